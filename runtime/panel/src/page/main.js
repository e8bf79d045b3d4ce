// b720 instrument panel: reads the state stream (GET /events, SSE), draws the instruments, and
// sends the pilot's and the instructor's commands (POST /api/...). docs/panel-protocol.md.
// The entry module (index.html loads it as type="module"); the others:
//   util.js      helpers, formatters, units, `live` (the state, /api/limits, /api/config)
//   pfd.js       the primary flight display        systems.js  controls, engines, configuration
//   map.js       approach map and profile          panels.js   header, data rows, autopilot, lists
//   commands.js  POSTs and their replies           input.js    keyboard and gamepad
import { wireCommands } from './commands.js';
import { sentSnapshot, startInput } from './input.js';
import { drawMap, record } from './map.js';
import { drawAp, drawHeader, drawLists } from './panels.js';
import { buildPfd, drawPfd } from './pfd.js';
import { buildCfg, buildCtl, buildEng, drawCfg, drawCtl, drawEng } from './systems.js';
import { $, attr, isNum, live } from './util.js';

let lastMsgMs = 0;

function onState(ev) {
  let s;
  try { s = JSON.parse(ev.data); } catch (e) { return; }
  if (!s || typeof s !== 'object') return;
  live.state = s;
  lastMsgMs = Date.now();
  setLink('live');
  record(s);
  drawHeader(s); drawPfd(s); drawAp(s); drawCtl(s); drawEng(s); drawCfg(s); drawLists(s);
  mapSoon();
}
// The map and profile are rebuilt at most 5 times a second, always with the latest state.
let mapLast = 0, mapTimer = null;
function mapSoon() {
  if (mapTimer) return;
  const wait = 200 - (Date.now() - mapLast);
  const draw = () => { mapTimer = null; mapLast = Date.now(); if (live.state) drawMap(live.state); };
  if (wait <= 0) draw(); else mapTimer = setTimeout(draw, wait);
}
function setLink(k) {
  attr('link-status', 'data-link', k);
  $('link-status').textContent = { live: 'LIVE', held: 'HELD', lost: 'NO DATA', connecting: 'CONNECTING' }[k];
  attr('panel', 'data-stale', k !== 'live' && k !== 'held');
}
// While frozen, or after the run's end, the binary publishes no new state (the stream stays open
// with comments): the last state is then held, not stale. A closed stream is lost at once.
const isHeld = () => { const S = live.state; return !!(S && (S.frozen || (S.outcome !== null && S.outcome !== undefined))); };
function checkLink(closed) {
  if (!lastMsgMs) { setLink('connecting'); return; }
  if (Date.now() - lastMsgMs <= 1500) { setLink('live'); return; }
  setLink(!closed && isHeld() ? 'held' : 'lost');
}

// ---------------------------------------------------------------- start
async function getJson(path) {
  try { const r = await fetch(path, { cache: 'no-store' }); return r.ok ? await r.json() : null; } catch (e) { return null; }
}
async function loadLimits() {
  const l = await getJson('/api/limits');
  const ok = l && ['column_in', 'wheel_deg', 'pedal_in'].every((k) => Array.isArray(l[k]) && l[k].length === 2 && l[k].every(isNum));
  if (ok) {
    live.limits = l;
    if (Array.isArray(l.speed_brake_deg)) $('sb-range').max = l.speed_brake_deg[1];
  } else {
    $('ctl-owner').textContent = 'GET /api/limits failed: keyboard and gamepad flying off; retrying';
    setTimeout(loadLimits, 2000);
  }
}
async function loadPoints() {
  const p = await getJson('/api/reposition');
  const sel = $('repo-select');
  sel.textContent = '';
  const pts = p && Array.isArray(p.points) ? p.points : [];
  for (const pt of pts) { const o = document.createElement('option'); o.value = pt.name; o.textContent = pt.name; o.title = pt.description || ''; sel.appendChild(o); }
  if (!pts.length) { const o = document.createElement('option'); o.value = ''; o.textContent = '(no points)'; sel.appendChild(o); }
  const desc = () => { const pt = pts.find((x) => x.name === sel.value); $('repo-desc').textContent = pt ? pt.description || '' : ''; };
  sel.addEventListener('change', desc);
  desc();
}
function fit() {
  const k = Math.min(window.innerWidth / 1280, window.innerHeight / 800);
  const p = $('panel');
  p.style.transform = `translate(${Math.max(0, (window.innerWidth - 1280 * k) / 2)}px, 0) scale(${k})`;
}
// GET /api/config: what the page draws with (every aircraft and airport datum); nothing is built
// before it has arrived.
const configOk = (c) => c && c.ils && Array.isArray(c.ils.markers) && c.surfaces && Array.isArray(c.flap_detents_deg) &&
  c.flap_detents_deg.length > 1 && isNum(c.thrust_full_scale_lbf) && isNum(c.bank_limit_deg) && isNum(c.stab_trim_hold_timeout_s);
async function loadConfig() {
  for (;;) {
    const c = await getJson('/api/config');
    if (configOk(c)) return c;
    setLink('connecting');
    $('link-status').textContent = 'NO CONFIG';
    await new Promise((r) => setTimeout(r, 2000));
  }
}

// read-only view for tests and the browser console
window.b720panel = Object.freeze({ state: () => live.state, limits: () => live.limits, config: () => live.config, sent: sentSnapshot });
window.addEventListener('resize', fit);
fit();
live.config = Object.freeze(await loadConfig());
buildPfd(); buildCtl(); buildEng(); buildCfg();
wireCommands();
startInput();
loadLimits();
loadPoints();
const es = new EventSource('/events' + location.search);
es.addEventListener('state', onState);
es.addEventListener('error', () => checkLink(es.readyState !== EventSource.OPEN));
setInterval(() => checkLink(es.readyState !== EventSource.OPEN), 250);
