// b720 panel: the pilot's inputs, keyboard and gamepad, to POST /api/controls (docs/panel-protocol.md:
// at most one packet every 30 ms, only what changed, inside GET /api/limits).
import { apDisconnect, message, post, toggleFreeze } from './commands.js';
import { $, clamp, commandHeaders, isNum, live } from './util.js';

// Column, wheel and pedals: held keys ramp at RATE (x 0.25 with Shift); released, they return to
// centre at CENTRE (a self-centring yoke). An axis is sent only after the pilot has moved it.
const RATE = { column_in: 4, wheel_deg: 120, pedal_in: 4 };       // per second
const CENTRE = { column_in: 8, wheel_deg: 240, pedal_in: 8 };
const STEP = { column_in: 0.01, wheel_deg: 0.1, pedal_in: 0.01 };
const THR_RATE = 0.25, SEND_MIN_MS = 30;
// A held trim is renewed at half the server's hold timeout (GET /api/config), so one renewal may be lost.
const trimRenewMs = () => live.config.stab_trim_hold_timeout_s * 1000 / 2;
const inp = { column_in: 0, wheel_deg: 0, pedal_in: 0, owned: {}, src: {}, thr: null, thrOwned: false };
const held = new Set();
let pending = {};                       // discrete fields for the next packet
const sent = {};                        // last value sent per field
let lastSend = 0, trim = 0, trimSrc = null, trimSentAt = 0;
const queue = (o) => { Object.assign(pending, o); };
function setTrim(v, src) { trim = v; trimSrc = v ? src : null; pending.stab_trim = v; trimSentAt = 0; }
const typing = (e) => { const t = e.target; return t && (t.tagName === 'INPUT' || t.tagName === 'SELECT' || t.tagName === 'TEXTAREA'); };
const KEYAXIS = { ArrowUp: ['column_in', 1], ArrowDown: ['column_in', -1], ArrowLeft: ['wheel_deg', -1], ArrowRight: ['wheel_deg', 1],
  KeyZ: ['pedal_in', 1], KeyX: ['pedal_in', -1] };
function flapStep(dir) {
  const S = live.state, fl = live.limits && live.limits.flaps_deg;
  const cur = 'flaps_deg' in pending ? pending.flaps_deg : S && S.config && isNum(S.config.flap_cmd_deg) ? S.config.flap_cmd_deg : 0;
  const det = live.config.flap_detents_deg.filter((d) => !fl || (d >= fl[0] && d <= fl[1]));
  const next = dir > 0 ? det.find((d) => d > cur + 0.01) : det.slice().reverse().find((d) => d < cur - 0.01);
  if (next !== undefined) queue({ flaps_deg: next });
}
function sbStep(dir) {
  const S = live.state, hi = live.limits && live.limits.speed_brake_deg ? live.limits.speed_brake_deg[1] : null;
  if (!isNum(hi)) return;
  const cur = 'speed_brake_deg' in pending ? pending.speed_brake_deg : S && S.config && isNum(S.config.speed_brake_deg) ? S.config.speed_brake_deg : 0;
  queue({ speed_brake_deg: clamp(Math.round((cur + dir * hi / 4) / (hi / 4)) * (hi / 4), 0, hi) });
}
function gearToggle() {
  const S = live.state;
  const cur = 'gear' in pending ? (pending.gear === 'down' ? 1 : 0) : S && S.config ? S.config.gear_cmd : 0;
  queue({ gear: cur ? 'up' : 'down' });
}
function toggleHelp() { $('help').hidden = !$('help').hidden; }
// Gamepad: an axis is taken over once it moves 0.1 from where it was first seen or last left.
const pad = { rest: {}, buttons: [] };
const dead = (v) => (Math.abs(v) < 0.05 ? 0 : (v - Math.sign(v) * 0.05) / 0.95);
function pollPad() {
  const pads = navigator.getGamepads ? Array.from(navigator.getGamepads()).filter(Boolean) : [];
  const g = pads[0];
  const limits = live.limits;
  if (!g || !limits) return;
  const axes = [['wheel_deg', 0, 1], ['column_in', 1, -1], ['pedal_in', 2, -1], ['throttle', 3, -1]];
  for (const [name, i, sign] of axes) {
    if (i >= g.axes.length) continue;
    const a = g.axes[i];
    if (pad.rest[name] === undefined) pad.rest[name] = a;
    const mine = name === 'throttle' ? inp.thrOwned === 'pad' : inp.src[name] === 'pad';
    if (!mine && Math.abs(a - pad.rest[name]) < 0.1) continue;
    pad.rest[name] = a;
    if (name === 'throttle') { inp.thrOwned = 'pad'; const t = clamp((1 + sign * a) / 2, 0, 1); inp.thr = [t, t, t, t]; continue; }
    const [lo, hi] = limits[name], v = sign * dead(a);
    inp.owned[name] = true; inp.src[name] = 'pad';
    inp[name] = v >= 0 ? v * hi : -v * lo;
  }
  const btn = (i) => !!(g.buttons[i] && g.buttons[i].pressed);
  const edge = (i) => btn(i) && !pad.buttons[i];
  if (edge(0)) apDisconnect();
  if (edge(1)) gearToggle();
  if (edge(2)) flapStep(-1);
  if (edge(3)) flapStep(1);
  if (edge(4)) sbStep(-1);
  if (edge(5)) sbStep(1);
  if (edge(9)) toggleFreeze();
  if (edge(12)) setTrim(-1, 'pad');
  if (edge(13)) setTrim(1, 'pad');
  if (trimSrc === 'pad' && !btn(12) && !btn(13)) setTrim(0, null);
  pad.buttons = g.buttons.map((b) => b.pressed);
}

let lastTick = performance.now();
function tick() {
  const now = performance.now(), dt = Math.min(0.1, (now - lastTick) / 1000);
  lastTick = now;
  const S = live.state, limits = live.limits;
  if (!limits) return;
  pollPad();
  const fine = held.has('ShiftLeft') || held.has('ShiftRight');
  for (const name of ['column_in', 'wheel_deg', 'pedal_in']) {
    if (inp.src[name] !== 'keyboard') continue;
    let dir = 0;
    for (const code in KEYAXIS) if (held.has(code) && KEYAXIS[code][0] === name) dir += KEYAXIS[code][1];
    const [lo, hi] = limits[name];
    if (dir) inp[name] = clamp(inp[name] + dir * RATE[name] * (fine ? 0.25 : 1) * dt, lo, hi);
    else { const c = CENTRE[name] * dt; inp[name] = Math.abs(inp[name]) <= c ? 0 : inp[name] - Math.sign(inp[name]) * c; }
  }
  const tdir = (held.has('PageUp') ? 1 : 0) - (held.has('PageDown') ? 1 : 0);
  if (tdir) {
    if (!inp.thr || inp.thrOwned === 'pad') inp.thr = S && Array.isArray(S.engines) ? S.engines.map((e) => (isNum(e.throttle) ? e.throttle : 0)) : [0, 0, 0, 0];
    inp.thrOwned = 'keyboard';
    inp.thr = inp.thr.map((t) => clamp(t + tdir * THR_RATE * dt, 0, 1));
    $('thr-all').value = inp.thr[0];
  }
  if (now - lastSend < SEND_MIN_MS) return;
  const out = Object.assign({}, pending);
  for (const name of ['column_in', 'wheel_deg', 'pedal_in']) {
    if (!inp.owned[name]) continue;
    const v = Math.round(inp[name] / STEP[name]) * STEP[name];
    const r = Number(v.toFixed(3));
    if (sent[name] !== r) out[name] = r;
  }
  if (inp.thrOwned && inp.thr) {
    const t = inp.thr.map((x) => Number(x.toFixed(3)));
    if (JSON.stringify(t) !== JSON.stringify(sent.throttle)) out.throttle = t;
  }
  if (trim && now - trimSentAt > trimRenewMs()) out.stab_trim = trim;   // a held trim is renewed
  if (!Object.keys(out).length) return;
  pending = {};
  lastSend = now;
  if ('stab_trim' in out) trimSentAt = now;
  Object.assign(sent, out);
  const owner = Object.keys(inp.src).map((k) => k + ' ' + inp.src[k]).join(', ');
  $('ctl-owner').textContent = 'sent ' + Object.keys(out).join(', ') + (owner ? ' \u00b7 ' + owner : '');
  post('/api/controls', out).then((r) => { if (!r.ok) message('instr-message', 'controls: ' + r.why, 'refused'); });
}

/** The control widgets, the help, the keyboard, and the 16 ms tick that polls the gamepad and sends. */
export function startInput() {
  live.config.flap_detents_deg.forEach((f) => { const o = document.createElement('option'); o.value = String(f); o.textContent = f; $('flap-select').appendChild(o); });
  $('flap-select').addEventListener('change', (e) => { queue({ flaps_deg: Number(e.target.value) }); e.target.blur(); });
  $('gear-up').addEventListener('click', () => queue({ gear: 'up' }));
  $('gear-down').addEventListener('click', () => queue({ gear: 'down' }));
  $('sb-range').addEventListener('change', (e) => { queue({ speed_brake_deg: Number(e.target.value) }); e.target.blur(); });
  $('thr-all').addEventListener('input', (e) => { inp.thr = [0, 1, 2, 3].map(() => Number(e.target.value)); inp.thrOwned = true; });
  $('thr-all').addEventListener('change', (e) => e.target.blur());
  for (const [id, v] of [['trim-nd', -1], ['trim-nu', 1]]) {
    const b = $(id);
    b.addEventListener('pointerdown', () => setTrim(v, 'mouse'));
    for (const evn of ['pointerup', 'pointerleave', 'pointercancel']) b.addEventListener(evn, () => { if (trimSrc === 'mouse') setTrim(0, null); });
  }

  $('help-button').addEventListener('click', toggleHelp);
  $('help').addEventListener('click', () => { $('help').hidden = true; });
  window.addEventListener('keydown', (e) => {
    if (typing(e) || e.ctrlKey || e.metaKey || e.altKey) return;
    if (e.key === 'Shift') { held.add(e.code); return; }
    const ax = KEYAXIS[e.code];
    if (ax) { held.add(e.code); inp.owned[ax[0]] = true; inp.src[ax[0]] = 'keyboard'; e.preventDefault(); return; }
    if (e.code === 'PageUp' || e.code === 'PageDown') { held.add(e.code); e.preventDefault(); return; }
    if (e.code === 'Home' || e.code === 'End') { e.preventDefault(); if (!e.repeat) setTrim(e.code === 'Home' ? -1 : 1, 'key'); return; }
    if (e.repeat) return;
    switch (e.code) {
      case 'KeyF': flapStep(e.shiftKey ? -1 : 1); break;
      case 'KeyG': gearToggle(); break;
      case 'KeyB': sbStep(e.shiftKey ? -1 : 1); break;
      case 'KeyP': toggleFreeze(); break;
      case 'KeyA': apDisconnect(); break;
      case 'KeyH': toggleHelp(); break;
      case 'Slash': if (e.shiftKey) toggleHelp(); break;
      case 'Escape': $('help').hidden = true; break;
      default: return;
    }
    e.preventDefault();
  });
  window.addEventListener('keyup', (e) => {
    held.delete(e.code);
    if ((e.code === 'Home' || e.code === 'End') && trimSrc === 'key') setTrim(0, null);
  });
  window.addEventListener('blur', () => { held.clear(); if (trim) setTrim(0, null); });
  window.addEventListener('pagehide', () => {
    if (trim) fetch('/api/controls', { method: 'POST', keepalive: true, headers: commandHeaders, body: '{"stab_trim":0}' });
  });
  setInterval(tick, 16);
}

/** The last value sent per field (a copy; window.b720panel.sent()). */
export const sentSnapshot = () => Object.assign({}, sent);
