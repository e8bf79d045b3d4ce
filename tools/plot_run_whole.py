"""The whole-run panels of tools/plot_run.py (x: time): autopilot modes, speed, thrust, pitch and
lateral surfaces, flaps, speed brakes and gear."""
from plot_common import finish
from plot_run_legend import quantity_legend

PITCH_MODES = ["attitude", "alt hold", "GS track", "flare", "go-around"]   # ap_pitch_mode 0..4
ROLL_MODES = ["attitude", "heading", "LOC armed", "LOC track"]             # ap_roll_mode 0..3
ROLL_MODE_BASE = len(PITCH_MODES) + 1   # roll modes drawn above the pitch modes in one panel

STYLES = ["-", "--", ":", "-."]


def draw_whole_run(full, runs, np):
    """Draws into the six axes `full`; sets each run's thrust_split (engines differ)."""
    f_modes, f_speed, f_thrust, f_pitch, f_lat, f_conf = full
    f_gear = f_conf.twinx()   # the gear on its own scale: 50 would sit on flaps 50
    for k, r in enumerate(runs):
        off = 0.12 * k / max(1, len(runs) - 1) if len(runs) > 1 else 0.0
        f_modes.step(r.t, r.c["ap_pitch_mode"] + off, where="post", color=r.colour, lw=1.3 * r.widen)
        f_modes.step(r.t, r.c["ap_roll_mode"] + ROLL_MODE_BASE + off, where="post", color=r.colour, lw=1.3 * r.widen)
        f_speed.plot(r.t, r.c["ve_kt"], color=r.colour, lw=1.3 * r.widen)
        f_speed.plot(r.t, r.c["pilot_speed_cmd_kt"], color=r.colour, lw=1.0 * r.widen, ls="--")
        thrusts = [r.c[f"thrust{e}_lbf"] for e in range(1, 5)]
        r.thrust_split = any(not np.allclose(th, thrusts[0], equal_nan=True) for th in thrusts[1:])
        for e, th in enumerate(thrusts if r.thrust_split else thrusts[:1]):
            f_thrust.plot(r.t, th / 1000.0, color=r.colour, lw=1.2 * r.widen, ls=STYLES[e])
        for e in range(1, 5):
            col = r.c.get(f"engine{e}_failed")
            t_f = r.first_time(col > 0.5, np) if col is not None else None
            if t_f is not None:
                f_thrust.axvline(t_f, color=r.colour, lw=0.8 * r.widen, ls=":")
                f_thrust.annotate(f"engine {e} fails", (t_f, 1.0), xycoords=("data", "axes fraction"),
                                  xytext=(3, -12), textcoords="offset points", fontsize=7, color=r.colour)
        f_pitch.plot(r.t, r.c["elevator_deg"], color=r.colour, lw=1.2 * r.widen, ls="-")
        f_pitch.plot(r.t, r.c["stabilizer_deg"], color=r.colour, lw=1.2 * r.widen, ls="--")
        f_lat.plot(r.t, r.c["aileron_deg"], color=r.colour, lw=1.2 * r.widen, ls="-")
        f_lat.plot(r.t, r.c["rudder_deg"], color=r.colour, lw=1.2 * r.widen, ls="--")
        f_lat.plot(r.t, r.c["spoiler_deg"], color=r.colour, lw=1.0 * r.widen, ls=":")
        f_conf.plot(r.t, r.c["flap_deg"], color=r.colour, lw=1.3 * r.widen, ls="-")
        f_conf.plot(r.t, r.c["airbrake_deg"], color=r.colour, lw=1.2 * r.widen, ls="--")
        f_gear.plot(r.t, r.c["gear"], color=r.colour, lw=1.0 * r.widen, ls=":")
    ticks = list(range(len(PITCH_MODES))) + [ROLL_MODE_BASE + k for k in range(len(ROLL_MODES))]
    f_modes.set_yticks(ticks)
    f_modes.set_yticklabels([f"pitch: {m}" for m in PITCH_MODES] + [f"roll: {m}" for m in ROLL_MODES], fontsize=8)
    f_modes.set_ylim(-0.5, ROLL_MODE_BASE + len(ROLL_MODES) - 0.5)
    f_modes.axhline(len(PITCH_MODES), color="k", lw=0.6)
    finish(f_modes, "Autopilot modes", "t [s]")
    quantity_legend(f_speed, [("equivalent airspeed", "-", 1.3), ("scenario pilot's speed target", "--", 1.0)])
    finish(f_speed, "Speed (throttles: scenario pilot)", "t [s]", "kt")
    if any(r.thrust_split for r in runs):
        quantity_legend(f_thrust, [(f"engine {e}", STYLES[e - 1], 1.2) for e in range(1, 5)], ncol=2)
        finish(f_thrust, "Thrust per engine", "t [s]", "1000 lbf")
    else:
        finish(f_thrust, "Thrust per engine (all four alike)", "t [s]", "1000 lbf")
    quantity_legend(f_pitch, [("elevator", "-", 1.2), ("stabilizer", "--", 1.2)])
    finish(f_pitch, "Pitch surfaces", "t [s]", "deg")
    quantity_legend(f_lat, [("aileron", "-", 1.2), ("rudder", "--", 1.2), ("spoilers, + right wing up", ":", 1.0)])
    finish(f_lat, "Lateral-directional surfaces", "t [s]", "deg")
    quantity_legend(f_conf, [("flaps [deg]", "-", 1.3), ("speed brakes [deg]", "--", 1.2), ("gear (right axis)", ":", 1.0)])
    finish(f_conf, "Configuration", "t [s]", "deg")
    f_gear.set_ylim(-0.05, 1.6)
    f_gear.set_yticks([0.0, 1.0])
    f_gear.set_yticklabels(["up", "down"], fontsize=8)
    f_gear.set_ylabel("gear", fontsize=9)
