"""Flying the panel from the keyboard and a gamepad: headless Chromium driven over the DevTools
protocol (tests/realtime/cdp.py) on the page a running `b720 fly --panel` serves; the POSTs the
page sends, and the binary's replies, are read back from the page's POST log (conftest.Page).
Checks the mapping of docs/panel-protocol.md: held keys ramp and a released yoke self-centres, at
most ~30 packets a second and none when nothing changes, the travel of GET /api/limits, the
discrete keys, the gamepad axes and buttons, the instructor's form, and a frozen stream held.
The scenario is the approach's cruise with the autopilot engaged and no scenario pilot or later
events, so that nothing but the page moves the levers. Skipped without chromium; every wait bounded.
"""
import time

import pytest

from conftest import Page
from test_fly import Fly

# scenarios/approach.yaml's start (cruise at 20,000 ft, Mach 0.4, 50 nmi out; all three channels
# engaged, LOCALIZER), for 10 minutes, without its pilot and later events.
CRUISE = """name: panel_keys
initial:
  trim: {altitude_ft: 20000, mach: 0.4, flaps_deg: 0, gear: up, heading_deg: 0}
  north_ft: -303805.0
environment:
  runway: {threshold_north_ft: 0, threshold_east_ft: 0, heading_deg: 0, length_ft: 10000, elevation_ft: 0}
simulation: {duration_s: 600, rate_hz: 100, output_rate_hz: 10, controls: cockpit}
events:
  - when: {t_s: 0}
    do: [{engage: [pitch, roll, yaw]}, {select: localizer}]
"""


class Server:
    """What the tests ask the binary directly: its limits and its state."""

    def __init__(self, fly):
        self.fly = fly

    def get(self, path):
        return self.fly.api(path)


@pytest.fixture
def flying(chromium, tmp_path):
    (tmp_path / "cruise.yaml").write_text(CRUISE)
    fly = Fly(tmp_path, "--panel", "0", "--time-scale", "1", scenario=str(tmp_path / "cruise.yaml"))
    page = None
    try:
        fly.wait_for(lambda s: s["t_s"] > 0.2)
        page = Page(chromium, tmp_path / "profile", fly.port)
        page.wait_for("window.b720panel && b720panel.state() && b720panel.limits() && true")
        yield Server(fly), page.browser, page
    finally:
        if page:
            page.close()
        fly.stop()


class Posts:
    def __init__(self, page):
        self.page = page

    def new(self, path=None):
        """The POSTs the page sent since the last call (of one path, if given), with the binary's replies."""
        return self.page.posts(path)


def settle(seconds):
    time.sleep(seconds)


def test_keyboard_yoke_ramps_and_self_centres(flying):
    server, b, page = flying
    lim = server.get("/api/limits")
    posts = Posts(page)
    posts.new()
    b.key("down", "ArrowUp")
    settle(0.6)
    b.key("up", "ArrowUp")
    settle(1.0)
    sent = posts.new("/api/controls")
    col = [p["body"]["column_in"] for p in sent if "column_in" in p["body"]]
    assert len(col) >= 5, sent
    peak = max(col)
    k = col.index(peak)
    assert 1.0 <= peak <= lim["column_in"][1], col
    assert col[:k + 1] == sorted(col[:k + 1]) and col[k:] == sorted(col[k:], reverse=True), col
    assert col[-1] == 0, col
    assert all(p["reply"]["ok"] for p in sent)
    times = [p["wall_s"] for p in sent]
    gaps = [b2 - a2 for a2, b2 in zip(times, times[1:])]
    # at most ~30 a second (arrival times: the page spaces them >= 30 ms, the network jitters)
    assert (len(sent) - 1) / (times[-1] - times[0]) <= 34, gaps
    assert min(gaps) >= 0.010, gaps
    settle(0.5)
    assert posts.new("/api/controls") == []              # nothing changes: nothing sent

    # held to the stop: the forward travel of /api/limits, and back
    b.key("down", "ArrowUp")
    settle(1.6)
    b.key("up", "ArrowUp")
    settle(1.0)
    col = [p["body"]["column_in"] for p in posts.new("/api/controls") if "column_in" in p["body"]]
    assert max(col) == pytest.approx(lim["column_in"][1]) and col[-1] == 0

    b.key("down", "ArrowLeft")
    b.key("down", "KeyZ")
    settle(0.3)
    b.key("up", "ArrowLeft")
    b.key("up", "KeyZ")
    settle(1.0)
    sent = posts.new("/api/controls")
    wheel = [p["body"]["wheel_deg"] for p in sent if "wheel_deg" in p["body"]]
    pedal = [p["body"]["pedal_in"] for p in sent if "pedal_in" in p["body"]]
    assert min(wheel) < -10 and wheel[-1] == 0, wheel        # left wheel: negative
    assert max(pedal) > 0.3 and pedal[-1] == 0, pedal        # Z, left pedal: + (nose left)


def test_keyboard_discrete_keys(flying):
    server, b, page = flying
    posts = Posts(page)
    posts.new()
    st = server.get("/api/state")
    assert st["config"]["flap_cmd_deg"] == 0 and st["config"]["gear_cmd"] == 0 and st["config"]["speed_brake_deg"] == 0

    def press(code, shift=False):
        if shift:
            b.key("down", "ShiftLeft", shift=True)
        b.key("down", code, shift=shift)
        b.key("up", code, shift=shift)
        if shift:
            b.key("up", "ShiftLeft")
        settle(0.35)                                          # the next state shows the new lever

    press("KeyF")
    press("KeyF", shift=True)
    press("KeyG")
    press("KeyB")
    bodies = [p["body"] for p in posts.new("/api/controls")]
    sb = server.get("/api/limits")["speed_brake_deg"][1]
    assert bodies == [{"flaps_deg": 10}, {"flaps_deg": 0}, {"gear": "down"}, {"speed_brake_deg": sb / 4}], bodies

    b.key("down", "Home")
    settle(0.2)
    b.key("up", "Home")
    settle(0.2)
    b.key("down", "End")
    settle(0.7)                                               # a held trim is renewed every 0.5 s
    b.key("up", "End")
    settle(0.2)
    trims = [p["body"]["stab_trim"] for p in posts.new("/api/controls") if "stab_trim" in p["body"]]
    assert trims[:2] == [-1, 0] and trims[-1] == 0 and set(trims[2:-1]) == {1} and len(trims) >= 4, trims

    b.key("down", "PageUp")
    settle(0.4)
    b.key("up", "PageUp")
    settle(0.3)
    thr = [p["body"]["throttle"] for p in posts.new("/api/controls") if "throttle" in p["body"]]
    assert thr and all(len(t) == 4 for t in thr)
    assert thr[-1][0] - st["engines"][0]["throttle"] == pytest.approx(0.1, abs=0.06), thr

    press("KeyP")
    press("KeyP")
    assert [p["body"] for p in posts.new("/api/freeze")] == [{"frozen": True}, {"frozen": False}]

    press("KeyA")
    settle(0.3)
    ap = [p["body"] for p in posts.new("/api/autopilot")]
    assert ap == [{"action": "disconnect"}]  # every channel off in one step of the simulation


def test_gamepad_axes_and_buttons(flying):
    server, b, page = flying
    lim = server.get("/api/limits")
    posts = Posts(page)
    posts.new()
    b.eval("""window.__pad = {axes: [0, 0, 0, 0], buttons: Array.from({length: 17}, () => ({pressed: false, value: 0}))};
              navigator.getGamepads = () => [window.__pad]; true""")
    settle(0.3)
    assert posts.new("/api/controls") == []                  # a resting pad sends nothing
    b.eval("window.__pad.axes = [0.5, -1, 0.2, -1]; true")    # half right, stick forward, right pedal, throttle up
    settle(0.3)
    bodies = [p["body"] for p in posts.new("/api/controls")]
    last = {}
    for body in bodies:
        last.update(body)
    assert last["wheel_deg"] == pytest.approx(lim["wheel_deg"][1] * 0.45 / 0.95, abs=0.1)
    assert last["column_in"] == pytest.approx(lim["column_in"][1])
    assert last["pedal_in"] == pytest.approx(lim["pedal_in"][0] * 0.15 / 0.95, abs=0.02)
    assert last["pedal_in"] < 0                               # right pedal: -
    assert last["throttle"] == [1, 1, 1, 1]
    b.eval("window.__pad.buttons[1] = {pressed: true, value: 1}; true")
    settle(0.2)
    b.eval("window.__pad.buttons[1] = {pressed: false, value: 0}; true")
    settle(0.2)
    assert [p["body"] for p in posts.new("/api/controls")] == [{"gear": "down"}]


def test_instructor_form(flying):
    server, b, page = flying
    posts = Posts(page)
    posts.new()
    b.eval("""document.getElementById('env-wind-from').value = '270';
              document.getElementById('env-wind-speed').value = '15';
              document.getElementById('env-turbulence').value = 'moderate';
              document.getElementById('env-apply').click(); true""")
    settle(0.3)
    b.eval("""document.getElementById('env-wind-from').value = '';
              document.getElementById('env-wind-speed').value = '';
              document.getElementById('env-turbulence').value = '';
              document.getElementById('env-isa').value = '-10';
              document.getElementById('env-apply').click(); true""")
    settle(0.3)
    assert [p["body"] for p in posts.new("/api/environment")] == [
        {"wind_from_deg": 270, "wind_speed_kt": 15, "turbulence": "moderate"}, {"isa_deviation_degC": -10}]
    b.eval("document.querySelector('.fail-eng[data-engine=\"2\"]').click(); true")
    b.wait_for("document.getElementById('eng2').getAttribute('data-failed') === 'true'", timeout=5)
    assert [p["body"] for p in posts.new("/api/fail_engine")] == [{"engine": 2}]
    b.eval("""const s = document.getElementById('repo-select'); s.value = 'final_5nmi';
              s.dispatchEvent(new Event('change')); document.getElementById('repo-button').click(); true""")
    # the binary trims the aircraft 5.5 nmi out at 1,500 ft on the localizer, time starting again
    b.wait_for("(() => { const s = b720panel.state(); return s.t_s < 2 && Math.abs(s.ils.along_ft + 5.5 * 6076.1) < 2000 && Math.abs(s.alt_ft - 1500) < 50; })()", timeout=10)
    assert [p["body"] for p in posts.new("/api/reposition")] == [{"point": "final_5nmi"}]
    assert "5.5 nmi final at 1,500 ft" in b.eval("document.getElementById('repo-desc').textContent")
    b.eval("""const t = document.getElementById('time-scale-select'); t.value = '2';
              t.dispatchEvent(new Event('change')); true""")
    b.wait_for("document.getElementById('time-scale-value').getAttribute('data-value') === '2'", timeout=5)
    assert [p["body"] for p in posts.new("/api/time_scale")] == [{"time_scale": 2}]


def test_frozen_stream_is_not_lost(flying):
    """Frozen, the binary republishes the frozen state (every 0.1 s): the panel shows it, not stale.
    (A stream with no new state, after the run's end, is held: test_panel_dom's crash.)"""
    server, b, page = flying
    b.key("down", "KeyP")
    b.key("up", "KeyP")
    b.wait_for("b720panel.state().frozen === true", timeout=5)
    settle(2.5)
    assert b.eval("document.getElementById('link-status').getAttribute('data-link')") in ("live", "held")
    assert b.eval("document.getElementById('panel').getAttribute('data-stale')") == "false"
    assert b.eval("document.getElementById('frozen-indicator').getAttribute('data-frozen')") == "true"
    b.key("down", "KeyP")
    b.key("up", "KeyP")
    b.wait_for("b720panel.state().frozen === false", timeout=5)
    b.wait_for("document.getElementById('link-status').getAttribute('data-link') === 'live'", timeout=5)
