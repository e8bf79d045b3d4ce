// b720 panel: the flight controls (column, wheel, pedals, surfaces, forces), the four engines and the
// configuration (flaps, gear, speed brake, stabilizer), built once and drawn from each state.
import { $, clamp, el, fsign, fthou, fx, isNum, live, setVal, show } from './util.js';

// ---------------------------------------------------------------- flight controls
const ctl = $('ctl');
const C = {};
export function buildCtl() {
  el('text', { x: 80, y: 11, 'text-anchor': 'middle', 'font-size': 10, class: 'tdim' }, ctl, 'COLUMN / WHEEL');
  el('rect', { x: 20, y: 18, width: 120, height: 120, fill: '#0b0d10', class: 'sdim' }, ctl);
  el('path', { d: 'M80 18V138M20 78H140', class: 'sdim', 'stroke-dasharray': '3 3' }, ctl);
  el('text', { x: 80, y: 30, 'text-anchor': 'middle', 'font-size': 9, class: 'tdim' }, ctl, 'FWD');
  el('text', { x: 80, y: 134, 'text-anchor': 'middle', 'font-size': 9, class: 'tdim' }, ctl, 'AFT');
  el('text', { x: 24, y: 82, 'font-size': 9, class: 'tdim' }, ctl, 'L');
  el('text', { x: 136, y: 82, 'text-anchor': 'end', 'font-size': 9, class: 'tdim' }, ctl, 'R');
  C.yoke = el('circle', { id: 'yoke-dot', cx: 80, cy: 78, r: 6, fill: '#4fd6ff', stroke: '#000' }, ctl);
  el('text', { x: 80, y: 156, 'text-anchor': 'middle', 'font-size': 9, class: 'tdim' }, ctl, 'square = travel of /api/limits');
  const bar = (y, label, id) => {
    el('text', { x: 165, y: y - 6, 'font-size': 10, class: 'tdim' }, ctl, label);
    el('rect', { x: 165, y, width: 150, height: 10, fill: '#0b0d10', class: 'sdim' }, ctl);
    el('line', { x1: 240, y1: y - 2, x2: 240, y2: y + 12, class: 'sdim' }, ctl);
    return el('rect', { id, x: 236, y: y - 2, width: 8, height: 14, fill: '#4fd6ff' }, ctl);
  };
  C.pedal = bar(24, 'PEDAL    L \u2190 \u2192 R', 'pedal-bar');
  C.elev = bar(62, 'ELEVATOR up \u2190 \u2192 down', 'elevator-bar');
  C.ail = bar(100, 'AILERON  L \u2190 \u2192 R', 'aileron-bar');
  C.rud = bar(138, 'RUDDER   L \u2190 \u2192 R', 'rudder-bar');
  const rows = [['COLUMN', 'column-value', 'in', 'stick-force-value'], ['WHEEL', 'wheel-value', 'deg', 'wheel-force-value'],
    ['PEDAL', 'pedal-value', 'in', 'pedal-force-value'], ['ELEV', 'elevator-value', 'deg'], ['AIL', 'aileron-value', 'deg'], ['RUD', 'rudder-value', 'deg']];
  el('text', { x: 448, y: 11, 'text-anchor': 'end', 'font-size': 10, class: 'tdim' }, ctl, 'POSITION');
  el('text', { x: 530, y: 11, 'text-anchor': 'end', 'font-size': 10, class: 'tdim' }, ctl, 'FORCE lbf');
  rows.forEach(([lab, id, unit, fid], i) => {
    const y = 32 + i * 24;
    el('text', { x: 336, y, 'font-size': 12, class: 'tdim' }, ctl, lab);
    el('text', { x: 448, y, 'text-anchor': 'end', 'font-size': 14, class: 't', id, 'data-value': '' }, ctl, '---');
    el('text', { x: 452, y, 'font-size': 10, class: 'tdim' }, ctl, unit);
    if (fid) el('text', { x: 530, y, 'text-anchor': 'end', 'font-size': 14, class: 'tc', id: fid, 'data-value': '' }, ctl, '---');
  });
}
const norm = (v, lo, hi) => (v >= 0 ? v / (hi || 1) : -v / (lo || -1));   // to -1..1 over an asymmetric travel
export function drawCtl(s) {
  const c = s.controls || {};
  setVal('column-value', c.column_in, fsign(2)); setVal('wheel-value', c.wheel_deg, fsign(1));
  setVal('pedal-value', c.pedal_in, fsign(2)); setVal('elevator-value', c.elevator_deg, fsign(1));
  setVal('aileron-value', c.aileron_deg, fsign(1)); setVal('rudder-value', c.rudder_deg, fsign(1));
  setVal('stick-force-value', c.stick_force_lbf, fsign(1)); setVal('wheel-force-value', c.wheel_force_lbf, fsign(1));
  setVal('pedal-force-value', c.pedal_force_lbf, fsign(1));
  const L = live.limits || {}, SURF = live.config.surfaces;
  const cl = L.column_in || [-1, 1], wl = L.wheel_deg || [-1, 1], pl = L.pedal_in || [-1, 1];
  if (isNum(c.column_in) && isNum(c.wheel_deg)) {
    C.yoke.setAttribute('cx', 80 + 60 * clamp(norm(c.wheel_deg, wl[0], wl[1]), -1, 1));
    C.yoke.setAttribute('cy', 78 - 60 * clamp(c.column_in >= 0 ? c.column_in / cl[1] : c.column_in / -cl[0], -1, 1));
  }
  const place = (r, v, lo, hi, sign) => { if (isNum(v)) r.setAttribute('x', 236 + sign * 75 * clamp(v >= 0 ? v / Math.abs(hi) : v / Math.abs(lo), -1, 1)); };
  place(C.pedal, c.pedal_in, pl[0], pl[1], -1);            // + = left pedal: pointer left
  place(C.elev, c.elevator_deg, SURF.elevator_deg[0], SURF.elevator_deg[1], 1);
  place(C.ail, c.aileron_deg, SURF.aileron_deg[0], SURF.aileron_deg[1], 1);
  place(C.rud, c.rudder_deg, SURF.rudder_deg[0], SURF.rudder_deg[1], -1);  // + = TE left: pointer left
}


// ---------------------------------------------------------------- engines and configuration
const eng = $('eng'), E = [];
export function buildEng() {
  for (let i = 0; i < 4; i++) {
    const x = 6 + i * 81, g = el('g', { id: 'eng' + (i + 1), 'data-failed': 'false' }, eng);
    el('rect', { x, y: 2, width: 75, height: 146, rx: 3, fill: '#0b0d10', stroke: '#2c333b', class: 'frame' }, g);
    el('text', { x: x + 37, y: 15, 'text-anchor': 'middle', 'font-size': 12, class: 't' }, g, 'ENG ' + (i + 1));
    el('rect', { x: x + 8, y: 22, width: 14, height: 80, fill: '#1b1f24', class: 'sdim' }, g);
    el('rect', { x: x + 30, y: 22, width: 38, height: 80, fill: '#1b1f24', class: 'sdim' }, g);
    const thr = el('rect', { x: x + 8, y: 102, width: 14, height: 0, fill: '#4fd6ff' }, g);
    const th = el('rect', { x: x + 30, y: 102, width: 38, height: 0, fill: '#3fdc6a' }, g);
    el('text', { x: x + 15, y: 113, 'text-anchor': 'middle', 'font-size': 8, class: 'tdim' }, g, 'THR');
    el('text', { x: x + 49, y: 113, 'text-anchor': 'middle', 'font-size': 8, class: 'tdim' }, g, 'THRUST');
    el('text', { x: x + 72, y: 128, 'text-anchor': 'end', 'font-size': 13, class: 'tc', id: `eng${i + 1}-throttle-value`, 'data-value': '' }, g, '---');
    el('text', { x: x + 72, y: 144, 'text-anchor': 'end', 'font-size': 13, class: 't', id: `eng${i + 1}-thrust-value`, 'data-value': '' }, g, '---');
    const fail = el('text', { x: x + 37, y: 68, 'text-anchor': 'middle', 'font-size': 18, 'font-weight': 'bold', fill: '#ff3b30', stroke: '#000', 'stroke-width': 3, 'paint-order': 'stroke', visibility: 'hidden' }, g, 'FAIL');
    E.push({ g, thr, th, fail });
  }
}
export function drawEng(s) {
  const es = Array.isArray(s.engines) ? s.engines : [];
  for (let i = 0; i < 4; i++) {
    const e = es[i] || {}, o = E[i];
    setVal(`eng${i + 1}-throttle-value`, e.throttle, fx(2));
    setVal(`eng${i + 1}-thrust-value`, e.thrust_lbf, fthou);
    const h1 = isNum(e.throttle) ? 80 * clamp(e.throttle, 0, 1) : 0, h2 = isNum(e.thrust_lbf) ? 80 * clamp(e.thrust_lbf / live.config.thrust_full_scale_lbf, 0, 1) : 0;
    o.thr.setAttribute('y', 102 - h1); o.thr.setAttribute('height', h1);
    o.th.setAttribute('y', 102 - h2); o.th.setAttribute('height', h2);
    const failed = !!e.failed;
    if (o.g.getAttribute('data-failed') !== String(failed)) {
      o.g.setAttribute('data-failed', String(failed));
      o.g.setAttribute('class', failed ? 'eng-failed' : '');
      show(o.fail, failed);
      o.th.setAttribute('fill', failed ? '#ff3b30' : '#3fdc6a');
      const b = document.querySelector(`.fail-eng[data-engine="${i + 1}"]`);
      if (b) b.setAttribute('data-failed', String(failed));
    }
  }
}

const cfg = $('cfg'), G = {};
export function buildCfg() {
  el('text', { x: 6, y: 12, 'font-size': 10, class: 'tdim' }, cfg, 'FLAPS');
  el('rect', { x: 14, y: 18, width: 12, height: 86, fill: '#0b0d10', class: 'sdim' }, cfg);
  const det = live.config.flap_detents_deg;
  for (const f of det) {
    const y = 18 + f / det[det.length - 1] * 86;
    el('line', { x1: 26, y1: y, x2: 32, y2: y, class: 'sdim' }, cfg);
    el('text', { x: 35, y: y + 4, 'font-size': 10, class: 'tdim' }, cfg, f);
  }
  G.flap = el('rect', { x: 14, y: 18, width: 12, height: 0, fill: '#f2f4f6' }, cfg);
  G.flapCmd = el('path', { id: 'flap-cmd-bug', d: 'M0 0 l-8 -5 v10 z', fill: '#4fd6ff' }, cfg);
  el('text', { x: 60, y: 34, 'font-size': 10, class: 'tdim' }, cfg, 'POS');
  el('text', { x: 112, y: 50, 'text-anchor': 'end', 'font-size': 15, class: 't', id: 'flaps-value', 'data-value': '' }, cfg, '---');
  el('text', { x: 60, y: 74, 'font-size': 10, class: 'tdim' }, cfg, 'LEVER');
  el('text', { x: 112, y: 90, 'text-anchor': 'end', 'font-size': 15, class: 'tc', id: 'flap-cmd-value', 'data-value': '' }, cfg, '---');

  el('text', { x: 130, y: 12, 'font-size': 10, class: 'tdim' }, cfg, 'GEAR');
  G.lights = [[160, 22], [134, 50], [186, 50]].map(([x, y]) => {
    const r = el('rect', { x, y, width: 24, height: 22, rx: 2, fill: '#0b0d10', stroke: '#2c333b' }, cfg);
    const t = el('text', { x: x + 12, y: y + 15, 'text-anchor': 'middle', 'font-size': 10, class: 'tdim' }, cfg, 'UP');
    return [r, t];
  });
  G.gearTxt = el('text', { x: 172, y: 92, 'text-anchor': 'middle', 'font-size': 13, class: 't', id: 'gear-value', 'data-value': '' }, cfg, '---');
  el('text', { x: 130, y: 108, 'font-size': 10, class: 'tdim' }, cfg, 'LEVER');
  el('text', { x: 214, y: 108, 'text-anchor': 'end', 'font-size': 12, class: 'tc', id: 'gear-cmd-value', 'data-value': '' }, cfg, '---');

  const hbar = (y, label, id, valId, unit) => {
    el('text', { x: 228, y: y - 4, 'font-size': 10, class: 'tdim' }, cfg, label);
    el('rect', { x: 228, y, width: 96, height: 8, fill: '#0b0d10', class: 'sdim' }, cfg);
    el('text', { x: 324, y: y + 26, 'text-anchor': 'end', 'font-size': 14, class: 't', id: valId, 'data-value': '' }, cfg, '---');
    el('text', { x: 228, y: y + 26, 'font-size': 10, class: 'tdim' }, cfg, unit);
    return el('rect', { id, x: 228, y: y - 2, width: 5, height: 12, fill: '#4fd6ff' }, cfg);
  };
  G.sb = hbar(14, 'SPEED BRAKE', 'speed-brake-bar', 'speed-brake-value', 'deg');
  G.stab = hbar(64, 'STABILIZER', 'stab-bar', 'stab-value', 'deg');
}
export function drawCfg(s) {
  const c = s.config || {};
  const det = live.config.flap_detents_deg, full = det[det.length - 1];   // the lever's last detent: a full bar
  setVal('flaps-value', c.flaps_deg, fx(1)); setVal('flap-cmd-value', c.flap_cmd_deg, fx(0));
  if (isNum(c.flaps_deg)) G.flap.setAttribute('height', 86 * clamp(c.flaps_deg / full, 0, 1));
  show(G.flapCmd, isNum(c.flap_cmd_deg));
  if (isNum(c.flap_cmd_deg)) G.flapCmd.setAttribute('transform', `translate(13 ${18 + 86 * clamp(c.flap_cmd_deg / full, 0, 1)})`);
  const g = c.gear;
  setVal('gear-value', g, (v) => (v >= 0.999 ? 'DOWN' : v <= 0.001 ? 'UP' : 'TRANSIT ' + Math.round(v * 100) + '%'));
  const state = !isNum(g) ? 'off' : g >= 0.999 ? 'down' : g <= 0.001 ? 'up' : 'transit';
  for (const [r, t] of G.lights) {
    r.setAttribute('fill', state === 'down' ? '#3fdc6a' : state === 'transit' ? '#ffb300' : '#0b0d10');
    t.setAttribute('class', state === 'up' || state === 'off' ? 'tdim' : '');
    t.setAttribute('fill', state === 'down' || state === 'transit' ? '#000' : '');
    t.textContent = state === 'down' ? 'DN' : state === 'transit' ? 'TR' : 'UP';
  }
  setVal('gear-cmd-value', c.gear_cmd, (v) => (v ? 'DOWN' : 'UP'));
  const sbHi = live.limits && live.limits.speed_brake_deg ? live.limits.speed_brake_deg[1] : null;
  setVal('speed-brake-value', c.speed_brake_deg, fx(1));
  if (isNum(c.speed_brake_deg) && isNum(sbHi)) G.sb.setAttribute('x', 228 + 91 * clamp(c.speed_brake_deg / sbHi, 0, 1));
  const st = live.config.surfaces.stabilizer_deg;
  setVal('stab-value', c.stabilizer_deg, fsign(2));
  if (isNum(c.stabilizer_deg)) G.stab.setAttribute('x', 228 + 91 * clamp((c.stabilizer_deg - st[0]) / (st[1] - st[0]), 0, 1));
  if (document.activeElement !== $('sb-range') && isNum(c.speed_brake_deg)) $('sb-range').value = c.speed_brake_deg;
  if (document.activeElement !== $('flap-select') && isNum(c.flap_cmd_deg)) $('flap-select').value = String(nearestDetent(c.flap_cmd_deg));
}
export const nearestDetent = (f) => live.config.flap_detents_deg.reduce((a, b) => (Math.abs(b - f) < Math.abs(a - f) ? b : a));
