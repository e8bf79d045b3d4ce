// b720 instrument panel: reads the state stream (GET /events, SSE), draws the instruments, and
// sends the pilot's and the instructor's commands (POST /api/...). docs/panel-protocol.md.
'use strict';
(function () {
  const NS = 'http://www.w3.org/2000/svg';
  const $ = (id) => document.getElementById(id);
  const isNum = (v) => typeof v === 'number' && isFinite(v);
  const clamp = (v, lo, hi) => Math.min(hi, Math.max(lo, v));
  const wrap180 = (a) => ((a % 360) + 540) % 360 - 180;
  const rad = Math.PI / 180;
  const FT_PER_NM = 6076.12;
  // ILS siting of tables/autopilot/ils.yaml (the state does not carry it; drawing only)
  const GS_ANTENNA_FT = 1000, GS_FULL_DEG = 0.7, LOC_HALF_WIDTH_AT_THR_FT = 350, LOC_BEYOND_END_FT = 1000;
  const MARKERS = [['outer', -30380, '#3d8bff'], ['middle', -3500, '#ffb300'], ['inner', -1000, '#f2f4f6']];
  const FLAP_DETENTS = [0, 10, 20, 30, 40, 50];
  // display ranges not in GET /api/limits (README travel)
  const SURF = { elevator_deg: [-23.5, 15], aileron_deg: [-17, 17], rudder_deg: [-25, 25] };
  const STAB_RANGE = [-13, 1.5];
  const THRUST_FULL_LBF = 20000;

  function el(tag, attrs, parent, text) {
    const e = document.createElementNS(NS, tag);
    for (const k in attrs) e.setAttribute(k, attrs[k]);
    if (text !== undefined) e.textContent = text;
    if (parent) parent.appendChild(e);
    return e;
  }
  // A displayed number: text formatted, data-value the value as received ("null" when not applicable).
  function setVal(id, v, f) {
    const e = $(id);
    if (!e) return;
    if (v === null || v === undefined || (typeof v === 'number' && !isFinite(v))) {
      if (e.getAttribute('data-value') !== 'null') { e.textContent = '---'; e.setAttribute('data-value', 'null'); }
      return;
    }
    const s = String(v);
    if (e.getAttribute('data-value') !== s) { e.textContent = f ? f(v) : s; e.setAttribute('data-value', s); }
  }
  const fx = (n) => (v) => v.toFixed(n);
  const fint = (v) => Math.round(v).toString();
  const fhdg = (v) => String(Math.round(((v % 360) + 360) % 360) || 360).padStart(3, '0');
  const fsign = (n) => (v) => { const r = Number(v.toFixed(n)) || 0; return (r > 0 ? '+' : '') + r.toFixed(n); };
  const fthou = (v) => Math.round(v).toLocaleString('en-US');
  const attr = (id, k, v) => { const e = $(id); if (e && e.getAttribute(k) !== String(v)) e.setAttribute(k, String(v)); };
  const show = (e, on) => e.setAttribute('visibility', on ? 'visible' : 'hidden');

  let S = null;             // the latest state
  let limits = null;        // GET /api/limits
  let lastMsgMs = 0;
  const hist = [];          // [{t, along, cross, h}] for the map and profile
  let groundspeedKt = null;

  // ---------------------------------------------------------------- PFD
  const pfd = $('pfd');
  const CX = 258, CY = 240, K = 8;                 // ADI centre, px per degree of pitch
  const P = {};
  (function buildPfd() {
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
  })();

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

  function drawPfd(s) {
    const pitch = s.pitch_deg, bank = s.bank_deg;
    const att = isNum(pitch) && isNum(bank);
    if (att) P.hz.setAttribute('transform', `rotate(${-bank} ${CX} ${CY}) translate(0 ${pitch * K})`);
    if (att) P.lad.setAttribute('transform', `rotate(${-bank} ${CX} ${CY}) translate(0 ${pitch * K})`);
    if (att) P.bank.setAttribute('transform', `rotate(${-bank} ${CX} ${CY})`);
    P.bankTri.setAttribute('fill', att && Math.abs(bank) > 35 ? '#ffb300' : '#fff');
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
    setVal('loc-dots-value', ils.loc_dots, fsign(2));
    setVal('gs-dots-value', ils.gs_dots, fsign(2));
    show(P.locPtr, isNum(ils.loc_dots));
    if (isNum(ils.loc_dots)) {
      const d = clamp(ils.loc_dots, -2.2, 2.2);
      P.locPtr.setAttribute('transform', `translate(${CX - d * 40} 408)`);   // right of course: needle left
      P.locPtr.setAttribute('fill', Math.abs(ils.loc_dots) >= 2 ? 'none' : '#ff4fe0');
      P.locPtr.setAttribute('stroke', Math.abs(ils.loc_dots) >= 2 ? '#ff4fe0' : '#000');
    }
    show(P.gsPtr, isNum(ils.gs_dots));
    if (isNum(ils.gs_dots)) {
      const d = clamp(ils.gs_dots, -2.2, 2.2);
      P.gsPtr.setAttribute('transform', `translate(414 ${CY + d * 32})`);      // above the path: needle down
      P.gsPtr.setAttribute('fill', Math.abs(ils.gs_dots) >= 2 ? 'none' : '#ff4fe0');
      P.gsPtr.setAttribute('stroke', Math.abs(ils.gs_dots) >= 2 ? '#ff4fe0' : '#000');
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

  // ---------------------------------------------------------------- flight controls
  const ctl = $('ctl');
  const C = {};
  (function buildCtl() {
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
  })();
  const norm = (v, lo, hi) => (v >= 0 ? v / (hi || 1) : -v / (lo || -1));   // to -1..1 over an asymmetric travel
  function drawCtl(s) {
    const c = s.controls || {};
    setVal('column-value', c.column_in, fsign(2)); setVal('wheel-value', c.wheel_deg, fsign(1));
    setVal('pedal-value', c.pedal_in, fsign(2)); setVal('elevator-value', c.elevator_deg, fsign(1));
    setVal('aileron-value', c.aileron_deg, fsign(1)); setVal('rudder-value', c.rudder_deg, fsign(1));
    setVal('stick-force-value', c.stick_force_lbf, fsign(1)); setVal('wheel-force-value', c.wheel_force_lbf, fsign(1));
    setVal('pedal-force-value', c.pedal_force_lbf, fsign(1));
    const L = limits || {};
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
  function drawEng(s) {
    const es = Array.isArray(s.engines) ? s.engines : [];
    for (let i = 0; i < 4; i++) {
      const e = es[i] || {}, o = E[i];
      setVal(`eng${i + 1}-throttle-value`, e.throttle, fx(2));
      setVal(`eng${i + 1}-thrust-value`, e.thrust_lbf, fthou);
      const h1 = isNum(e.throttle) ? 80 * clamp(e.throttle, 0, 1) : 0, h2 = isNum(e.thrust_lbf) ? 80 * clamp(e.thrust_lbf / THRUST_FULL_LBF, 0, 1) : 0;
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
  (function buildCfg() {
    el('text', { x: 6, y: 12, 'font-size': 10, class: 'tdim' }, cfg, 'FLAPS');
    el('rect', { x: 14, y: 18, width: 12, height: 86, fill: '#0b0d10', class: 'sdim' }, cfg);
    for (const f of FLAP_DETENTS) {
      const y = 18 + f / 50 * 86;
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
  })();
  function drawCfg(s) {
    const c = s.config || {};
    const fl = (limits && limits.flaps_deg) || [0, 50];
    setVal('flaps-value', c.flaps_deg, fx(1)); setVal('flap-cmd-value', c.flap_cmd_deg, fx(0));
    if (isNum(c.flaps_deg)) G.flap.setAttribute('height', 86 * clamp(c.flaps_deg / fl[1], 0, 1));
    show(G.flapCmd, isNum(c.flap_cmd_deg));
    if (isNum(c.flap_cmd_deg)) G.flapCmd.setAttribute('transform', `translate(13 ${18 + 86 * clamp(c.flap_cmd_deg / fl[1], 0, 1)})`);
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
    const sbHi = (limits && limits.speed_brake_deg) ? limits.speed_brake_deg[1] : 60;
    setVal('speed-brake-value', c.speed_brake_deg, fx(1));
    if (isNum(c.speed_brake_deg)) G.sb.setAttribute('x', 228 + 91 * clamp(c.speed_brake_deg / sbHi, 0, 1));
    const st = (limits && limits.stabilizer_deg) || STAB_RANGE;
    setVal('stab-value', c.stabilizer_deg, fsign(2));
    if (isNum(c.stabilizer_deg)) G.stab.setAttribute('x', 228 + 91 * clamp((c.stabilizer_deg - st[0]) / (st[1] - st[0]), 0, 1));
    if (document.activeElement !== $('sb-range') && isNum(c.speed_brake_deg)) $('sb-range').value = c.speed_brake_deg;
    if (document.activeElement !== $('flap-select') && isNum(c.flap_cmd_deg)) $('flap-select').value = String(nearestDetent(c.flap_cmd_deg));
  }
  const nearestDetent = (f) => FLAP_DETENTS.reduce((a, b) => (Math.abs(b - f) < Math.abs(a - f) ? b : a));

  // ---------------------------------------------------------------- approach map and profile
  const map = $('map'), prof = $('prof');
  const MW = 364, MH = 250, PW = 364, PH = 140;
  const RANGES = [1, 2, 5, 10, 20, 40, 80];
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
  function drawMap(s) {
    while (map.firstChild) map.removeChild(map.firstChild);
    while (prof.firstChild) prof.removeChild(prof.firstChild);
    const r = s.runway || {}, f = rwyFrame(s);
    if (!f) { el('text', { x: MW / 2, y: MH / 2, 'text-anchor': 'middle', class: 'tdim' }, map, 'no position'); return; }
    const Lr = isNum(r.length_ft) ? r.length_ft : 10000, Wr = isNum(r.width_ft) ? r.width_ft : 150;
    const d = Math.max(-f.along, Math.abs(f.cross) * 1.6, 0) / FT_PER_NM;
    const R = RANGES.find((x) => x * 0.92 >= d) || RANGES[RANGES.length - 1];
    setVal('map-range-value', R);
    const sc = (MH - 50) / (R * FT_PER_NM);                    // px per ft
    const y0 = f.along > 0 ? MH - 60 + f.along * sc : 34;          // threshold
    const X = (cross) => MW / 2 + cross * sc, Y = (along) => y0 - along * sc;
    // localizer full-scale wedge, extended centreline with nmi ticks
    const ant = Lr + LOC_BEYOND_END_FT, far = -R * FT_PER_NM * 1.2;
    const hw = (a) => LOC_HALF_WIDTH_AT_THR_FT * (ant - a) / ant;
    el('path', { d: `M${X(0)} ${Y(ant)} L${X(-hw(far))} ${Y(far)} M${X(0)} ${Y(ant)} L${X(hw(far))} ${Y(far)}`, stroke: '#4fd6ff', 'stroke-opacity': 0.35, fill: 'none' }, map);
    el('line', { x1: X(0), y1: Y(0), x2: X(0), y2: Y(far), stroke: '#f2f4f6', 'stroke-dasharray': '6 5', 'stroke-opacity': 0.7 }, map);
    const tickEvery = R <= 2 ? 0.5 : R <= 10 ? 1 : R <= 20 ? 5 : 10, labEvery = R <= 2 ? 1 : R <= 5 ? 1 : R <= 10 ? 5 : R <= 20 ? 5 : 20;
    for (let nm = tickEvery; nm <= R * 1.2; nm += tickEvery) {
      const y = Y(-nm * FT_PER_NM);
      el('line', { x1: X(0) - 4, y1: y, x2: X(0) + 4, y2: y, class: 's' }, map);
      if (Math.abs(nm / labEvery - Math.round(nm / labEvery)) < 1e-6) el('text', { x: X(0) + 7, y: y + 4, 'font-size': 10, class: 'tdim' }, map, nm);
    }
    for (const [name, a, col] of MARKERS) {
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
      const L = (groundspeedKt ? groundspeedKt * 1.6878 * 60 : FT_PER_NM) * sc, a = (s.track_deg - rh) * rad;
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
    const gsa = s.ils && isNum(s.ils.glideslope_angle_deg) ? s.ils.glideslope_angle_deg : 3;
    const a0 = -R * FT_PER_NM, a1 = Math.max(Lr * 0.3, R * FT_PER_NM * 0.12);
    const pathH = (a) => (GS_ANTENNA_FT - a) * Math.tan(gsa * rad);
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
    for (const [name, a, col] of MARKERS) if (a > a0) el('line', { x1: PX(a), y1: yt, x2: PX(a), y2: yb, stroke: col, 'stroke-opacity': 0.6, 'stroke-dasharray': '2 3', 'data-marker': name }, prof);
    const wedge = (da) => `M${PX(GS_ANTENNA_FT)} ${PY(0)} L${PX(a0)} ${PY((GS_ANTENNA_FT - a0) * Math.tan((gsa + da) * rad))}`;
    el('path', { d: wedge(GS_FULL_DEG) + wedge(-GS_FULL_DEG), stroke: '#ff4fe0', 'stroke-opacity': 0.3, fill: 'none' }, prof);
    el('line', { id: 'prof-glidepath', x1: PX(GS_ANTENNA_FT), y1: PY(0), x2: PX(a0), y2: PY(pathH(a0)), stroke: '#ff4fe0', 'stroke-width': 1.5 }, prof);
    el('line', { x1: PX(0), y1: yb, x2: PX(Math.min(Lr, a1)), y2: yb, stroke: '#9aa3ad', 'stroke-width': 4 }, prof);
    if (hist.length > 1) el('polyline', { points: hist.filter((p) => isNum(p.h)).map((p) => `${PX(p.along).toFixed(1)},${PY(p.h).toFixed(1)}`).join(' '), fill: 'none', stroke: '#3fdc6a', 'stroke-opacity': 0.6 }, prof);
    if (isNum(h)) el('circle', { id: 'prof-aircraft', cx: PX(clamp(f.along, a0, a1)), cy: PY(clamp(h, 0, hmax)), r: 4, fill: '#ffd21f', stroke: '#000' }, prof);
  }
  function record(s) {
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
      : dt >= 0.9 ? Math.hypot(f.along - p.along, f.cross - p.cross) / dt / 1.6878 : groundspeedKt;
  }

  // ---------------------------------------------------------------- panels, header, lists
  let alertsKey = '', logKey = '';
  function drawLists(s) {
    const al = Array.isArray(s.alerts) ? s.alerts : [];
    const ak = JSON.stringify(al);
    if (ak !== alertsKey) {
      alertsKey = ak;
      const ul = $('alerts-list');
      ul.textContent = '';
      al.forEach((a, i) => { const li = document.createElement('li'); li.id = 'alert-' + i; li.textContent = String(a); ul.appendChild(li); });
      ul.setAttribute('data-count', al.length);
    }
    const lg = Array.isArray(s.log) ? s.log.slice(-14) : [];
    const lk = JSON.stringify(lg);
    if (lk !== logKey) {
      logKey = lk;
      const ul = $('log-list');
      ul.textContent = '';
      lg.forEach((e, i) => {
        const li = document.createElement('li');
        li.id = 'log-' + i;
        const sp = document.createElement('span');
        sp.textContent = (isNum(e.t_s) ? e.t_s.toFixed(1) : '---').padStart(7) + '  ';
        li.appendChild(sp);
        li.appendChild(document.createTextNode(String(e.what)));
        li.title = String(e.what);
        ul.appendChild(li);
      });
      ul.setAttribute('data-count', lg.length);
    }
  }
  function drawHeader(s) {
    setVal('scenario-value', s.scenario);
    setVal('t-value', s.t_s, fx(1));
    setVal('time-scale-value', s.time_scale, (v) => String(Number(v.toFixed(2))));
    const tss = $('time-scale-select');
    if (document.activeElement !== tss && isNum(s.time_scale) && tss.querySelector(`option[value="${s.time_scale}"]`)) tss.value = String(s.time_scale);
    attr('frozen-indicator', 'data-frozen', !!s.frozen);
    attr('freeze-button', 'data-frozen', !!s.frozen);
    $('freeze-button').textContent = s.frozen ? 'RESUME' : 'FREEZE';
    const o = $('outcome-value');
    const ov = s.outcome === null || s.outcome === undefined ? 'null' : String(s.outcome);
    if (o.getAttribute('data-value') !== ov) { o.setAttribute('data-value', ov); o.textContent = ov === 'null' ? '' : ov.toUpperCase(); }
    const rt = s.realtime || {};
    setVal('frames-value', rt.frames); setVal('overruns-value', rt.overruns); setVal('max-late-value', rt.max_late_ms, fx(2));
    setVal('pitch-value', s.pitch_deg, fsign(1)); setVal('bank-value', s.bank_deg, fsign(1));
    setVal('alpha-value', s.alpha_deg, fsign(1)); setVal('beta-value', s.beta_deg, fsign(1));
    setVal('gamma-value', s.gamma_deg, fsign(2)); setVal('nz-value', s.n_z, fx(2));
    setVal('track-value', s.track_deg, fhdg);
    setVal('groundspeed-value', groundspeedKt === null ? null : isNum(s.ground_speed_kt) ? s.ground_speed_kt : Math.round(groundspeedKt), (v) => Math.round(v) + ' kt');
    setVal('slips-value', rt.slips);
    const ils = s.ils || {};
    setVal('along-value', ils.along_ft, fint); setVal('cross-value', ils.cross_ft, fsign(0)); setVal('ils-height-value', ils.height_ft, fint);
    const p = s.position || {};
    setVal('north-value', p.north_ft, fint); setVal('east-value', p.east_ft, fint);
  }
  const MODE_TEXT = { attitude: 'ATTITUDE', heading: 'HEADING HOLD', localizer_armed: 'LOC ARMED', localizer: 'LOC TRACK',
    altitude_hold: 'ALT HOLD', glideslope: 'G/S TRACK', flare: 'FLARE', go_around: 'GO-AROUND' };
  function drawAp(s) {
    const ap = s.ap || {};
    for (const ch of ['pitch', 'roll', 'yaw']) attr('ap-' + ch, 'data-engaged', !!ap[ch + '_engaged']);
    const sel = ap.selectors || {};
    for (const k of ['manual', 'localizer', 'alt_hold', 'gs_auto', 'gs_man']) attr('sel-' + k, 'data-lit', !!sel[k]);
    setVal('roll-mode-value', ap.roll_mode, (v) => MODE_TEXT[v] || v);
    setVal('pitch-mode-value', ap.pitch_mode, (v) => MODE_TEXT[v] || v);
    setVal('theta-cmd-value', ap.theta_cmd_deg, fsign(1)); setVal('phi-cmd-value', ap.phi_cmd_deg, fsign(1));
    setVal('speed-target-value', ap.speed_target_kt, (v) => Math.round(v) + ' kt');
  }

  function onState(ev) {
    let s;
    try { s = JSON.parse(ev.data); } catch (e) { return; }
    if (!s || typeof s !== 'object') return;
    S = s;
    lastMsgMs = Date.now();
    setLink('live');
    record(s);
    drawHeader(s); drawPfd(s); drawAp(s); drawCtl(s); drawEng(s); drawCfg(s); drawLists(s);
    mapSoon();
    if (!onState.first) { onState.first = true; runClickHook(); }
  }
  // The map and profile are rebuilt at most 5 times a second, always with the latest state.
  let mapLast = 0, mapTimer = null;
  function mapSoon() {
    if (mapTimer) return;
    const wait = 200 - (Date.now() - mapLast);
    const draw = () => { mapTimer = null; mapLast = Date.now(); if (S) drawMap(S); };
    if (wait <= 0) draw(); else mapTimer = setTimeout(draw, wait);
  }
  function setLink(k) {
    attr('link-status', 'data-link', k);
    $('link-status').textContent = { live: 'LIVE', held: 'HELD', lost: 'NO DATA', connecting: 'CONNECTING' }[k];
    attr('panel', 'data-stale', k !== 'live' && k !== 'held');
  }
  // While frozen, or after the run's end, the binary publishes no new state (the stream stays open
  // with comments): the last state is then held, not stale. A closed stream is lost at once.
  const isHeld = () => !!(S && (S.frozen || (S.outcome !== null && S.outcome !== undefined)));
  function checkLink(closed) {
    if (!lastMsgMs) { setLink('connecting'); return; }
    if (Date.now() - lastMsgMs <= 1500) { setLink('live'); return; }
    setLink(!closed && isHeld() ? 'held' : 'lost');
  }

  // ---------------------------------------------------------------- commands
  async function post(path, body) {
    try {
      const r = await fetch(path, { method: 'POST', headers: { 'Content-Type': 'application/json' }, body: JSON.stringify(body) });
      let j = null;
      try { j = await r.json(); } catch (e) { j = null; }
      if (!j || typeof j.ok !== 'boolean') return { ok: false, why: `HTTP ${r.status}, no reply object` };
      return j;
    } catch (e) {
      return { ok: false, why: 'no reply: ' + e.message };
    }
  }
  const msgTimers = {};
  function message(id, text, state, ms) {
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
  function apDisconnect() {
    const ap = (S && S.ap) || {};
    const chans = ['pitch', 'roll', 'yaw'].filter((c) => ap[c + '_engaged']);
    if (!chans.length) { message('ap-message', 'A/P DISC: no channel engaged', 'ok', 2000); return; }
    // One request: the binary takes every channel off in the same step.
    post('/api/autopilot', { action: 'disconnect' }).then((r) => {
      if (!r.ok) message('ap-message', r.why, 'refused');
      else message('ap-message', 'A/P DISC: ' + chans.join(', ') + ' disengaged', 'ok', 3000);
    });
  }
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
  const toggleFreeze = () => instr('/api/freeze', { frozen: !(S && S.frozen) }, S && S.frozen ? 'resume' : 'freeze');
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
  FLAP_DETENTS.forEach((f) => { const o = document.createElement('option'); o.value = String(f); o.textContent = f; $('flap-select').appendChild(o); });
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

  // ---------------------------------------------------------------- keyboard, gamepad -> POST /api/controls
  // Column, wheel and pedals: held keys ramp at RATE (x 0.25 with Shift); released, they return to
  // centre at CENTRE (a self-centring yoke). An axis is sent only after the pilot has moved it.
  const RATE = { column_in: 4, wheel_deg: 120, pedal_in: 4 };       // per second
  const CENTRE = { column_in: 8, wheel_deg: 240, pedal_in: 8 };
  const STEP = { column_in: 0.01, wheel_deg: 0.1, pedal_in: 0.01 };
  const THR_RATE = 0.25, SEND_MIN_MS = 30, TRIM_RENEW_MS = 500;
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
    const fl = (limits && limits.flaps_deg) || [0, 50];
    const cur = 'flaps_deg' in pending ? pending.flaps_deg : S && S.config && isNum(S.config.flap_cmd_deg) ? S.config.flap_cmd_deg : 0;
    const det = FLAP_DETENTS.filter((d) => d >= fl[0] && d <= fl[1]);
    const next = dir > 0 ? det.find((d) => d > cur + 0.01) : det.slice().reverse().find((d) => d < cur - 0.01);
    if (next !== undefined) queue({ flaps_deg: next });
  }
  function sbStep(dir) {
    const hi = limits && limits.speed_brake_deg ? limits.speed_brake_deg[1] : null;
    if (!isNum(hi)) return;
    const cur = 'speed_brake_deg' in pending ? pending.speed_brake_deg : S && S.config && isNum(S.config.speed_brake_deg) ? S.config.speed_brake_deg : 0;
    queue({ speed_brake_deg: clamp(Math.round((cur + dir * hi / 4) / (hi / 4)) * (hi / 4), 0, hi) });
  }
  function gearToggle() {
    const cur = 'gear' in pending ? (pending.gear === 'down' ? 1 : 0) : S && S.config ? S.config.gear_cmd : 0;
    queue({ gear: cur ? 'up' : 'down' });
  }
  function toggleHelp() { $('help').hidden = !$('help').hidden; }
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
    if (trim) fetch('/api/controls', { method: 'POST', keepalive: true, headers: { 'Content-Type': 'application/json' }, body: '{"stab_trim":0}' });
  });

  // Gamepad: an axis is taken over once it moves 0.1 from where it was first seen or last left.
  const pad = { rest: {}, buttons: [] };
  const dead = (v) => (Math.abs(v) < 0.05 ? 0 : (v - Math.sign(v) * 0.05) / 0.95);
  function pollPad() {
    const pads = navigator.getGamepads ? Array.from(navigator.getGamepads()).filter(Boolean) : [];
    const g = pads[0];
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
    if (trim && now - trimSentAt > TRIM_RENEW_MS) out.stab_trim = trim;   // a held trim is renewed
    if (!Object.keys(out).length) return;
    pending = {};
    lastSend = now;
    if ('stab_trim' in out) trimSentAt = now;
    Object.assign(sent, out);
    const owner = Object.keys(inp.src).map((k) => k + ' ' + inp.src[k]).join(', ');
    $('ctl-owner').textContent = 'sent ' + Object.keys(out).join(', ') + (owner ? ' \u00b7 ' + owner : '');
    post('/api/controls', out).then((r) => { if (!r.ok) message('instr-message', 'controls: ' + r.why, 'refused'); });
  }
  setInterval(tick, 16);

  // ---------------------------------------------------------------- start
  async function getJson(path) {
    try { const r = await fetch(path, { cache: 'no-store' }); return r.ok ? await r.json() : null; } catch (e) { return null; }
  }
  async function loadLimits() {
    const l = await getJson('/api/limits');
    const ok = l && ['column_in', 'wheel_deg', 'pedal_in'].every((k) => Array.isArray(l[k]) && l[k].length === 2 && l[k].every(isNum));
    if (ok) {
      limits = l;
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
  // test hook: ?click=id1,id2 clicks those elements, 300 ms apart, after the first state
  function runClickHook() {
    const q = new URLSearchParams(location.search).get('click');
    if (!q) return;
    q.split(',').forEach((id, i) => setTimeout(() => { const e = $(id); if (e) e.click(); }, 200 + 300 * i));
  }
  function fit() {
    const k = Math.min(window.innerWidth / 1280, window.innerHeight / 800);
    const p = $('panel');
    p.style.transform = `translate(${Math.max(0, (window.innerWidth - 1280 * k) / 2)}px, 0) scale(${k})`;
  }
  // read-only view for tests and the browser console
  window.b720panel = Object.freeze({ state: () => S, limits: () => limits, sent: () => Object.assign({}, sent) });
  window.addEventListener('resize', fit);
  fit();
  loadLimits();
  loadPoints();
  const es = new EventSource('/events' + location.search);
  es.addEventListener('state', onState);
  es.addEventListener('error', () => checkLink(es.readyState !== EventSource.OPEN));
  setInterval(() => checkLink(es.readyState !== EventSource.OPEN), 250);
})();
