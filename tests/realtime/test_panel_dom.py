"""The instrument panel (runtime/panel/src/page) as the b720 binary serves it, read back from the DOM.

`b720 fly scenarios/approach.yaml --panel 0` is flown fast to the outer marker, with a 15 kt
crosswind (off the centreline, drift), engine 4 failed and a JSON controls input gone stale, and
frozen there: LOC and G/S tracking, the outer marker lit. Headless Chromium loads the page from
the binary over the DevTools protocol (conftest.Page) and waits until it shows that instant: every
displayed number of docs/panel-protocol.md's id list must carry the state's value (GET /api/state)
in data-value and show it within the display's resolution; the ILS pointers and the flight-path
marker must sit where the state puts them; the lights, buttons, FMA and lists must follow. A
state whose numbers are all null (the page's filter hook: the binary itself sends null only for
some) must show dashes and hide the pointers; a crash (a gear-up scenario) must show its outcome;
the ground speed estimated from positions, without the state's ground_speed_kt, must match the
binary's. A selection the autopilot refuses (sel-manual clicked through DevTools, live) must show the binary's
refusal; the instructor's buttons must post. Every page file must be served with its type.
Skipped without chromium; every step bounded in time.
"""
import json
import os
import re
import socket
import time
import urllib.request

import pytest

from conftest import PANEL_DIR, Page
from test_fly import Fly
from panel_http import token

# id -> (path in the state, tolerance of the displayed text)
NUMBERS = {
    "t-value": ("t_s", 0.05), "time-scale-value": ("time_scale", 0.05),
    "ias-value": ("ias_kt", 0.5), "ve-value": ("ve_kt", 0.5), "tas-value": ("tas_kt", 0.5), "mach-value": ("mach", 0.0005),
    "groundspeed-value": ("ground_speed_kt", 0.5),
    "alt-value": ("alt_ft", 0.5), "h-gear-value": ("h_gear_ft", 0.5), "vs-value": ("vs_fpm", 5.0),
    "pitch-value": ("pitch_deg", 0.05), "bank-value": ("bank_deg", 0.05), "heading-value": ("heading_deg", 0.5),
    "track-value": ("track_deg", 0.5), "track-rose-value": ("track_deg", 0.5), "alpha-value": ("alpha_deg", 0.05),
    "beta-value": ("beta_deg", 0.05), "gamma-value": ("gamma_deg", 0.005), "nz-value": ("n_z", 0.005),
    "loc-dots-value": ("ils.loc_dots", 0.005), "gs-dots-value": ("ils.gs_dots", 0.005),
    "along-value": ("ils.along_ft", 0.5), "cross-value": ("ils.cross_ft", 0.5), "ils-height-value": ("ils.height_ft", 0.5),
    "gs-angle-value": ("ils.glideslope_angle_deg", 0.005),
    "theta-cmd-value": ("ap.theta_cmd_deg", 0.05), "phi-cmd-value": ("ap.phi_cmd_deg", 0.05),
    "speed-target-value": ("ap.speed_target_kt", 0.5), "speed-target-tape": ("ap.speed_target_kt", 0.5),
    "flaps-value": ("config.flaps_deg", 0.05), "flap-cmd-value": ("config.flap_cmd_deg", 0.5),
    "speed-brake-value": ("config.speed_brake_deg", 0.05), "stab-value": ("config.stabilizer_deg", 0.005),
    "column-value": ("controls.column_in", 0.005), "wheel-value": ("controls.wheel_deg", 0.05),
    "pedal-value": ("controls.pedal_in", 0.005), "elevator-value": ("controls.elevator_deg", 0.05),
    "aileron-value": ("controls.aileron_deg", 0.05), "rudder-value": ("controls.rudder_deg", 0.05),
    "stick-force-value": ("controls.stick_force_lbf", 0.05), "wheel-force-value": ("controls.wheel_force_lbf", 0.05),
    "pedal-force-value": ("controls.pedal_force_lbf", 0.05),
    "north-value": ("position.north_ft", 0.5), "east-value": ("position.east_ft", 0.5),
    "runway-elevation-value": ("runway.elevation_ft", 0.5), "course-value": ("runway.heading_deg", 0.5),
    "frames-value": ("realtime.frames", 0), "overruns-value": ("realtime.overruns", 0), "slips-value": ("realtime.slips", 0),
    "max-late-value": ("realtime.max_late_ms", 0.005),
}
for _i in range(4):
    NUMBERS["eng%d-throttle-value" % (_i + 1)] = ("engines.%d.throttle" % _i, 0.005)
    NUMBERS["eng%d-thrust-value" % (_i + 1)] = ("engines.%d.thrust_lbf" % _i, 0.5)
HEADINGS = {"heading-value", "track-value", "track-rose-value", "course-value"}


def at(state, path):
    v = state
    for part in path.split("."):
        v = v[int(part)] if isinstance(v, list) else v[part]
    return v


def shown_number(text):
    t = text.strip().replace(",", "").replace("\u00b0", "").replace(" kt", "").replace("+", "")
    return float(t)


def fly_to_the_outer_marker(tmp_path):
    """A frozen b720 fly at the outer marker (see the module's doc); returns (Fly, state)."""
    udp = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    udp.bind(("127.0.0.1", 0))
    port = udp.getsockname()[1]
    udp.close()
    f = Fly(tmp_path, "--panel", "0", "--time-scale", "50", "--controls-in", str(port))
    try:
        f.wait_for(lambda s: s["t_s"] > 0.1)
        assert f.api("/api/environment", {"wind_from_deg": 270, "wind_speed_kt": 15})["ok"]
        tx = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        tx.sendto(b'{"stab_trim": 0}', ("127.0.0.1", port))   # one packet: the input goes stale
        tx.close()
        f.wait_for(lambda s: s["ils"]["along_ft"] > -36000, timeout=120)
        assert f.api("/api/time_scale", {"time_scale": 2})["ok"]
        assert f.api("/api/fail_engine", {"engine": 4})["ok"]
        f.wait_for(lambda s: s["ils"]["marker_active"] and s["ils"]["marker"] == "outer", timeout=30)
        assert f.api("/api/freeze", {"frozen": True})["ok"]
        time.sleep(0.4)
        state = f.state()
        assert state["frozen"] and state["ils"]["marker_active"] and state["ils"]["marker"] == "outer"
        return f, state
    except Exception:
        f.stop()
        raise


@pytest.fixture(scope="module")
def outer_marker(tmp_path_factory):
    f, state = fly_to_the_outer_marker(tmp_path_factory.mktemp("outer_marker"))
    yield f, state
    f.stop()


def shown(chromium, tmp_path, port, state, query="", state_filter=None, name="profile"):
    """The page's DOM once it shows the frozen state (t_s equal), one frame later."""
    page = Page(chromium, tmp_path / name, port, query, state_filter)
    try:
        page.wait_for("window.b720panel && b720panel.state() && b720panel.state().t_s === %r" % state["t_s"])
        time.sleep(0.3)
        return page.dom()
    finally:
        page.close()


def test_every_number_shows_the_state(outer_marker, chromium, tmp_path):
    f, state = outer_marker
    dom = shown(chromium, tmp_path, f.port, state)
    assert f.state()["t_s"] == state["t_s"], "the frozen state moved"
    missing = [i for i in NUMBERS if i not in dom.ids]
    assert not missing, missing
    for ident, (path, tol) in NUMBERS.items():
        want = at(state, path)
        node = dom.ids[ident]
        assert want is not None, ident
        assert float(node["attrs"]["data-value"]) == pytest.approx(want, abs=1e-9, rel=1e-12), ident
        got = shown_number(node["text"])
        diff = abs((got - want + 180) % 360 - 180) if ident in HEADINGS else abs(got - want)
        assert diff <= tol * 1.0001 + (0.5 if tol == 0 else 0), (ident, node["text"], want)
    assert dom.ids["scenario-value"]["text"] == state["scenario"] == "approach"
    assert dom.ids["roll-mode-value"]["attrs"]["data-value"] == state["ap"]["roll_mode"] == "localizer"
    assert dom.ids["pitch-mode-value"]["attrs"]["data-value"] == state["ap"]["pitch_mode"] == "glideslope"
    assert dom.ids["marker-value"]["attrs"]["data-value"] == "outer"
    assert dom.ids["gear-value"]["text"] == "DOWN" and dom.ids["gear-cmd-value"]["text"] == "DOWN"
    assert dom.ids["link-status"]["attrs"]["data-link"] in ("live", "held")
    assert dom.ids["outcome-value"]["attrs"]["data-value"] == "null"
    assert dom.ids["frozen-indicator"]["attrs"]["data-frozen"] == "true"
    assert dom.ids["freeze-button"]["text"] == "RESUME"


def test_lights_buttons_lists(outer_marker, chromium, tmp_path):
    f, state = outer_marker
    dom = shown(chromium, tmp_path, f.port, state)
    ap = state["ap"]
    for ch in ("pitch", "roll", "yaw"):
        assert ap[ch + "_engaged"]
        assert dom.ids["ap-" + ch]["attrs"]["data-engaged"] == "true"
    for k, v in ap["selectors"].items():
        assert dom.ids["sel-" + k]["attrs"]["data-lit"] == str(v).lower(), k
    assert ap["selectors"]["localizer"] and ap["selectors"]["gs_auto"]
    assert dom.ids["marker-outer"]["attrs"]["data-lit"] == "true"
    assert dom.ids["marker-middle"]["attrs"]["data-lit"] == "false"
    assert dom.ids["marker-inner"]["attrs"]["data-lit"] == "false"
    for i, e in enumerate(state["engines"]):
        assert dom.ids["eng%d" % (i + 1)]["attrs"]["data-failed"] == str(e["failed"]).lower()
    assert state["engines"][3]["failed"] and not state["engines"][0]["failed"]
    alerts = [n for n in dom.ids.values() if re.fullmatch(r"alert-\d+", n["attrs"]["id"])]
    assert [a["text"] for a in sorted(alerts, key=lambda n: n["attrs"]["id"])] == state["alerts"]
    assert any("stale input: JSON controls" in a for a in state["alerts"]), state["alerts"]
    assert dom.ids["alerts-list"]["attrs"]["data-count"] == str(len(state["alerts"]))
    log = sorted((n for n in dom.ids.values() if re.fullmatch(r"log-\d+", n["attrs"]["id"])),
                 key=lambda n: int(n["attrs"]["id"][4:]))
    want = state["log"][-14:]
    assert len(log) == len(want) > 0
    for node, entry in zip(log, want):
        assert node["text"].split(None, 1)[1] == entry["what"]
        # One decimal: at most half a tenth off, and a time on the half (25.05, stored a hair above)
        # rounds up, so the bound carries the NUMBERS check's relative slack (a flaky 25.1 vs 25.05).
        assert float(node["text"].split()[0]) == pytest.approx(entry["t_s"], abs=0.05 * 1.0001)
    # FMA: the engaged roll and pitch modes, FLARE armed under G/S, the channels
    assert dom.ids["fma-roll"]["text"] == "LOC" and dom.ids["fma-pitch"]["text"] == "G/S"
    assert dom.ids["fma-pitch-armed"]["text"] == "FLARE"
    assert dom.ids["fma-spd"]["text"] == "SPD %d" % round(ap["speed_target_kt"])
    assert dom.ids["fma-ap"]["text"] == "A/P" and dom.ids["fma-ap-armed"]["text"] == "PITCH ROLL YAW"


def translate(node):
    m = re.search(r"translate\(\s*([-\d.e]+)[ ,]+([-\d.e]+)\s*\)", node["attrs"].get("transform", ""))
    assert m, node["attrs"]
    return float(m.group(1)), float(m.group(2))


def test_needles_deflect_toward_the_beam(outer_marker, chromium, tmp_path):
    """+ loc_dots (right of course): pointer left of centre; + gs_dots (above the path): pointer below."""
    f, state = outer_marker
    dom = shown(chromium, tmp_path, f.port, state)
    ils = state["ils"]
    loc, gs = ils["loc_dots"], ils["gs_dots"]
    assert loc != 0 and gs != 0, ils                       # the crosswind and the capture leave both off centre
    assert (loc > 0) == (ils["cross_ft"] > 0)              # + = right of course
    x, y = translate(dom.ids["loc-pointer"])
    assert x == pytest.approx(258 - 40 * loc, abs=0.01) and y == 408
    x, y = translate(dom.ids["gs-pointer"])
    assert x == 414 and y == pytest.approx(240 + 32 * gs, abs=0.01)
    # flight-path marker: gamma below the horizon, drift = track - heading (the crab into the wind)
    fpm = dom.ids["fpm"]
    drift = (state["track_deg"] - state["heading_deg"] + 180) % 360 - 180
    assert abs(drift) > 0.5, drift
    assert float(fpm["attrs"]["data-gamma"]) == pytest.approx(state["gamma_deg"])
    assert float(fpm["attrs"]["data-drift"]) == pytest.approx(drift, abs=1e-3)
    x, y = translate(fpm)
    assert x == pytest.approx(258 + 8 * drift, abs=0.01) and y == pytest.approx(240 - 8 * state["gamma_deg"], abs=0.01)
    assert dom.ids["fd-pitch"]["attrs"]["visibility"] == "visible" and dom.ids["fd-roll"]["attrs"]["visibility"] == "visible"


# Every number of NUMBERS, the ILS object's and the autopilot's, set to null: a server may send
# null for any of them (docs/panel-protocol.md); the binary does for some only.
NULL_FILTER = """(s) => {
  const paths = %s;
  for (const p of paths) {
    const parts = p.split('.');
    let o = s;
    for (const k of parts.slice(0, -1)) o = o[k];
    o[parts[parts.length - 1]] = null;
  }
  return s;
}""" % json.dumps(sorted({p for p, _ in NUMBERS.values()} - {"t_s"}))


def test_null_numbers_show_dashes_and_hide_pointers(outer_marker, chromium, tmp_path):
    f, state = outer_marker
    dom = shown(chromium, tmp_path, f.port, state, state_filter=NULL_FILTER)
    for ident, (path, _tol) in NUMBERS.items():
        if path == "t_s":
            continue
        node = dom.ids[ident]
        assert node["attrs"]["data-value"] == "null" and node["text"].strip() == "---", ident
    for ident in ("loc-pointer", "gs-pointer", "fd-pitch", "fd-roll", "speed-bug", "fpm", "course-pointer", "track-marker"):
        assert dom.ids[ident]["attrs"]["visibility"] == "hidden", ident
    assert dom.ids["frozen-indicator"]["attrs"]["data-frozen"] == "true"


def test_a_crash_is_shown_held_with_its_nulls(chromium, tmp_path):
    """A gear-up landing: outcome crashed, the stream held after the end; no autopilot, no pilot: the
    commands and the speed target null (as the binary sends them)."""
    (tmp_path / "gear_up.yaml").write_text(
        "name: gear_up\ninitial:\n  state: {airspeed_kt: 140, alpha_deg: 4, theta_deg: 1, thrust_lbf: 3000, flaps_deg: 50, gear: up, altitude_ft: 30}\n"
        "simulation: {duration_s: 30, stop: duration}\n")
    f = Fly(tmp_path, "--panel", "0", scenario=str(tmp_path / "gear_up.yaml"))
    try:
        state = f.wait_for(lambda s: s["outcome"] is not None, timeout=60)
        time.sleep(0.5)
        state = f.state()
        assert state["outcome"] == "crashed"
        page = Page(chromium, tmp_path / "profile", f.port)
        try:
            page.wait_for("window.b720panel && b720panel.state() && b720panel.state().t_s === %r" % state["t_s"])
            # the run has ended: no new state, comments only; 1.5 s on, the last state is held, not stale
            page.wait_for("document.getElementById('link-status').dataset.link === 'held'", timeout=6)
            dom = page.dom()
        finally:
            page.close()
    finally:
        f.stop()
    assert dom.ids["panel"]["attrs"]["data-stale"] == "false"
    assert dom.ids["outcome-value"]["attrs"]["data-value"] == "crashed"
    assert dom.ids["outcome-value"]["text"] == "CRASHED"
    for ident in ("speed-target-value", "speed-target-tape", "theta-cmd-value", "phi-cmd-value"):
        path = NUMBERS[ident][0]
        assert at(state, path) is None, ident
        assert dom.ids[ident]["attrs"]["data-value"] == "null" and dom.ids[ident]["text"].strip() == "---", ident
    assert dom.ids["fd-pitch"]["attrs"]["visibility"] == "hidden"
    assert dom.ids["speed-bug"]["attrs"]["visibility"] == "hidden"
    assert dom.ids["fma-ap"]["text"] == "A/P OFF"
    assert dom.ids["alerts-list"]["attrs"]["data-count"] == "0"
    for name in ("outer", "middle", "inner"):
        assert dom.ids["marker-" + name]["attrs"]["data-lit"] == "false"


def test_trail_and_ground_speed_estimated_from_positions(chromium, tmp_path):
    """Without the state's ground_speed_kt (filtered out) the page estimates it from 3 s of positions."""
    f = Fly(tmp_path, "--panel", "0", "--time-scale", "4")
    page = None
    try:
        f.wait_for(lambda s: s["t_s"] > 0.1)
        page = Page(chromium, tmp_path / "profile", f.port, state_filter="(s) => { delete s.ground_speed_kt; return s; }")
        page.wait_for("(() => { const e = document.getElementById('groundspeed-value'); return e && e.getAttribute('data-value') !== 'null' && e.getAttribute('data-value'); })()")
        time.sleep(1.0)
        est = float(page.eval("document.getElementById('groundspeed-value').getAttribute('data-value')"))
        dom = page.dom()
        state = f.state()
    finally:
        if page:
            page.close()
        f.stop()
    assert est == pytest.approx(state["ground_speed_kt"], abs=1.5)
    to_go_nm = -state["ils"]["along_ft"] / (1852 / 0.3048)
    want = next(r for r in (1, 2, 5, 10, 20, 40, 80) if r * 0.92 >= to_go_nm - 0.05)
    assert dom.ids["map-range-value"]["attrs"]["data-value"] == str(want)
    assert "prof-aircraft" in dom.ids and "map-aircraft" in dom.ids and "prof-glidepath" in dom.ids
    assert len(dom.by_tag.get("polyline", [])) == 2


@pytest.fixture
def live(tmp_path):
    f = Fly(tmp_path, "--panel", "0", "--time-scale", "1")
    try:
        f.wait_for(lambda s: s["t_s"] > 0.5)
        yield f
    finally:
        f.stop()


def test_refused_selection_is_shown_with_its_reason(live, chromium, tmp_path):
    page = Page(chromium, tmp_path / "profile", live.port)
    try:
        page.click_when_live("sel-manual")
        why = page.wait_for("(() => { const m = document.getElementById('ap-message'); "
                            "return m && m.dataset.state === 'refused' ? m.textContent : null; })()")
        posts = page.posts("/api/autopilot")
    finally:
        page.close()
    assert [p["body"] for p in posts] == [{"action": "select", "selector": "manual"}]
    assert posts[0]["status"] == 409 and posts[0]["reply"]["ok"] is False
    assert why == posts[0]["reply"]["why"]
    assert why.startswith("MANUAL refused: it is interlocked against LOCALIZER"), why


def test_instructor_buttons_post(live, chromium, tmp_path):
    page = Page(chromium, tmp_path / "profile", live.port)
    try:
        page.click_when_live("freeze-button", "reset-button")
        page.wait_for("window.__posts.length >= 2 && window.__posts.every((p) => p.reply)", timeout=10)
        page.wait_for("document.getElementById('instr-message').dataset.state === 'ok'", timeout=5)
        posts = page.posts()
    finally:
        page.close()
    assert [(p["path"], p["body"]) for p in posts] == [("/api/freeze", {"frozen": True}), ("/api/reset", {})]
    assert all(p["reply"]["ok"] for p in posts)
    assert live.state()["frozen"]


CONTENT_TYPES = {".html": "text/html; charset=utf-8", ".js": "text/javascript; charset=utf-8", ".css": "text/css; charset=utf-8"}


def page_files():
    out = []
    for dp, _dn, fns in os.walk(PANEL_DIR):
        for fn in sorted(fns):
            out.append(os.path.relpath(os.path.join(dp, fn), PANEL_DIR).replace(os.sep, "/"))
    return sorted(out)


def test_every_page_file_is_served_with_its_type(outer_marker):
    f, _ = outer_marker
    files = page_files()
    assert "index.html" in files and "main.js" in files
    for name in files:
        url = "http://127.0.0.1:%d/%s" % (f.port, "" if name == "index.html" else name)
        with urllib.request.urlopen(url, timeout=5) as r:
            body = r.read()
            assert r.headers["Content-Type"] == CONTENT_TYPES[os.path.splitext(name)[1]], name
        with open(os.path.join(PANEL_DIR, name), "rb") as src:
            want = src.read()
        if name == "index.html":  # the served page carries the process's secret in its placeholder
            want = want.replace(b"@B720_PANEL_TOKEN@", token(f.port).encode())
        assert body == want, name
    # GET /api/config: the data the page draws with, from the tables
    cfg = f.api("/api/config")
    assert [m["name"] for m in cfg["ils"]["markers"]] == ["outer", "middle", "inner"]
    assert cfg["flap_detents_deg"][0] == 0 and cfg["surfaces"]["elevator_deg"][0] < 0 < cfg["surfaces"]["elevator_deg"][1]


def test_panel_files_small_and_self_contained():
    total = 0
    for name in page_files():
        with open(os.path.join(PANEL_DIR, name), encoding="utf-8") as f:
            text = f.read()
        total += len(text.encode())
        # no external resources: nothing fetched from another origin
        assert not re.search(r"""(src|href)\s*=\s*["']?\s*(https?:)?//""", text), name
        assert not re.search(r"url\(\s*['\"]?(https?:)?//", text), name
        assert "@import" not in text and "fonts.googleapis" not in text, name
        assert not re.search(r"""fetch\(\s*['"`]https?:""", text), name
        assert not re.search(r"EventSource\(\s*['\"`]https?:", text), name
        # modules import only each other, by relative path
        for m in re.finditer(r"""^import .* from\s*['"]([^'"]+)['"]""", text, re.M):
            assert re.fullmatch(r"\./[\w-]+\.js", m.group(1)) and m.group(1)[2:] in page_files(), (name, m.group(1))
        if name.endswith(".js"):
            assert len(text.splitlines()) <= 600, name
    assert total < 100 * 1024, total
