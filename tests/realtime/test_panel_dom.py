"""The instrument panel (runtime/panel/src/page) against the mock server, read back from the DOM.

Headless Chromium loads http://127.0.0.1:PORT/?fixed=1&count=3 (the fixed state, three messages a
connection, so --virtual-time-budget can run), and --dump-dom gives the DOM: every displayed number
of docs/panel-protocol.md's id list must carry the state's value in data-value and show it in its
text within the display's resolution; the ILS pointers must deflect the right way; the lights,
buttons, lists and the null variant (?fixed=2) must follow. A selection the autopilot refuses
(?click=sel-manual) must show the refusal text. The mock's own replies (Table 23, validation) are
checked without a browser. Skipped without chromium; every step bounded in time.
"""
import math
import os
import re

import pytest

from conftest import PANEL_DIR, DomIndex, dump_dom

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


def load(chromium, server, tmp_path, query):
    state = server.get("/mock/state?" + query.split("&")[0])
    dom = DomIndex(dump_dom(chromium, server.url + "?" + query, tmp_path / "profile"))
    return state, dom


def test_fixed_state_values(mock_server, chromium, tmp_path):
    state, dom = load(chromium, mock_server, tmp_path, "fixed=1&count=3")
    missing = [i for i in NUMBERS if i not in dom.ids]
    assert not missing, missing
    for ident, (path, tol) in NUMBERS.items():
        want = at(state, path)
        node = dom.ids[ident]
        assert want is not None, ident
        assert float(node["attrs"]["data-value"]) == pytest.approx(want, abs=1e-9), ident
        got = shown_number(node["text"])
        if ident in HEADINGS:
            assert abs((got - want + 180) % 360 - 180) <= tol, (ident, node["text"], want)
        else:
            assert abs(got - want) <= tol, (ident, node["text"], want)
    assert dom.ids["scenario-value"]["text"] == state["scenario"]
    assert dom.ids["roll-mode-value"]["attrs"]["data-value"] == state["ap"]["roll_mode"] == "localizer"
    assert dom.ids["pitch-mode-value"]["attrs"]["data-value"] == state["ap"]["pitch_mode"] == "glideslope"
    assert dom.ids["marker-value"]["attrs"]["data-value"] == "outer"
    assert dom.ids["gear-value"]["text"] == "DOWN" and dom.ids["gear-cmd-value"]["text"] == "DOWN"
    assert dom.ids["link-status"]["attrs"]["data-link"] == "live"
    assert dom.ids["outcome-value"]["attrs"]["data-value"] == "null"
    assert dom.ids["frozen-indicator"]["attrs"]["data-frozen"] == "false"


def test_fixed_state_lights_buttons_lists(mock_server, chromium, tmp_path):
    state, dom = load(chromium, mock_server, tmp_path, "fixed=1&count=3")
    ap = state["ap"]
    for ch in ("pitch", "roll", "yaw"):
        assert dom.ids["ap-" + ch]["attrs"]["data-engaged"] == str(ap[ch + "_engaged"]).lower()
    for k, v in ap["selectors"].items():
        assert dom.ids["sel-" + k]["attrs"]["data-lit"] == str(v).lower(), k
    assert state["ils"]["marker_active"] and state["ils"]["marker"] == "outer"
    assert dom.ids["marker-outer"]["attrs"]["data-lit"] == "true"
    assert dom.ids["marker-middle"]["attrs"]["data-lit"] == "false"
    assert dom.ids["marker-inner"]["attrs"]["data-lit"] == "false"
    for i, e in enumerate(state["engines"]):
        assert dom.ids["eng%d" % (i + 1)]["attrs"]["data-failed"] == str(e["failed"]).lower()
    assert state["engines"][3]["failed"]
    alerts = [n for n in dom.ids.values() if re.fullmatch(r"alert-\d+", n["attrs"]["id"])]
    assert [a["text"] for a in sorted(alerts, key=lambda n: n["attrs"]["id"])] == state["alerts"]
    assert dom.ids["alerts-list"]["attrs"]["data-count"] == str(len(state["alerts"]))
    log = sorted((n for n in dom.ids.values() if re.fullmatch(r"log-\d+", n["attrs"]["id"])),
                 key=lambda n: int(n["attrs"]["id"][4:]))
    want = state["log"][-14:]
    assert len(log) == len(want) > 0
    for node, entry in zip(log, want):
        assert node["text"].split(None, 1)[1] == entry["what"]
        assert float(node["text"].split()[0]) == pytest.approx(entry["t_s"], abs=0.05)
    # FMA: the engaged roll and pitch modes, channels
    assert dom.ids["fma-roll"]["text"] == "LOC" and dom.ids["fma-pitch"]["text"] == "G/S"
    assert dom.ids["fma-ap-armed"]["text"] == "PITCH ROLL YAW"


def translate(node):
    m = re.search(r"translate\(\s*([-\d.e]+)[ ,]+([-\d.e]+)\s*\)", node["attrs"].get("transform", ""))
    assert m, node["attrs"]
    return float(m.group(1)), float(m.group(2))


def test_needles_deflect_toward_the_beam(mock_server, chromium, tmp_path):
    """+ loc_dots (right of course): pointer left of centre; + gs_dots (above the path): pointer below."""
    state, dom = load(chromium, mock_server, tmp_path, "fixed=1&count=3")
    loc, gs = state["ils"]["loc_dots"], state["ils"]["gs_dots"]
    assert loc > 0 and gs > 0
    x, y = translate(dom.ids["loc-pointer"])
    assert x == pytest.approx(258 - 40 * loc, abs=0.01) and y == 408
    x, y = translate(dom.ids["gs-pointer"])
    assert x == 414 and y == pytest.approx(240 + 32 * gs, abs=0.01)
    # flight-path marker: gamma below the horizon, drift = track - heading (right of centre here)
    fpm = dom.ids["fpm"]
    drift = (state["track_deg"] - state["heading_deg"] + 180) % 360 - 180
    assert float(fpm["attrs"]["data-gamma"]) == pytest.approx(state["gamma_deg"])
    assert float(fpm["attrs"]["data-drift"]) == pytest.approx(drift, abs=1e-3)
    x, y = translate(fpm)
    assert x == pytest.approx(258 + 8 * drift, abs=0.01) and y == pytest.approx(240 - 8 * state["gamma_deg"], abs=0.01)


def test_trail_and_ground_speed_from_the_prelude(mock_server, chromium, tmp_path):
    """fixed=2 has no ground_speed_kt: the page estimates it from the prelude's positions."""
    state, dom = load(chromium, mock_server, tmp_path, "fixed=2&prelude=30&count=3")
    assert state["ground_speed_kt"] is None
    assert float(dom.ids["groundspeed-value"]["attrs"]["data-value"]) == pytest.approx(236.0 / 1.6878, abs=1.5)
    assert dom.ids["map-range-value"]["attrs"]["data-value"] == "10"
    assert "prof-aircraft" in dom.ids and "map-aircraft" in dom.ids
    assert len(dom.by_tag.get("polyline", [])) == 2


def test_nulls_frozen_outcome(mock_server, chromium, tmp_path):
    state, dom = load(chromium, mock_server, tmp_path, "fixed=2&count=3")
    for ident in ("loc-dots-value", "gs-dots-value", "along-value", "cross-value", "ils-height-value",
                  "speed-target-value", "speed-target-tape", "theta-cmd-value", "phi-cmd-value", "alpha-value"):
        node = dom.ids[ident]
        assert node["attrs"]["data-value"] == "null" and node["text"].strip() == "---", ident
    assert dom.ids["loc-pointer"]["attrs"]["visibility"] == "hidden"
    assert dom.ids["gs-pointer"]["attrs"]["visibility"] == "hidden"
    assert dom.ids["fd-pitch"]["attrs"]["visibility"] == "hidden"
    assert dom.ids["frozen-indicator"]["attrs"]["data-frozen"] == "true"
    assert dom.ids["freeze-button"]["text"] == "RESUME"
    assert dom.ids["outcome-value"]["attrs"]["data-value"] == "crashed"
    assert dom.ids["outcome-value"]["text"] == "CRASHED"
    assert dom.ids["alerts-list"]["attrs"]["data-count"] == "0"
    for name in ("outer", "middle", "inner"):
        assert dom.ids["marker-" + name]["attrs"]["data-lit"] == "false"


def test_refused_selection_is_shown_with_its_reason(mock_server, chromium, tmp_path):
    state, dom = load(chromium, mock_server, tmp_path, "fixed=1&count=3&click=sel-manual")
    posts = [p for p in mock_server.get("/mock/posts") if p["path"] == "/api/autopilot"]
    assert posts and posts[0]["body"] == {"action": "select", "selector": "manual"}
    why = posts[0]["reply"]["why"]
    assert why == "MANUAL refused: it is interlocked against LOCALIZER, GS AUTO and GS MAN"
    msg = dom.ids["ap-message"]
    assert msg["attrs"]["data-state"] == "refused"
    assert msg["text"] == why


def test_instructor_buttons_post(mock_server, chromium, tmp_path):
    state, dom = load(chromium, mock_server, tmp_path, "fixed=1&count=3&click=freeze-button,reset-button")
    posts = [(p["path"], p["body"]) for p in mock_server.get("/mock/posts")]
    assert posts == [("/api/freeze", {"frozen": True}), ("/api/reset", {})]
    assert dom.ids["instr-message"]["attrs"]["data-state"] == "ok"


def test_panel_files_small_and_self_contained():
    total = 0
    for name in ("index.html", "panel.js", "panel.css"):
        with open(os.path.join(PANEL_DIR, name), encoding="utf-8") as f:
            text = f.read()
        total += len(text.encode())
        # no external resources: nothing fetched from another origin
        assert not re.search(r"""(src|href)\s*=\s*["']?\s*(https?:)?//""", text), name
        assert not re.search(r"url\(\s*['\"]?(https?:)?//", text), name
        assert "@import" not in text and "fonts.googleapis" not in text, name
        assert not re.search(r"""fetch\(\s*['"`]https?:""", text), name
        assert not re.search(r"EventSource\(\s*['\"`]https?:", text), name
    assert total < 100 * 1024, total


def test_mock_replies_follow_table_23(mock_server):
    post = mock_server.post
    # the live sim at t ~ 0: LOCALIZER and ALT HOLD selected, all channels engaged
    assert post("/api/autopilot", {"action": "select", "selector": "manual"}) == {
        "ok": False, "why": "MANUAL refused: it is interlocked against LOCALIZER, GS AUTO and GS MAN"}
    assert mock_server.last_status == 409                  # refused by the simulation, as the binary replies
    assert post("/api/autopilot", {"action": "select", "selector": "gs_auto"}) == {"ok": True}
    assert post("/api/autopilot", {"action": "deselect", "selector": "localizer"}) == {
        "ok": False, "why": "LOCALIZER deselect refused: GS AUTO depends on it (deselect GS AUTO first)"}
    assert post("/api/autopilot", {"action": "select", "selector": "gs_man"})["ok"]
    assert post("/api/autopilot", {"action": "select", "selector": "alt_hold"}) == {
        "ok": False, "why": "ALT HOLD refused: glide-slope track is engaged"}
    assert post("/api/autopilot", {"action": "warp"})["ok"] is False
    assert post("/api/controls", {"column_in": 99})["ok"] is False
    assert post("/api/controls", {"colum_in": 1}) == {"ok": False, "why": "unknown key: colum_in"}
    assert mock_server.last_status == 400                  # malformed
    assert post("/api/time_scale", {"time_scale": 200})["ok"] is False and mock_server.last_status == 409
    assert post("/api/fail_engine", {"engine": 5})["ok"] is False
    assert post("/api/reposition", {"point": "nowhere"})["ok"] is False
    pts = mock_server.get("/api/reposition")["points"]
    assert post("/api/reposition", {"point": pts[-1]["name"]}) == {"ok": True}
    assert post("/api/environment", {"wind_from_deg": 270, "wind_speed_kt": 15, "turbulence": "light"}) == {"ok": True}
    assert post("/api/controls", {"column_in": 1.5, "throttle": [0.5, 0.5, 0.5, 0.6], "gear": "down"}) == {"ok": True}
    lim = mock_server.get("/api/limits")
    for k in ("column_in", "wheel_deg", "pedal_in", "flaps_deg", "speed_brake_deg"):
        assert len(lim[k]) == 2 and lim[k][0] < lim[k][1]
    st = mock_server.get("/mock/state")
    assert st["controls"]["column_in"] == 1.5 and st["engines"][3]["throttle"] == 0.6
    assert math.isclose(st["config"]["gear"], 1.0)
