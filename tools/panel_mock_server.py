#!/usr/bin/python3
"""A stand-in for `b720 fly SCENARIO --panel PORT`: serves the instrument panel and a synthetic
state stream on 127.0.0.1 only, takes the panel's commands and logs them (docs/panel-protocol.md).

    /usr/bin/python3 tools/panel_mock_server.py [--port 0] [--seconds 60] [--time-scale 5]

The stream is an ILS approach to a 235 deg runway in a 12 kt wind from 200 deg (a left crab):
ALT HOLD at 2,000 ft with LOCALIZER armed and captured, GS AUTO selected, glide-slope capture at
the centreline crossing, the outer, middle and inner markers, flaps 50 and gear, the flare at the
inner marker, touchdown and rollout (outcome "landed"), about 290 s of simulation time. A
stale-input alert is shown from 60 to 75 s. The autopilot selectors follow Table 23 as
runtime/autopilot/src/mode_logic.cc implements it, with its refusal texts, so a refused
selection gets the real reply. Freeze, reset, reposition, environment and engine failure act on
the mock; flight controls are echoed in the `controls` block (the flight path is scripted and
does not respond to them).

Test hooks (not part of the protocol; the real binary need not have them):
  GET /events?fixed=1      the fixed state (FIXED_T, outer marker overhead, engine 4 failed), repeated
  GET /events?fixed=2      the same with the nullable numbers null, frozen and outcome "crashed"
  GET /events?fixed=1&prelude=S  first the states of the S seconds before it, one a second (the trail)
  GET /events?t0=S         this client's stream starts at simulation time S (the shared sim is moved there)
  GET /events?count=N      N messages, then the stream ends (retry 200 ms): a headless browser's
                           --virtual-time-budget only runs while no request is pending, so an
                           endless stream would hold --dump-dom and --screenshot until the server stops
  GET /mock/state?fixed=1  one state as JSON (also ?fixed=2, or the live state without a query)
  GET /mock/posts          every POST so far: [{"path", "body", "reply", "status", "wall_s"}] (wall_s: seconds since the start)
Like the binary, a refusal is HTTP 409 and a malformed request 400 (both with {"ok": false, "why"}),
and while frozen the stream sends no new state, only a ": idle" comment a second.
The page forwards its own query string to /events, so http://127.0.0.1:PORT/?fixed=1 shows the
fixed state.

The server stops after --seconds (default 60) of wall time, or on Ctrl-C. On start it prints
`listening on http://127.0.0.1:PORT/` (PORT chosen by the system with --port 0) and flushes.
"""
import argparse
import copy
import json
import math
import os
import sys
import threading
import time
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from urllib.parse import parse_qs, urlsplit

HERE = os.path.dirname(os.path.abspath(__file__))
PANEL_DIR = os.path.join(HERE, "..", "runtime", "panel", "src", "page")

# The mock's world -------------------------------------------------------------------------
RUNWAY = {"heading_deg": 235.0, "length_ft": 10000.0, "width_ft": 150.0,
          "threshold_north_ft": 1200.0, "threshold_east_ft": -800.0, "elevation_ft": 400.0}
GS_ANGLE = 3.0          # tables/autopilot/ils.yaml
GS_ANTENNA = 1000.0     # ft past the threshold
GS_FULL_SCALE = 0.7     # deg, two dots
LOC_FULL_SCALE = math.degrees(math.atan(350.0 / (RUNWAY["length_ft"] + 1000.0)))
MARKERS = [("outer", -30380.0), ("middle", -3500.0), ("inner", -1000.0)]
LIMITS = {"column_in": [-7.0, 4.5], "wheel_deg": [-120.0, 120.0], "pedal_in": [-4.2, 4.2],
          "flaps_deg": [0.0, 50.0], "speed_brake_deg": [0.0, 60.0]}
X0 = -60000.0           # along the runway at t = 0 [ft]
VG = 236.0              # ground speed on the approach [ft/s]
LEVEL_FT = 2000.0       # ALT HOLD height above the runway (gear)
CG_ABOVE_GEAR = 10.0
FIXED_T = 125.6         # the outer marker overhead
POINTS = [{"name": "final_10nm", "description": "10 nmi final, 2,000 ft, LOCALIZER armed, ALT HOLD", "t": 0.0},
          {"name": "gs_intercept", "description": "12 s before glide-slope capture, GS AUTO armed", "t": 85.0},
          {"name": "outer_marker", "description": "5 nmi, on the glide slope, 10 s before the outer marker", "t": 115.0},
          {"name": "short_final", "description": "1 nmi final, flaps 50, 330 ft", "t": 228.0}]
TURBULENCE = ("off", "light", "moderate", "severe")


def gs_height(x):
    """cg height of the glide path at `x` ft past the threshold."""
    return (GS_ANTENNA - x) * math.tan(math.radians(GS_ANGLE))


def smoothstep(a, b, v):
    s = min(1.0, max(0.0, (v - a) / (b - a)))
    return s * s * (3 - 2 * s)


T_IM = (-1000.0 - X0) / VG                   # over the inner marker: the flare
FLARE_TAU, FLARE_HF, FLARE_MAX_SINK = 4.0, -6.0, 12.3   # exponential to hF below the runway, sink capped


def _path_gear(t):
    """Wheels on the glide path, with a slow weave (12 ft at 1,000 ft and above) once established."""
    x = X0 + VG * t
    h = gs_height(x) - CG_ABOVE_GEAR
    return h + 12.0 * min(1.0, h / 1000.0) * math.sin(t / 9.0) * smoothstep(T_GS, T_GS + 20, t)


T_GS = (X0 - (GS_ANTENNA - (LEVEL_FT + CG_ABOVE_GEAR) / math.tan(math.radians(GS_ANGLE)))) / -VG
def _flare(s):
    """Height s seconds into the flare: the capped sink, then the exponential (touchdown at None)."""
    h0 = _path_gear(T_IM)
    h_switch = FLARE_MAX_SINK * FLARE_TAU + FLARE_HF
    s1 = max(0.0, (h0 - h_switch) / FLARE_MAX_SINK)
    if s < s1:
        return h0 - FLARE_MAX_SINK * s
    return FLARE_HF + (min(h0, h_switch) - FLARE_HF) * math.exp(-(s - s1) / FLARE_TAU)


def _touchdown_s():
    h0 = _path_gear(T_IM)
    h_switch = FLARE_MAX_SINK * FLARE_TAU + FLARE_HF
    s1 = max(0.0, (h0 - h_switch) / FLARE_MAX_SINK)
    return s1 + FLARE_TAU * math.log((min(h0, h_switch) - FLARE_HF) / -FLARE_HF)


T_TD = T_IM + _touchdown_s()                 # touchdown
T_STOP = T_TD + 26.0                         # stopped on the runway
T_TOUCH_END = T_STOP + 5.0                   # the stream holds the stopped aircraft from here


def x_of(t):
    """Distance past the threshold: constant ground speed, braking to a stop after touchdown."""
    if t <= T_TD:
        return X0 + VG * t
    dt = min(t, T_STOP) - T_TD
    return X0 + VG * T_TD + VG * dt - 0.5 * (VG / (T_STOP - T_TD)) * dt * dt


def h_gear_of(t):
    """Wheels above the runway: level, a 6 s pitch-over onto the path, the flare, the ground."""
    if t < T_GS + 3.0:
        w = smoothstep(T_GS - 3.0, T_GS + 3.0, t)
        return (1 - w) * LEVEL_FT + w * min(LEVEL_FT, _path_gear(t))
    if t < T_IM:
        return _path_gear(t)
    return max(0.0, _flare(t - T_IM))


def ias_of(t):
    """160 kt to the outer marker, 140 kt from 20 s after it, braking after touchdown."""
    t_om = (-30380.0 - X0) / VG
    v = 160.0 - 20.0 * smoothstep(t_om, t_om + 20.0, t)
    if t > T_TD:
        v *= max(0.0, 1.0 - (t - T_TD) / (T_STOP - T_TD))
    return v


def cross_of(t):
    """Right of the centreline: the localizer intercept from 3,500 ft right, then a small weave."""
    return 3500.0 * math.exp(-t / 30.0) + 6.0 * math.sin(t / 7.0) * smoothstep(40, 80, t) * (1 - smoothstep(200, 240, t))


def wrap360(a):
    return a % 360.0


class MockAutopilot:
    """Selectors, channels and modes, with Table 23 (runtime/autopilot/src/mode_logic.cc)."""
    NAMES = {"manual": "MANUAL", "localizer": "LOCALIZER", "alt_hold": "ALT HOLD", "gs_auto": "GS AUTO",
             "gs_man": "GS MAN"}
    PERMITTED = {0b00000, 0b10000, 0b10100, 0b01000, 0b01100, 0b01110, 0b01010, 0b01001, 0b00001}

    def __init__(self):
        self.sel = {k: False for k in self.NAMES}
        self.engaged = {"pitch": False, "roll": False, "yaw": False}
        self.roll_mode = "attitude"
        self.pitch_mode = "attitude"
        self.go_around = False
        self.flare = False
        self.loc_track = False
        self.gs_track = False

    @classmethod
    def permitted(cls, s):
        key = (s["manual"] << 4) | (s["localizer"] << 3) | (s["alt_hold"] << 2) | (s["gs_auto"] << 1) | s["gs_man"]
        return key in cls.PERMITTED

    def request(self, which, on):
        s = self.sel
        n = dict(s)
        name = self.NAMES[which]
        gs_track = self.pitch_mode in ("glideslope", "flare")
        if on:
            if which == "manual":
                if s["localizer"] or s["gs_auto"] or s["gs_man"]:
                    return "MANUAL refused: it is interlocked against LOCALIZER, GS AUTO and GS MAN"
                n["manual"] = True
            elif which == "localizer":
                if s["manual"]:
                    return "LOCALIZER refused: interlocking logic precludes it while MANUAL is selected"
                n["localizer"] = True
            elif which == "alt_hold":
                if gs_track or s["gs_man"]:
                    return "ALT HOLD refused: glide-slope track is engaged"
                n["alt_hold"] = True
            elif which == "gs_auto":
                if s["manual"]:
                    return "GS AUTO refused: interlocking logic precludes it while MANUAL is selected"
                if not s["localizer"]:
                    return "GS AUTO refused: the autopilot must be in LOCALIZER to engage GS AUTO"
                if s["gs_man"]:
                    return "GS AUTO refused: GS MAN is selected"
                n["gs_auto"] = True
            elif which == "gs_man":
                if s["manual"]:
                    return "GS MAN refused: interlocking logic precludes it while MANUAL is selected"
                n["gs_man"] = True
                n["alt_hold"] = False
                n["gs_auto"] = False
        else:
            if which == "localizer" and s["gs_auto"]:
                return "LOCALIZER deselect refused: GS AUTO depends on it (deselect GS AUTO first)"
            n[which] = False
        if not self.permitted(n):
            return name + (" refused" if on else " deselect refused") + ": the resulting combination is not one of Table 23's"
        self.sel = n
        return ""

    def update(self, loc_err_deg, gs_dots, marker_passed):
        """Mode transitions for the present beams (called every step)."""
        s = self.sel
        if not s["localizer"]:
            self.loc_track = False
        elif not self.loc_track and loc_err_deg is not None and abs(loc_err_deg) < 1.75:
            self.loc_track = True
        if self.go_around:
            self.roll_mode = "heading"
        elif s["localizer"]:
            self.roll_mode = "localizer" if self.loc_track else "localizer_armed"
        elif s["manual"]:
            self.roll_mode = "heading"
        else:
            self.roll_mode = "attitude"
        if not (s["gs_auto"] or s["gs_man"]):
            self.gs_track = False
            self.flare = False
        elif not self.gs_track and (s["gs_man"] or (self.loc_track and gs_dots is not None and gs_dots >= 0.0)):
            self.gs_track = True
        if self.gs_track and self.engaged["pitch"] and marker_passed == "inner":
            self.flare = True
        if self.go_around:
            self.pitch_mode = "go_around"
        elif self.flare:
            self.pitch_mode = "flare"
        elif self.gs_track:
            self.pitch_mode = "glideslope"
        elif s["alt_hold"]:
            self.pitch_mode = "altitude_hold"
        else:
            self.pitch_mode = "attitude"


class MockSim:
    """The mock's shared simulation: a clock, the autopilot, the instructor's settings."""

    def __init__(self, time_scale):
        self.lock = threading.Lock()
        self.time_scale = time_scale
        self.wall0 = time.monotonic()
        self.posts = []
        self.reset_to(0.0)

    # -- state ------------------------------------------------------------------------
    def reset_to(self, t):
        self.t = 0.0
        self.wall_last = time.monotonic()
        self.frozen = False
        self.ap = MockAutopilot()
        self.log = []
        self.failed = [False] * 4
        self.throttle_override = None
        self.controls = {"column_in": 0.0, "wheel_deg": 0.0, "pedal_in": 0.0}
        self.flaps_override = None
        self.gear_override = None
        self.speed_brake = 0.0
        self.stab_trim = 0
        self.stab_offset = 0.0
        self.env = {"wind_from_deg": 200.0, "wind_speed_kt": 12.0, "turbulence": "off", "isa_deviation_degC": 0.0}
        self.extra_alerts = []
        self.outcome = None
        self.last_marker = "none"
        self.events_done = set()
        self._advance_to(t)

    def _event(self, what):
        self.log.append({"t_s": round(self.t, 2), "what": what})
        del self.log[:-12]

    def _script(self):
        """The scripted pilot: what the scenario's events would do."""
        t = self.t
        ap = self.ap
        for name, when, action in (
                ("engage", 0.0, lambda: (ap.engaged.update(pitch=True, roll=True, yaw=True),
                                         self._event("autopilot: pitch, roll and yaw engaged"),
                                         ap.request("localizer", True), self._event("LOCALIZER selected"),
                                         ap.request("alt_hold", True), self._event("ALT HOLD selected"))),
                ("gs_auto", 30.0, lambda: (ap.request("gs_auto", True), self._event("GS AUTO selected (armed)"))),
                ("gear", T_GS - 25.0, lambda: self._event("gear down")),
                ("alt_refused", T_GS + 8.0, lambda: self._event(
                    "pilot: " + (ap.request("alt_hold", True) or "ALT HOLD selected")))):
            if name not in self.events_done and t >= when:
                self.events_done.add(name)
                action()

    def _advance_to(self, t_target):
        """Steps the mode logic from self.t to t_target (0.1 s steps)."""
        while self.t < t_target - 1e-9:
            self.t = min(t_target, self.t + 0.1)
            self._script()
            self._step_modes()

    def _step_modes(self):
        k = self.kinematics(self.t)
        before = (self.ap.roll_mode, self.ap.pitch_mode)
        marker = k["passed"]
        if marker != self.last_marker and marker != "none":
            self._event(marker + " marker passed")
            self.last_marker = marker
        self.ap.update(k["loc_err"], k["gs_dots"], marker)
        names = {"localizer": "LOCALIZER captured (localizer track)", "glideslope": "glide-slope track engaged",
                 "flare": "FLARE engaged", "altitude_hold": "altitude hold engaged", "go_around": "go-around"}
        if self.ap.roll_mode != before[0] and self.ap.roll_mode in names:
            self._event(names[self.ap.roll_mode])
        if self.ap.pitch_mode != before[1] and self.ap.pitch_mode in names:
            self._event(names[self.ap.pitch_mode])
        if self.stab_trim:
            self.stab_offset = max(-8.0, min(6.0, self.stab_offset + 0.05 * self.stab_trim))
        if self.outcome is None and self.t >= T_TD:
            self.outcome = "landed"
            self._event("touchdown: %.0f ft past the threshold, sink %.1f ft/s; landed"
                        % (x_of(T_TD), -FLARE_HF / FLARE_TAU))

    def tick(self):
        """Advances the clock to now (unless frozen)."""
        now = time.monotonic()
        dt = (now - self.wall_last) * self.time_scale
        self.wall_last = now
        if not self.frozen:
            self._advance_to(min(T_TOUCH_END, self.t + dt))

    # -- kinematics ---------------------------------------------------------------------
    @staticmethod
    def kinematics(t):
        """The scripted flight path at simulation time t (runway frame)."""
        x = x_of(t)
        y = cross_of(t)
        hg = h_gear_of(t)
        dt = 0.05
        vx = (x_of(t + dt) - x_of(t - dt)) / (2 * dt)
        vy = (cross_of(t + dt) - cross_of(t - dt)) / (2 * dt)
        vh = (h_gear_of(t + dt) - h_gear_of(t - dt)) / (2 * dt)
        hcg = hg + CG_ABOVE_GEAR
        loc_err = math.degrees(math.atan2(y, RUNWAY["length_ft"] + 1000.0 - x))
        rng = GS_ANTENNA - x
        gs_err = math.degrees(math.atan2(hcg, rng)) - GS_ANGLE if rng > 100.0 else None
        # "marker": the one overhead while over its beam, else the last passed
        passed = "none"
        overhead = None
        for name, mx in MARKERS:
            if x >= mx:
                passed = name
            if abs(x - mx) < max(400.0, 0.7 * hcg):
                overhead = name
        return {"x": x, "y": y, "hg": hg, "hcg": hcg, "vx": vx, "vy": vy, "vh": vh, "loc_err": loc_err,
                "gs_err": gs_err,
                "loc_dots": max(-2.0, min(2.0, 2.0 * loc_err / LOC_FULL_SCALE)),
                "gs_dots": None if gs_err is None else max(-2.0, min(2.0, 2.0 * gs_err / GS_FULL_SCALE)),
                "marker": overhead or passed, "marker_active": overhead is not None, "passed": passed}

    def state(self, wall_elapsed, fixed=0):
        """The protocol's state object at self.t."""
        t = self.t
        k = self.kinematics(t)
        rh = RUNWAY["heading_deg"]
        gs_fps = math.hypot(k["vx"], k["vy"])
        track_rel = math.degrees(math.atan2(k["vy"], k["vx"])) if gs_fps > 1.0 else 0.0
        track = wrap360(rh + track_rel)
        # wind: crab into it (heading = track - drift); airspeed = ground speed + headwind
        wdir, wkt = self.env["wind_from_deg"], self.env["wind_speed_kt"]
        cross_kt = wkt * math.sin(math.radians(wdir - track))   # + from the right
        on_ground = k["hg"] <= 0.0
        tas_kt = max(1.0, ias_of(t) * 1.02)
        drift = 0.0 if on_ground else math.degrees(math.asin(max(-1.0, min(1.0, cross_kt / tas_kt))))
        heading = wrap360(track + drift)
        gamma = math.degrees(math.atan2(k["vh"], gs_fps)) if gs_fps > 1 else 0.0
        # bank from the rate of turn of the track
        k2 = self.kinematics(t + 0.5)
        tr2 = math.degrees(math.atan2(k2["vy"], k2["vx"]))
        turn_rate = math.radians(((tr2 - track_rel + 180) % 360 - 180) / 0.5)
        bank = 0.0 if on_ground else math.degrees(math.atan(gs_fps * turn_rate / 32.174))
        flaps_cmd = 50.0 if k["x"] >= -30380.0 else 30.0
        flaps = min(flaps_cmd, 30.0 + max(0.0, (k["x"] + 30380.0) / VG) * 1.0)
        if self.flaps_override is not None:
            flaps_cmd = flaps = self.flaps_override
        alpha = 0.0 if on_ground else 4.5 - 0.025 * (flaps - 30.0)
        pitch = gamma + alpha
        if on_ground:
            pitch = max(0.0, 3.0 - 1.5 * (t - T_TD))
        gear_cmd = 1 if t >= T_GS - 25.0 else 0
        gear = min(1.0, max(0.0, (t - (T_GS - 25.0)) / 10.0))
        if self.gear_override is not None:
            gear_cmd = self.gear_override
            gear = float(gear_cmd)
        ias = ias_of(t)
        target = 160.0 if k["x"] < -30380.0 else 140.0
        alt = RUNWAY["elevation_ft"] + k["hcg"]
        thr_base = 0.0 if self.ap.pitch_mode == "flare" or on_ground else 0.46 + 0.04 * math.sin(t / 5.0)
        throttles = [thr_base] * 4 if self.throttle_override is None else list(self.throttle_override)
        engines = []
        for i in range(4):
            failed = self.failed[i]
            thrust = 0.0 if failed else 1100.0 + 16000.0 * throttles[i] ** 1.3
            engines.append({"throttle": round(throttles[i], 4), "thrust_lbf": round(thrust, 1), "failed": failed})
        c = self.controls
        q = 0.5 * 0.00238 * (ias * 1.6878) ** 2
        ap = self.ap
        north = RUNWAY["threshold_north_ft"] + k["x"] * math.cos(math.radians(rh)) - k["y"] * math.sin(math.radians(rh))
        east = RUNWAY["threshold_east_ft"] + k["x"] * math.sin(math.radians(rh)) + k["y"] * math.cos(math.radians(rh))
        alerts = list(self.extra_alerts)
        if 60.0 <= t < 75.0:
            alerts.append("stale input: JSON controls, no packet for %.2f s" % (0.5 + (t - 60.0) * 0.02))
        for i in range(4):
            if self.failed[i]:
                alerts.append("engine %d failed" % (i + 1))
        st = {
            "t_s": round(t, 3), "frozen": self.frozen, "time_scale": self.time_scale, "scenario": "mock approach",
            "ias_kt": round(ias, 2), "ve_kt": round(ias * 0.995, 2), "tas_kt": round(tas_kt, 2),
            "mach": round(tas_kt / 661.5, 4),
            "alt_ft": round(alt, 1), "h_gear_ft": round(k["hg"], 1), "vs_fpm": round(k["vh"] * 60.0, 1),
            "pitch_deg": round(pitch, 3), "bank_deg": round(bank, 3), "heading_deg": round(heading, 3),
            "track_deg": round(track, 3), "alpha_deg": round(alpha, 3), "beta_deg": round(0.3 * math.sin(t / 3.0), 3),
            "gamma_deg": round(gamma, 3), "n_z": round(1.0 / math.cos(math.radians(bank)), 4),
            "ground_speed_kt": round(gs_fps / 1.6878, 2),
            "ils": {"loc_dots": round(k["loc_dots"], 4),
                    "gs_dots": None if k["gs_dots"] is None else round(k["gs_dots"], 4),
                    "along_ft": round(k["x"], 1), "cross_ft": round(k["y"], 1), "height_ft": round(k["hcg"], 1),
                    "marker": k["marker"], "marker_active": k["marker_active"], "glideslope_angle_deg": GS_ANGLE},
            "ap": {"pitch_engaged": ap.engaged["pitch"], "roll_engaged": ap.engaged["roll"],
                   "yaw_engaged": ap.engaged["yaw"], "roll_mode": ap.roll_mode, "pitch_mode": ap.pitch_mode,
                   "selectors": dict(ap.sel), "theta_cmd_deg": round(pitch + 0.4 * math.sin(t / 2.0), 3),
                   "phi_cmd_deg": round(bank + 1.5 * math.sin(t / 4.0), 3),
                   "speed_target_kt": None if on_ground else target},
            "engines": engines,
            "config": {"flaps_deg": round(flaps, 2), "flap_cmd_deg": flaps_cmd, "gear": round(gear, 3),
                       "gear_cmd": gear_cmd, "speed_brake_deg": self.speed_brake,
                       "stabilizer_deg": round(-5.2 + self.stab_offset, 3)},
            "controls": {"column_in": c["column_in"], "wheel_deg": c["wheel_deg"], "pedal_in": c["pedal_in"],
                         "elevator_deg": round(-3.0 - 2.2 * c["column_in"] + 0.5 * math.sin(t / 2.0), 3),
                         "aileron_deg": round(0.1 * c["wheel_deg"] + 0.8 * math.sin(t / 4.0), 3),
                         "rudder_deg": round(8.3 * c["pedal_in"], 3),
                         "stick_force_lbf": round(18.0 * c["column_in"] + 0.004 * q * c["column_in"], 2),
                         "wheel_force_lbf": round(0.35 * c["wheel_deg"], 2),
                         "pedal_force_lbf": round(45.0 * c["pedal_in"], 2)},
            "position": {"north_ft": round(north, 1), "east_ft": round(east, 1)},
            "runway": dict(RUNWAY),
            "alerts": alerts, "log": list(self.log),
            "realtime": {"frames": int(wall_elapsed * 100), "overruns": 2, "slips": 0, "max_late_ms": 0.84},
            "outcome": self.outcome,
        }
        if fixed:
            st["realtime"] = {"frames": 12560, "overruns": 0, "slips": 1, "max_late_ms": 0.42}
            st["controls"].update({"column_in": 0.8, "wheel_deg": -12.0, "pedal_in": 0.3,
                                   "stick_force_lbf": 14.4, "wheel_force_lbf": -4.2, "pedal_force_lbf": 13.5})
            st["engines"][3] = {"throttle": st["engines"][3]["throttle"], "thrust_lbf": 0.0, "failed": True}
            st["alerts"] = ["stale input: JSON controls, no packet for 0.52 s", "engine 4 failed"]
        if fixed == 2:
            st["frozen"] = True
            st["outcome"] = "crashed"
            st["ils"].update({"loc_dots": None, "gs_dots": None, "along_ft": None, "cross_ft": None,
                              "height_ft": None, "marker": "none", "marker_active": False})
            st["ap"].update({"speed_target_kt": None, "theta_cmd_deg": None, "phi_cmd_deg": None})
            st["alpha_deg"] = None
            st["ground_speed_kt"] = None     # the page estimates it from the positions
            st["alerts"] = []
        return st

    # -- commands -------------------------------------------------------------------------
    def command(self, path, body):
        """Applies one POST; returns (HTTP status, reply) like the binary: 200 done, 409 refused by
        the simulation, 400 a malformed request; (404, None) for an unknown path."""
        handler = {"/api/controls": self._controls, "/api/autopilot": self._autopilot, "/api/freeze": self._freeze,
                   "/api/reset": self._reset, "/api/reposition": self._reposition,
                   "/api/environment": self._environment, "/api/fail_engine": self._fail_engine,
                   "/api/time_scale": self._time_scale}.get(path)
        if handler is None:
            return 404, None
        if not isinstance(body, dict):
            return 400, {"ok": False, "why": "the body must be a JSON object"}
        reply = handler(body)
        status = reply.pop("_status", 200 if reply["ok"] else 409)
        return status, reply

    def _time_scale(self, b):
        v = b.get("time_scale")
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            return {"ok": False, "why": "'time_scale' is a number", "_status": 400}
        if not 0.01 <= v <= 100:
            return {"ok": False, "why": "the time scale is 0.01 .. 100"}
        self.time_scale = float(v)
        self._event("instructor: time scale %g" % v)
        return {"ok": True}

    @staticmethod
    def _number(body, key, lo, hi):
        v = body[key]
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            raise ValueError("%s must be a number" % key)
        if not lo <= v <= hi:
            raise ValueError("%s = %g outside [%g, %g]" % (key, v, lo, hi))
        return float(v)

    def _controls(self, b):
        known = {"column_in", "wheel_deg", "pedal_in", "throttle", "flaps_deg", "gear", "speed_brake_deg", "stab_trim"}
        unknown = sorted(set(b) - known)
        if unknown:
            return {"ok": False, "why": "unknown key: " + ", ".join(unknown), "_status": 400}
        try:
            new = {}
            for key in ("column_in", "wheel_deg", "pedal_in", "flaps_deg", "speed_brake_deg"):
                if key in b:
                    new[key] = self._number(b, key, *LIMITS[key])
            if "throttle" in b:
                v = b["throttle"]
                if isinstance(v, list):
                    if len(v) != 4:
                        raise ValueError("throttle: a number or a list of four")
                    new["throttle"] = [self._number({"throttle": x}, "throttle", 0, 1) for x in v]
                else:
                    new["throttle"] = [self._number(b, "throttle", 0, 1)] * 4
            if "gear" in b and b["gear"] not in ("up", "down"):
                raise ValueError("gear must be \"up\" or \"down\"")
            if "stab_trim" in b and b["stab_trim"] not in (-1, 0, 1):
                raise ValueError("stab_trim must be -1, 0 or 1")
        except ValueError as e:
            return {"ok": False, "why": str(e), "_status": 400}
        for key in ("column_in", "wheel_deg", "pedal_in"):
            if key in new:
                self.controls[key] = new[key]
        if "throttle" in new:
            self.throttle_override = new["throttle"]
        if "flaps_deg" in new:
            self.flaps_override = new["flaps_deg"]
        if "speed_brake_deg" in new:
            self.speed_brake = new["speed_brake_deg"]
        if "gear" in b:
            self.gear_override = 1 if b["gear"] == "down" else 0
        if "stab_trim" in b:
            self.stab_trim = b["stab_trim"]
        return {"ok": True}

    def _autopilot(self, b):
        action = b.get("action")
        ap = self.ap
        if action in ("engage", "disengage"):
            ch = b.get("channel")
            if ch not in ap.engaged:
                return {"ok": False, "why": "channel must be pitch, roll or yaw", "_status": 400}
            ap.engaged[ch] = action == "engage"
            self._event("autopilot: %s %sd" % (ch, action))
            return {"ok": True}
        if action in ("select", "deselect"):
            which = b.get("selector")
            if which not in ap.NAMES:
                return {"ok": False, "why": "selector must be manual, localizer, alt_hold, gs_auto or gs_man", "_status": 400}
            why = ap.request(which, action == "select")
            self._event(why or "%s %sed" % (ap.NAMES[which], action))
            return {"ok": not why, "why": why} if why else {"ok": True}
        if action == "disconnect":
            for ch in ap.engaged:
                ap.engaged[ch] = False
            self._event("autopilot: every channel disengaged")
            return {"ok": True}
        if action == "go_around":
            if not (ap.engaged["pitch"] and ap.engaged["roll"]):
                why = "go-around refused: the pitch and roll channels must be engaged"
                self._event(why)
                return {"ok": False, "why": why}
            ap.go_around = True
            ap.sel = {k: k == "manual" for k in ap.sel}
            self._event("go-around")
            return {"ok": True}
        return {"ok": False, "why": "action must be engage, disengage, select, deselect, go_around or disconnect", "_status": 400}

    def _freeze(self, b):
        if not isinstance(b.get("frozen"), bool):
            return {"ok": False, "why": "frozen must be true or false", "_status": 400}
        self.frozen = b["frozen"]
        self._event("instructor: " + ("frozen" if self.frozen else "resumed"))
        return {"ok": True}

    def _reset(self, b):
        self.reset_to(0.0)
        self._event("instructor: reset")
        return {"ok": True}

    def _reposition(self, b):
        for p in POINTS:
            if p["name"] == b.get("point"):
                self.reset_to(p["t"])
                self._event("instructor: reposition to " + p["name"])
                return {"ok": True}
        return {"ok": False, "why": "unknown point %r (GET /api/reposition lists them)" % (b.get("point"),), "_status": 400}

    def _environment(self, b):
        known = {"wind_from_deg", "wind_speed_kt", "turbulence", "isa_deviation_degC"}
        if set(b) - known:
            return {"ok": False, "why": "unknown key: " + ", ".join(sorted(set(b) - known)), "_status": 400}
        try:
            new = {}
            for key, lo, hi in (("wind_from_deg", 0, 360), ("wind_speed_kt", 0, 100), ("isa_deviation_degC", -50, 50)):
                if key in b:
                    new[key] = self._number(b, key, lo, hi)
            if "turbulence" in b:
                if b["turbulence"] not in TURBULENCE:
                    raise ValueError("turbulence must be off, light, moderate or severe")
                new["turbulence"] = b["turbulence"]
        except ValueError as e:
            return {"ok": False, "why": str(e), "_status": 400}
        self.env.update(new)
        self._event("instructor: environment " + ", ".join("%s %s" % kv for kv in sorted(new.items())))
        return {"ok": True}

    def _fail_engine(self, b):
        e = b.get("engine")
        if isinstance(e, bool) or not isinstance(e, int):
            return {"ok": False, "why": "'engine' is 1 .. 4", "_status": 400}
        if e not in (1, 2, 3, 4):
            return {"ok": False, "why": "engines are 1 (left outboard) .. 4 (right outboard)"}
        if self.failed[e - 1]:
            return {"ok": False, "why": "engine %d has already failed" % e}
        self.failed[e - 1] = True
        self._event("engine %d failed" % e)
        return {"ok": True}


def fixed_state(which):
    """The fixed state (1) or its null variant (2), independent of the shared sim."""
    sim = MockSim(1.0)
    sim._advance_to(FIXED_T)
    return sim.state(0.0, fixed=which)


def fixed_prelude(which, seconds):
    """The states leading to the fixed one, a second apart (for the map's trail and ground speed)."""
    sim = MockSim(1.0)
    out = []
    for k in range(int(seconds), 0, -1):
        sim._advance_to(max(0.0, FIXED_T - k))
        out.append(sim.state(0.0, fixed=which))
    return out


# HTTP -------------------------------------------------------------------------------------
CONTENT_TYPES = {".html": "text/html; charset=utf-8", ".js": "text/javascript; charset=utf-8",
                 ".css": "text/css; charset=utf-8", ".png": "image/png"}


def make_handler(sim, stop, args):
    class Handler(BaseHTTPRequestHandler):
        protocol_version = "HTTP/1.1"
        server_version = "b720-panel-mock"

        def log_message(self, fmt, *a):
            if args.verbose:
                sys.stderr.write("mock: " + fmt % a + "\n")

        def _send(self, code, body, ctype="application/json"):
            data = body if isinstance(body, bytes) else json.dumps(body).encode()
            self.send_response(code)
            self.send_header("Content-Type", ctype)
            self.send_header("Content-Length", str(len(data)))
            self.send_header("Cache-Control", "no-store")
            self.end_headers()
            self.wfile.write(data)

        def do_GET(self):
            u = urlsplit(self.path)
            q = parse_qs(u.query)
            fixed = int(q.get("fixed", ["0"])[0] or 0)
            if u.path in ("/", "/index.html", "/panel.js", "/panel.css"):
                name = "index.html" if u.path == "/" else u.path[1:]
                try:
                    with open(os.path.join(args.panel_dir, name), "rb") as f:
                        data = f.read()
                except OSError:
                    return self._send(404, {"ok": False, "why": "no " + name})
                return self._send(200, data, CONTENT_TYPES[os.path.splitext(name)[1]])
            if u.path == "/api/limits":
                return self._send(200, LIMITS)
            if u.path == "/api/reposition":
                return self._send(200, {"points": [{"name": p["name"], "description": p["description"]} for p in POINTS]})
            if u.path == "/mock/state":
                if fixed:
                    return self._send(200, fixed_state(fixed))
                with sim.lock:
                    sim.tick()
                    return self._send(200, sim.state(time.monotonic() - sim.wall0))
            if u.path == "/mock/posts":
                with sim.lock:
                    return self._send(200, list(sim.posts))
            if u.path == "/events":
                return self._events(fixed, q)
            return self._send(404, {"ok": False, "why": "no such path: " + u.path})

        def _events(self, fixed, q):
            self.send_response(200)
            self.send_header("Content-Type", "text/event-stream")
            self.send_header("Cache-Control", "no-store")
            self.send_header("Connection", "close")
            self.end_headers()
            self.close_connection = True
            if "t0" in q:
                with sim.lock:
                    sim.reset_to(max(0.0, min(T_TOUCH_END, float(q["t0"][0]))))
            fixed_json = json.dumps(fixed_state(fixed), separators=(",", ":")) if fixed else None
            if fixed and "prelude" in q:
                for st in fixed_prelude(fixed, min(240.0, float(q["prelude"][0]))):
                    self.wfile.write(("event: state\ndata: %s\n\n" % json.dumps(st, separators=(",", ":"))).encode())
            count = int(q["count"][0]) if "count" in q else None
            period = 1.0 / args.rate
            nxt = time.monotonic()
            sent_frozen_at, last_idle = None, 0.0
            try:
                self.wfile.write(b"retry: 200\n\n" if count else b"retry: 1000\n\n")
                while not stop.is_set() and (count is None or count > 0):
                    if count is not None:
                        count -= 1
                    if fixed_json is not None:
                        payload = fixed_json
                    else:
                        with sim.lock:
                            sim.tick()
                            frozen_at = sim.t if sim.frozen else None
                            payload = json.dumps(sim.state(time.monotonic() - sim.wall0), separators=(",", ":"))
                        if frozen_at is not None and frozen_at == sent_frozen_at:
                            # the binary publishes nothing while frozen: a comment keeps the stream open
                            if time.monotonic() - last_idle >= 1.0:
                                self.wfile.write(b": idle\n\n")
                                self.wfile.flush()
                                last_idle = time.monotonic()
                            nxt += period
                            stop.wait(max(0.0, nxt - time.monotonic()))
                            continue
                        sent_frozen_at = frozen_at
                    self.wfile.write(("event: state\ndata: %s\n\n" % payload).encode())
                    self.wfile.flush()
                    nxt += period
                    stop.wait(max(0.0, nxt - time.monotonic()))
            except (BrokenPipeError, ConnectionResetError, OSError):
                pass

        def do_POST(self):
            u = urlsplit(self.path)
            n = int(self.headers.get("Content-Length") or 0)
            if n > 65536:
                return self._send(413, {"ok": False, "why": "body too large"})
            raw = self.rfile.read(n)
            try:
                body = json.loads(raw or b"{}")
            except ValueError:
                body = None
            with sim.lock:
                sim.tick()
                status, reply = (400, {"ok": False, "why": "the body is not JSON"}) if body is None else sim.command(u.path, body)
                if reply is None:
                    return self._send(404, {"ok": False, "why": "no such path: " + u.path})
                sim.posts.append({"path": u.path, "body": body, "reply": reply, "status": status,
                                  "wall_s": round(time.monotonic() - sim.wall0, 4)})
            sys.stderr.write("mock: POST %s %s -> %d %s\n" % (u.path, json.dumps(body), status, json.dumps(reply)))
            self._send(status, reply)

    return Handler


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--port", type=int, default=8720, help="TCP port on 127.0.0.1 (0: any free port; default 8720)")
    p.add_argument("--seconds", type=float, default=60.0, help="stop after this many seconds of wall time (default 60)")
    p.add_argument("--time-scale", type=float, default=5.0, help="simulation seconds per wall second (default 5)")
    p.add_argument("--rate", type=float, default=30.0, help="state messages per second (default 30)")
    p.add_argument("--panel-dir", default=PANEL_DIR, help="folder of index.html, panel.js, panel.css")
    p.add_argument("--verbose", action="store_true", help="log every request to stderr")
    args = p.parse_args(argv)
    if not 0 < args.seconds <= 86400 or not 0 < args.time_scale <= 100 or not 1 <= args.rate <= 200:
        p.error("--seconds in (0, 86400], --time-scale in (0, 100], --rate in [1, 200]")
    sim = MockSim(args.time_scale)
    stop = threading.Event()
    server = ThreadingHTTPServer(("127.0.0.1", args.port), make_handler(sim, stop, args))
    server.daemon_threads = True
    print("listening on http://127.0.0.1:%d/" % server.server_address[1], flush=True)
    t = threading.Thread(target=server.serve_forever, kwargs={"poll_interval": 0.1}, daemon=True)
    t.start()
    try:
        stop.wait(args.seconds)
    except KeyboardInterrupt:
        pass
    stop.set()
    server.shutdown()
    server.server_close()
    return 0


if __name__ == "__main__":
    sys.exit(main())
