// b720 panel: the approach map (runway up) and the vertical profile, drawn from the state and the
// ILS siting of GET /api/config; the trail and the ground-speed estimate kept from the states.
import { $, clamp, el, FPS_PER_KT, fhdg, FT_PER_NM, isNum, live, rad, setVal } from './util.js';

const map = $('map'), prof = $('prof');
const MW = 364, MH = 250, PW = 364, PH = 140;
const RANGES = [1, 2, 5, 10, 20, 40, 80];
const MARKER_COLOUR = { outer: '#3d8bff', middle: '#ffb300', inner: '#f2f4f6' };
const hist = [];          // [{t, along, cross, h}] for the map and profile
let groundspeedKt = null;
/** The ground speed shown: the state's, or the page's estimate from 3 s of positions (kt; null until then). */
export const groundSpeedKt = () => groundspeedKt;
function rwyFrame(s) {
  // along (past the threshold) and cross (right of the centreline) from the position and the runway
  const r = s.runway, p = s.position;
  if (!r || !p || !isNum(p.north_ft) || !isNum(p.east_ft) || !isNum(r.heading_deg)) return null;
  const dn = p.north_ft - r.threshold_north_ft, de = p.east_ft - r.threshold_east_ft, h = r.heading_deg * rad;
  return { along: dn * Math.cos(h) + de * Math.sin(h), cross: -dn * Math.sin(h) + de * Math.cos(h) };
}
function heightAbove(s) {
  if (s.ils && isNum(s.ils.height_ft)) return s.ils.height_ft;
  if (isNum(s.alt_ft) && s.runway && isNum(s.runway.elevation_ft)) return s.alt_ft - s.runway.elevation_ft;
  return isNum(s.h_gear_ft) ? s.h_gear_ft : null;
}
export function drawMap(s) {
  while (map.firstChild) map.removeChild(map.firstChild);
  while (prof.firstChild) prof.removeChild(prof.firstChild);
  const r = s.runway || {}, f = rwyFrame(s);
  if (!f) { el('text', { x: MW / 2, y: MH / 2, 'text-anchor': 'middle', class: 'tdim' }, map, 'no position'); return; }
  const Lr = isNum(r.length_ft) ? r.length_ft : 0, Wr = isNum(r.width_ft) ? r.width_ft : 0;   // unknown: the threshold only
  const ils = live.config.ils;
  const markers = ils.markers.map((m) => [m.name, -m.distance_ft, MARKER_COLOUR[m.name] || '#f2f4f6']);
  const d = Math.max(-f.along, Math.abs(f.cross) * 1.6, 0) / FT_PER_NM;
  const R = RANGES.find((x) => x * 0.92 >= d) || RANGES[RANGES.length - 1];
  setVal('map-range-value', R);
  const sc = (MH - 50) / (R * FT_PER_NM);                    // px per ft
  const y0 = f.along > 0 ? MH - 60 + f.along * sc : 34;          // threshold
  const X = (cross) => MW / 2 + cross * sc, Y = (along) => y0 - along * sc;
  // localizer full-scale wedge, extended centreline with nmi ticks
  const ant = Lr + ils.localizer_beyond_far_end_ft, far = -R * FT_PER_NM * 1.2;
  const hw = (a) => ils.localizer_width_at_threshold_ft / 2 * (ant - a) / ant;
  el('path', { d: `M${X(0)} ${Y(ant)} L${X(-hw(far))} ${Y(far)} M${X(0)} ${Y(ant)} L${X(hw(far))} ${Y(far)}`, stroke: '#4fd6ff', 'stroke-opacity': 0.35, fill: 'none' }, map);
  el('line', { x1: X(0), y1: Y(0), x2: X(0), y2: Y(far), stroke: '#f2f4f6', 'stroke-dasharray': '6 5', 'stroke-opacity': 0.7 }, map);
  const tickEvery = R <= 2 ? 0.5 : R <= 10 ? 1 : R <= 20 ? 5 : 10, labEvery = R <= 2 ? 1 : R <= 5 ? 1 : R <= 10 ? 5 : R <= 20 ? 5 : 20;
  for (let nm = tickEvery; nm <= R * 1.2; nm += tickEvery) {
    const y = Y(-nm * FT_PER_NM);
    el('line', { x1: X(0) - 4, y1: y, x2: X(0) + 4, y2: y, class: 's' }, map);
    if (Math.abs(nm / labEvery - Math.round(nm / labEvery)) < 1e-6) el('text', { x: X(0) + 7, y: y + 4, 'font-size': 10, class: 'tdim' }, map, nm);
  }
  for (const [name, a, col] of markers) {
    el('ellipse', { cx: X(0), cy: Y(a), rx: 9, ry: 3, fill: 'none', stroke: col, 'stroke-width': 1.5, 'data-marker': name }, map);
  }
  el('rect', { x: X(0) - Math.max(2, Wr * sc / 2), y: Y(Lr), width: Math.max(4, Wr * sc), height: Lr * sc, fill: '#9aa3ad', stroke: '#fff' }, map);
  el('line', { x1: X(-Wr), y1: Y(0), x2: X(Wr), y2: Y(0), stroke: '#3fdc6a', 'stroke-width': 2 }, map);
  // trail, track vector, aircraft
  if (hist.length > 1) {
    el('polyline', { points: hist.map((p) => `${X(p.cross).toFixed(1)},${Y(p.along).toFixed(1)}`).join(' '), fill: 'none', stroke: '#3fdc6a', 'stroke-opacity': 0.5 }, map);
  }
  const rh = isNum(r.heading_deg) ? r.heading_deg : 0;
  const ax = X(f.cross), ay = Y(f.along);
  if (isNum(s.track_deg)) {
    const L = (groundspeedKt ? groundspeedKt * FPS_PER_KT * 60 : FT_PER_NM) * sc, a = (s.track_deg - rh) * rad;
    el('line', { id: 'map-track', x1: ax, y1: ay, x2: ax + L * Math.sin(a), y2: ay - L * Math.cos(a), stroke: '#ff4fe0', 'stroke-width': 1.5, 'stroke-dasharray': '5 3' }, map);
  }
  const acg = el('g', { id: 'map-aircraft', transform: `translate(${ax.toFixed(1)} ${ay.toFixed(1)}) rotate(${isNum(s.heading_deg) ? s.heading_deg - rh : 0})` }, map);
  el('path', { d: 'M0 -9 L2 -3 L9 1 L9 3 L2 1 L1.5 6 L4 8 L4 9 L0 8 L-4 9 L-4 8 L-1.5 6 L-2 1 L-9 3 L-9 1 L-2 -3 Z', fill: '#ffd21f', stroke: '#000', 'stroke-width': 0.8 }, acg);
  // north arrow and labels
  const na = el('g', { transform: `translate(${MW - 24} 26) rotate(${-rh})` }, map);
  el('circle', { cx: 0, cy: 0, r: 17, fill: 'none', stroke: '#2c333b' }, na);
  el('path', { d: 'M0 10 V-9 M-4 -5 L0 -11 L4 -5', stroke: '#f2f4f6', 'stroke-width': 1.5, fill: 'none' }, na);
  el('text', { x: 0, y: 0, 'text-anchor': 'middle', 'font-size': 10, class: 't', transform: `translate(0 -20) rotate(${rh})`, dy: 4 }, na, 'N');
  el('text', { x: 6, y: 14, 'font-size': 10, class: 'tdim' }, map, `RWY ${fhdg(rh)}  ${Math.round(Lr)} x ${Math.round(Wr)} ft`);
  el('text', { x: 6, y: 27, 'font-size': 10, class: 'tdim' }, map, `to thr ${(Math.max(0, -f.along) / FT_PER_NM).toFixed(1)} NM`);
  el('text', { x: 6, y: 40, 'font-size': 10, class: 'tdim' }, map, `GS ${groundspeedKt ? Math.round(groundspeedKt) + ' kt' : '---'}`);
  el('text', { x: 6, y: 53, 'font-size': 10, class: 'tm' }, map, 'track, 60 s');

  // profile: distance to the threshold (nmi, left = far) against height above the runway
  const h = heightAbove(s);
  const gsa = s.ils && isNum(s.ils.glideslope_angle_deg) ? s.ils.glideslope_angle_deg : ils.glideslope_angle_deg;
  const a0 = -R * FT_PER_NM, a1 = Math.max(Lr * 0.3, R * FT_PER_NM * 0.12);
  const pathH = (a) => (ils.glideslope_antenna_past_threshold_ft - a) * Math.tan(gsa * rad);
  const hmax = Math.max(pathH(a0), isNum(h) ? h : 0, 200) * 1.15;
  const x0p = 34, x1p = PW - 6, yb = PH - 16, yt = 8;
  const PX = (a) => x0p + (a - a0) / (a1 - a0) * (x1p - x0p), PY = (hh) => yb - hh / hmax * (yb - yt);
  el('rect', { x: x0p, y: yt, width: x1p - x0p, height: yb - yt, fill: 'none', stroke: '#2c333b' }, prof);
  const hstep = [100, 200, 500, 1000, 2000, 5000, 10000].find((x) => hmax / x <= 4);
  for (let hh = 0; hh <= hmax; hh += hstep) {
    el('line', { x1: x0p, y1: PY(hh), x2: x1p, y2: PY(hh), stroke: '#2c333b' }, prof);
    el('text', { x: x0p - 3, y: PY(hh) + 4, 'text-anchor': 'end', 'font-size': 9, class: 'tdim' }, prof, hh >= 1000 ? hh / 1000 + 'k' : hh);
  }
  for (let nm = 0; nm <= R; nm += tickEvery) {
    const x = PX(-nm * FT_PER_NM);
    el('line', { x1: x, y1: yb, x2: x, y2: yb + 3, class: 'sdim' }, prof);
    if (Math.abs(nm / labEvery - Math.round(nm / labEvery)) < 1e-6) el('text', { x, y: PH - 3, 'text-anchor': 'middle', 'font-size': 9, class: 'tdim' }, prof, nm);
  }
  el('text', { x: x0p + 4, y: yt + 10, 'font-size': 9, class: 'tdim' }, prof, 'height ft / NM to threshold, glide path ' + gsa.toFixed(1) + '\u00b0');
  for (const [name, a, col] of markers) if (a > a0) el('line', { x1: PX(a), y1: yt, x2: PX(a), y2: yb, stroke: col, 'stroke-opacity': 0.6, 'stroke-dasharray': '2 3', 'data-marker': name }, prof);
  const wedge = (da) => `M${PX(ils.glideslope_antenna_past_threshold_ft)} ${PY(0)} L${PX(a0)} ${PY((ils.glideslope_antenna_past_threshold_ft - a0) * Math.tan((gsa + da) * rad))}`;
  el('path', { d: wedge(ils.glideslope_full_scale_deg) + wedge(-ils.glideslope_full_scale_deg), stroke: '#ff4fe0', 'stroke-opacity': 0.3, fill: 'none' }, prof);
  el('line', { id: 'prof-glidepath', x1: PX(ils.glideslope_antenna_past_threshold_ft), y1: PY(0), x2: PX(a0), y2: PY(pathH(a0)), stroke: '#ff4fe0', 'stroke-width': 1.5 }, prof);
  el('line', { x1: PX(0), y1: yb, x2: PX(Math.min(Lr, a1)), y2: yb, stroke: '#9aa3ad', 'stroke-width': 4 }, prof);
  if (hist.length > 1) el('polyline', { points: hist.filter((p) => isNum(p.h)).map((p) => `${PX(p.along).toFixed(1)},${PY(p.h).toFixed(1)}`).join(' '), fill: 'none', stroke: '#3fdc6a', 'stroke-opacity': 0.6 }, prof);
  if (isNum(h)) el('circle', { id: 'prof-aircraft', cx: PX(clamp(f.along, a0, a1)), cy: PY(clamp(h, 0, hmax)), r: 4, fill: '#ffd21f', stroke: '#000' }, prof);
}
export function record(s) {
  const f = rwyFrame(s);
  if (!isNum(s.t_s) || !f) return;
  const last = hist[hist.length - 1];
  if (last && (s.t_s < last.t - 1e-6 || s.t_s - last.t > 120)) { hist.length = 0; groundspeedKt = null; }   // reset, reposition
  if (!hist.length || s.t_s - hist[hist.length - 1].t >= 0.5) {
    hist.push({ t: s.t_s, along: f.along, cross: f.cross, h: heightAbove(s) });
    if (hist.length > 1500) hist.splice(0, hist.length - 1500);
  }
  // ground speed over the last ~3 s of samples (not in the state)
  let j = hist.length - 1;
  while (j > 0 && s.t_s - hist[j].t < 3) j--;
  const p = hist[j], dt = s.t_s - p.t;
  groundspeedKt = isNum(s.ground_speed_kt) ? s.ground_speed_kt
    : dt >= 0.9 ? Math.hypot(f.along - p.along, f.cross - p.cross) / dt / FPS_PER_KT : groundspeedKt;
}
