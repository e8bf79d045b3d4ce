"""Second half of the one-time authoring aid: aircraft, atmosphere, envelope, controls,
hinge moments, engine and autopilot files. Same rules as initial_transcription.py."""
import os

from initial_transcription import est, err, grid, r6, rep, src
from yamlfmt import write_file


def lk(eid, doc, source, unit, num, den, stated, erratum=None, basis=None):
    kw = dict(unit=unit, numerator=num, denominator=den, stated=stated)
    if basis:
        kw = dict(basis=basis, **kw)
    if erratum:
        return err(eid, "linkage", doc, source, erratum, **kw)
    return rep(eid, "linkage", doc, source, **kw)


def aircraft(out):
    e = [
        rep("gross_weight", "constant", "Gross weight (constant through a run).", src(table=1), value="185000.0", unit="lbf"),
        rep("mass", "constant", "Aircraft mass m.", src(table=1), basis="185,000 lb / 32.17 ft/s^2 = 5751 slug.", value="5751.0", unit="slug"),
        err("cg_position", "constant", "Centre-of-gravity position as a fraction of the mean aerodynamic chord (0.25 is the quarter chord, where the data are referred: a = 0).", src(table=1),
            dict(readings=["Table 1: .25 % MAC", "25 % MAC (fraction .25)"], chosen="fraction .25 of MAC",
                 why="The pitching-moment data are referred to .25 MAC and the cg-shift terms use a = distance from .25 MAC to cg; .25 percent would put the cg 0.05 ft from the leading edge of the MAC, far outside any loading. The percent sign is a unit slip."),
            value=0.25, unit="1"),
        est("ixx", "constant", "Roll moment of inertia I_x, body axes.", src(table=1, text="Data not available"),
            basis="DC-8 (Teper 1969: W 190,000 lb, b 142.3 ft, Ixx 3.09e6) radius of gyration kx/b = .1607 rescaled to the 720B's mass and span: Ix = m (.1607 b)^2.",
            reference="public-facts.md section 2 (DERIVED, DC-8 row preferred)", value=2.54e6, unit="slugft2"),
        est("iyy", "constant", "Pitch moment of inertia I_y, body axes.", src(table=1, text="Data not available"),
            basis="DC-8 ky/b = .1568 rescaled: Iy = m (.1568 b)^2. Span scaling may understate pitch inertia (the 720B is 136 ft long); the FlightGear 707-320 (2.89e6 for a longer, heavier airplane) brackets it.",
            reference="public-facts.md section 2 (DERIVED)", value=2.42e6, unit="slugft2"),
        est("izz", "constant", "Yaw moment of inertia I_z, body axes.", src(table=1, text="Data not available"),
            basis="DC-8 kz/b = .2160 rescaled: Iz = m (.2160 b)^2.", reference="public-facts.md section 2 (DERIVED)", value=4.59e6, unit="slugft2"),
        est("ixz", "constant", "Product of inertia I_xz, body axes.", src(table=1, text="Data not available"),
            basis="DC-8 ratio Ixz/Ix = .009 applied to Ix 2.54e6 (axis system of Teper's value not confirmed as body axes).", reference="public-facts.md sections 1a, 2", value=2.3e4, unit="slugft2"),
        rep("wing_area", "constant", "Wing reference area S.", src(table=2), value="2433.0", unit="ft2"),
        rep("wing_span", "constant", "Wing span b.", src(table=2), value="130.83", unit="ft"),
        rep("mean_chord", "constant", "Wing mean aerodynamic chord c.", src(table=2), value="20.16", unit="ft"),
        rep("elevator_area", "constant", "Elevator area S_e (both sides).", src(table=2), value="118.0", unit="ft2"),
        rep("elevator_chord", "constant", "Elevator chord c_e.", src(table=2), value="2.72", unit="ft"),
        rep("rudder_area", "constant", "Rudder area S_r.", src(table=2), value="102.0", unit="ft2"),
        est("rudder_chord", "constant", "Rudder chord c_r.", src(table=2, text="Data not available"),
            basis="Rudder area 102 ft^2 over a rudder span of about 22 ft (720B fin about 27 ft tall above the fuselage) gives 4.6 ft.", reference="report Table 2 (area); public-facts.md section 0", value=4.6, unit="ft"),
        rep("aileron_area_outboard", "constant", "Outboard aileron area, one side (Table 2: 2 x 19.4).", src(table=2), value="19.4", unit="ft2"),
        rep("aileron_area_inboard", "constant", "Inboard aileron area, one side (Table 2: 2 x 39.8).", src(table=2), value="39.8", unit="ft2"),
        rep("aileron_chord_outboard", "constant", "Outboard aileron chord.", src(table=2), value="2.09", unit="ft"),
        rep("aileron_chord_inboard", "constant", "Inboard aileron chord.", src(table=2), value="2.9", unit="ft"),
        est("elevator_inertia", "constant", "Elevator moment of inertia about its hinge, I_e (both sides).", src(table=2, text="Data not available"),
            basis="Mass about 2 lb/ft^2 x 118 ft^2 = 7.3 slug, mass-balanced so the radius of gyration about the hinge is about c_e/2.6: I = 7.3 (2.72/2.6)^2 x 1.1 = 8.8, rounded to 8. With the estimated hinge derivatives this gives a surface mode near 20-30 rad/s, well below the 100 Hz integration limit.",
            reference="report Table 2 (area, chord); generic light-alloy control-surface weights", value=8.0, unit="slugft2"),
        est("rudder_inertia", "constant", "Rudder moment of inertia about its hinge, I_r.", src(table=2, text="Data not available"),
            basis="Mass 2 lb/ft^2 x 102 ft^2 = 6.3 slug, radius of gyration about c_r/2.3 = 2.0 ft: 25 slug ft^2.", reference="report Table 2; rudder_chord estimate", value=25.0, unit="slugft2"),
        est("aileron_inertia", "constant", "Inboard aileron moment of inertia about its hinge, I_a (one side).", src(table=2, text="Data not available"),
            basis="Mass 2 lb/ft^2 x 39.8 ft^2 = 2.5 slug, mass-balanced radius of gyration about c_a/2.5 = 1.16 ft: 3.4, rounded to 3.5.", reference="report Table 2", value=3.5, unit="slugft2"),
        rep("thrust_line_below_cg", "constant", "Mean distance of the engine thrust axis below the cg, l_E (already inside dC_mT: do not apply twice).", src(table=2), value="2.28", unit="ft"),
        rep("thrust_incidence", "constant", "Incidence of the engine thrust axis to the fuselage reference line, i_pr.", src(table=2), value="0.0", unit="deg"),
        rep("gravity", "constant", "Acceleration of gravity as the report uses it.", src(section="LIST OF ABBREVIATIONS AND SYMBOLS", text="g Acceleration of gravity (32.2)"), value="32.2", unit="fps2"),
        rep("radian", "constant", "One radian in degrees as the report's formulas write it (57.3); the runtime uses the exact value.", src(section="ACCELERATION EQUATIONS", text="/57.3"), value="57.3", unit="deg/rad"),
        rep("qbar_from_ve_divisor", "constant", "Dynamic pressure from equivalent airspeed: q = Ve^2 / 295 psf with Ve in knots.", src(section="LONGITUDINAL CONTROL SYSTEM", text="q = Ve^2/295 (PSF)"), value="295.0", unit="1"),
        est("accelerometer_station", "constant", "Distance of the normal accelerometer ahead of the cg, x_accel.", src(section="ACCELERATION EQUATIONS", text="x_accel distance from center of gravity to accelerometer station"),
            basis="Not given. 0 places the accelerometer at the cg, so a_n is the cg normal acceleration until the real station is known.", reference="report notation list", value=0.0, unit="ft"),
        est("main_gear_below_cg", "constant", "Height of the main-gear contact point below the cg (body z), for touchdown detection.", src(figure=5),
            basis="720B on its gear: cg about 12 ft above the ground line with the wing 12 ft up (ground_effect.yaml) and the cg near the wing plane; the main gear contact point therefore 12 ft below the cg along body z at zero pitch.",
            reference="report Figure 5 caption (three-view lost); 707 family layout", value=12.0, unit="ft"),
        est("main_gear_aft_of_cg", "constant", "Distance of the main-gear contact point aft of the cg (body x), for touchdown detection with the nose up.", src(figure=5),
            basis="Main gear of 707-family airplanes sits about 15 percent MAC aft of the quarter chord: 0.15 x 20.16 = 3 ft.", reference="707 family layout", value=3.0, unit="ft"),
    ]
    write_file(os.path.join(out, "aircraft/aircraft.yaml"), "aircraft",
               "Mass, inertia and geometry (report Tables 1 and 2). Table 3 lists the initial conditions a run must give: landing gear position, flap position, speed-brake position, altitude, velocity, p, q, r, alpha, beta, phi, theta, psi, thrust and mass; the scenario schema takes exactly these.", e)


def atmosphere(out):
    e = [
        rep("sea_level_temperature", "constant", "US 1976 sea-level temperature T0.", src(section="GENERAL DISCUSSION", text="available from any standard atmospheric table such as that given in Reference 6"),
            basis="288.15 K x 1.8.", value=518.67, unit="degR"),
        rep("sea_level_pressure", "constant", "US 1976 sea-level pressure p0.", src(section="GENERAL DISCUSSION", text="standard atmospheric table (Reference 6)"), basis="101,325 Pa / 47.88026.", value=2116.217, unit="psf"),
        rep("sea_level_density", "constant", "US 1976 sea-level density rho0 (for equivalent airspeed).", src(section="GENERAL DISCUSSION", text="v_e = sqrt(rho / rho_h=0) v"), basis="public-facts.md section 6 table.", value=0.002376891, unit="slugpft3"),
        rep("lapse_rate", "constant", "Tropospheric temperature lapse rate (6.5 K per geopotential km).", src(section="GENERAL DISCUSSION", text="standard atmospheric table (Reference 6)"), basis="6.5 K/km x 1.8 x 0.3048 / 1000 = 0.0035662 degR/ft.", value=0.00356616, unit="degR/ft"),
        rep("gas_constant", "constant", "Specific gas constant of air R = R*/M0.", src(section="GENERAL DISCUSSION", text="standard atmospheric table (Reference 6)"), basis="8314.32/28.9644 = 287.053 J/(kg K) = 1716.56 ft^2/(s^2 degR).", value=1716.557, unit="ft2/(s2*degR)"),
        rep("standard_gravity", "constant", "Standard gravity g0 of the geopotential altitude definition.", src(section="GENERAL DISCUSSION", text="standard atmospheric table (Reference 6)"), basis="9.80665 m/s^2 / 0.3048.", value=32.17405, unit="fps2"),
        rep("heat_capacity_ratio", "constant", "Ratio of specific heats gamma.", src(section="GENERAL DISCUSSION", text="standard atmospheric table (Reference 6)"), value=1.4, unit="1"),
        rep("tropopause_altitude", "constant", "Geopotential altitude of the tropopause (11 km).", src(section="GENERAL DISCUSSION", text="standard atmospheric table (Reference 6)"), value=36089.24, unit="ft"),
        rep("tropopause_temperature", "constant", "Standard temperature from the tropopause to 65,617 ft (216.65 K).", src(section="GENERAL DISCUSSION", text="standard atmospheric table (Reference 6)"), value=389.97, unit="degR"),
        rep("tropopause_pressure", "constant", "Standard pressure at the tropopause (22,632.06 Pa).", src(section="GENERAL DISCUSSION", text="standard atmospheric table (Reference 6)"), value=472.6799, unit="psf"),
        rep("atmosphere_temperature", "formula", "Ambient temperature at geopotential altitude h with a temperature offset dT from standard.", src(section="GENERAL DISCUSSION", text="programmed as a function of altitude and temperature"),
            output=dict(name="temperature", unit="degR"), inputs=[dict(name="h", unit="ft", range=[-2000.0, 65617.0]), dict(name="delta_t", unit="degR", range=[-90.0, 90.0])],
            piecewise=dict(on="h", extrapolation="clamp", branches=[(-2000.0, 36089.24, "sea_level_temperature - lapse_rate * h + delta_t"), (36089.24, 65617.0, "tropopause_temperature + delta_t")])),
        rep("atmosphere_pressure", "formula", "Ambient pressure at geopotential altitude h (a temperature offset leaves pressure at a given pressure altitude unchanged).", src(section="GENERAL DISCUSSION", text="standard atmospheric table (Reference 6)"),
            output=dict(name="pressure", unit="psf"), inputs=[dict(name="h", unit="ft", range=[-2000.0, 65617.0])],
            piecewise=dict(on="h", extrapolation="clamp", branches=[(-2000.0, 36089.24, "sea_level_pressure * (1.0 - lapse_rate * h / sea_level_temperature) ** (standard_gravity / (gas_constant * lapse_rate))"),
                                                                (36089.24, 65617.0, "tropopause_pressure * exp(-standard_gravity * (h - tropopause_altitude) / (gas_constant * tropopause_temperature))")])),
        rep("atmosphere_density", "formula", "Air density rho = p / (R T), with the offset temperature.", src(section="GENERAL DISCUSSION", text="atmospheric density rho ... programmed as a function of altitude and temperature"),
            output=dict(name="density", unit="slugpft3"), inputs=[dict(name="h", unit="ft", range=[-2000.0, 65617.0]), dict(name="delta_t", unit="degR", range=[-90.0, 90.0])],
            piecewise=dict(on="h", extrapolation="clamp", branches=[(-2000.0, 36089.24, "sea_level_pressure * (1.0 - lapse_rate * h / sea_level_temperature) ** (standard_gravity / (gas_constant * lapse_rate)) / (gas_constant * (sea_level_temperature - lapse_rate * h + delta_t))"),
                                                                (36089.24, 65617.0, "tropopause_pressure * exp(-standard_gravity * (h - tropopause_altitude) / (gas_constant * tropopause_temperature)) / (gas_constant * (tropopause_temperature + delta_t))")])),
        rep("atmosphere_sound_speed", "formula", "Speed of sound sqrt(gamma R T), with the offset temperature.", src(section="GENERAL DISCUSSION", text="speed of sound a ... programmed as a function of altitude and temperature"),
            output=dict(name="sound_speed", unit="fps"), inputs=[dict(name="h", unit="ft", range=[-2000.0, 65617.0]), dict(name="delta_t", unit="degR", range=[-90.0, 90.0])],
            piecewise=dict(on="h", extrapolation="clamp", branches=[(-2000.0, 36089.24, "sqrt(heat_capacity_ratio * gas_constant * (sea_level_temperature - lapse_rate * h + delta_t))"),
                                                                (36089.24, 65617.0, "sqrt(heat_capacity_ratio * gas_constant * (tropopause_temperature + delta_t))")])),
    ]
    write_file(os.path.join(out, "atmosphere/atmosphere.yaml"), "atmosphere",
               "US Standard Atmosphere 1976 (NOAA-S/T 76-1562) in English units, troposphere and lower stratosphere to 65,617 ft geopotential, with a temperature offset. The report asks for 'any standard atmospheric table such as that given in Reference 6'; the defining constants are data here and the layer equations are formulas.", e)


def envelope(out):
    def rng(eid, doc, lo, hi, unit, letter, provenance="report", **kw):
        f = rep if provenance == "report" else (lambda *a, **k: est(*a, **k))
        return [f(eid + "_min", "constant", doc + " (lower limit).", src(section="DEFINITION OF FLIGHT REGIME", text=f"item {letter}"), value=lo, unit=unit, **kw),
                f(eid + "_max", "constant", doc + " (upper limit).", src(section="DEFINITION OF FLIGHT REGIME", text=f"item {letter}"), value=hi, unit=unit, **kw)]

    pm = dict(basis="The extracted text prints '+10' where the typescript had a plus-minus sign: the range is symmetric.")
    e = []
    e += rng("envelope_altitude", "Model validity: altitude", "0.0", "20000.0", "ft", "a")
    e += rng("envelope_mach", "Model validity: Mach number", ".1", ".4", "1", "b")
    e += rng("envelope_alpha", "Model validity: angle of attack", "0.0", "10.0", "deg", "d")
    e += rng("envelope_beta", "Model validity: sideslip", "-15.0", "15.0", "deg", "e", **pm)
    e += rng("envelope_aileron", "Model validity: aileron", "-10.0", "10.0", "deg", "f", **pm)
    e += rng("envelope_speed_brake", "Model validity: speed brakes (also used as spoilers, limited per Figure 3)", "0.0", "60.0", "deg", "g")
    e += rng("envelope_rudder", "Model validity: rudder", "-10.0", "10.0", "deg", "h", **pm)
    e += rng("envelope_elevator", "Model validity: elevator", "-10.0", "10.0", "deg", "i", **pm)
    e.append(err("envelope_stabilizer_min", "constant", "Model validity: stabilizer (lower limit, most nose-up trim).", src(section="DEFINITION OF FLIGHT REGIME", text="item j"),
                 dict(readings=["flight-regime list: -1.5 to -13 deg", "control-system text: -13 to +1.5 deg travel"], chosen="envelope -13 to -1.5 deg; travel -13 to +1.5 deg (controls/elevator.yaml)",
                      why="The two statements describe different things: the list gives the range the aerodynamic data cover, the control text the mechanical travel. Both are kept; the envelope monitor warns beyond -1.5 deg while the stabilizer may still travel to +1.5 deg."), value="-13.0", unit="deg"))
    e.append(rep("envelope_stabilizer_max", "constant", "Model validity: stabilizer (upper limit).", src(section="DEFINITION OF FLIGHT REGIME", text="item j"), value="-1.5", unit="deg"))
    e += rng("envelope_roll", "Model validity: roll angle", "-90.0", "90.0", "deg", "k", **pm)
    e += rng("envelope_pitch", "Model validity: pitch angle", "-10.0", "10.0", "deg", "l", **pm)
    e += rng("envelope_flap", "Configuration: trailing-edge flaps", "0.0", "50.0", "deg", "T.E. flaps")
    e.append(est("flap_rate", "constant", "Trailing-edge flap extension/retraction rate.", src(section="DEFINITION OF FLIGHT REGIME", text="Information on the rate of change from one configuration to another ... is currently not available"),
                 basis="707-family flaps take about 40 s from 0 to 50 deg: 1.25 deg/s.", reference="typical first-generation jet transport flap times", value=1.25, unit="deg/s"))
    e.append(est("gear_transit_time", "constant", "Landing-gear extension/retraction time (drag and moment increments ramp over it).", src(section="DEFINITION OF FLIGHT REGIME", text="rate of change ... not available"),
                 basis="About 10 s for a 707-family main gear cycle.", reference="typical first-generation jet transport", value=10.0, unit="s"))
    e.append(est("airbrake_rate", "constant", "Speed-brake (symmetric spoiler) deflection rate.", src(section="DEFINITION OF FLIGHT REGIME", text="rate of change ... not available"),
                 basis="Hydraulic spoiler actuators: full 60 deg in about 2 s.", reference="typical hydraulic spoiler actuator rates", value=30.0, unit="deg/s"))
    e.append(est("le_flap_transit_time", "constant", "Leading-edge flap extension/retraction time.", src(section="DEFINITION OF FLIGHT REGIME", text="L.E. flaps: retracted or fully extended"),
                 basis="Krueger flaps extend in a few seconds: 4 s.", reference="typical hydraulic Krueger flap", value=4.0, unit="s"))
    e.append(est("actuator_time_constant", "constant", "Time constant of the proportional band with which flaps, gear, airbrakes and stabilizer approach their commands (they move at their rate limits otherwise).", src(section="DEFINITION OF FLIGHT REGIME", text="rate of change ... not available"),
                 basis="0.1 s: short against every rate-limited transit, long against the 0.01 s step, so the actuator derivative stays continuous for RK4.", reference="numerical choice", value=0.1, unit="s"))
    write_file(os.path.join(out, "aircraft/envelope.yaml"), "envelope",
               "Flight regime and configuration limits (report DEFINITION OF FLIGHT REGIME items a-n): where the data are valid. Leaving them is reported, not prevented. Thrust limits are in engine.yaml; gross weight and cg are fixed at the initial condition.", e)


def controls(out):
    col = [-8.0, -1.0, 0.0, 1.0, 8.0]
    e = [
        lk("elev_quadrant_per_column_deg", "Elevator quadrant motion per column motion (angular).", src(table="16, 19"), "deg/deg", [15.47], [9.303], "1.66"),
        lk("elev_quadrant_per_column", "Elevator quadrant motion per inch of column.", src(table="16, 19"), "deg/in", ["elev_quadrant_per_column_deg", 57.3], [34.5], "2.76"),
        err("elev_tab_per_quadrant", "linkage", "Commanded tab motion per quadrant motion.", src(table="16, 19"),
            dict(readings=["Table 16: 7.2 (6.72)(3.0)(2.0) / [7.2 (3.29)(3.10)(1.88)]", "Table 19: 7.2 (6.72)(3.0)(2.0) / [7.2 (3.29)(3.16)(1.88)]"], chosen="Table 19: 3.16",
                 why="With 3.16 the factors give 2.063, matching the stated 2.06 in both tables; with 3.10 they give 2.103."),
            unit="deg/deg", numerator=[7.2, 6.72, 3.0, 2.0], denominator=[7.2, 3.29, 3.16, 1.88], stated="2.06"),
        lk("elev_tab_per_column", "Commanded elevator tab motion per inch of column.", src(table="16, 19"), "deg/in", ["elev_tab_per_quadrant", "elev_quadrant_per_column"], [], "5.69"),
        lk("elev_quadrant_per_servo", "Elevator quadrant motion per autopilot servo motion.", src(table=19), "deg/deg", [1.875], [9.303], ".202"),
        lk("elev_tab_per_servo", "Commanded tab motion per autopilot servo motion.", src(table=19), "deg/deg", ["elev_tab_per_quadrant", "elev_quadrant_per_servo"], [], ".416"),
        rep("elevator_aero_gain", "constant", "Elevator aerodynamic gain K_e (approach configuration, elevator under 10 deg).", src(table="16, 19"), value="1.67", unit="1"),
        lk("elevator_per_tab", "Elevator motion per commanded tab motion, K_e/(1 + K_e), approach.", src(table="16, 19"), "deg/deg", ["elevator_aero_gain"], [2.67], ".625",
           basis="1 + K_e = 2.67 is written as the number the report prints."),
        lk("elevator_per_servo", "Elevator motion per autopilot servo motion, approach.", src(table=19), "deg/deg", ["elevator_per_tab", "elev_tab_per_servo"], [], ".26"),
        rep("elevator_up_limit", "constant", "Elevator travel, trailing edge up (negative), relative to the stabilizer.", src(section="LONGITUDINAL CONTROL SYSTEM", text="23.5 deg up"), value="-23.5", unit="deg"),
        rep("elevator_down_limit", "constant", "Elevator travel, trailing edge down, relative to the stabilizer.", src(section="LONGITUDINAL CONTROL SYSTEM", text="15 deg down"), value="15.0", unit="deg"),
        rep("stabilizer_min", "constant", "Stabilizer incidence travel, lower end.", src(section="LONGITUDINAL CONTROL SYSTEM", text="-13 deg to +1.5 deg"), value="-13.0", unit="deg"),
        rep("stabilizer_max", "constant", "Stabilizer incidence travel, upper end.", src(section="LONGITUDINAL CONTROL SYSTEM", text="-13 deg to +1.5 deg"), value="1.5", unit="deg"),
        est("stabilizer_trim_rate", "constant", "Electric stabilizer trim rate.", src(section="LONGITUDINAL CONTROL SYSTEM", text="electric motor actuated by control switches"),
            basis="First-generation jet electric trim moves the stabilizer about 0.5 deg/s (full travel in about 30 s).", reference="typical 707-family trim rates", value=0.5, unit="deg/s"),
        rep("elevator_damper_band", "constant", "Last part of elevator travel where the ground gust dampers engage (no effect in flight).", src(section="LONGITUDINAL CONTROL SYSTEM"), value="5.0", unit="deg"),
        rep("stick_force_gsc", "constant", "Tab hinge-moment gearing G S c of the stick-force equation F = F_spring + C_Ht q G S c + F_friction.", src(section="LONGITUDINAL CONTROL SYSTEM", text="GSc = 11.43 ft^2"), value="11.43", unit="ft2"),
        rep("stick_friction", "constant", "Column friction force (acts against column motion).", src(section="LONGITUDINAL CONTROL SYSTEM", text="F_friction = +/-2 lb"), value="2.0", unit="lbf"),
        est("column_forward_travel", "constant", "Column travel forward of neutral.", src(figure=40),
            basis="Elevator down stop 15 deg at .625 deg/deg and 5.69 deg/in with no air load reaches at about 4.2 in; rounded up for the centering-spring range.", reference="report Tables 16/19", value=4.5, unit="in"),
        est("column_aft_travel", "constant", "Column travel aft of neutral.", src(figure=40),
            basis="Elevator up stop 23.5 deg at the same gearing: about 6.6 in; 7 in.", reference="report Tables 16/19", value=7.0, unit="in"),
        est("column_centering_force", "table", "Elevator control-tab centering spring force versus column position (positive column is forward; force opposes displacement).", src(figure=41),
            basis="Breakout 3 lb within 1 in, then 1.2 lb/in: 11.4 lb at 8 in. Jet-transport column feel springs run 1-3 lb/in.", reference="report Figure 41 caption; FAR 25.143 force levels for scale",
            output=dict(name="force", unit="lbf"), axes=[dict(name="column", unit="in", breakpoints=col, extrapolation="linear")], data=[-11.4, -3.0, 0.0, 3.0, 11.4]),
    ]
    dt = [-20.0, -10.0, 0.0, 10.0, 20.0]
    de = [-20.0, -10.0, 0.0, 10.0, 15.0]
    for eid, fig, fac, flaps in (("elevator_tab_hinge_flaps_up", 38, 1.0, "up"), ("elevator_tab_hinge_flaps_down", "39, 61", 1.1, "down")):
        e.append(est(eid, "table", f"Elevator control-tab hinge-moment coefficient C_Ht, flaps {flaps}, versus tab deflection relative to the elevator and elevator angle.", src(figure=fig),
                     basis=f"C_Ht = {fac} (-.0035 dt - .0008 de) per deg: tab hinge slope of a plain tab at 25-30 percent tab chord, and the elevator's flow turning; flaps down adds 10 percent (higher tail downwash). With 11.43 ft^2 gearing it gives about 6 lb per column inch at 140 KEAS, plus the spring.",
                     reference="report stick-force equation (LONGITUDINAL CONTROL SYSTEM); generic tab hinge data",
                     output=dict(name="c_ht", unit="1"), axes=[dict(name="tab", unit="deg", breakpoints=dt, extrapolation="linear"), dict(name="elevator", unit="deg", breakpoints=de, extrapolation="linear")],
                     data=grid(lambda t, d, fac=fac: fac * (-0.0035 * t - 0.0008 * d), dt, de)))
    write_file(os.path.join(out, "controls/elevator.yaml"), "elevator",
               "Longitudinal control system (report LONGITUDINAL CONTROL SYSTEM, Tables 16 and 19, Figures 37-43, 60-61). Figure 43 (force with no air load) is the Figure 41 spring plus the 2 lb friction and has no entry of its own; Figure 42 (stabilizer hinge moment) only serves manual trim-wheel forces, which the model does not simulate.", e)

    wh = [-100.0, -1.0, 0.0, 1.0, 100.0]
    flaps4 = [0.0, 30.0, 40.0, 50.0]
    e = [
        lk("ail_quadrant_per_wheel", "Inboard aileron quadrant motion per wheel motion.", src(table="17, 20"), "deg/deg", [2.47], [11.12], ".222"),
        lk("ail_tab_per_quadrant", "Commanded aileron tab motion per quadrant motion.", src(table="17, 20"), "deg/deg", [2.80, 1.75], [1.70, 1.75], "1.65"),
        lk("ail_tab_per_wheel", "Commanded aileron tab motion per wheel motion.", src(table="17, 20"), "deg/deg", ["ail_tab_per_quadrant", "ail_quadrant_per_wheel"], [], ".366"),
        err("ail_quadrant_per_servo", "linkage", "Aileron quadrant motion per autopilot servo motion.", src(table=20),
            dict(readings=["stated .1685", "1.875/11.12 = .16862"], chosen="stated .1685", why="The report truncated instead of rounding (.1686); the difference is 0.07 percent and the report's later products use .1685, so the stated value is kept."),
            unit="deg/deg", numerator=[1.875], denominator=[11.12], stated=".1685"),
        lk("ail_tab_per_servo", "Commanded aileron tab motion per servo motion.", src(table=20), "deg/deg", ["ail_tab_per_quadrant", "ail_quadrant_per_servo"], [], ".278"),
        rep("aileron_aero_gain", "constant", "Aileron aerodynamic gain K_a (approach, aileron under 15 deg).", src(table="17, 20"), value="1.27", unit="1"),
        lk("aileron_per_tab", "Inboard aileron motion per commanded tab motion, K_a/(1 + K_a), approach.", src(table="17, 20"), "deg/deg", ["aileron_aero_gain"], [2.27], ".56"),
        lk("aileron_per_servo", "Inboard aileron motion per servo motion, approach.", src(table=20), "deg/deg", ["aileron_per_tab", "ail_tab_per_servo"], [], ".156"),
        rep("wheel_radius", "constant", "Wheel rim radius at which wheel force is measured.", src(section="WHEEL FORCE CHARACTERISTICS", text="7 in. radius"), value="7.0", unit="in"),
        rep("wheel_friction", "constant", "Wheel force due to system friction (sign of wheel rate).", src(section="WHEEL FORCE CHARACTERISTICS"), value="4.5", unit="lbf"),
        rep("wheel_inertia", "constant", "Control-system inertia as wheel force per wheel acceleration.", src(section="WHEEL FORCE CHARACTERISTICS", text="I = .00224 (pound wheel force)/(deg/sec^2)"), value=".00224", unit="lbf*s2/deg"),
        rep("wheel_aero_gradient_flaps_up", "constant", "Aerodynamic wheel-force gradient inside +/-dw1, flaps up (F = .00151 q dw).", src(section="WHEEL FORCE CHARACTERISTICS"), value=".00151", unit="lbf/(psf*deg)"),
        rep("wheel_aero_gradient_flaps_down", "constant", "Aerodynamic wheel-force gradient inside +/-dw1, flaps 30-50 (F = .0023 q dw).", src(section="WHEEL FORCE CHARACTERISTICS"), value=".0023", unit="lbf/(psf*deg)"),
        err("wheel_aero_tab_gradient_flaps_up", "constant", "Aerodynamic wheel-force gradient between dw1 and dw2 (aileron on its stop, tab still moving), flaps up.", src(section="WHEEL FORCE CHARACTERISTICS"),
            dict(readings=["dw1..dw2 formula: .0032", "cable-stretch formula at dw2: .00302"], chosen=".0032", why="The force must be continuous at dw2; the running formula's .0032 is printed where it is defined, the .00302 in the later restatement looks like a dropped digit. The saturated form uses the same slope."),
            value=".0032", unit="lbf/(psf*deg)"),
        err("wheel_aero_tab_gradient_flaps_down", "constant", "Aerodynamic wheel-force gradient between dw1 and dw2, flaps 30-50.", src(section="WHEEL FORCE CHARACTERISTICS"),
            dict(readings=["dw1..dw2 formula: .00708", "cable-stretch formula at dw2: .00700"], chosen=".00708", why="As for flaps up: continuity at dw2 needs one slope; the defining formula's value is used."),
            value=".00708", unit="lbf/(psf*deg)"),
        err("wheel_aero_force_flaps_up", "formula", "Aerodynamic wheel force for wheel magnitude |dw| (apply the sign of dw), flaps up.", src(section="WHEEL FORCE CHARACTERISTICS"),
            dict(readings=["beyond dw1: q [.00151 dw + .0032 (dw - dw1)]", "flaps-down and saturated forms: q [.00151 dw1 + slope (dw - dw1)]"], chosen="q [.00151 min(dw, dw1) + .0032 (min(dw, dw2) - dw1)+]",
                 why="Both readings agree at dw1; the flaps-down law and the cable-stretch restatement both hold the first term at dw1 once the aileron is on its stop (its hinge moment cannot grow), so the flaps-up second branch is read the same way."),
            output=dict(name="force", unit="lbf"),
            inputs=[dict(name="qbar", unit="psf", range=[0.0, 400.0]), dict(name="wheel", unit="deg", range=[0.0, 120.0]), dict(name="dw1", unit="deg", range=[60.0, 90.0]), dict(name="dw2", unit="deg", range=[90.0, 110.0])],
            expr="qbar * (wheel_aero_gradient_flaps_up * min(wheel, dw1) + wheel_aero_tab_gradient_flaps_up * max(0.0, min(wheel, dw2) - dw1))"),
        rep("wheel_aero_force_flaps_down", "formula", "Aerodynamic wheel force for wheel magnitude |dw| (apply the sign of dw), flaps 30-50.", src(section="WHEEL FORCE CHARACTERISTICS"),
            output=dict(name="force", unit="lbf"),
            inputs=[dict(name="qbar", unit="psf", range=[0.0, 400.0]), dict(name="wheel", unit="deg", range=[0.0, 120.0]), dict(name="dw1", unit="deg", range=[60.0, 90.0]), dict(name="dw2", unit="deg", range=[90.0, 110.0])],
            expr="qbar * (wheel_aero_gradient_flaps_down * min(wheel, dw1) + wheel_aero_tab_gradient_flaps_down * max(0.0, min(wheel, dw2) - dw1))"),
        rep("wheel_stop_angle", "table", "Wheel angle dw1 at which the aileron reaches its stop (flaps down: outboard aileron at 20 deg).", src(section="WHEEL FORCE CHARACTERISTICS", text="dw1 = 73.5/80.0/82.0/81.5 deg for flaps 50/40/30/up"),
            output=dict(name="dw1", unit="deg"), axes=[dict(name="flap", unit="deg", breakpoints=flaps4, extrapolation="clamp")], data=["81.5", "82.0", "80.0", "73.5"]),
        rep("wheel_tab_stop_angle", "table", "Wheel angle dw2 at which the aileron control tab reaches 20 deg.", src(section="WHEEL FORCE CHARACTERISTICS", text="dw2 = 93.0/96.0/97.5/100.0 deg for flaps 50/40/30/up"),
            output=dict(name="dw2", unit="deg"), axes=[dict(name="flap", unit="deg", breakpoints=flaps4, extrapolation="clamp")], data=["100.0", "97.5", "96.0", "93.0"]),
        rep("cable_stretch_base", "constant", "Cable-stretch force law F_RATE = .025 dw2 + 7.92 (dw - dw2): the constant per degree of dw2.", src(section="WHEEL FORCE CHARACTERISTICS"), value=".025", unit="lbf/deg"),
        rep("cable_stretch_gradient", "constant", "Cable-stretch force gradient beyond dw2 (F_RATE = .025 dw2 + 7.92 (dw - dw2)).", src(section="WHEEL FORCE CHARACTERISTICS"), value="7.92", unit="lbf/deg"),
        rep("cable_stretch_correction", "constant", "Wheel angle correction for cable stretch: dw' = dw + .187 sum(forces).", src(section="WHEEL FORCE CHARACTERISTICS"), value=".187", unit="deg/lbf", basis="Printed without units; read as degrees of wheel per pound of total wheel force."),
        est("wheel_spring_force", "table", "Combined trim and centering spring wheel force versus wheel angle (trim at neutral; positive is right wheel).", src(figure=44),
            basis="Preload breakout 2.1 lb within 1 deg, then .05 lb/deg: 7 lb at 100 deg. Jet transports of the period show 2-3 lb breakout and 5-10 lb at full wheel with no air load.",
            reference="report Figure 44 caption; generic transport wheel feel", output=dict(name="force", unit="lbf"), axes=[dict(name="wheel", unit="deg", breakpoints=wh, extrapolation="linear")], data=[-7.05, -2.1, 0.0, 2.1, 7.05]),
        est("aileron_inboard_stop", "constant", "Inboard aileron deflection stop.", src(section="WHEEL FORCE CHARACTERISTICS", text="dw1 corresponds to wheel angle when aileron reaches stops"),
            basis="With flaps up the aileron reaches its stop at dw1 = 81.5 deg wheel; no air load the tab gearing .366 x K_a/(1+K_a) .56 gives .205 deg/deg, so the stop is about 16.7 deg; 17 deg. (Flaps 50: outboard 20 deg at ratio 1.33 puts the inboard at 15 deg.)",
            reference="report Table 17 and the dw1 values", value=17.0, unit="deg"),
        rep("aileron_outboard_stop", "constant", "Outboard aileron deflection limit with flaps down.", src(section="WHEEL FORCE CHARACTERISTICS", text="limit aileron angle is defined by outboard aileron reaching 20 deg"), value="20.0", unit="deg"),
    ]
    dtab = [-20.0, -10.0, 0.0, 10.0, 20.0]
    e.append(est("aileron_tab_hinge", "table", "Inboard aileron spring-tab hinge-moment coefficient versus tab deflection relative to the aileron and flap angle.", src(figure=46),
                 basis="C_Ht = -.004 dt (1 + .002 dF) per deg: plain tab slope; flaps slightly raise the local dynamic pressure. Consistent with K_a = 1.27 through the hinge derivatives of hinge.yaml.",
                 reference="report Figure 46 caption, Table 17 (K_a)", output=dict(name="c_ht", unit="1"),
                 axes=[dict(name="tab", unit="deg", breakpoints=dtab, extrapolation="linear"), dict(ref="flap_three", extrapolation="clamp")], data=grid(lambda t, f: -0.004 * t * (1 + 0.002 * f), dtab, [0.0, 30.0, 50.0])))
    write_file(os.path.join(out, "controls/aileron.yaml"), "aileron",
               "Lateral control system (report LATERAL CONTROL SYSTEM, WHEEL FORCE CHARACTERISTICS, Tables 17 and 20, Figures 44-51). Figure 50 is the outboard ratio formula in aero/roll.yaml; Figure 51 (force with no air load) is Figure 44 plus friction. Positive wheel is right wheel.", e)

    pedal = [-4.2, -0.2, 0.0, 0.2, 4.2]
    e = [
        lk("rud_quadrant_per_pedal", "Rudder quadrant motion per pedal motion, programmed boost.", src(table="18, 22"), "deg/in", [57.3, 4.34, 15.47], [19.25, 2.82, 7.14], "9.925",
           erratum=dict(readings=["stated 9.925", "57.3 (4.34)(15.47)/[19.25 (2.82)(7.14)] = 9.9256"], chosen="stated 9.925", why="Truncated rather than rounded (9.926); 0.006 percent. The report's products use 9.925.")),
        err("rudder_per_quadrant", "linkage", "Rudder motion per quadrant motion, programmed boost.", src(table="18, 22"),
            dict(readings=["stated .835", "3.92 (4.76)/[4.50 (4.96)] = .8360"], chosen="stated .835", why="0.1 percent apart; the report's products (8.30, .220) were formed with .835."),
            unit="deg/deg", numerator=[3.92, 4.76], denominator=[4.50, 4.96], stated=".835"),
        err("rudder_per_pedal", "linkage", "Rudder motion per pedal motion, programmed boost.", src(table="18, 22"),
            dict(readings=["stated 8.30", ".835 x 9.925 = 8.287"], chosen="stated 8.30", why="The product rounds to 8.29; the report states 8.30. 0.15 percent: the stated gearing is kept as the report's design value."),
            unit="deg/in", numerator=["rudder_per_quadrant", "rud_quadrant_per_pedal"], denominator=[], stated="8.30"),
        lk("rud_tab_rod_per_pedal", "Tab input rod motion per pedal motion.", src(table="18, 22"), "in/in", [4.76, 4.39, "rud_quadrant_per_pedal"], [57.3, 4.96], ".730"),
        lk("rud_valve_per_tab_rod", "Valve input rod motion per tab input rod motion.", src(table="18, 22"), "in/in", [3.92], [4.39], ".893"),
        err("rudder_per_valve", "linkage", "Rudder motion per main-piston (valve) motion.", src(table="18, 21, 22"),
            dict(readings=["stated 12.72", "57.3/4.5 = 12.733"], chosen="stated 12.72", why="All three tables print 12.72 for 57.3/4.5 = 12.73 (truncation); the later products use 12.72."),
            unit="deg/in", numerator=[57.3], denominator=[4.5], stated="12.72"),
        lk("rud_quadrant_per_servo", "Rudder quadrant motion per autopilot servo motion.", src(table=22), "deg/deg", [1.875], [7.14], ".263"),
        lk("rudder_per_servo", "Rudder motion per autopilot servo motion.", src(table=22), "deg/deg", ["rudder_per_quadrant", "rud_quadrant_per_servo"], [], ".220"),
        lk("pedal_per_servo", "Pedal motion per autopilot servo motion.", src(table=22), "in/deg", ["rud_quadrant_per_servo"], ["rud_quadrant_per_pedal"], ".0265"),
        err("ytd_manual_per_pedal", "linkage", "Full-time yaw damper system: manual input motion per pedal motion.", src(table=21),
            dict(readings=["stated .775", "4.34 (15.47)(4.46)(57.3)/[2.82 (7.14)(57.3)(19.25)] = .7726"], chosen="stated .775", why="0.3 percent apart, beyond print precision; one factor was probably mis-transcribed in the report. The stated value feeds its own product (12.91)."),
            unit="in/in", numerator=[4.34, 15.47, 4.46, 57.3], denominator=[2.82, 7.14, 57.3, 19.25], stated=".775"),
        err("ytd_valve_per_manual", "linkage", "Full-time yaw damper system: control valve motion per manual input motion.", src(table=21),
            dict(readings=["stated 1.241", "2.64 (7.00)(1.00)(2.05)/[3.36 (2.80)(3.34)(.97)] = 1.2429"], chosen="stated 1.241", why="0.15 percent apart; stated value kept, as the report used it in 12.91."),
            unit="in/in", numerator=[2.64, 7.00, 1.00, 2.05], denominator=[3.36, 2.80, 3.34, 0.97], stated="1.241"),
        lk("ytd_valve_per_piston", "Full-time yaw damper system: control valve motion per main piston motion.", src(table=21), "in/in", [4.20, 1.00, 2.05], [2.80, 3.34, 0.97], ".95"),
        err("ytd_rudder_per_pedal", "linkage", "Full-time yaw damper system: rudder motion per pedal motion.", src(table=21),
            dict(readings=["stated 12.91", "12.72 x 1.241 x .775 / .95 = 12.878"], chosen="stated 12.91", why="The stated product is 0.25 percent above the product of the stated factors; kept as the report's figure for the full-time boost gearing."),
            unit="deg/in", numerator=["rudder_per_valve", "ytd_valve_per_manual", "ytd_manual_per_pedal"], denominator=["ytd_valve_per_piston"], stated="12.91"),
        err("ytd_valve_per_damper", "linkage", "Full-time yaw damper system: control valve motion per yaw-damper piston motion.", src(table=21),
            dict(readings=["stated 1.112", "1.05/.97 = 1.0825"], chosen="stated 1.112", why="2.7 percent apart, too much for rounding: a factor is missing or mis-printed. The stated ratio is kept because the damper gain 14.92 deg/in was built from it."),
            unit="in/in", numerator=[1.05], denominator=[0.97], stated="1.112"),
        err("ytd_rudder_per_damper", "linkage", "Full-time yaw damper system: rudder motion per yaw-damper piston motion.", src(table=21),
            dict(readings=["stated 14.92", "12.72/.95 x 1.112 = 14.889"], chosen="stated 14.92", why="0.2 percent apart; stated kept."),
            unit="deg/in", numerator=["rudder_per_valve", "ytd_valve_per_damper"], denominator=["ytd_valve_per_piston"], stated="14.92"),
        rep("rudder_tab_ratio", "constant", "Rudder tab to rudder ratio in the programmed-boost range (dt/dr).", src(section="DIRECTIONAL CONTROL SYSTEM", figure=55), value="-0.4", unit="deg/deg"),
        rep("rudder_programmed_boost_limit", "constant", "Upper end of the programmed-boost range (tab balancing), rudder deflection.", src(section="DIRECTIONAL CONTROL SYSTEM"), value="17.0", unit="deg"),
        rep("rudder_limit", "constant", "Rudder deflection limit (end of the full-time boost range).", src(section="DIRECTIONAL CONTROL SYSTEM", text="full time boost range extends from 17 to 25 deg"), value="25.0", unit="deg"),
        rep("rudder_tab_reversal", "constant", "Rudder deflection at which the tab reverses from balancing to anti-balancing (full boost).", src(section="DIRECTIONAL CONTROL SYSTEM"), value="-6.8", unit="deg"),
        rep("rudder_tab_max_antibalance", "constant", "Rudder deflection of maximum anti-balancing tab action (full boost).", src(section="DIRECTIONAL CONTROL SYSTEM"), value="20.0", unit="deg"),
        rep("pedal_force_per_tab_hinge", "constant", "Pedal air-load force per unit q and tab hinge coefficient: F_A/q = -20.1 C_ht.", src(figure=53), value="-20.1", unit="lbf/psf"),
        rep("pedal_inertia_accel", "constant", "Pedal inertia force per rudder acceleration (F_inertia = .0916 dr'' - .0635 dr).", src(section="DIRECTIONAL CONTROL FORCES"), value=".0916", unit="lbf*s2/deg"),
        rep("pedal_inertia_deflection", "constant", "Pedal force term per rudder deflection in F_inertia = .0916 dr'' - .0635 dr.", src(section="DIRECTIONAL CONTROL FORCES"), value="-.0635", unit="lbf/deg"),
        rep("pedal_friction", "constant", "Pedal friction force.", src(section="DIRECTIONAL CONTROL FORCES", text="F_Frict = +/-8 lbs"), value="8.0", unit="lbf"),
        rep("pedal_forward_stop", "constant", "Forward pedal stop.", src(figure=55, text="FORWARD PEDAL STOPS AT 12.36 deg (4.2 in)"), value="4.2", unit="in"),
        rep("pedal_forward_stop_angle", "constant", "Forward pedal stop as pedal angle.", src(figure=55, text="FORWARD PEDAL STOPS AT 12.36 deg (4.2 in)"), value="12.36", unit="deg"),
        est("pedal_centering_force", "table", "Rudder centering spring force versus pedal position (positive pedal is right pedal forward).", src(figure="52, 56"),
            basis="Breakout 12 lb within 0.2 in, then 18 lb/in: 86 lb at the 4.2 in stop. Transport pedal feel of the period: 10-20 lb breakout, 60-100 lb at full pedal with no air load.",
            reference="report Figures 52, 56 captions", output=dict(name="force", unit="lbf"), axes=[dict(name="pedal", unit="in", breakpoints=pedal, extrapolation="linear")], data=[-84.0, -12.0, 0.0, 12.0, 84.0]),
        est("q_bellows_gradient", "constant", "'Q' bellows pedal force per psf of dynamic pressure per inch of pedal (full-time boost range).", src(figure=52),
            basis="Sized so that at 140 KEAS (66 psf) the bellows add about 35 lb per pedal inch: .53 lb/(psf in); written per psf per deg of rudder at 8.3 deg/in: .064 lb/(psf deg).",
            reference="report Figure 52 caption", value=0.064, unit="lbf/(psf*deg)"),
        est("q_spring_gradient", "constant", "'Q' bellows mechanical spring force per inch of pedal.", src(figure=52), basis="A light preload spring, 5 lb/in.", reference="report Figure 52 caption", value=5.0, unit="lbf/in"),
        est("rudder_trim_spring_gradient", "constant", "Rudder trim spring force per inch of pedal from the trim position (boost off).", src(figure=57), basis="15 lb/in, like the centering spring it acts with.", reference="report Figure 57 caption", value=15.0, unit="lbf/in"),
    ]
    drs = [-25.0, -17.0, -10.0, 0.0, 10.0, 17.0, 25.0]
    bs = [-15.0, 0.0, 15.0]
    e.append(est("rudder_tab_hinge", "table", "Rudder tab hinge-moment coefficient C_ht versus rudder deflection and sideslip (programmed full-time boost, tab at -0.4 dr below 17 deg).", src(figure=53),
                 basis="C_ht = -.0045 dr + .0012 beta per deg inside 17 deg (about 60 lb pedal at 10 deg rudder and 66 psf through F_A/q = -20.1 C_ht); beyond 17 deg the boost carries the load and the tab slope halves.",
                 reference="report Figure 53 notes (F_A/q = -20.1 C_ht, balance configuration 6)", output=dict(name="c_ht", unit="1"),
                 axes=[dict(name="rudder", unit="deg", breakpoints=drs, extrapolation="clamp"), dict(name="beta", unit="deg", breakpoints=bs, extrapolation="clamp")],
                 data=grid(lambda d, b: -0.0045 * (max(-17, min(17, d)) + 0.5 * (d - max(-17, min(17, d)))) + 0.0012 * b, drs, bs)))
    ve = [0.0, 160.0, 200.0, 250.0, 300.0, 350.0, 400.0]
    e.append(est("rudder_boost_limit", "table", "Maximum rudder deflection the boost can hold versus equivalent airspeed (boost-limit line).", src(figure=58),
                 basis="Full 25 deg to 160 KEAS, then hinge-moment limited, dr_max = 25 (160/Ve)^2.", reference="report Figure 58 caption", output=dict(name="rudder_max", unit="deg"),
                 axes=[dict(name="ve", unit="kt", breakpoints=ve, extrapolation="clamp")], data=[r6(25.0 if v <= 160 else 25.0 * (160 / v) ** 2) for v in ve]))
    write_file(os.path.join(out, "controls/rudder.yaml"), "rudder",
               "Directional control system (report DIRECTIONAL CONTROL SYSTEM and FORCES, Tables 18, 21, 22, Figures 52-59, 63-64). Figure 59 (trim capability) is a result, not an input, and has no entry. Positive rudder is trailing edge left (positive side force, nose-left yaw).", e)

    vabs = [0.0, 200.0, 250.0, 300.0, 350.0, 400.0]
    wabs = [0.0, 10.0, 50.0, 100.0]
    ab = [0.0, 20.0, 40.0, 60.0]
    spw = lambda w: max(0.0, (w - 10.0) / 90.0 * 40.0)
    e = [
        rep("spoiler_full_deflection_speed", "constant", "Equivalent airspeed up to which full spoiler deflection is available.", src(section="LATERAL CONTROL SYSTEM", text="Maximum spoiler deflection may be obtained up to an equivalent airspeed of 200 knots"), value="200.0", unit="kt"),
        est("airbrake_max_deflection", "table", "Maximum spoiler / airbrake deflection versus equivalent airspeed (hydraulic blow-down).", src(figure="3, 47"),
            basis="60 deg up to 200 KEAS (report text), then limited by hydraulic hinge-moment capacity, which falls as 1/q: 60 (200/Ve)^2.", reference="report LATERAL CONTROL SYSTEM text", output=dict(name="deflection_max", unit="deg"),
            axes=[dict(name="ve", unit="kt", breakpoints=vabs, extrapolation="clamp")], data=[r6(60.0 if v <= 200 else 60.0 * (200 / v) ** 2) for v in vabs]),
        est("spoiler_per_wheel", "table", "Lateral spoiler deflection on the up-going wing versus wheel magnitude (speed brakes stowed).", src(figure=48),
            basis="Dead band to 10 deg wheel (small inputs by ailerons only), then linear to 40 deg at 100 deg wheel.", reference="report Figure 48 caption", output=dict(name="spoiler", unit="deg"),
            axes=[dict(name="wheel", unit="deg", breakpoints=wabs, extrapolation="clamp")], data=[r6(spw(w)) for w in wabs]),
        est("spoiler_up_wing_with_airbrake", "table", "Spoiler deflection on the up-going wing versus wheel magnitude and speed-brake angle.", src(figure=49),
            basis="min(60, airbrake + spoiler_per_wheel(|dw|)): the lateral command adds to the speed-brake position through independent hydraulic inputs (report text), up to the 60 deg stop.",
            reference="report LATERAL CONTROL SYSTEM text", output=dict(name="spoiler", unit="deg"),
            axes=[dict(name="wheel", unit="deg", breakpoints=wabs, extrapolation="clamp"), dict(name="airbrake", unit="deg", breakpoints=ab, extrapolation="clamp")], data=grid(lambda w, a: min(60.0, a + spw(w)), wabs, ab)),
        est("spoiler_down_wing_with_airbrake", "table", "Spoiler deflection on the down-going wing versus wheel magnitude and speed-brake angle.", src(figure=49),
            basis="max(0, airbrake - spoiler_per_wheel(|dw|)): with speed brakes out the down-going wing's spoilers retract to give the roll.", reference="report LATERAL CONTROL SYSTEM text", output=dict(name="spoiler", unit="deg"),
            axes=[dict(name="wheel", unit="deg", breakpoints=wabs, extrapolation="clamp"), dict(name="airbrake", unit="deg", breakpoints=ab, extrapolation="clamp")], data=grid(lambda w, a: max(0.0, a - spw(w)), wabs, ab)),
        rep("outboard_airbrake_flap_schedule", "table", "Outboard airbrake deflection forced by the flap cam as flaps move from 40 to 50 deg.", src(section="LATERAL CONTROL SYSTEM", text="outboard airbrakes are deflected 7 deg when the flaps move from 40 to 50 deg"),
            basis="Linear between the stated end points (the cam profile is not given).", output=dict(name="airbrake", unit="deg"),
            axes=[dict(name="flap", unit="deg", breakpoints=[40.0, 50.0], extrapolation="clamp")], data=["0.0", "7.0"]),
        rep("airbrake_max", "constant", "Speed-brake deflection limit.", src(section="DEFINITION OF FLIGHT REGIME", text="Speed brakes 0 to 60 deg"), value="60.0", unit="deg"),
    ]
    write_file(os.path.join(out, "controls/spoiler.yaml"), "spoiler", "Spoilers as lateral control and as airbrakes (report LATERAL CONTROL SYSTEM, Figures 3, 47-49).", e)


def hinge(out):
    H = "report HINGE MOMENT EQUATIONS; report Tables 16-20 (K_e, K_a); public-facts.md section 9 (no hinge data found)"
    e = [
        est("ch_elevator_alpha", "constant", "Elevator hinge moment due to angle of attack, C_he_alpha.", src(section="HINGE MOMENT EQUATIONS"),
            basis="Internally balanced elevator at the tail: -.0025/deg (alpha at the tail reduced by downwash, balance plate unloading).", reference=H, value=-0.0025, unit="1/deg"),
        est("ch_elevator_delta", "constant", "Elevator hinge moment due to elevator deflection, C_he_de.", src(section="HINGE MOMENT EQUATIONS"),
            basis="-.0060/deg, chosen with the tab derivative so that -C_he_dt/C_he_de = K_e = 1.67 (report's approach aerodynamic gain).", reference=H, value=-0.0060, unit="1/deg"),
        est("ch_elevator_tab", "constant", "Elevator hinge moment due to tab deflection (tab measured in the sense that drives the elevator the same way), C_he_dt.", src(section="HINGE MOMENT EQUATIONS"),
            basis="+.0100/deg = 1.67 x .0060 (K_e).", reference=H, value=0.0100, unit="1/deg"),
        est("ch_elevator_rate", "constant", "Elevator hinge moment due to elevator rate, C_he_de-dot.", src(section="HINGE MOMENT EQUATIONS"),
            basis="-1.2e-4 per deg/s gives about 0.3 damping of the surface mode (21 rad/s at 66 psf with I_e 8 slug ft^2 and the report's q S c/(2 I) factor).", reference=H, value=-1.2e-4, unit="s/deg"),
        est("ch_aileron_beta", "constant", "Aileron hinge moment due to sideslip, C_ha_beta.", src(section="HINGE MOMENT EQUATIONS"), basis="Small for a swept wing's inboard aileron: -.0002/deg.", reference=H, value=-0.0002, unit="1/deg"),
        est("ch_aileron_roll_rate", "constant", "Aileron hinge moment due to roll rate, C_ha_p, per deg/s.", src(section="HINGE MOMENT EQUATIONS"), basis="Local alpha change p y/V at the aileron: -1e-4 per deg/s.", reference=H, value=-1.0e-4, unit="s/deg"),
        est("ch_aileron_delta", "constant", "Aileron hinge moment due to aileron deflection, C_ha_da.", src(section="HINGE MOMENT EQUATIONS"), basis="-.0055/deg with nose overhang and two plate balances; with the tab derivative, -C_ha_dt/C_ha_da = K_a = 1.27.", reference=H, value=-0.0055, unit="1/deg"),
        est("ch_aileron_tab", "constant", "Aileron hinge moment due to tab deflection, C_ha_dt.", src(section="HINGE MOMENT EQUATIONS"), basis="+.006985/deg = 1.27 x .0055 (K_a).", reference=H, value=0.006985, unit="1/deg"),
        est("ch_aileron_rate", "constant", "Aileron hinge moment due to aileron rate, C_ha_da-dot, per deg/s.", src(section="HINGE MOMENT EQUATIONS"), basis="-1e-4 per deg/s for about 0.3 damping of the surface mode.", reference=H, value=-1.0e-4, unit="s/deg"),
        est("ch_rudder_beta", "constant", "Rudder hinge moment due to sideslip, C_hr_beta (tab balancing mode only).", src(section="HINGE MOMENT EQUATIONS"), basis="-.003/deg (fin alpha equals sideslip, partly balanced).", reference=H, value=-0.003, unit="1/deg"),
        est("ch_rudder_yaw_rate", "constant", "Rudder hinge moment due to yaw rate, C_hr_r, per deg/s.", src(section="HINGE MOMENT EQUATIONS"), basis="Fin alpha change r l_v/V: -2e-4 per deg/s.", reference=H, value=-2.0e-4, unit="s/deg"),
        est("ch_rudder_delta", "constant", "Rudder hinge moment due to rudder deflection, C_hr_dr.", src(section="HINGE MOMENT EQUATIONS"), basis="-.005/deg with balance panels 1-3.", reference=H, value=-0.005, unit="1/deg"),
        est("ch_rudder_tab", "constant", "Rudder hinge moment due to tab deflection, C_hr_dt.", src(section="HINGE MOMENT EQUATIONS"), basis="+.004/deg.", reference=H, value=0.004, unit="1/deg"),
        est("ch_rudder_rate", "constant", "Rudder hinge moment due to rudder rate, C_hr_dr-dot, per deg/s.", src(section="HINGE MOMENT EQUATIONS"), basis="-1.5e-4 per deg/s.", reference=H, value=-1.5e-4, unit="s/deg"),
    ]
    write_file(os.path.join(out, "aero/hinge.yaml"), "hinge",
               "Hinge-moment derivatives of the spring-tab elevator and ailerons and of the rudder (report HINGE MOMENT EQUATIONS: 'This information was not available'). All estimated; rate derivatives are per deg/s.", e)


def engine(out):
    thr = [0.0, 0.2, 0.4, 0.6, 0.8, 1.0]
    m3 = [0.0, 0.2, 0.4]
    h3 = [0.0, 10000.0, 20000.0]
    lapse = {(0.0, 0.0): 1.0, (0.0, 10000.0): 0.740, (0.0, 20000.0): 0.534, (0.2, 0.0): 0.934, (0.2, 10000.0): 0.697, (0.2, 20000.0): 0.506, (0.4, 0.0): 0.921, (0.4, 10000.0): 0.692, (0.4, 20000.0): 0.506}
    sigma = {0.0: 1.0, 10000.0: 0.7385, 20000.0: 0.5328}

    def thrust(t, m, h):
        idle = 900.0 * sigma[h] * (1 - 1.5 * m)
        mx = 17000.0 * lapse[(m, h)]
        return idle + (mx - idle) * t ** 1.4

    F = [0.0, 0.2, 0.4, 0.6, 0.8, 1.0]
    E = "public-facts.md section 3 (FAA TCDS 1E8: JT3D-1 17,000 lb dry take-off, 14,500 lb max continuous; Aeromatic JT3D-3 lapse table, idle N1 30 / N2 60 percent; JT8D data table format)"
    e = [
        est("engine_thrust", "table", "Net thrust per engine versus throttle (0 idle, 1 take-off), Mach and altitude.", src(figure=31),
            basis="T = idle + (max - idle) throttle^1.4. max = 17,000 lb (JT3D-1 dry take-off, TCDS 1E8) x lapse(M, h) from the Aeromatic JT3D-3 table (1.0/.740/.534 at M 0, .934/.697/.506 at M .2, .921/.692/.506 at M .4 for SL/10k/20k). idle = 900 sigma (1 - 1.5 M) lb (ram drag erodes idle thrust with speed). The 1.4 exponent gives the usual slow thrust rise at low throttle.",
            reference=E, output=dict(name="thrust", unit="lbf"),
            axes=[dict(name="throttle", unit="1", breakpoints=thr, extrapolation="clamp"), dict(name="mach", unit="1", breakpoints=m3, extrapolation="clamp"), dict(name="h", unit="ft", breakpoints=h3, extrapolation="clamp")],
            data=grid(thrust, thr, m3, h3)),
        est("engine_epr", "table", "Engine pressure ratio versus thrust fraction of the take-off thrust available at the flight condition.", src(figure=32),
            basis="EPR = 1.0 + 0.9 f^0.8: 1.9 at take-off thrust, about 1.05 at idle; JT8D take-off EPR is 1.98 for scale.", reference=E, output=dict(name="epr", unit="1"),
            axes=[dict(name="thrust_fraction", unit="1", breakpoints=F, extrapolation="clamp")], data=[r6(1.0 + 0.9 * f ** 0.8) for f in F]),
        est("engine_n2", "table", "High-pressure rotor speed N2 versus thrust fraction.", src(figure=33),
            basis="N2 = 60 + 40 f^0.45 percent: idle 60 percent (Aeromatic JT3D-3), 100 percent at take-off.", reference=E, output=dict(name="n2", unit="pct"),
            axes=[dict(name="thrust_fraction", unit="1", breakpoints=F, extrapolation="clamp")], data=[r6(60 + 40 * f ** 0.45) for f in F]),
        est("engine_n1", "table", "Low-pressure rotor speed N1 versus thrust fraction.", src(figure=34),
            basis="N1 = 30 + 70 f^0.6 percent: idle 30 percent (Aeromatic JT3D-3), 100 percent at take-off.", reference=E, output=dict(name="n1", unit="pct"),
            axes=[dict(name="thrust_fraction", unit="1", breakpoints=F, extrapolation="clamp")], data=[r6(30 + 70 * f ** 0.6) for f in F]),
        est("engine_egt", "table", "Exhaust gas temperature versus thrust fraction.", src(figure=35),
            basis="EGT = 810 + 360 f degR (350 C idle-ish to 550 C at take-off), typical of JT3D-class turbofans.", reference=E, output=dict(name="egt", unit="degR"),
            axes=[dict(name="thrust_fraction", unit="1", breakpoints=F, extrapolation="clamp")], data=[r6(810 + 360 * f) for f in F]),
        est("engine_fuel_flow", "table", "Fuel flow per engine versus net thrust and Mach.", src(figure=36),
            basis="FF = TSFC T + 600 lb/h, TSFC = 0.55 + 0.35 M lb/(lbf h): JT3D static TSFC about .53-.56, rising with Mach as ram drag grows; the 600 lb/h floor is idle flow.",
            reference=E, output=dict(name="fuel_flow", unit="lbph"),
            axes=[dict(name="thrust", unit="lbf", breakpoints=[0.0, 4000.0, 8000.0, 12000.0, 17000.0], extrapolation="linear"), dict(name="mach", unit="1", breakpoints=m3, extrapolation="clamp")],
            data=grid(lambda t, m: (0.55 + 0.35 * m) * t + 600.0, [0.0, 4000.0, 8000.0, 12000.0, 17000.0], m3)),
        est("engine_spool_time_constant", "table", "First-order thrust time constant versus thrust fraction (spool-up is slow from idle).", src(figure=30),
            basis="tau = 3.0 s at idle, 1.5 s at 0.3, 0.8 s above 0.6: idle to 90 percent thrust in about 7 s, inside the 8 s of 14 CFR 25.119's go-around thrust, the classic slow first-generation fan spool-up.",
            reference=E + "; 14 CFR 25.119 as quoted there", output=dict(name="tau", unit="s"),
            axes=[dict(name="thrust_fraction", unit="1", breakpoints=[0.0, 0.3, 0.6, 1.0], extrapolation="clamp")], data=[3.0, 1.5, 0.8, 0.8]),
        est("engine_max_continuous", "constant", "Maximum continuous thrust, sea-level static, per engine.", src(figure=31), basis="FAA TCDS 1E8 JT3D-1 max continuous.", reference=E, value=14500.0, unit="lbf"),
        est("engine_takeoff_thrust", "constant", "Take-off thrust, sea-level static, per engine (dry).", src(figure=31), basis="FAA TCDS 1E8 JT3D-1 dry take-off.", reference=E, value=17000.0, unit="lbf"),
    ]
    write_file(os.path.join(out, "engine/engine.yaml"), "engine",
               "Four Pratt & Whitney JT3D turbofans (report ENGINE THRUST DATA: Figures 30-36 lost). All estimated from the type certificate ratings and a generic lapse model until the Boeing/P&W charts are dropped in.", e)


def autopilot(out):
    AP = "report AUTOMATIC FLIGHT CONTROL SYSTEM (block diagrams Figures 65-67 lost, 'VARIABLES NOT AVAILABLE'); initial design values, tuned in the autopilot issue against b720 linearize"

    def g(eid, doc, value, unit, basis, fig, lo=None, hi=None):
        kw = dict(value=value, unit=unit)
        if lo is not None:
            kw.update(min=lo, max=hi)
        return est(eid, "constant", doc, src(figure=fig), basis=basis, reference=AP, **kw)

    e = [
        rep("ap_elevator_per_servo", "constant", "Autopilot elevator servo gearing (see controls/elevator.yaml elevator_per_servo).", src(table=19), value=".26", unit="deg/deg"),
        rep("bank_limit_attitude", "constant", "Bank command limit in attitude hold and MANUAL (heading hold).", src(section="NONE SELECTED MODE", text="bank angle is limited to +/-35 degrees"), value="35.0", unit="deg"),
        rep("bank_limit_localizer", "constant", "Bank command limit in LOCALIZER until 60 s after GS track engages.", src(section="LOCALIZER", text="limited to +/-30 degrees"), value="30.0", unit="deg"),
        rep("bank_limit_glideslope", "constant", "Bank command limit in LOCALIZER from 60 s after GS track engages.", src(section="LOCALIZER", text="reduced to +/-17 degrees"), value="17.0", unit="deg"),
        rep("bank_limit_reduction_delay", "constant", "Time after GS track engagement at which the LOCALIZER bank limit drops to 17 deg.", src(section="LOCALIZER", text="60 seconds after glide slope track mode is engaged"), value="60.0", unit="s"),
        rep("pitch_limit", "constant", "Pitch attitude command limit.", src(section="NONE SELECTED MODE", text="pitch angle is limited to +/-17 degrees"), value="17.0", unit="deg"),
        rep("loc_integrator_window", "constant", "Localizer error below which the localizer integrator runs (Gamma_R).", src(section="LOCALIZER", text="less than Gamma_R (0.267 degrees)"), value="0.267", unit="deg"),
        g("loc_capture_threshold", "Localizer error below which LOCALIZER can activate, and above which it deactivates ('a preset constant whose value was not specified').", 1.0, "deg",
          "About 0.4 of full-scale deflection for a 2.5 deg full-scale localizer: the pilot captures, then engages.", 65, 0.1, 5.0),
        g("roll_command_rate", "Rate at which the roll attitude command switch moves the bank command.", 3.0, "deg/s", "Standard-rate roll-in in about 8 s.", 65, 0.5, 10.0),
        g("pitch_command_rate", "Rate at which the pitch attitude command switch moves the pitch command.", 1.0, "deg/s", "Gentle airline pitch changes.", 66, 0.1, 5.0),
        g("roll_attitude_gain", "Aileron servo per degree of bank error.", 1.5, "deg/deg", "With the .156 servo gearing gives .23 deg aileron per deg bank error; roll-mode bandwidth about 1 rad/s.", 65, 0.0, 10.0),
        g("roll_rate_gain", "Aileron servo per deg/s of roll rate (roll damping).", 1.0, "deg/degps", "Damps the bank loop to about 0.7.", 65, 0.0, 10.0),
        g("heading_gain", "Bank command per degree of heading error (MANUAL heading hold).", 1.5, "deg/deg", "Bank = 1.5 x heading error: 20 deg error saturates near the 35 deg limit, a usual autopilot heading gain.", 65, 0.0, 5.0),
        g("heading_integrator_gain", "Bank command per degree-second of heading error (low-gain integrator).", 0.02, "deg/(deg*s)", "Time constant about 75 s, far below the heading loop's bandwidth.", 65, 0.0, 1.0),
        g("loc_gain", "Bank command per degree of localizer error (straight gain).", 10.0, "deg/deg", "At the 5 nmi point 1 deg of localizer error is about 500 ft; 10 deg of bank closes it in about 30 s.", 65, 0.0, 50.0),
        g("loc_integrator_gain", "Bank command per degree-second of localizer error (inside Gamma_R only).", 0.3, "deg/(deg*s)", "Trims out crosswind in about a minute.", 65, 0.0, 5.0),
        g("loc_path_damping_gain", "Bank command per degree of heading error from the runway course (path damping the report assumes).", 1.5, "deg/deg", "The report assumes heading error provides path damping; equal to the heading-hold gain.", 65, 0.0, 5.0),
        g("loc_course_preset_gain", "Bank command per degree of the preset course signal.", 1.0, "deg/deg", "The report calls the preset course signal's purpose unclear; unit gain on the selected course error.", 65, 0.0, 5.0),
        g("pitch_attitude_gain", "Elevator servo per degree of pitch attitude error.", 3.0, "deg/deg", "With the .26 servo gearing, .78 deg elevator per deg pitch error.", 66, 0.0, 20.0),
        g("pitch_rate_gain", "Elevator servo per deg/s of washed-out pitch rate.", 2.0, "deg/degps", "Adds short-period damping to about 0.7.", 66, 0.0, 20.0),
        g("pitch_rate_washout", "Time constant of the pitch-rate washout.", 2.0, "s", "Passes the short period (about 1.5 rad/s), blocks the steady pitch rate of a turn.", 66, 0.1, 20.0),
        g("altitude_gain", "Pitch command per foot of altitude error (ALT HOLD).", 0.03, "deg/ft", "100 ft error commands 3 deg of pitch.", 66, 0.0, 1.0),
        g("altitude_integrator_gain", "Pitch command per foot-second of altitude error (shared with GS track).", 0.0008, "deg/(ft*s)", "Low-gain integrator, time constant about 40 s.", 66, 0.0, 0.1),
        g("glideslope_gain", "Pitch command per degree of glide-slope error (straight gain).", 8.0, "deg/deg", "At 4 nmi 0.1 deg of GS error is 42 ft; 0.8 deg of pitch corrects it in about 10 s.", 66, 0.0, 50.0),
        g("glideslope_integrator_gain", "Pitch command per degree-second of glide-slope error.", 0.4, "deg/(deg*s)", "Removes the steady error from a wrong descent attitude in about 20 s.", 66, 0.0, 5.0),
        g("flare_final_altitude", "Preset final altitude h_F of the exponential flare ('unspecified').", -15.0, "ft", "Below the runway so the exponential still sinks at touchdown (about 2 ft/s with tau 4 s from a 50 ft start).", 66, -100.0, 0.0),
        g("flare_time_constant", "Preset flare time constant tau ('unspecified').", 4.0, "s", "Flare from about 50 ft at 12 ft/s sink: h - h_F decays with tau = (50 + 15)/12 ~ 5 s; 4 s for a firmer capture.", 66, 0.5, 20.0),
        g("flare_gain", "Pitch command per foot of flare altitude error.", 0.3, "deg/ft", "Stiffer than ALT HOLD: the flare must track within a few feet in 10 s.", 66, 0.0, 5.0),
        g("yaw_damper_gain", "Rudder servo per deg/s of washed-out yaw rate.", 2.0, "deg/degps", "With the .22 servo gearing, .44 deg rudder per deg/s: Dutch-roll damping from about .1 to about .4.", 67, 0.0, 20.0),
        g("yaw_rate_washout", "Time constant of the yaw-rate washout.", 3.0, "s", "Passes the Dutch roll (about 1 rad/s), blocks the steady yaw rate of a turn.", 67, 0.1, 20.0),
        g("roll_to_yaw_crossfeed", "Rudder servo per degree of roll command during GS track (turn coordination).", 0.1, "deg/deg", "Small coordination of localizer corrections.", 67, 0.0, 2.0),
        g("servo_limit", "Autopilot servo travel limit (all three channels).", 40.0, "deg", "Keeps the surfaces inside their stops through the servo gearings (.26, .156, .22).", 65, 1.0, 90.0),
        g("servo_rate_limit", "Autopilot servo rate limit.", 40.0, "deg/s", "About 10 deg/s of elevator through .26 gearing.", 65, 1.0, 200.0),
        g("glideslope_capture_hysteresis", "Glide-slope error band counted as crossing the centreline for GS AUTO engagement.", 0.01, "deg", "The centreline crossing is detected as a sign change; this band absorbs numerical noise.", 66, 0.0, 0.1),
    ]
    vals = [0.0, 200.0, 500.0, 1000.0, 1500.0, 2500.0]
    e.append(est("loc_desensitization", "table", "Localizer-error desensitization gain versus radio altitude (decreasing with decreasing altitude).", src(section="LOCALIZER", figure=65),
                 basis="Gain = h/1500 clipped to [0.25, 1]: the localizer's angular sensitivity per foot grows as range shrinks, which on a 3 deg glide path is proportional to height.", reference=AP,
                 output=dict(name="gain", unit="1"), axes=[dict(name="h", unit="ft", breakpoints=vals, extrapolation="clamp")], data=[r6(min(1.0, max(0.25, h / 1500.0))) for h in vals]))
    write_file(os.path.join(out, "autopilot/autopilot.yaml"), "autopilot",
               "Three-axis autopilot constants (report AUTOMATIC FLIGHT CONTROL SYSTEM, AUTOPILOT OPERATION, FLARE MODE). The report gives the limits; every gain of the lost block diagrams is an estimated slot with a declared min/max.", e)


def write_all(out):
    for d in ("aero", "aircraft", "atmosphere", "autopilot", "controls", "engine"):
        os.makedirs(os.path.join(out, d), exist_ok=True)
    aircraft(out); atmosphere(out); envelope(out); controls(out); hinge(out); engine(out); autopilot(out)
