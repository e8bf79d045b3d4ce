// b720 panel: the primary flight display (FMA, attitude, speed and altitude tapes, vertical speed,
// ILS scales, heading arc), built once and drawn from each state.
import { $, attr, clamp, el, fhdg, fint, fsign, isNum, live, rad, setVal, show, wrap180 } from './util.js';

const pfd = $('pfd');
const CX = 258, CY = 240, K = 8;                 // ADI centre, px per degree of pitch
const P = {};
export function buildPfd() {
  const defs = el('defs', {}, pfd);
  const cp = el('clipPath', { id: 'adi-clip' }, defs);
  el('rect', { x: 118, y: 90, width: 280, height: 300, rx: 10 }, cp);
  const cs = el('clipPath', { id: 'spd-clip' }, defs); el('rect', { x: 22, y: 80, width: 78, height: 320 }, cs);
  const ca = el('clipPath', { id: 'alt-clip' }, defs); el('rect', { x: 432, y: 80, width: 80, height: 320 }, ca);
  const ch = el('clipPath', { id: 'hdg-clip' }, defs); el('rect', { x: 112, y: 446, width: 292, height: 74 }, ch);
  const pat = el('pattern', { id: 'hatch', width: 8, height: 8, patternUnits: 'userSpaceOnUse', patternTransform: 'rotate(45)' }, defs);
  el('rect', { width: 4, height: 8, fill: '#ffb300' }, pat);

  // FMA
  const fma = el('g', { id: 'fma' }, pfd);
  el('rect', { x: 22, y: 4, width: 530, height: 44, fill: '#000', stroke: '#2c333b' }, fma);
  for (let i = 1; i < 4; i++) el('line', { x1: 22 + i * 132.5, y1: 6, x2: 22 + i * 132.5, y2: 46, class: 'sdim' }, fma);
  const cell = (i, id) => {
    const x = 22 + i * 132.5 + 66;
    P[id + '1'] = el('text', { x, y: 24, 'text-anchor': 'middle', 'font-size': 15, 'font-weight': 'bold', class: 'tg', id: 'fma-' + id }, fma, '');
    P[id + '2'] = el('text', { x, y: 42, 'text-anchor': 'middle', 'font-size': 12, class: 't', id: 'fma-' + id + '-armed' }, fma, '');
  };
  cell(0, 'spd'); cell(1, 'roll'); cell(2, 'pitch'); cell(3, 'ap');
  P.spd1.setAttribute('class', 'tm');

  // ADI
  const adi = el('g', { 'clip-path': 'url(#adi-clip)' }, pfd);
  const hz = el('g', { id: 'adi-horizon' }, adi);
  P.hz = hz;
  el('rect', { x: CX - 700, y: CY - 1400, width: 1400, height: 1400, fill: '#2f6fb3' }, hz);
  el('rect', { x: CX - 700, y: CY, width: 1400, height: 1400, fill: '#7a4f24' }, hz);
  el('line', { x1: CX - 700, y1: CY, x2: CX + 700, y2: CY, stroke: '#fff', 'stroke-width': 2 }, hz);
  const ladClip = el('clipPath', { id: 'ladder-clip' }, defs);
  el('rect', { x: CX - 100, y: CY - 104, width: 200, height: 216 }, ladClip);
  const ladOuter = el('g', { 'clip-path': 'url(#ladder-clip)' }, adi);
  P.lad = el('g', {}, ladOuter);
  const lad = el('g', { class: 's', 'stroke-width': 1.6 }, P.lad);
  for (let p = -90; p <= 90; p += 2.5) {
    if (p === 0) continue;
    const y = CY - p * K, w = p % 10 === 0 ? 45 : p % 5 === 0 ? 24 : 10;
    el('line', { x1: CX - w, y1: y, x2: CX + w, y2: y }, lad);
    if (p % 10 === 0) {
      el('text', { x: CX - w - 4, y: y + 4, 'text-anchor': 'end', 'font-size': 12, class: 't', stroke: 'none' }, P.lad, Math.abs(p));
      el('text', { x: CX + w + 4, y: y + 4, 'text-anchor': 'start', 'font-size': 12, class: 't', stroke: 'none' }, P.lad, Math.abs(p));
    }
  }
  // flight-path marker: gamma up the ladder, drift (track - heading) across it
  const fpm = el('g', { id: 'fpm' }, P.lad);
  el('circle', { cx: 0, cy: 0, r: 6, stroke: '#000', 'stroke-width': 4, fill: 'none' }, fpm);
  el('path', { d: 'M-18 0H-6M6 0H18M0 -6V-14', stroke: '#000', 'stroke-width': 4 }, fpm);
  el('circle', { cx: 0, cy: 0, r: 6, stroke: '#3fdc6a', 'stroke-width': 2, fill: 'none' }, fpm);
  el('path', { d: 'M-18 0H-6M6 0H18M0 -6V-14', stroke: '#3fdc6a', 'stroke-width': 2 }, fpm);
  P.fpm = fpm;
  // autopilot command bars (theta_cmd, phi_cmd), magenta
  P.fdPitch = el('line', { id: 'fd-pitch', x1: CX - 60, x2: CX + 60, y1: CY, y2: CY, stroke: '#ff4fe0', 'stroke-width': 3 }, adi);
  P.fdRoll = el('line', { id: 'fd-roll', x1: CX, x2: CX, y1: CY - 60, y2: CY + 60, stroke: '#ff4fe0', 'stroke-width': 3 }, adi);
  // bank scale (fixed) and sky pointer (rolls with the horizon)
  const R = 122;
  const bs = el('g', { stroke: '#fff', 'stroke-width': 2 }, adi);
  el('path', { d: `M${CX - R * Math.sin(60 * rad)} ${CY - R * Math.cos(60 * rad)} A${R} ${R} 0 0 1 ${CX + R * Math.sin(60 * rad)} ${CY - R * Math.cos(60 * rad)}`, fill: 'none' }, bs);
  for (const a of [-60, -45, -30, -20, -10, 10, 20, 30, 45, 60]) {
    const L = Math.abs(a) === 30 || Math.abs(a) === 60 ? 14 : 8;
    const s = Math.sin(a * rad), c = Math.cos(a * rad);
    el('line', { x1: CX + R * s, y1: CY - R * c, x2: CX + (R + L) * s, y2: CY - (R + L) * c }, bs);
  }
  el('path', { d: `M${CX} ${CY - R} l-7 -12 h14 z`, fill: 'none' }, bs);
  P.bank = el('g', { id: 'bank-pointer' }, adi);
  P.bankTri = el('path', { d: `M${CX} ${CY - R} l-8 13 h16 z`, fill: '#fff', stroke: '#000' }, P.bank);
  // aircraft symbol
  const ac = el('g', { fill: '#000', stroke: '#ffd21f', 'stroke-width': 2.5 }, pfd);
  el('path', { d: `M${CX - 78} ${CY - 4} h50 v16 h-10 v-8 h-40 z` }, ac);
  el('path', { d: `M${CX + 78} ${CY - 4} h-50 v16 h10 v-8 h40 z` }, ac);
  el('rect', { x: CX - 5, y: CY - 5, width: 10, height: 10 }, ac);
  // radio height
  el('rect', { x: CX - 46, y: 360, width: 92, height: 22, fill: '#000', opacity: 0.75 }, pfd);
  el('text', { x: CX - 40, y: 376, 'font-size': 11, class: 'tdim' }, pfd, 'RA');
  P.ra = el('text', { x: CX + 40, y: 377, 'text-anchor': 'end', 'font-size': 16, class: 't', id: 'h-gear-value', 'data-value': '' }, pfd, '---');
  el('rect', { x: 118, y: 90, width: 280, height: 300, rx: 10, fill: 'none', stroke: '#2c333b' }, pfd);

  // marker lights
  P.mk = {};
  [['outer', 'OM', '#3d8bff'], ['middle', 'MM', '#ffb300'], ['inner', 'IM', '#f2f4f6']].forEach(([name, lab, col], i) => {
    const x = 330 + i * 32;
    const g = el('g', { id: 'marker-' + name, 'data-lit': 'false' }, pfd);
    el('circle', { cx: x, cy: 68, r: 12, fill: col, class: 'mk', 'data-lit': 'false' }, g);
    el('text', { x, y: 72, 'text-anchor': 'middle', 'font-size': 10, 'font-weight': 'bold', class: 'mkt' }, g, lab);
    P.mk[name] = g;
  });
  el('text', { x: 318, y: 72, 'text-anchor': 'end', 'font-size': 10, class: 'tdim' }, pfd, 'MKR');

  // speed tape
  el('rect', { x: 22, y: 80, width: 78, height: 320, fill: '#262b31' }, pfd);
  P.spdTape = el('g', { 'clip-path': 'url(#spd-clip)' }, pfd);
  P.spdTicks = el('g', {}, P.spdTape);
  P.spdBug = el('path', { id: 'speed-bug', d: 'M100 0 l-8 -8 h-6 v16 h6 z', fill: 'none', stroke: '#ff4fe0', 'stroke-width': 2 }, P.spdTape);
  el('path', { d: `M22 ${CY - 14} h62 l8 -0 l8 14 l-8 14 h-70 z`, fill: '#000', stroke: '#fff', 'stroke-width': 1.5 }, pfd);
  P.ias = el('text', { x: 82, y: CY + 7, 'text-anchor': 'end', 'font-size': 20, class: 't', id: 'ias-value', 'data-value': '' }, pfd, '---');
  el('text', { x: 24, y: 74, 'font-size': 11, class: 'tdim' }, pfd, 'SPD');
  P.spdSel = el('text', { x: 98, y: 75, 'text-anchor': 'end', 'font-size': 15, class: 'tm', id: 'speed-target-tape' }, pfd, '---');
  el('text', { x: 24, y: 418, 'font-size': 12, class: 'tdim' }, pfd, 'M');
  P.mach = el('text', { x: 98, y: 418, 'text-anchor': 'end', 'font-size': 14, class: 't', id: 'mach-value', 'data-value': '' }, pfd, '---');
  el('text', { x: 24, y: 436, 'font-size': 12, class: 'tdim' }, pfd, 'EAS');
  P.ve = el('text', { x: 98, y: 436, 'text-anchor': 'end', 'font-size': 14, class: 't', id: 've-value', 'data-value': '' }, pfd, '---');

  // altitude tape
  el('rect', { x: 432, y: 80, width: 80, height: 320, fill: '#262b31' }, pfd);
  P.altTape = el('g', { 'clip-path': 'url(#alt-clip)' }, pfd);
  P.altTicks = el('g', {}, P.altTape);
  P.rwyElev = el('rect', { id: 'alt-runway', x: 432, y: 0, width: 14, height: 300, fill: 'url(#hatch)' }, P.altTape);
  el('path', { d: `M432 ${CY} l8 -14 h72 v28 h-72 z`, fill: '#000', stroke: '#fff', 'stroke-width': 1.5 }, pfd);
  P.alt = el('text', { x: 508, y: CY + 7, 'text-anchor': 'end', 'font-size': 20, class: 't', id: 'alt-value', 'data-value': '' }, pfd, '---');
  el('text', { x: 434, y: 74, 'font-size': 11, class: 'tdim' }, pfd, 'ALT ft');
  el('text', { x: 518, y: 96, 'font-size': 10, class: 'tdim' }, pfd, 'V/S');
  el('text', { x: 434, y: 418, 'font-size': 11, class: 'tdim' }, pfd, 'RWY');
  P.elev = el('text', { x: 510, y: 418, 'text-anchor': 'end', 'font-size': 13, class: 'ta', id: 'runway-elevation-value', 'data-value': '' }, pfd, '---');

  // vertical speed
  el('path', { d: 'M516 100 h18 l20 60 v160 l-20 60 h-18 z', fill: '#1b1f24' }, pfd);
  const vsf = (v) => { const a = Math.abs(v), s = Math.sign(v);
    return s * (a <= 1000 ? 0.06 * a : a <= 2000 ? 60 + 0.04 * (a - 1000) : 100 + 35 * Math.min(1, (a - 2000) / 4000)); };
  P.vsf = vsf;
  for (const v of [-6000, -2000, -1500, -1000, -500, 0, 500, 1000, 1500, 2000, 6000]) {
    const y = CY - vsf(v), big = v === 0 || Math.abs(v) % 1000 === 0;
    el('line', { x1: 516, y1: y, x2: big ? 526 : 522, y2: y, class: 's', 'stroke-width': big ? 2 : 1 }, pfd);
    if (v !== 0 && big) el('text', { x: 529, y: y + 4, 'font-size': 11, class: 't' }, pfd, Math.abs(v / 1000));
  }
  P.vsNeedle = el('line', { id: 'vs-needle', x1: 556, y1: CY, x2: 520, y2: CY, stroke: '#fff', 'stroke-width': 2.5 }, pfd);
  P.vs = el('text', { x: 554, y: 74, 'text-anchor': 'end', 'font-size': 13, class: 't', id: 'vs-value', 'data-value': '' }, pfd, '---');
  el('text', { x: 554, y: 392, 'text-anchor': 'end', 'font-size': 10, class: 'tdim' }, pfd, 'fpm');

  // glide-slope scale (right of the ADI): + above the path, the pointer deflects down
  const gs = el('g', {}, pfd);
  el('text', { x: 414, y: 164, 'text-anchor': 'middle', 'font-size': 10, class: 'tdim' }, gs, 'GS');
  for (const d of [-2, -1, 1, 2]) el('circle', { cx: 414, cy: CY + 32 * d, r: 4, class: 's', 'stroke-width': 1.5 }, gs);
  el('line', { x1: 403, y1: CY, x2: 425, y2: CY, stroke: '#ffd21f', 'stroke-width': 2 }, gs);
  P.gsPtr = el('path', { id: 'gs-pointer', d: 'M0 -9 L7 0 L0 9 L-7 0 Z', fill: '#ff4fe0', stroke: '#000' }, gs);
  // localizer scale (below the ADI): + right of course, the pointer deflects left
  const loc = el('g', {}, pfd);
  el('text', { x: CX - 104, y: 412, 'text-anchor': 'end', 'font-size': 10, class: 'tdim' }, loc, 'LOC');
  for (const d of [-2, -1, 1, 2]) el('circle', { cx: CX + 40 * d, cy: 408, r: 4, class: 's', 'stroke-width': 1.5 }, loc);
  el('line', { x1: CX, y1: 396, x2: CX, y2: 420, stroke: '#ffd21f', 'stroke-width': 2 }, loc);
  P.locPtr = el('path', { id: 'loc-pointer', d: 'M-9 0 L0 -7 L9 0 L0 7 Z', fill: '#ff4fe0', stroke: '#000' }, loc);

  // heading arc (a compass rose centred below the display), track marker, runway course
  const HCY = 722, HR = 270;
  P.HCY = HCY;
  const hg = el('g', { 'clip-path': 'url(#hdg-clip)' }, pfd);
  el('circle', { cx: CX, cy: HCY, r: HR, fill: '#1b1f24', stroke: '#7d8793' }, hg);
  P.rose = el('g', { id: 'hdg-rose' }, hg);
  for (let d = 0; d < 360; d += 5) {
    const L = d % 10 === 0 ? 12 : 7;
    el('line', { x1: CX, y1: HCY - HR, x2: CX, y2: HCY - HR + L, class: 's', 'stroke-width': 1.5, transform: `rotate(${d} ${CX} ${HCY})` }, P.rose);
    if (d % 10 === 0) {
      el('text', { x: CX, y: HCY - HR + 28, 'text-anchor': 'middle', 'font-size': d % 30 === 0 ? 15 : 13, class: 't', transform: `rotate(${d} ${CX} ${HCY})` }, P.rose, String(d / 10));
    }
  }
  P.crs = el('line', { id: 'course-pointer', x1: CX, y1: HCY - HR, x2: CX, y2: HCY - HR + 16, stroke: '#ff4fe0', 'stroke-width': 4 }, P.rose);
  P.trk = el('g', { id: 'track-marker' }, hg);
  el('path', { d: `M${CX} ${HCY - HR + 33} l-6 9 l6 9 l6 -9 z`, fill: 'none', stroke: '#3fdc6a', 'stroke-width': 2 }, P.trk);
  el('line', { x1: CX, y1: HCY - HR + 51, x2: CX, y2: HCY - HR + 80, stroke: '#3fdc6a', 'stroke-width': 1.5 }, P.trk);
  el('path', { d: `M${CX} ${HCY - HR + 1} l-7 -10 h14 z`, fill: '#fff' }, pfd);
  el('rect', { x: CX - 30, y: 420, width: 60, height: 22, fill: '#000', stroke: '#fff', 'stroke-width': 1.5 }, pfd);
  P.hdg = el('text', { x: CX, y: 437, 'text-anchor': 'middle', 'font-size': 17, class: 't', id: 'heading-value', 'data-value': '' }, pfd, '---');
  el('text', { x: CX - 36, y: 437, 'text-anchor': 'end', 'font-size': 11, class: 'tm' }, pfd, 'CRS');
  P.crsTxt = el('text', { x: CX - 64, y: 437, 'text-anchor': 'end', 'font-size': 13, class: 'tm', id: 'course-value', 'data-value': '' }, pfd, '---');
  el('text', { x: CX + 36, y: 437, 'font-size': 11, class: 'tg' }, pfd, 'TRK');
  P.trkTxt = el('text', { x: CX + 64, y: 437, 'font-size': 13, class: 'tg', id: 'track-rose-value', 'data-value': '' }, pfd, '---');
  // ILS numbers (dots) under the speed tape and over the heading
  el('text', { x: 24, y: 452, 'font-size': 12, class: 'tdim' }, pfd, 'TAS');
  P.tas = el('text', { x: 98, y: 452, 'text-anchor': 'end', 'font-size': 14, class: 't', id: 'tas-value', 'data-value': '' }, pfd, '---');
  el('text', { x: 24, y: 472, 'font-size': 11, class: 'tdim' }, pfd, 'LOC dots');
  P.locDots = el('text', { x: 98, y: 486, 'text-anchor': 'end', 'font-size': 14, class: 'tm', id: 'loc-dots-value', 'data-value': '' }, pfd, '---');
  el('text', { x: 24, y: 500, 'font-size': 11, class: 'tdim' }, pfd, 'GS dots');
  P.gsDots = el('text', { x: 98, y: 516, 'text-anchor': 'end', 'font-size': 14, class: 'tm', id: 'gs-dots-value', 'data-value': '' }, pfd, '---');
  el('text', { x: 434, y: 466, 'font-size': 11, class: 'tdim' }, pfd, 'MARKER');
  P.mkTxt = el('text', { x: 552, y: 482, 'text-anchor': 'end', 'font-size': 14, class: 't', id: 'marker-value', 'data-value': '' }, pfd, '---');
  el('text', { x: 434, y: 500, 'font-size': 11, class: 'tdim' }, pfd, 'G/P');
  P.gpa = el('text', { x: 552, y: 516, 'text-anchor': 'end', 'font-size': 14, class: 't', id: 'gs-angle-value', 'data-value': '' }, pfd, '---');
}

// Ticks of a tape around a centre value: rebuilt when the value leaves the built window.
function tape(g, centre, built, step, labelEvery, pxPer, x0, width, left, fmtLab, min) {
  if (built !== null && Math.abs(centre - built) < labelEvery * 2) return built;
  while (g.firstChild) g.removeChild(g.firstChild);
  const c = Math.round(centre / labelEvery) * labelEvery, span = labelEvery * 6;
  for (let v = c - span; v <= c + span; v += step) {
    if (min !== undefined && v < min) continue;
    const y = -(v - c) * pxPer, lab = Math.abs(v % labelEvery) < 1e-6;
    const xa = left ? x0 : x0 + width, xb = left ? x0 + (lab ? 12 : 7) : x0 + width - (lab ? 12 : 7);
    el('line', { x1: xa, y1: y, x2: xb, y2: y, class: 's', 'stroke-width': 1.5 }, g);
    if (lab) el('text', { x: left ? x0 + 16 : x0 + width - 16, y: y + 5, 'text-anchor': left ? 'start' : 'end', 'font-size': 14, class: 't' }, g, fmtLab(v));
  }
  g.dataset.centre = c;
  return c;
}
let spdBuilt = null, altBuilt = null;

export function drawPfd(s) {
  const pitch = s.pitch_deg, bank = s.bank_deg;
  const att = isNum(pitch) && isNum(bank);
  if (att) P.hz.setAttribute('transform', `rotate(${-bank} ${CX} ${CY}) translate(0 ${pitch * K})`);
  if (att) P.lad.setAttribute('transform', `rotate(${-bank} ${CX} ${CY}) translate(0 ${pitch * K})`);
  if (att) P.bank.setAttribute('transform', `rotate(${-bank} ${CX} ${CY})`);
  P.bankTri.setAttribute('fill', att && Math.abs(bank) > live.config.bank_limit_deg ? '#ffb300' : '#fff');   // past the autopilot's
  const drift = isNum(s.track_deg) && isNum(s.heading_deg) ? clamp(wrap180(s.track_deg - s.heading_deg), -15, 15) : null;
  const fpmOn = isNum(s.gamma_deg) && drift !== null && att;
  show(P.fpm, fpmOn);
  if (fpmOn) P.fpm.setAttribute('transform', `translate(${CX + drift * K} ${CY - s.gamma_deg * K})`);
  P.fpm.setAttribute('data-gamma', fpmOn ? s.gamma_deg : 'null');
  P.fpm.setAttribute('data-drift', fpmOn ? drift.toFixed(3) : 'null');
  const ap = s.ap || {};
  const fdp = ap.pitch_engaged && isNum(ap.theta_cmd_deg) && att;
  show(P.fdPitch, fdp);
  if (fdp) { const y = CY - clamp(ap.theta_cmd_deg - pitch, -12, 12) * K; P.fdPitch.setAttribute('y1', y); P.fdPitch.setAttribute('y2', y); }
  const fdr = ap.roll_engaged && isNum(ap.phi_cmd_deg) && att;
  show(P.fdRoll, fdr);
  if (fdr) { const x = CX + clamp(ap.phi_cmd_deg - bank, -25, 25) * 3; P.fdRoll.setAttribute('x1', x); P.fdRoll.setAttribute('x2', x); }

  // speed
  const ias = s.ias_kt;
  setVal('ias-value', ias, fint);
  if (isNum(ias)) {
    spdBuilt = tape(P.spdTicks, ias, spdBuilt, 5, 10, 4, 22, 78, false, (v) => v, 0);
    P.spdTicks.setAttribute('transform', `translate(0 ${CY + (ias - spdBuilt) * 4})`);
  }
  const tgt = ap.speed_target_kt;
  setVal('speed-target-tape', tgt, fint);
  show(P.spdBug, isNum(tgt) && isNum(ias));
  if (isNum(tgt) && isNum(ias)) P.spdBug.setAttribute('transform', `translate(0 ${clamp(CY - (tgt - ias) * 4, 84, 396)})`);
  setVal('mach-value', s.mach, (v) => v.toFixed(3).replace(/^0/, ''));
  setVal('ve-value', s.ve_kt, fint);
  setVal('tas-value', s.tas_kt, fint);

  // altitude
  const alt = s.alt_ft;
  setVal('alt-value', alt, fint);
  if (isNum(alt)) {
    altBuilt = tape(P.altTicks, alt, altBuilt, 100, 200, 0.36, 432, 80, true, (v) => v, undefined);
    P.altTicks.setAttribute('transform', `translate(0 ${CY + (alt - altBuilt) * 0.36})`);
  }
  const elev = s.runway ? s.runway.elevation_ft : null;
  setVal('runway-elevation-value', elev, fint);
  show(P.rwyElev, isNum(elev) && isNum(alt));
  if (isNum(elev) && isNum(alt)) P.rwyElev.setAttribute('y', CY + (alt - elev) * 0.36);
  setVal('h-gear-value', s.h_gear_ft, fint);
  const vs = s.vs_fpm;
  setVal('vs-value', vs, (v) => (v > 0 ? '+' : '') + Math.round(v / 10) * 10);
  if (isNum(vs)) P.vsNeedle.setAttribute('y2', CY - P.vsf(vs));

  // heading
  const hdg = s.heading_deg;
  setVal('heading-value', hdg, fhdg);
  if (isNum(hdg)) P.rose.setAttribute('transform', `rotate(${-hdg} ${CX} ${P.HCY})`);
  const trk = s.track_deg;
  setVal('track-rose-value', trk, fhdg);
  show(P.trk, isNum(trk) && isNum(hdg));
  if (isNum(trk) && isNum(hdg)) P.trk.setAttribute('transform', `rotate(${wrap180(trk - hdg)} ${CX} ${P.HCY})`);
  const crs = s.runway ? s.runway.heading_deg : null;
  setVal('course-value', crs, fhdg);
  show(P.crs, isNum(crs));
  if (isNum(crs)) P.crs.setAttribute('transform', `rotate(${crs} ${CX} ${P.HCY})`);

  // ILS
  const ils = s.ils || {};
  const full = live.config.ils.full_scale_dots;   // the receiver's full scale: the pointer hollow there
  setVal('loc-dots-value', ils.loc_dots, fsign(2));
  setVal('gs-dots-value', ils.gs_dots, fsign(2));
  show(P.locPtr, isNum(ils.loc_dots));
  if (isNum(ils.loc_dots)) {
    const d = clamp(ils.loc_dots, -1.1 * full, 1.1 * full);
    P.locPtr.setAttribute('transform', `translate(${CX - d * 40} 408)`);   // right of course: needle left
    P.locPtr.setAttribute('fill', Math.abs(ils.loc_dots) >= full ? 'none' : '#ff4fe0');
    P.locPtr.setAttribute('stroke', Math.abs(ils.loc_dots) >= full ? '#ff4fe0' : '#000');
  }
  show(P.gsPtr, isNum(ils.gs_dots));
  if (isNum(ils.gs_dots)) {
    const d = clamp(ils.gs_dots, -1.1 * full, 1.1 * full);
    P.gsPtr.setAttribute('transform', `translate(414 ${CY + d * 32})`);      // above the path: needle down
    P.gsPtr.setAttribute('fill', Math.abs(ils.gs_dots) >= full ? 'none' : '#ff4fe0');
    P.gsPtr.setAttribute('stroke', Math.abs(ils.gs_dots) >= full ? '#ff4fe0' : '#000');
  }
  const mk = ils.marker || 'none';
  setVal('marker-value', mk, (v) => v.toUpperCase());
  for (const name of ['outer', 'middle', 'inner']) {
    const lit = !!ils.marker_active && mk === name;
    const g = P.mk[name];
    if (g.getAttribute('data-lit') !== String(lit)) { g.setAttribute('data-lit', String(lit)); g.firstChild.setAttribute('data-lit', String(lit)); }
  }
  setVal('gs-angle-value', ils.glideslope_angle_deg, (v) => v.toFixed(2) + '\u00b0');

  // FMA
  const ROLL = { attitude: ['ATT', ''], heading: ['HDG HOLD', ''], localizer_armed: ['', 'LOC ARMED'], localizer: ['LOC', ''] };
  const PITCH = { attitude: ['ATT', ''], altitude_hold: ['ALT HOLD', ''], glideslope: ['G/S', ''], flare: ['FLARE', ''], go_around: ['GO AROUND', ''] };
  const anyEng = ap.pitch_engaged || ap.roll_engaged || ap.yaw_engaged;
  const rm = ROLL[ap.roll_mode] || [String(ap.roll_mode || '---'), ''];
  const pm = PITCH[ap.pitch_mode] || [String(ap.pitch_mode || '---'), ''];
  const sel = ap.selectors || {};
  const pmArmed = ap.pitch_mode === 'altitude_hold' && sel.gs_auto ? 'G/S' : ap.pitch_mode === 'glideslope' ? 'FLARE' : '';
  P.roll1.textContent = ap.roll_engaged ? rm[0] : ''; P.roll2.textContent = ap.roll_engaged ? rm[1] : '';
  P.pitch1.textContent = ap.pitch_engaged ? pm[0] : ''; P.pitch2.textContent = ap.pitch_engaged ? pmArmed : '';
  P.spd1.textContent = isNum(tgt) ? 'SPD ' + Math.round(tgt) : '';
  P.spd2.textContent = isNum(tgt) ? 'pilot speed hold' : '';
  P.ap1.textContent = anyEng ? 'A/P' : 'A/P OFF';
  P.ap1.setAttribute('class', anyEng ? 'tg' : 'ta');
  P.ap2.textContent = anyEng ? ['pitch', 'roll', 'yaw'].filter((c) => ap[c + '_engaged']).map((c) => c.toUpperCase()).join(' ') : '';
}
