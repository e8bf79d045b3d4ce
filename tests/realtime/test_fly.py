"""b720 fly through the binary, on the loopback only (127.0.0.1), every run bounded.

FlightGear's FDM packets arrive and decode (an independent reader of the v24 layout, not the
encoder's code) with the position the record CSV has, placed by an independent WGS-84
computation; a JSON controls packet moves the column and the CSV shows it through the linkage;
the panel API: a refused selection says why, freeze holds the state bit for bit, reset
restores the start, reposition trims on the localizer; Ctrl-C ends with complete outputs.
"""
import csv
import json
import math
import os
import signal
import socket
import struct
import subprocess
import time
import urllib.request

import pytest

from panel_http import request

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..", "..")
B720 = os.environ.get("B720_BIN", os.path.join(ROOT, "build", "b720"))
APPROACH = os.path.join(ROOT, "scenarios", "approach.yaml")

# tables/environment/airport.yaml (KACY runway 13), for the independent position check.
KACY_LAT, KACY_LON, KACY_ELEV_FT, KACY_HDG = 39.46426008, -74.5910113, 74.8, 117.989389
FT = 0.3048


def free_udp_port():
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    s.bind(("127.0.0.1", 0))
    p = s.getsockname()[1]
    s.close()
    return p


class Fly:
    """A running `b720 fly`, stopped (SIGINT, then kill) when the test ends."""

    def __init__(self, tmp_path, *args, scenario=APPROACH):
        self.csv = tmp_path / "record.csv"
        self.summary = tmp_path / "summary.json"
        self.p = subprocess.Popen([B720, "fly", scenario, "-o", str(self.csv), "--summary", str(self.summary), *args],
                                  stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        self.port = None
        if "--panel" in args:
            line = self.p.stdout.readline()  # "panel: http://127.0.0.1:PORT/" comes first
            assert line.startswith("panel: http://127.0.0.1:"), line + self.p.stderr.read()
            self.port = int(line.strip().rstrip("/").rsplit(":", 1)[1])

    def api(self, path, body=None, timeout=5):
        return request(self.port, path, body, timeout)[1]

    def state(self):
        return self.api("/api/state")

    def wait_for(self, cond, timeout=20):
        end = time.time() + timeout
        while time.time() < end:
            s = self.state()
            if s and cond(s):
                return s
            time.sleep(0.05)
        raise AssertionError("condition not reached; last state: " + json.dumps(self.state())[:400])

    def stop(self):
        if self.p.poll() is None:
            self.p.send_signal(signal.SIGINT)
        try:
            out, err = self.p.communicate(timeout=20)
        except subprocess.TimeoutExpired:
            self.p.kill()
            out, err = self.p.communicate()
        return self.p.returncode, out, err


@pytest.fixture
def fly_factory(tmp_path):
    runs = []

    def make(*args, **kw):
        f = Fly(tmp_path, *args, **kw)
        runs.append(f)
        return f

    yield make
    for f in runs:
        f.stop()


def geodetic_from_local(north_ft, east_ft, h_ft, runway_elev_ft=0.0):
    """b720's runway frame on KACY 13 (heading turned onto the site's) as docs/flightgear.md says
    --vertical height places it: the latitude and longitude of b720's point (north, east, height
    above the runway) in the plane tangent to WGS-84 at the threshold, the height above the
    runway kept. Computed here from the ellipsoid's definition, not with b720's code."""
    a, f = 6378137.0, 1 / 298.257223563
    e2 = f * (2 - f)
    lat0, lon0 = math.radians(KACY_LAT), math.radians(KACY_LON)
    rot = math.radians(KACY_HDG - 0.0)  # the scenario runway points north
    n = (north_ft * math.cos(rot) - east_ft * math.sin(rot)) * FT
    e = (north_ft * math.sin(rot) + east_ft * math.cos(rot)) * FT
    h0 = KACY_ELEV_FT * FT
    N0 = a / math.sqrt(1 - e2 * math.sin(lat0) ** 2)
    x0 = (N0 + h0) * math.cos(lat0) * math.cos(lon0)
    y0 = (N0 + h0) * math.cos(lat0) * math.sin(lon0)
    z0 = (N0 * (1 - e2) + h0) * math.sin(lat0)
    sl, cl, so, co = math.sin(lat0), math.cos(lat0), math.sin(lon0), math.cos(lon0)
    u = (h_ft - runway_elev_ft) * FT
    x = x0 - sl * co * n - so * e + cl * co * u
    y = y0 - sl * so * n + co * e + cl * so * u
    z = z0 + cl * n + sl * u
    lon = math.atan2(y, x)
    p = math.hypot(x, y)
    lat = math.atan2(z, p * (1 - e2))
    for _ in range(10):
        N = a / math.sqrt(1 - e2 * math.sin(lat) ** 2)
        lat = math.atan2(z + e2 * N * math.sin(lat), p)
    return math.degrees(lat), math.degrees(lon), (KACY_ELEV_FT + h_ft - runway_elev_ft) * FT


def decode_fdm(b):
    """FGNetFDM v24, read at its offsets (net_fdm.hxx order): version, padding, lon, lat, alt."""
    assert len(b) == 408
    version, = struct.unpack_from(">I", b, 0)
    lon, lat, alt = struct.unpack_from(">ddd", b, 8)
    agl, phi, theta, psi = struct.unpack_from(">ffff", b, 32)
    vcas, = struct.unpack_from(">f", b, 32 + 4 * 9)
    return version, math.degrees(lat), math.degrees(lon), alt, agl, math.degrees(psi), vcas


def test_fdm_packets_carry_the_flown_position(fly_factory, tmp_path):
    port = free_udp_port()
    rx = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    rx.bind(("127.0.0.1", port))
    rx.settimeout(5)
    f = fly_factory("--fdm-out", f"127.0.0.1:{port}", "--time-scale", "4")
    packets = []
    t0 = time.time()
    while time.time() - t0 < 2.0:
        packets.append((time.time() - t0, rx.recv(2048)))
    code, out, err = f.stop()
    assert code == 130, err
    # 60 packets per wall second of simulated time at time scale 4: 100 Hz / round(100 / 60) = 1 every 2 steps -> 50 per
    # simulated second, 200 per wall second.
    rate = len(packets) / 2.0
    assert 120 < rate < 260, rate
    rows = list(csv.DictReader(open(f.csv)))
    last = rows[-1]
    # The first packet goes out after the second step (60 Hz from 100 Hz: every second step),
    # 0.02 s after the CSV's first row: 2.6 m further along at 250 kt.
    first = rows[0]
    version, lat, lon, alt, agl, psi, vcas = decode_fdm(packets[0][1])
    assert version == 24
    v_fps = float(first["V_fps"])
    want_lat, want_lon, want_alt = geodetic_from_local(float(first["north_ft"]) + 0.02 * v_fps, float(first["east_ft"]), float(first["h_ft"]))
    dn = (lat - want_lat) * 111_030
    de = (lon - want_lon) * 111_030 * math.cos(math.radians(lat))
    assert math.hypot(dn, de) < 1.0, (dn, de)
    assert abs(alt - want_alt) < 1.0, (alt, want_alt)
    version, lat, lon, alt, agl, psi, vcas = decode_fdm(packets[-1][1])
    assert version == 24
    # The last packet was sent within a few steps of the last CSV row (the record ends at the same
    # step): compare with the CSV's last position, placed independently.
    want_lat, want_lon, want_alt = geodetic_from_local(float(last["north_ft"]), float(last["east_ft"]), float(last["h_ft"]))
    north_m = (lat - want_lat) * 111_000
    east_m = (lon - want_lon) * 111_000 * math.cos(math.radians(lat))
    # 0.1 s of flight at 250 kt is 13 m: the packet and the row are at most that far apart.
    assert math.hypot(north_m, east_m) < 30.0, (north_m, east_m)
    assert abs(alt - want_alt) < 10.0
    assert abs(((psi - KACY_HDG + 180) % 360) - 180) < 1.0  # heading 0 in the scenario = the runway's heading
    assert 150 < vcas < 260


def test_json_controls_move_the_column_through_the_linkage(fly_factory, tmp_path):
    port = free_udp_port()
    f = fly_factory("--controls-in", str(port), "--time-scale", "4")
    time.sleep(0.5)
    tx = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    for _ in range(20):
        tx.sendto(b'{"column_in": 2.0}', ("127.0.0.1", port))
        time.sleep(0.02)
    time.sleep(1.0)
    code, out, err = f.stop()
    rows = list(csv.DictReader(open(f.csv)))
    cols = [float(r["column_in"]) for r in rows]
    assert cols[0] != 2.0 and cols[-1] == 2.0
    # Column forward drives the elevator trailing edge down through the linkage and tab.
    i = next(k for k, c in enumerate(cols) if c == 2.0)
    assert float(rows[-1]["elevator_deg"]) > float(rows[i - 1]["elevator_deg"]) + 0.5
    # The packet stream stopped: the input went stale, and the log says so.
    s = json.loads(f.summary.read_text())
    whats = [e["event"] for e in s["mode_events"]]
    assert any("stale input: JSON controls" in w for w in whats), whats


def test_panel_api_refusal_freeze_reset_reposition(fly_factory, tmp_path):
    f = fly_factory("--panel", "0", "--time-scale", "4")
    s = f.wait_for(lambda s: s["t_s"] > 1.0)
    # LOCALIZER is selected at t = 0: MANUAL is interlocked against it (Table 23).
    r = f.api("/api/autopilot", {"action": "select", "selector": "manual"})
    assert r["ok"] is False and "MANUAL refused" in r["why"], r
    assert f.api("/api/autopilot", {"action": "fly"})["ok"] is False
    # Freeze: the state holds bit for bit.
    assert f.api("/api/freeze", {"frozen": True})["ok"]
    time.sleep(0.3)
    a = f.state()
    time.sleep(0.5)
    b = f.state()
    assert a["frozen"] and b["frozen"]
    for k in ("t_s", "alt_ft", "position", "pitch_deg", "controls"):
        assert a[k] == b[k], k
    f.api("/api/freeze", {"frozen": False})
    f.wait_for(lambda s: s["t_s"] > b["t_s"] + 0.5)
    # Reset: the scenario's start again.
    assert f.api("/api/reset", {})["ok"]
    s = f.wait_for(lambda s: s["t_s"] < 1.0)
    assert abs(s["position"]["north_ft"] - (-303805.0)) < 500 and abs(s["alt_ft"] - 20000) < 50
    # Reposition: trimmed 10 nmi out at 3,000 ft on the localizer, ALT HOLD.
    names = [p["name"] for p in f.api("/api/reposition")["points"]]
    assert "final_10nmi" in names
    assert f.api("/api/reposition", {"point": "final_10nmi"})["ok"]
    s = f.wait_for(lambda s: s["t_s"] > 0.5 and abs(s["position"]["north_ft"] + 60761) < 2000)
    assert abs(s["alt_ft"] - 3000) < 30 and abs(s["vs_fpm"]) < 300
    assert s["ap"]["roll_mode"] == "localizer" and s["ap"]["pitch_mode"] == "altitude_hold", s["ap"]
    assert s["config"]["gear_cmd"] == 1 and s["config"]["flap_cmd_deg"] == 30
    assert f.api("/api/reposition", {"point": "nowhere"})["ok"] is False
    code, out, err = f.stop()
    assert code == 130, err
    summary = json.loads(f.summary.read_text())
    assert summary["segments"] == 3
    assert summary["realtime"]["frames"] > 100


def test_the_panel_answers_only_this_machine(fly_factory):
    f = fly_factory("--panel", "0", "--time-scale", "4")
    f.wait_for(lambda s: s["t_s"] > 0.2)
    url = f"http://127.0.0.1:{f.port}/api/freeze"
    # A text/plain POST (what another origin's page may send without a preflight) is refused.
    req = urllib.request.Request(url, data=b'{"frozen": true}', method="POST", headers={"Content-Type": "text/plain"})
    with pytest.raises(urllib.error.HTTPError) as e:
        urllib.request.urlopen(req, timeout=5)
    assert e.value.code == 415
    # A page reached through another name (DNS rebinding) is refused.
    req = urllib.request.Request(f"http://127.0.0.1:{f.port}/api/state", headers={"Host": "evil.example:80"})
    with pytest.raises(urllib.error.HTTPError) as e:
        urllib.request.urlopen(req, timeout=5)
    assert e.value.code == 403
    assert f.state()["frozen"] is False
    # The disconnect: every channel off at once.
    assert f.api("/api/autopilot", {"action": "disconnect"})["ok"]
    s = f.wait_for(lambda s: not s["ap"]["pitch_engaged"])
    assert not s["ap"]["roll_engaged"] and not s["ap"]["yaw_engaged"]


def test_bad_fly_options_are_refused(tmp_path):
    for args, want in (
        (["--fdm-out", "127.0.0.1"], "give HOST:PORT"),
        (["--site", "91,0,0,0"], "latitude within"),
        (["--fdm-out", "127.0.0.1:70000"], "give HOST:PORT"),
    ):
        r = subprocess.run([B720, "fly", APPROACH, *args], capture_output=True, text=True, timeout=30)
        assert r.returncode == 2 and want in r.stderr, (args, r.stderr)


def test_a_panel_port_in_use_is_refused(fly_factory, tmp_path):
    # httplib's default SO_REUSEPORT let a second b720 fly bind the same port, the kernel then
    # sharing the panel's connections between the two simulations.
    first = fly_factory("--panel", "0")
    r = subprocess.run([B720, "fly", APPROACH, "--panel", str(first.port)], capture_output=True, text=True, timeout=30)
    assert r.returncode == 2 and "the panel cannot listen on 127.0.0.1:" in r.stderr, r.stderr


def test_malformed_commands_are_refused_with_a_reason(fly_factory):
    # A number where a word belongs was a 500 (j.value() threw); integers past int's range
    # wrapped (engine 4294967297 failed engine 1); an environment field misspelt was ignored.
    f = fly_factory("--panel", "0")
    f.wait_for(lambda s: s.get("t_s", 0) > 0)
    for path, body, code, why in (
        ("/api/autopilot", {"action": 5}, 400, "'action' is engage"),
        ("/api/autopilot", {"action": "engage", "channel": 1}, 400, "'channel' is pitch"),
        ("/api/autopilot", {"action": "select", "selector": []}, 400, "'selector' is manual"),
        ("/api/reposition", {"point": 5}, 400, "no reposition point"),
        ("/api/fail_engine", {"engine": 4294967297}, 409, "engines are 1"),
        ("/api/controls", {"stab_trim": 4294967297}, 400, "'stab_trim' is -1"),
        ("/api/controls", {"stab_trim": 18446744073709551615}, 400, "'stab_trim' is -1"),
        ("/api/environment", {"wind_speed": 5}, 400, "unknown field 'wind_speed'"),
    ):
        got, reply = request(f.port, path, body)
        assert got == code and reply["ok"] is False and why in reply["why"], (path, body, got, reply)
    s = f.state()
    assert not any(e["failed"] for e in s["engines"])


def test_many_state_streams_leave_the_commands_served(fly_factory):
    # httplib's pool of 8 threads was held by 8 SSE streams: every later request, commands
    # included, waited forever. Streams are capped (503 past 16) below a larger pool.
    f = fly_factory("--panel", "0")
    f.wait_for(lambda s: s.get("t_s", 0) > 0)
    streams = []
    try:
        for _ in range(20):
            c = socket.create_connection(("127.0.0.1", f.port), timeout=5)
            c.sendall(b"GET /events HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n")
            streams.append(c)
        time.sleep(1.0)
        assert f.api("/api/freeze", {"frozen": False}, timeout=3) == {"ok": True}
        assert f.state()["t_s"] > 0
        refused = 0
        for c in streams:
            c.settimeout(3)
            refused += c.recv(64).startswith(b"HTTP/1.1 503")
        assert refused == 4
    finally:
        for c in streams:
            c.close()



def test_ctrl_c_while_frozen_is_told_as_a_signal(fly_factory):
    # The summary said "ended from the panel" for a Ctrl-C (the session ends the step on the
    # stop flag before the runner sees it).
    f = fly_factory("--panel", "0")
    f.wait_for(lambda s: s.get("t_s", 0) > 0.2)
    assert f.api("/api/freeze", {"frozen": True}) == {"ok": True}
    time.sleep(0.3)
    rc, out, err = f.stop()
    assert rc == 130, err
    summary = json.loads(f.summary.read_text())
    assert summary["status"] == "interrupted" and summary["message"].startswith("interrupted by a signal at t = "), summary["message"]
    assert len(f.csv.read_text().splitlines()) >= 2



def test_summary_gives_the_time_scale_last_set(fly_factory):
    # realtime.time_scale was the command line's even after POST /api/time_scale.
    f = fly_factory("--panel", "0", "--time-scale", "2")
    f.wait_for(lambda s: s.get("t_s", 0) > 0)
    assert f.api("/api/time_scale", {"time_scale": 4}) == {"ok": True}
    f.wait_for(lambda s: s["time_scale"] == 4)
    rc, out, err = f.stop()
    assert rc == 130, err
    assert json.loads(f.summary.read_text())["realtime"]["time_scale"] == 4




def post(port, path, body):
    return request(port, path, body)


def test_replay_refuses_the_commands_it_cannot_take(tmp_path):
    # A replay took every command with ok and did nothing (time scale, reset, controls, ...), and
    # an autopilot button waited 1 s for a step that never comes; it ended saying t = 0 .. the
    # record's end even when interrupted at the start.
    record = tmp_path / "run.csv"
    r = subprocess.run([B720, "run", os.path.join(ROOT, "tests", "closed_loop", "glideslope_capture.yaml"), "-o", str(record)],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    p = subprocess.Popen([B720, "replay", str(record), "--time-scale", "0.01", "--panel", "0"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        port = int(p.stdout.readline().strip().rstrip("/").rsplit(":", 1)[1])
        for path, body in (("/api/time_scale", {"time_scale": 10}), ("/api/reset", {}), ("/api/controls", {"column_in": 1}),
                           ("/api/autopilot", {"action": "go_around"}), ("/api/fail_engine", {"engine": 2})):
            code, reply = post(port, path, body)
            assert code == 409 and reply["why"].startswith("a replay"), (path, code, reply)
        assert post(port, "/api/freeze", {"frozen": True}) == (200, {"ok": True})
    finally:
        p.send_signal(signal.SIGINT)
        out, err = p.communicate(timeout=20)
    assert p.returncode == 130, err
    t_end = float(out.split(" .. ")[1].split(" s")[0])
    assert t_end < 1.0, out


def test_direct_controls_refuse_the_column(fly_factory, tmp_path):
    # With simulation.controls: direct the column was taken (ok, shown on the panel) and moved no surface.
    sc = tmp_path / "direct.yaml"
    sc.write_text("""name: direct
initial:
  trim: {altitude_ft: 5000, keas: 180, flaps_deg: 0, gear: up, heading_deg: 0, weight_lbf: 150000, cg_mac: 0.25}
simulation: {duration_s: 60, rate_hz: 100, output_rate_hz: 10, controls: direct}
""")
    f = fly_factory("--panel", "0", scenario=str(sc))
    f.wait_for(lambda s: s.get("t_s", 0) > 0)
    code, reply = post(f.port, "/api/controls", {"column_in": -3})
    assert code == 409 and "controls: direct" in reply["why"], reply
    assert post(f.port, "/api/controls", {"throttle": 0.5}) == (200, {"ok": True})
    rc, out, err = f.stop()
    assert "flies simulation.controls: direct" in err

def test_replay_plays_a_record_back_to_flightgear_and_the_panel(tmp_path):
    record = tmp_path / "run.csv"
    r = subprocess.run([B720, "run", os.path.join(ROOT, "tests", "closed_loop", "glideslope_capture.yaml"), "-o", str(record)],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    rows = list(csv.DictReader(open(record)))
    port = free_udp_port()
    rx = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    rx.bind(("127.0.0.1", port))
    rx.settimeout(5)
    p = subprocess.Popen([B720, "replay", str(record), "--time-scale", "30", "--fdm-out", f"127.0.0.1:{port}", "--panel", "0"],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    line = p.stdout.readline()
    panel_port = int(line.strip().rstrip("/").rsplit(":", 1)[1])
    with urllib.request.urlopen(f"http://127.0.0.1:{panel_port}/api/state", timeout=5) as resp:
        state = json.loads(resp.read() or b"{}")
    packets = [rx.recv(2048) for _ in range(100)]
    out, err = p.communicate(timeout=60)
    assert p.returncode == 0, err
    assert "replayed" in out
    # 120 s of record at 30x: 4 s of wall, 60 frames a second, each shown to FlightGear.
    assert all(len(b) == 408 for b in packets)
    if state:
        # The panel's state is the record blended at its time: altitude within the rows around it.
        t = state["t_s"]
        near = [float(r["h_ft"]) for r in rows if abs(float(r["t_s"]) - t) <= 0.1]
        assert near and min(near) - 1 <= state["alt_ft"] <= max(near) + 1
    bad = subprocess.run([B720, "replay", str(tmp_path / "nothing.csv")], capture_output=True, text=True, timeout=30)
    assert bad.returncode == 2
    (tmp_path / "junk.csv").write_text("a,b\n1,2\n")
    bad = subprocess.run([B720, "replay", str(tmp_path / "junk.csv")], capture_output=True, text=True, timeout=30)
    assert bad.returncode == 2 and "not a b720 record" in bad.stderr
