// b720 panel: the helpers every module uses (SVG elements, displayed numbers, formatters), the unit
// conversions, and `live`, what the page has from the server: the latest state, GET /api/limits
// and GET /api/config (every aircraft and airport datum the page draws with).

const NS = 'http://www.w3.org/2000/svg';
export const $ = (id) => document.getElementById(id);
// The server's per-process secret, which it writes into the page it serves: every command carries
// it (X-B720-Token), so that no page of another origin, which cannot read this one, can act.
const tokenMeta = document.querySelector('meta[name="b720-token"]');
export const commandHeaders = { 'Content-Type': 'application/json', 'X-B720-Token': tokenMeta ? tokenMeta.content : '' };
export const isNum = (v) => typeof v === 'number' && isFinite(v);
export const clamp = (v, lo, hi) => Math.min(hi, Math.max(lo, v));
export const wrap180 = (a) => ((a % 360) + 540) % 360 - 180;
export const rad = Math.PI / 180;
// Definitions, as runtime/core/include/b720/core/units.h states them: the international foot and
// nautical mile (1852 m), the knot (1852 m/h).
const M_PER_FT = 0.3048;
export const FT_PER_NM = 1852 / M_PER_FT;
export const FPS_PER_KT = 1852 / 3600 / M_PER_FT;

/** What the page has from the server (docs/panel-protocol.md). */
export const live = {
  state: null,    // the latest state (GET /events)
  limits: null,   // GET /api/limits: the pilot's control travel
  config: null,   // GET /api/config: ILS siting, surface ranges, thrust scale, flap detents
};

export function el(tag, attrs, parent, text) {
  const e = document.createElementNS(NS, tag);
  for (const k in attrs) e.setAttribute(k, attrs[k]);
  if (text !== undefined) e.textContent = text;
  if (parent) parent.appendChild(e);
  return e;
}
// A displayed number: text formatted, data-value the value as received ("null" when not applicable).
export function setVal(id, v, f) {
  const e = $(id);
  if (!e) return;
  if (v === null || v === undefined || (typeof v === 'number' && !isFinite(v))) {
    if (e.getAttribute('data-value') !== 'null') { e.textContent = '---'; e.setAttribute('data-value', 'null'); }
    return;
  }
  const s = String(v);
  if (e.getAttribute('data-value') !== s) { e.textContent = f ? f(v) : s; e.setAttribute('data-value', s); }
}
export const fx = (n) => (v) => v.toFixed(n);
export const fint = (v) => Math.round(v).toString();
export const fhdg = (v) => String(Math.round(((v % 360) + 360) % 360) || 360).padStart(3, '0');
export const fsign = (n) => (v) => { const r = Number(v.toFixed(n)) || 0; return (r > 0 ? '+' : '') + r.toFixed(n); };
export const fthou = (v) => Math.round(v).toLocaleString('en-US');
export const attr = (id, k, v) => { const e = $(id); if (e && e.getAttribute(k) !== String(v)) e.setAttribute(k, String(v)); };
export const show = (e, on) => e.setAttribute('visibility', on ? 'visible' : 'hidden');
