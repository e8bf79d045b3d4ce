// b720 panel: commands to the server (POST /api/...), their replies shown under the mode panel and
// the instructor panel, and the autopilot's and the instructor's buttons.
import { $, commandHeaders, live } from './util.js';

export async function post(path, body) {
  try {
    const r = await fetch(path, { method: 'POST', headers: commandHeaders, body: JSON.stringify(body) });
    let j = null;
    try { j = await r.json(); } catch (e) { j = null; }
    if (!j || typeof j.ok !== 'boolean') return { ok: false, why: `HTTP ${r.status}, no reply object` };
    return j;
  } catch (e) {
    return { ok: false, why: 'no reply: ' + e.message };
  }
}
const msgTimers = {};
export function message(id, text, state, ms) {
  const m = $(id);
  m.textContent = text; m.setAttribute('data-state', state);
  clearTimeout(msgTimers[id]);
  msgTimers[id] = setTimeout(() => { m.textContent = ''; m.setAttribute('data-state', ''); }, ms || 6000);
}
async function apCommand(body, label) {
  const r = await post('/api/autopilot', body);
  if (r.ok) message('ap-message', label + ': ' + (r.why || 'accepted'), 'ok', r.why ? 5000 : 2500);
  else message('ap-message', r.why || (label + ' refused (no reason given)'), 'refused', 6000);
  return r;
}
async function instr(path, body, label) {
  const r = await post(path, body);
  if (r.ok) message('instr-message', label + ': ' + (r.why || 'done'), 'ok', 4000);
  else message('instr-message', label + ': ' + (r.why || 'refused'), 'refused', 6000);
  return r;
}
export function apDisconnect() {
  const S = live.state, ap = (S && S.ap) || {};
  const chans = ['pitch', 'roll', 'yaw'].filter((c) => ap[c + '_engaged']);
  if (!chans.length) { message('ap-message', 'A/P DISC: no channel engaged', 'ok', 2000); return; }
  // One request: the binary takes every channel off in the same step.
  post('/api/autopilot', { action: 'disconnect' }).then((r) => {
    if (!r.ok) message('ap-message', r.why, 'refused');
    else message('ap-message', 'A/P DISC: ' + chans.join(', ') + ' disengaged', 'ok', 3000);
  });
}
export const toggleFreeze = () => { const S = live.state; return instr('/api/freeze', { frozen: !(S && S.frozen) }, S && S.frozen ? 'resume' : 'freeze'); };
/** The autopilot's and the instructor's buttons and forms: each click one POST. */
export function wireCommands() {
  document.querySelectorAll('.ap-ch').forEach((b) => b.addEventListener('click', () => {
    const on = b.getAttribute('data-engaged') === 'true';
    apCommand({ action: on ? 'disengage' : 'engage', channel: b.dataset.channel }, (on ? 'disengage ' : 'engage ') + b.dataset.channel);
  }));
  document.querySelectorAll('.ap-sel').forEach((b) => b.addEventListener('click', () => {
    const on = b.getAttribute('data-lit') === 'true';
    apCommand({ action: on ? 'deselect' : 'select', selector: b.dataset.selector }, (on ? 'deselect ' : 'select ') + b.textContent);
  }));
  $('ap-ga').addEventListener('click', () => apCommand({ action: 'go_around' }, 'go-around'));
  $('ap-disc').addEventListener('click', apDisconnect);
  $('freeze-button').addEventListener('click', toggleFreeze);
  $('reset-button').addEventListener('click', () => instr('/api/reset', {}, 'reset'));
  $('time-scale-select').addEventListener('change', (e) => { instr('/api/time_scale', { time_scale: Number(e.target.value) }, 'time scale'); e.target.blur(); });
  $('repo-button').addEventListener('click', () => { const v = $('repo-select').value; if (v) instr('/api/reposition', { point: v }, 'reposition ' + v); });
  $('env-form').addEventListener('submit', (e) => {
    e.preventDefault();
    const body = {};
    const num = (id, k) => { const v = $(id).value.trim(); if (v !== '') body[k] = Number(v); };
    num('env-wind-from', 'wind_from_deg'); num('env-wind-speed', 'wind_speed_kt'); num('env-isa', 'isa_deviation_degC');
    if ($('env-turbulence').value) body.turbulence = $('env-turbulence').value;
    if (!Object.keys(body).length) { message('instr-message', 'environment: nothing to set (blank fields are left as they are)', 'refused', 3000); return; }
    instr('/api/environment', body, 'environment');
  });
  document.querySelectorAll('.fail-eng').forEach((b) => b.addEventListener('click', () => instr('/api/fail_engine', { engine: Number(b.dataset.engine) }, 'fail engine ' + b.dataset.engine)));
}
