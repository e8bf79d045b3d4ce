"""One run of tools/plot_run.py: its columns, its summary and what the panels derive from them
(runway, ground speed and track, wind in runway axes, touchdown and its criteria)."""
import math
from pathlib import Path

import plot_common
from plot_common import finite

FT_PER_NMI = 6076.12
FPS_PER_KT = 1852.0 / 3600.0 / 0.3048

# A scenario's default runway (environment.runway: tables/common/scenario_limits.yaml) and the
# touchdown box of issue 11 (tables/ground/landing.yaml), used when a summary does not carry
# "runway" or "touchdown.criteria".
_LENGTH_FT, _WIDTH_FT = plot_common.default_runway_ft()
DEFAULT_RUNWAY = {"threshold_north_ft": 0.0, "threshold_east_ft": 0.0, "heading_deg": 0.0,
                  "length_ft": _LENGTH_FT, "width_ft": _WIDTH_FT, "elevation_ft": 0.0}
DEFAULT_BOX_FT = plot_common.default_touchdown_box_ft()   # along min, max; lateral min, max


def wrap180(a):
    return (a + 180.0) % 360.0 - 180.0


class Run:
    """One run: its columns, its summary and what the panels derive from them."""

    def __init__(self, csv_path, cols, summary, np):
        self.path = Path(csv_path)
        self.c = cols
        self.s = summary or {}
        self.t = cols["t_s"]
        self.runway = self._runway(np)
        self._kinematics(np)
        self._wind(np)
        self._touchdown(np)
        self.criteria = self._criteria()

    def _runway(self, np):
        rw = dict(DEFAULT_RUNWAY)
        given = self.s.get("runway") if isinstance(self.s.get("runway"), dict) else {}
        for k in rw:
            if finite(given.get(k)):
                rw[k] = float(given[k])
        if not finite(given.get("heading_deg")):
            # The CSV's runway axes fix the heading: the track's angle in north/east less its angle
            # in along/cross, between the two rows farthest apart.
            c = self.c
            dn, de = c["north_ft"][-1] - c["north_ft"][0], c["east_ft"][-1] - c["east_ft"][0]
            da, dc = c["along_runway_ft"][-1] - c["along_runway_ft"][0], c["cross_runway_ft"][-1] - c["cross_runway_ft"][0]
            if math.hypot(dn, de) > 100.0 and all(map(math.isfinite, (dn, de, da, dc))):
                rw["heading_deg"] = wrap180(math.degrees(math.atan2(de, dn) - math.atan2(dc, da))) % 360.0
        return rw

    def _kinematics(self, np):
        c, t = self.c, self.t
        with np.errstate(all="ignore"):
            if len(t) > 1:
                vn, ve = np.gradient(c["north_ft"], t), np.gradient(c["east_ft"], t)
            else:
                vn = ve = np.full_like(t, math.nan)
            self.gs_kt = np.hypot(vn, ve) / FPS_PER_KT
            track = np.degrees(np.arctan2(ve, vn))
            track[~(self.gs_kt > 1.0)] = math.nan      # no track when (nearly) at rest
        if "ground_speed_kt" in c and np.isfinite(c["ground_speed_kt"]).any():
            self.gs_kt = c["ground_speed_kt"]
        if "track_deg" in c and np.isfinite(c["track_deg"]).any():
            track = c["track_deg"]
        self.track_deg = track
        if "crab_deg" in c and np.isfinite(c["crab_deg"]).any():
            self.crab_deg = c["crab_deg"]
        else:
            self.crab_deg = wrap180(c["psi_deg"] - track)
        h = self.runway["heading_deg"]
        self.psi_rel_deg = wrap180(c["psi_deg"] - h)
        self.track_rel_deg = wrap180(track - h)
        self.sink_fps = -c["h_dot_fps"]
        self.tas_kt = (c["V_aero_fps"] if "V_aero_fps" in c else c["V_fps"]) / FPS_PER_KT

    def _wind(self, np):
        """Wind at the aircraft in runway axes [kt]: mean, and mean plus turbulence and gusts."""
        c = self.c
        zero = np.zeros_like(self.t)
        u, v, w = ((np.nan_to_num(c.get(f"turb_{a}_fps", zero)) + np.nan_to_num(c.get(f"gust_{a}_fps", zero)))
                   for a in "uvw")
        ph, th, ps = (np.radians(c[k]) for k in ("phi_deg", "theta_deg", "psi_deg"))
        sf, cf, st, ct, sp, cp = np.sin(ph), np.cos(ph), np.sin(th), np.cos(th), np.sin(ps), np.cos(ps)
        # ned_R_b, 3-2-1 Euler angles: the body-axis turbulence as air velocity over the ground.
        tn = ct * cp * u + (sf * st * cp - cf * sp) * v + (cf * st * cp + sf * sp) * w
        te = ct * sp * u + (sf * st * sp + cf * cp) * v + (cf * st * sp - sf * cp) * w
        td = -st * u + sf * ct * v + cf * ct * w
        h = math.radians(self.runway["heading_deg"])
        ch, sh = math.cos(h), math.sin(h)

        def components(n, e, d):
            # headwind: air against the landing direction; crosswind: + blowing left to right
            # (a wind from the left); vertical: + up.
            return (-(n * ch + e * sh) / FPS_PER_KT, (-n * sh + e * ch) / FPS_PER_KT, -d / FPS_PER_KT)

        wn, we, wd = c["wind_north_fps"], c["wind_east_fps"], c["wind_down_fps"]
        self.head_kt, self.cross_kt, self.up_kt = components(wn, we, wd)
        self.head_tot_kt, self.cross_tot_kt, self.up_tot_kt = components(wn + tn, we + te, wd + td)
        self.has_turbulence = bool(np.any(np.abs(np.stack([u, v, w])) > 1e-9))
        self.wind_speed_kt = np.hypot(wn, we) / FPS_PER_KT
        self.wind_from_deg = np.degrees(np.arctan2(-we, -wn)) % 360.0

    def _touchdown(self, np):
        """t, along, cross of the touchdown, its row, and where it came from."""
        c, t = self.c, self.t
        td = self.s.get("touchdown")
        self.td_summary = td if isinstance(td, dict) else None
        if self.td_summary and finite(td.get("t_s")):
            self.td_t = float(td["t_s"])
            self.td_i = int(min(np.searchsorted(t, self.td_t), len(t) - 1))
            x, y = td.get("distance_past_threshold_ft"), td.get("lateral_offset_ft")
            self.td_x = float(x) if finite(x) else float(np.interp(self.td_t, t, c["along_runway_ft"]))
            self.td_y = float(y) if finite(y) else float(np.interp(self.td_t, t, c["cross_runway_ft"]))
            self.td_kind = "summary"
            return
        wow = c["weight_on_wheels"] > 0.5
        rise = np.flatnonzero(wow[1:] & ~wow[:-1]) + 1
        if self.s and "touchdown" in self.s and td is None:
            rise = rise[:0]                       # the summary says there was none
        if len(rise):
            i, self.td_kind = int(rise[0]), "weight on wheels"
        else:
            i, self.td_kind = len(t) - 1, "end of run"
        self.td_i, self.td_t = i, float(t[i])
        self.td_x, self.td_y = float(c["along_runway_ft"][i]), float(c["cross_runway_ft"][i])

    def _criteria(self):
        td = self.td_summary or {}
        crit = td.get("criteria")
        return {k: v for k, v in crit.items() if isinstance(v, dict)} if isinstance(crit, dict) else {}

    @property
    def touched_down(self):
        return self.td_kind != "end of run"

    def box(self):
        """The touchdown box (along min, max; lateral min, max) from the criteria, else the default."""
        a0, a1, l0, l1 = DEFAULT_BOX_FT
        d = self.criteria.get("distance_past_threshold_ft", {})
        lat = self.criteria.get("lateral_offset_ft", {})
        a0 = float(d["min"]) if finite(d.get("min")) else a0
        a1 = float(d["max"]) if finite(d.get("max")) else a1
        if finite(lat.get("max")) and not finite(lat.get("min")):
            l0, l1 = -abs(float(lat["max"])), abs(float(lat["max"]))   # a limit on |lateral|
        else:
            l0 = float(lat["min"]) if finite(lat.get("min")) else l0
            l1 = float(lat["max"]) if finite(lat.get("max")) else l1
        return a0, a1, l0, l1

    def touchdown_value(self, key):
        """A touchdown figure: the summary's (signed), else its criterion's, else the CSV's row."""
        if not self.touched_down:
            return None
        v = (self.td_summary or {}).get(key)
        if finite(v):
            return float(v)
        v = self.criteria.get(key, {}).get("value")
        if finite(v):
            return float(v)
        i = self.td_i
        row = {"distance_past_threshold_ft": self.td_x, "lateral_offset_ft": self.td_y,
               "sink_rate_fps": self.sink_fps[i], "pitch_deg": self.c["theta_deg"][i],
               "bank_deg": self.c["phi_deg"][i], "crab_deg": self.crab_deg[i], "airspeed_kt": self.tas_kt[i],
               "ve_kt": self.c["ve_kt"][i]}
        v = row.get(key)
        return float(v) if v is not None and math.isfinite(v) else None

    def scenario(self):
        s = self.s.get("scenario")
        return s if isinstance(s, str) and s else None

    def outcome(self):
        o = self.s.get("outcome")
        if isinstance(o, str) and o:
            return o
        st, msg = self.s.get("status"), self.s.get("message")
        if isinstance(st, str) and st:
            return f"status {st}" + (f" ({msg})" if isinstance(msg, str) and msg and msg != st else "")
        return None

    def conditions(self):
        cond = self.s.get("conditions")
        if isinstance(cond, str) and cond:
            return cond
        # Not in the summary: what the CSV says, marked as such.
        i, c, parts = self.td_i, self.c, []
        if math.isfinite(self.wind_speed_kt[i]) and self.wind_speed_kt[i] < 0.5:
            parts.append(f"calm at {'touchdown' if self.touched_down else 'the end'}")
        elif math.isfinite(self.wind_speed_kt[i]):
            parts.append(f"wind {self.wind_from_deg[i]:03.0f}/{self.wind_speed_kt[i]:.0f} kt at "
                         f"{'touchdown' if self.touched_down else 'the end'}")
        if "weight_lbf" in c and math.isfinite(c["weight_lbf"][0]):
            parts.append(f"{c['weight_lbf'][0]:.0f} lbf")
        if "cg_mac" in c and math.isfinite(c["cg_mac"][0]):
            parts.append(f"cg {c['cg_mac'][0]:.2f} MAC")
        return "; ".join(parts) + " (from the CSV)" if parts else ""

    def first_time(self, mask, np):
        idx = np.flatnonzero(mask)
        return float(self.t[idx[0]]) if len(idx) else None

