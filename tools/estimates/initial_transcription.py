"""One-time authoring aid: wrote the first version of tables/ (report values typed from
the report; estimate grids computed from the closed forms quoted in each entry's basis).

tables/ is the source of truth from then on, and has been edited by hand since (shared
axes, autopilot gains and their measured margins, the elevator tab-hinge sign, new ILS and
pilot-aid files). This script therefore reproduces the original estimate grids, not the
current files; it writes into --out only, so it can never overwrite hand edits. Use it to
audit how an estimate grid was made:
    /usr/bin/python3 tools/estimates/initial_transcription.py --out /tmp/tables-check
"""
import argparse
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from yamlfmt import entry, write_file  # noqa: E402

DOC = "b720b-model-report"
S, B, C = 2433.0, 130.83, 20.16
ASPECT = B * B / S
P_PSF = {0.0: 2116.22, 10000.0: 1455.33, 20000.0: 972.49}  # US 1976 (public-facts.md section 6)


def src(**k):
    return dict(document=DOC, **{a: str(b) for a, b in k.items()})


def rep(eid, kind, doc, source, **kw):
    return entry(id=eid, kind=kind, doc=doc, source=source, provenance="report", **kw)


def est(eid, kind, doc, source, basis, reference, **kw):
    return entry(id=eid, kind=kind, doc=doc, source=source, provenance="estimated", basis=basis, reference=reference, **kw)


def err(eid, kind, doc, source, erratum, **kw):
    return entry(id=eid, kind=kind, doc=doc, source=source, provenance="erratum", erratum=erratum, **kw)


def r6(x):
    return float(f"{x:.6g}")


def grid(f, *axes):
    if len(axes) == 1:
        return [r6(f(x)) for x in axes[0]]
    return [grid(lambda *r, x=x: f(x, *r), *axes[1:]) for x in axes[0]]


def qbar(mach, h):
    return 0.7 * P_PSF[h] * mach * mach


SPOILER_SHAPE = dict(zip([0, 10, 20, 30, 40, 50, 60], [0.0, 0.12, 0.35, 0.58, 0.77, 0.91, 1.0]))
AB_DEG = [0.0, 10.0, 20.0, 30.0, 40.0, 50.0, 60.0]
MACH3 = [0.2, 0.3, 0.4]
ALT3 = [0.0, 10000.0, 20000.0]


def aeroelastic(mach, h):
    return 1.0 - 0.0012 * qbar(mach, h)


SPOILER_BASIS = ("Shape S(d) = 0, .12, .35, .58, .77, .91, 1.0 at d = 0..60 deg (spoiler dead zone then saturation, as for "
                 "upper-surface spoilers on swept wings) times an aeroelastic factor 1 - .0012 q with q = 0.7 p(h) M^2 psf "
                 "(US 1976 pressure), times the peak increment given below")
AB_REF = "public-facts.md section 4 (Roskam Part I drag increments, generic swept-wing transport); report Figures 7-9, 14-16 captions"


# ---------------------------------------------------------------------------------------------
def lift():
    e = []
    e.append(rep("cl_basic", "table", "Basic lift coefficient C_L0 versus angle of attack and trailing-edge flap angle.", src(table=10),
                 basis="Interpolate for intermediate flap deflections (Table 10 footnote). Alpha extrapolates linearly so trim stays continuous; the envelope monitor flags leaving 0-10 deg.",
                 output=dict(name="c_l0", unit="1"),
                 axes=[dict(name="alpha", unit="deg", breakpoints=[0.0, 4.0, 8.0, 10.0, 12.0, 14.0, 16.0], extrapolation="linear"), dict(ref="flap_three", extrapolation="clamp")],
                 data=[[".12", ".575", ".755"], [".475", ".93", "1.115"], [".825", "1.29", "1.465"], ["1.0", "1.45", "1.60"], ["1.155", "1.57", "1.70"], ["1.245", "1.635", "1.75"], ["1.27", "1.645", "1.75"]]))
    e.append(rep("dcl0_mach_altitude", "table", "Deviation of the basic lift coefficient due to Mach number and altitude, dC_L0.", src(table=11),
                 output=dict(name="dc_l0", unit="1"), axes=[dict(ref="mach_table11", extrapolation="clamp"), dict(ref="altitude_table11", extrapolation="clamp")],
                 data=[["0", "0", "0"], ["-.005", "0", "0"], ["-.02", "-.015", "-.005"]]))
    e.append(rep("dcla_mach_altitude", "table", "Deviation of the lift-curve slope due to Mach number and altitude, dC_La (multiplies alpha in deg).", src(table=12),
                 output=dict(name="dc_la", unit="1/deg"), axes=[dict(ref="mach_table11", extrapolation="clamp"), dict(ref="altitude_table11", extrapolation="clamp")],
                 data=[["0", "0", "0"], ["-.004", "-.00225", "-.001"], ["-.0135", "-.009", "-.005"]]))
    e.append(rep("cl_stabilizer", "constant", "Lift due to stabilizer angle from its -4 deg reference, C_L_SFRL (multiplies S_FRL + 4).", src(table=4, text="C_LSFRL is constant over the flight range of interest and is equal to .01/degree"), value=".01", unit="1/deg"))
    e.append(rep("stabilizer_reference", "constant", "Stabilizer angle at which the basic lift and moment data hold (the 4 in S_FRL + 4).", src(table=4, text="change of stabilizer angle from S_FRL = -4"), value="-4.0", unit="deg"))
    e.append(rep("cl_elevator", "constant", "Lift due to elevator angle, C_L_de.", src(table=4, text="C_Lde = .0042/degree over the flight range of interest"), value=".0042", unit="1/deg"))
    e.append(rep("dcl_ground_effect", "formula", "Lift increment in ground effect, dC_L_GE = K (.0125 + .009 dF + .004 alpha).", src(table=4, section="LIFT CHARACTERISTICS"),
                 output=dict(name="dc_l_ge", unit="1"),
                 inputs=[dict(name="k_ge", unit="1", range=[0.0, 1.0]), dict(name="flap", unit="deg", range=[0.0, 50.0]), dict(name="alpha", unit="deg", range=[-5.0, 16.0])],
                 expr="k_ge * (0.0125 + 0.009 * flap + 0.004 * alpha)"))
    for eid, fig, peak in (("dcl_airbrake_inboard_flaps_up", 7, -0.055), ("dcl_airbrake_outboard_flaps_up", 8, -0.040)):
        side = "inboard" if "inboard" in eid else "outboard"
        e.append(est(eid, "table", f"Lift increment of the {side} airbrake, flaps up, alpha 2.5 deg, for either airbrake (double for both at the same angle).", src(figure=fig),
                     basis=f"{SPOILER_BASIS}; peak {peak} at 60 deg: the {side} spoiler pair spans about 15 percent of the semispan, spoiling roughly that share of the wing lift at alpha 2.5 deg (CL about 0.35).",
                     reference=AB_REF, output=dict(name="dc_l_ab", unit="1"),
                     axes=[dict(name="airbrake", unit="deg", breakpoints=AB_DEG, extrapolation="clamp"), dict(name="mach", unit="1", breakpoints=MACH3, extrapolation="clamp"), dict(name="h", unit="ft", breakpoints=ALT3, extrapolation="clamp")],
                     data=grid(lambda d, m, h, p=peak: p * SPOILER_SHAPE[int(d)] * aeroelastic(m, h), AB_DEG, MACH3, ALT3)))
    e.append(est("dcl_airbrake_flaps_down", "table", "Lift increment of either airbrake with flaps down (double for both at the same angle).", src(figure=9),
                 basis="S(d) as for Figures 7-8, peak -0.075 at 60 deg and flaps 30, growing .4 percent per flap degree: spoilers ahead of a slotted flap also spoil the slot flow, so the flaps-down loss exceeds the flaps-up loss.",
                 reference=AB_REF, output=dict(name="dc_l_ab", unit="1"),
                 axes=[dict(name="airbrake", unit="deg", breakpoints=AB_DEG, extrapolation="clamp"), dict(name="flap", unit="deg", breakpoints=[30.0, 40.0, 50.0], extrapolation="clamp")],
                 data=grid(lambda d, f: -0.075 * SPOILER_SHAPE[int(d)] * (1 + 0.004 * (f - 30)), AB_DEG, [30.0, 40.0, 50.0])))
    write_file(os.path.join(OUT, "aero/lift.yaml"), "lift",
               "Lift build-up in stability axes (report Table 4): CL = CL0 + dCL0 + dCLa*alpha + CLs*(S_FRL + 4) + CLde*de + dCL_GE + dCL_AB. The ground-effect factor K is in ground_effect.yaml.", e)


# ---------------------------------------------------------------------------------------------
H_WING_ON_GROUND = 12.0


def phi(hw):
    return 1.0 / (1.0 + (16.0 * hw / B) ** 2)


def ground_effect():
    hs = [0.0, 5.0, 10.0, 20.0, 30.0, 40.0, 60.0, 80.0, 100.0, 150.0, 200.0]
    e = [est("ground_effect_factor", "table", "Ground-effect factor K (1 on the runway, 0 far from it) versus main-gear height above the runway.", src(figure=6),
             basis=f"K = phi(h + {H_WING_ON_GROUND}) / phi({H_WING_ON_GROUND}), phi(hw) = 1 / (1 + (16 hw / b)^2), the Wetmore-Turner induced-drag factor complement, with hw the wing height above ground and the wing {H_WING_ON_GROUND} ft above ground when the gear touches (estimated from the 707/720 layout); normalised so that K = 1 at touchdown, as the report's increments assume.",
             reference="public-facts.md section 4 (McCormick / Wetmore-Turner ground-effect factor); report Figure 6 caption",
             output=dict(name="k_ge", unit="1"), axes=[dict(name="h_gear", unit="ft", breakpoints=hs, extrapolation="clamp")],
             data=[r6(phi(h + H_WING_ON_GROUND) / phi(H_WING_ON_GROUND)) for h in hs]),
         est("wing_height_on_ground", "constant", "Height of the wing quarter-chord above the runway with the main gear on the ground (used to build K).", src(figure=6),
             basis="720B ground line: wing root about 9 ft, mean aerodynamic chord station higher through dihedral; 12 ft to the MAC quarter chord.", reference="report Figure 5 caption (three-view lost); 707 family layout", value=H_WING_ON_GROUND, unit="ft")]
    write_file(os.path.join(OUT, "aero/ground_effect.yaml"), "ground_effect", "Ground-proximity factor K of report Figure 6, shared by the lift, drag and pitching-moment increments.", e)


# ---------------------------------------------------------------------------------------------
CL_DRAG = [round(0.2 * i, 1) for i in range(10)]
FLAP5 = [0.0, 20.0, 30.0, 40.0, 50.0]
CD0 = {0: 0.0165, 20: 0.036, 30: 0.055, 40: 0.072, 50: 0.090}
KIND = {0: 0.0566, 20: 0.060, 30: 0.062, 40: 0.064, 50: 0.066}
CLMIN = {0: 0.15, 20: 0.45, 30: 0.55, 40: 0.65, 50: 0.75}
CLBRK = {0: 1.0, 20: 1.35, 30: 1.45, 40: 1.5, 50: 1.55}


def cd_basic(cl, f, le):
    f = int(f)
    cd0 = CD0[f]
    brk = CLBRK[f]
    if f == 0:
        cd0 += 0.005 * le
        brk += 0.2 * le
    else:
        cd0 -= 0.003 * (1 - le)
        brk -= 0.25 * (1 - le)
    return cd0 + KIND[f] * (cl - CLMIN[f]) ** 2 + 0.2 * max(0.0, cl - brk) ** 2


def drag():
    e = []
    e.append(est("cd_basic", "table", "Basic drag coefficient C_D0 versus lift coefficient, trailing-edge flap angle and leading-edge flap (0 retracted, 1 extended).", src(figure=10),
                 basis="Parabolic polar CD = CD0 + k (CL - CLmin)^2 + 0.2 max(0, CL - CLbreak)^2. Clean: CD0 .0165, k = 1/(pi A e) = .0566 with A = b^2/S = 7.035 and e = 0.80, CLmin .15, CLbreak 1.0. Flaps 20/30/40/50: CD0 .036/.055/.072/.090, k .060/.062/.064/.066, CLmin .45/.55/.65/.75, CLbreak 1.35/1.45/1.5/1.55. The flaps-down values assume the leading-edge flaps out (their normal schedule): retracting them takes .003 off CD0 and .25 off CLbreak; extending them flaps-up adds .005 and .2.",
                 reference="public-facts.md section 4 (Roskam Part I Table 3.6: clean CD0 .014-.020, e .80-.85; landing flaps dCD0 .055-.075, e .70-.75); report Table 5",
                 output=dict(name="c_d0", unit="1"),
                 axes=[dict(name="c_l", unit="1", breakpoints=CL_DRAG, extrapolation="linear"), dict(name="flap", unit="deg", breakpoints=FLAP5, extrapolation="clamp"), dict(name="le_flap", unit="1", breakpoints=[0.0, 1.0], extrapolation="clamp")],
                 data=grid(cd_basic, CL_DRAG, FLAP5, [0.0, 1.0])))
    e.append(rep("dcd_mach", "constant", "Drag increment due to Mach number, dC_DM: negligible over the flight regime.", src(table=5, text="This effect is negligible over the flight regime of interest"), value="0.0", unit="1"))
    sig_td = 1.0 - phi(H_WING_ON_GROUND)
    e.append(est("dcd_ground_effect_bar", "table", "Drag increment in ground effect at K = 1, dC_DGE-bar (the model multiplies it by K).", src(figure=11),
                 basis=f"Induced drag in ground effect is sigma times its free-air value (Wetmore-Turner); at touchdown height (wing {H_WING_ON_GROUND} ft) 1 - sigma = {phi(H_WING_ON_GROUND):.3f}, so dCD_GE-bar = -{phi(H_WING_ON_GROUND):.3f} k(dF) CL^2 with k the polar factor of cd_basic. sigma = {sig_td:.3f}.",
                 reference="public-facts.md section 4 (McCormick ground-effect factor); report Figure 11 caption",
                 output=dict(name="dc_d_ge_bar", unit="1"),
                 axes=[dict(name="c_l", unit="1", breakpoints=CL_DRAG, extrapolation="linear"), dict(ref="flap_three", extrapolation="clamp")],
                 data=grid(lambda cl, f: -phi(H_WING_ON_GROUND) * KIND[int(f)] * cl * cl, CL_DRAG, [0.0, 30.0, 50.0])))
    e.append(rep("dcd_airbrake_flaps_up", "table", "Drag increment of either airbrake, flaps up (double for inboard and outboard at the same angle).", src(table=13),
                 basis="Table 13 verbatim for 20, 40 and 60 deg. The 0 deg row (all zero) is added: a closed airbrake adds no drag, and without it the table would give .005 at 0 deg. The 40 deg / CL .8 value .0300 breaks the column's trend (.0165 at CL .6, .0415 at 60 deg); it is kept as printed.",
                 output=dict(name="dc_d_ab", unit="1"),
                 axes=[dict(name="airbrake", unit="deg", breakpoints=[0.0, 20.0, 40.0, 60.0], extrapolation="clamp"), dict(name="c_l", unit="1", breakpoints=[0.0, 0.2, 0.4, 0.6, 0.8], extrapolation="clamp")],
                 data=[["0", "0", "0", "0", "0"], [".0050", ".0055", ".0060", ".0070", ".0082"], [".0116", ".0131", ".0144", ".0165", ".0300"], [".0200", ".0220", ".0245", ".0310", ".0415"]]))
    e.append(est("dcd_airbrake_flaps_down", "table", "Drag increment of either airbrake with flaps down (double for both at the same angle).", src(figure=12),
                 basis="Table 13 at its highest lift coefficient (CL .8: .0082/.0300/.0415 at 20/40/60 deg) scaled to flaps 30 as .010/.024/.040, growing .5 percent per flap degree: the flaps-down wing carries more lift ahead of the spoilers.",
                 reference="report Table 13; public-facts.md section 4", output=dict(name="dc_d_ab", unit="1"),
                 axes=[dict(name="airbrake", unit="deg", breakpoints=[0.0, 20.0, 40.0, 60.0], extrapolation="clamp"), dict(name="flap", unit="deg", breakpoints=[30.0, 40.0, 50.0], extrapolation="clamp")],
                 data=grid(lambda d, f: {0: 0.0, 20: 0.010, 40: 0.024, 60: 0.040}[int(d)] * (1 + 0.005 * (f - 30)), [0.0, 20.0, 40.0, 60.0], [30.0, 40.0, 50.0])))
    e.append(rep("dcd_gear", "constant", "Drag increment of the extended landing gear, dC_DG.", src(table=5, text="dC_DG = .0221 for the flight regime of interest"), value=".0221", unit="1"))
    beta = [-20.0, -15.0, -10.0, -5.0, 0.0, 5.0, 10.0, 15.0, 20.0]
    e.append(rep("dcd_sideslip", "table", "Drag increment due to sideslip and rudder, dC_D_beta.", src(table=14),
                 output=dict(name="dc_d_beta", unit="1"),
                 axes=[dict(name="beta", unit="deg", breakpoints=beta, extrapolation="clamp"), dict(name="rudder", unit="deg", breakpoints=[0.0, 15.0, 25.0], extrapolation="clamp")],
                 data=[[".076", ".09", ".099"], [".041", ".054", ".0625"], [".017", ".027", ".036"], [".004", ".011", ".02"], ["0", ".004", ".0125"], [".004", ".008", ".014"], [".018", ".02", ".023"], [".042", ".04", ".039"], [".076", ".068", ".062"]]))
    write_file(os.path.join(OUT, "aero/drag.yaml"), "drag", "Drag build-up in stability axes (report Table 5): CD = CD0 + dCDM + K dCDGE-bar + dCD_AB + dCDG + dCD_beta.", e)


# ---------------------------------------------------------------------------------------------
ALPHA_CM = [-4.0, 0.0, 4.0, 8.0, 10.0, 12.0, 14.0, 16.0]
CM_C0 = {0: 0.10, 20: 0.040, 30: 0.008, 40: -0.020, 50: -0.046}


def cm_alpha_part(a):
    # slope -0.016/deg to 10 deg, -0.010 from 10 to 12, -0.004 beyond (swept-wing pitch-up)
    if a <= 10:
        return -0.016 * a
    if a <= 12:
        return -0.16 - 0.010 * (a - 10)
    return -0.18 - 0.004 * (a - 12)


def pitch():
    e = []
    e.append(est("cm_basic", "table", "Basic pitching-moment coefficient about the quarter-chord, rigid airplane, stabilizer at -4 deg, C_m0, versus alpha, flap angle and leading-edge flap (0 retracted, 1 extended).", src(figure=13),
                 basis="Cm0 = c0(dF) + m(alpha) + LE term. m(alpha): -.016/deg to 10 deg (static margin about 0.18 against CL_alpha .089/deg), -.010/deg from 10 to 12 deg, -.004/deg beyond (swept-wing pitch-up). c0 = .10/.040/.008/-.020/-.046 at flaps 0/20/30/40/50, set so that the report's own build-up (dCm0, dCm_alpha, Cm_S, dCm_T, dCm_G) trims with the stabilizer near -3 deg in cruise (20,000 ft, M .4), -3.4 deg at flaps 30 / 180 KEAS and -7 deg at flaps 50 / 140 KEAS with the elevator near zero, inside the report's -13 to +1.5 deg travel; the flap increment (-0.146 for flaps 50) is -0.23 per unit of flap lift, typical of double-slotted flaps on a swept wing. Leading-edge flaps off their schedule shift Cm by +/-0.008.",
                 reference="report Tables 4, 6, 10 (trim balance worked from them); public-facts.md section 1 (747 Cm_alpha -1.45/rad at CL 1.76 for spread)",
                 output=dict(name="c_m0", unit="1"),
                 axes=[dict(name="alpha", unit="deg", breakpoints=ALPHA_CM, extrapolation="linear"), dict(name="flap", unit="deg", breakpoints=FLAP5, extrapolation="clamp"), dict(name="le_flap", unit="1", breakpoints=[0.0, 1.0], extrapolation="clamp")],
                 data=grid(lambda a, f, le: CM_C0[int(f)] + cm_alpha_part(a) + (-0.008 * le if f == 0 else 0.008 * (1 - le)), ALPHA_CM, FLAP5, [0.0, 1.0])))
    e.append(rep("dcm0_mach_altitude", "formula", "Deviation of the basic moment coefficient due to Mach and altitude, dC_m0 = .015 ((20,000 - h)/20,000) M.", src(table=6, section="PITCHING MOMENT CHARACTERISTICS"),
                 output=dict(name="dc_m0", unit="1"), inputs=[dict(name="mach", unit="1", range=[0.0, 0.5]), dict(name="h", unit="ft", range=[0.0, 20000.0])],
                 expr="0.015 * ((20000.0 - h) / 20000.0) * mach"))
    e.append(err("dcm_alpha", "formula", "Deviation of the moment-curve slope, dC_m_alpha (multiplies alpha in deg) = (.022M - .0018) - (h/20,000)(.01M - .0005).",
                 src(table=6, section="PITCHING MOMENT CHARACTERISTICS"),
                 dict(readings=["Table 6: (.022M-.0018) - h/20,000 (.01M-.005)", "text: (.022M-.0018) - h/20,000 (.01M-.0005)"], chosen="text: .0005",
                      why="With .0005 the deviation shrinks with altitude at a given Mach (0.007 at sea level, 0.0035 at 20,000 ft for M .4) and nearly vanishes as M goes to 0, as the lift-slope deviation of Table 12 does (an aeroelastic effect that scales with dynamic pressure). With .005 it would grow with altitude and change sign at M 0, which no dynamic-pressure effect does."),
                 output=dict(name="dc_m_alpha", unit="1/deg"), inputs=[dict(name="mach", unit="1", range=[0.0, 0.5]), dict(name="h", unit="ft", range=[0.0, 20000.0])],
                 expr="(0.022 * mach - 0.0018) - (h / 20000.0) * (0.01 * mach - 0.0005)"))
    e.append(err("cm_stabilizer", "formula", "Moment due to stabilizer angle from -4 deg, C_m_SFRL (multiplies S_FRL + 4) = .01M - .03065 per deg.",
                 src(table=6, section="PITCHING MOMENT CHARACTERISTICS"),
                 dict(readings=["Table 6 and text: .01M - .3065", "corrected: .01M - .03065"], chosen=".01M - .03065",
                      why="Off by a factor of ten. The elevator's moment-to-lift ratio is Cm_de/CL_de = -.01352/.0042 = -3.2 chords (a 65 ft tail arm). The stabilizer's lift derivative is .01/deg, so its moment derivative must be about -3.2 x .01 = -.032/deg, and -.03065 matches that (the stabilizer is then 2.3 times as powerful as the elevator, close to its 2.4 times the lift). -.3065 would need a 620 ft tail arm, and a 1 deg trim change would move Cm by ten times the whole elevator's 1 deg effect. The .01M term keeps its printed value (a 13 percent aeroelastic loss at M .4, like the elevator's)."),
                 output=dict(name="c_m_stab", unit="1/deg"), inputs=[dict(name="mach", unit="1", range=[0.0, 0.5])], expr="0.01 * mach - 0.03065"))
    e.append(rep("dcm_elevator", "formula", "Moment increment due to elevator, with static aeroelastic effects, dC_m_de = [-.01352 de + .000003167 de^3][.98 - .000667 (Ve - 100)].", src(table=6, section="PITCHING MOMENT CHARACTERISTICS", text="restricted to -23.5 < de < 15"),
                 output=dict(name="dc_m_de", unit="1"), inputs=[dict(name="elevator", unit="deg", range=[-23.5, 15.0]), dict(name="ve", unit="kt", range=[60.0, 400.0])],
                 expr="(-0.01352 * elevator + 0.000003167 * elevator ** 3) * (0.98 - 0.000667 * (ve - 100.0))"))
    e.append(rep("dcm_cg_shift", "formula", "Moment change per unit cg shift a/c, dC_m(a/c) = [(.068M - .13) - (h/20,000)(.048M - .007)][1 + .156 dF - .00104 dF^2].", src(table=6, section="PITCHING MOMENT CHARACTERISTICS"),
                 output=dict(name="dc_m_cg", unit="1"), inputs=[dict(name="mach", unit="1", range=[0.0, 0.5]), dict(name="h", unit="ft", range=[0.0, 20000.0]), dict(name="flap", unit="deg", range=[0.0, 50.0])],
                 expr="((0.068 * mach - 0.13) - (h / 20000.0) * (0.048 * mach - 0.007)) * (1.0 + 0.156 * flap - 0.00104 * flap ** 2)"))
    e.append(rep("dcm_alpha_cg_shift", "table", "Change of the moment slope with alpha per unit cg shift, dC_m_alpha(a/c) (multiplies (a/c) alpha in deg).", src(table=15),
                 output=dict(name="dc_m_alpha_cg", unit="1/deg"),
                 axes=[dict(name="mach", unit="1", breakpoints=[0.15, 0.2, 0.3, 0.4], extrapolation="clamp"), dict(ref="altitude_table11", extrapolation="clamp")],
                 data=[["-.0862", "-.0877", "-.0885"], ["-.085", "-.0866", "-.088"], ["-.0805", "-.0835", "-.086"], ["-.0756", "-.08", "-.084"]]))
    e.append(err("dcm_ground_effect", "formula", "Moment increment in ground effect (flaps down), dC_m_GE = K (.0208 - .14604 CL + .04476 CL^2).", src(table=6, section="PITCHING MOMENT CHARACTERISTICS"),
                 dict(readings=["Table 6: .14604", "text: .14606"], chosen="Table 6: .14604",
                      why="The readings differ by 2e-5 CL (under 0.003 percent of the term): no physical test separates them. The summary tables are the report's programming reference ('Variables Required for Programming'), so Table 6 is used."),
                 output=dict(name="dc_m_ge", unit="1"), inputs=[dict(name="k_ge", unit="1", range=[0.0, 1.0]), dict(name="c_l", unit="1", range=[0.0, 2.0])],
                 expr="k_ge * (0.0208 - 0.14604 * c_l + 0.04476 * c_l ** 2)"))
    for eid, fig, peak, side in (("dcm_airbrake_inboard_flaps_up", 14, -0.030, "inboard"), ("dcm_airbrake_outboard_flaps_up", 15, 0.012, "outboard")):
        why = ("the inboard spoilers sit ahead of the cg on the swept wing and reduce the downwash at the tail, both nose-down" if side == "inboard"
               else "the outboard spoilers sit aft of the cg on the swept wing: losing lift there pitches nose-up, partly offset by the tail")
        e.append(est(eid, "table", f"Pitching-moment increment of the {side} airbrake, flaps up (either airbrake; double for both).", src(figure=fig),
                     basis=f"{SPOILER_BASIS}; peak {peak} at 60 deg: {why}.", reference=AB_REF, output=dict(name="dc_m_ab", unit="1"),
                     axes=[dict(name="airbrake", unit="deg", breakpoints=AB_DEG, extrapolation="clamp"), dict(name="mach", unit="1", breakpoints=MACH3, extrapolation="clamp"), dict(name="h", unit="ft", breakpoints=ALT3, extrapolation="clamp")],
                     data=grid(lambda d, m, h, p=peak: p * SPOILER_SHAPE[int(d)] * aeroelastic(m, h), AB_DEG, MACH3, ALT3)))
    e.append(est("dcm_airbrake_flaps_down", "table", "Pitching-moment increment of the airbrakes, flaps down, versus airbrake angle (linear interpolation to the flaps-up data is allowed by the report).", src(figure=16),
                 basis="S(d) as for Figures 14-15 with peak -0.020 at 60 deg: with flaps down the spoilers also reduce the flap's aft load, a smaller net nose-down moment than flaps up inboard.",
                 reference=AB_REF, output=dict(name="dc_m_ab", unit="1"),
                 axes=[dict(name="airbrake", unit="deg", breakpoints=AB_DEG, extrapolation="clamp")], data=[r6(-0.020 * SPOILER_SHAPE[int(d)]) for d in AB_DEG]))
    e.append(rep("dcm_gear", "formula", "Moment increment due to landing gear, dC_mG = .014 - .0003 dF.", src(table=6, section="PITCHING MOMENT CHARACTERISTICS"),
                 output=dict(name="dc_m_g", unit="1"), inputs=[dict(name="flap", unit="deg", range=[0.0, 50.0])], expr="0.014 - 0.0003 * flap"))
    e.append(rep("cm_alpha_dot", "formula", "Moment due to alpha-dot, C_m_alpha-dot = -.096 + .04 ((20,000 - h)/20,000) M, per deg (used as (c/2V) C_m_alpha-dot alpha-dot).", src(table=6, section="PITCHING MOMENT CHARACTERISTICS"),
                 output=dict(name="c_m_alpha_dot", unit="1/deg"), inputs=[dict(name="mach", unit="1", range=[0.0, 0.5]), dict(name="h", unit="ft", range=[0.0, 20000.0])],
                 expr="-0.096 + 0.04 * ((20000.0 - h) / 20000.0) * mach"))
    e.append(rep("cm_theta_dot", "formula", "Moment due to theta-dot (pitch damping), C_m_theta-dot = -.25 + [.04 + ((20,000 - h)/20,000)(.064)] M, per deg.", src(table=6, section="PITCHING MOMENT CHARACTERISTICS"),
                 output=dict(name="c_m_theta_dot", unit="1/deg"), inputs=[dict(name="mach", unit="1", range=[0.0, 0.5]), dict(name="h", unit="ft", range=[0.0, 20000.0])],
                 expr="-0.25 + (0.04 + ((20000.0 - h) / 20000.0) * 0.064) * mach"))
    e.append(rep("dcm_thrust", "formula", "Moment increment due to engine thrust, dC_mT = .0321 (T1 + T4)/Ve^2 + .0462 (T2 + T3)/Ve^2 (it already holds the thrust-line moment: do not add T l_E again).", src(table=6, section="PITCHING MOMENT CHARACTERISTICS"),
                 basis="The coefficients carry units of kt^2/lbf. As a check, .0321 and .0462 equal z 295/(S c) with z = 5.3 and 7.7 ft: outboard and inboard thrust lines below the cg (wing dihedral lifts the outboard pods).",
                 output=dict(name="dc_m_t", unit="1"),
                 inputs=[dict(name="t1", unit="lbf", range=[0.0, 20000.0]), dict(name="t2", unit="lbf", range=[0.0, 20000.0]), dict(name="t3", unit="lbf", range=[0.0, 20000.0]), dict(name="t4", unit="lbf", range=[0.0, 20000.0]), dict(name="ve", unit="kt", range=[60.0, 400.0])],
                 expr="0.0321 * (t1 + t4) / ve ** 2 + 0.0462 * (t2 + t3) / ve ** 2"))
    write_file(os.path.join(OUT, "aero/pitch.yaml"), "pitch",
               "Pitching-moment build-up about the quarter-chord in stability axes (report Table 6): Cm = Cm0 + dCm0 + dCm_alpha alpha + Cm_S (S_FRL + 4) + dCm_de + dCm(a/c) (a/c) + dCm_alpha(a/c) (a/c) alpha + dCm_GE + dCm_AB + dCm_G + (c/2V) Cm_alpha-dot alpha-dot + (c/2V) Cm_theta-dot theta-dot + dCm_T.", e)


# ---------------------------------------------------------------------------------------------
CL5 = [0.0, 0.4, 0.8, 1.2, 1.6]
F3 = [0.0, 30.0, 50.0]
BETA9 = [-20.0, -15.0, -10.0, -5.0, 0.0, 5.0, 10.0, 15.0, 20.0]
LAT_REF = "public-facts.md section 1 (747 power approach: Clb -.281, Clp -.502, Clr .195, Cnb .184, Cnp -.222, Cnr -.36, CYb -1.08 per rad; FlightGear 707: CYb -1, Clb -.1, Cnb .12, Cnr -.15 per rad); report Tables 7-9"


def roll():
    e = []
    e.append(est("cl_sideslip", "table", "Rolling-moment coefficient due to sideslip (the contribution itself, not a slope) versus beta, CL and flap angle.", src(figure=17),
                 basis="Cl = clb beta (1 - .12 (beta/15)^2), clb = -(.0011 + .0018 CL)(1 - .003 dF) per deg: swept-wing dihedral effect growing with CL (-.135/rad at cruise CL .7, -.19/rad at approach CL 1.2, between the 707 hobby model and the 747 approach set), reduced by flap inboard loading, softening at large sideslip.",
                 reference=LAT_REF, output=dict(name="c_l_beta", unit="1"),
                 axes=[dict(name="beta", unit="deg", breakpoints=BETA9, extrapolation="linear"), dict(ref="cl_lateral", extrapolation="clamp"), dict(ref="flap_three", extrapolation="clamp")],
                 data=grid(lambda b, cl, f: -(0.0011 + 0.0018 * cl) * (1 - 0.003 * f) * b * (1 - 0.12 * (b / 15) ** 2), BETA9, CL5, F3)))
    e.append(rep("cl_roll_rate", "formula", "Roll damping C_l_phi-dot = (.000372 Ve - .436)/57.3 per deg (used as (b/2V) C_l_phi-dot phi-dot).", src(table=7, section="ROLLING MOMENT CHARACTERISTICS"),
                 output=dict(name="c_l_p", unit="1/deg"), inputs=[dict(name="ve", unit="kt", range=[60.0, 400.0])], expr="(0.000372 * ve - 0.436) / 57.3"))
    e.append(rep("cl_yaw_rate", "formula", "Roll due to yaw rate C_l_psi-dot = (.054 + .230 CL + .0005 dF)/57.3 per deg.", src(table=7, section="ROLLING MOMENT CHARACTERISTICS"),
                 output=dict(name="c_l_r", unit="1/deg"), inputs=[dict(name="c_l", unit="1", range=[0.0, 2.0]), dict(name="flap", unit="deg", range=[0.0, 50.0])], expr="(0.054 + 0.230 * c_l + 0.0005 * flap) / 57.3"))
    SPS = [0.0, 5.0, 10.0, 15.0, 20.0, 30.0, 40.0]
    shape = dict(zip(SPS, [0.0, 0.06, 0.2, 0.38, 0.55, 0.8, 1.0]))
    peak = {0.0: 0.016, 30.0: 0.022, 50.0: 0.025}
    e.append(est("dcl_spoiler_bar", "table", "Rigid spoiler rolling-moment increment dC_l_s-bar (spoiler up on the right wing gives positive, right-wing-down roll) versus spoiler angle and flap angle; the model multiplies it by the aeroelastic ratio of Figure 21.", src(figure="18, 19, 20"),
                 basis="Cl = peak(dF) shape(ds); shape = 0, .06, .20, .38, .55, .80, 1.0 at 0, 5, 10, 15, 20, 30, 40 deg (spoiler dead zone, then saturation); peak .016 flaps up (alpha 1.6 deg), .022 flaps 30, .025 flaps 50, about twice the full inboard-aileron roll power (.00058/deg x 15 deg), as on jets where spoilers carry high-speed roll control. Mach dependence of Figure 18 is folded into the aeroelastic ratio.",
                 reference="report Table 7 (aileron derivatives for scale); public-facts.md section 9 (no peer spoiler data found)",
                 output=dict(name="dc_l_s_bar", unit="1"),
                 axes=[dict(name="spoiler", unit="deg", breakpoints=SPS, extrapolation="clamp"), dict(ref="flap_three", extrapolation="clamp")],
                 data=grid(lambda s, f: peak[f] * shape[s], SPS, F3)))
    VE = [100.0, 150.0, 200.0, 250.0, 300.0, 350.0, 400.0]
    e.append(est("spoiler_aeroelastic_ratio", "table", "Spoiler aeroelastic effect R_e/R_r (elastic to rigid effectiveness) versus equivalent airspeed and altitude.", src(figure=21),
                 basis="R = max(0.3, 1 - 4.5e-6 (Ve^2 - 100^2)(1 + 0.1 h/20,000)): wing twist under spoiler load grows with dynamic pressure (Ve^2); altitude adds a small Mach effect. Gives .84 at 200 KEAS and .64 at 300 KEAS at sea level, between the report's own inboard-aileron ratio (.91 - .00185 Ve: .54 at 200 KEAS) and rigid.",
                 reference="report Table 7 ((R_e/R_r)_i and (R_e/R_r)_o formulas, for scale)", output=dict(name="re_rr_spoiler", unit="1"),
                 axes=[dict(name="ve", unit="kt", breakpoints=VE, extrapolation="clamp"), dict(ref="altitude_table11", extrapolation="clamp")],
                 data=grid(lambda v, h: max(0.3, 1 - 4.5e-6 * (v * v - 1e4) * (1 + 0.1 * h / 20000)), VE, ALT3)))
    e.append(rep("cl_aileron_inboard", "formula", "Inboard-aileron roll power C_l_dai, per deg: [.00058 + .0000108 dF][1 - .1087 CL] for 0 <= CL <= .92, [.00058 + .0000108 dF][.9 - 2.5 (CL - .92)] for .92 <= CL <= 1.2.", src(table=7, section="ROLLING MOMENT CHARACTERISTICS"),
                 basis="Lift coefficient is clamped to the stated 0-1.2 range (the second branch would reverse sign beyond CL 1.28).",
                 output=dict(name="c_l_dai", unit="1/deg"), inputs=[dict(name="c_l", unit="1", range=[0.0, 1.2]), dict(name="flap", unit="deg", range=[0.0, 50.0])],
                 piecewise=dict(on="c_l", extrapolation="clamp", branches=[(0.0, 0.92, "(0.00058 + 0.0000108 * flap) * (1.0 - 0.1087 * c_l)"), (0.92, 1.2, "(0.00058 + 0.0000108 * flap) * (0.9 - 2.5 * (c_l - 0.92))")])))
    e.append(rep("aileron_aeroelastic_inboard", "formula", "Inboard-aileron aeroelastic ratio (R_e/R_r)_i = .91 - .00185 Ve.", src(table=7, section="ROLLING MOMENT CHARACTERISTICS"),
                 output=dict(name="re_rr_i", unit="1"), inputs=[dict(name="ve", unit="kt", range=[60.0, 400.0])], expr="0.91 - 0.00185 * ve"))
    e.append(rep("cl_aileron_outboard", "formula", "Outboard-aileron roll power C_l_dao, per deg: .00145 for 0 <= CL <= 1.05, .00145 [1 - .878 (CL - 1.05)] for 1.05 <= CL <= 1.75.", src(table=7, section="ROLLING MOMENT CHARACTERISTICS"),
                 output=dict(name="c_l_dao", unit="1/deg"), inputs=[dict(name="c_l", unit="1", range=[0.0, 1.75])],
                 piecewise=dict(on="c_l", extrapolation="clamp", branches=[(0.0, 1.05, "0.00145"), (1.05, 1.75, "0.00145 * (1.0 - 0.878 * (c_l - 1.05))")])))
    e.append(rep("aileron_aeroelastic_outboard", "formula", "Outboard-aileron aeroelastic ratio (R_e/R_r)_o = .865 - .00315 Ve.", src(table=7, section="ROLLING MOMENT CHARACTERISTICS"),
                 output=dict(name="re_rr_o", unit="1"), inputs=[dict(name="ve", unit="kt", range=[60.0, 400.0])], expr="0.865 - 0.00315 * ve"))
    e.append(rep("aileron_outboard_ratio", "formula", "Outboard to inboard aileron deflection ratio da_o/da_i: .05 dF for dF <= 20 deg, 1 + .011 (dF - 20) for 20 <= dF <= 50 deg (locked at flaps up).", src(table=7, figure=50, section="ROLLING MOMENT CHARACTERISTICS"),
                 output=dict(name="dao_per_dai", unit="1"), inputs=[dict(name="flap", unit="deg", range=[0.0, 50.0])],
                 piecewise=dict(on="flap", extrapolation="clamp", branches=[(0.0, 20.0, "0.05 * flap"), (20.0, 50.0, "1.0 + 0.011 * (flap - 20.0)")])))
    e.append(err("cl_rudder", "formula", "Roll due to rudder C_l_dr = .00065 + .000006 dF - .0004 CL, per deg (rudder up to 11 deg).", src(table=7, section="ROLLING MOMENT CHARACTERISTICS"),
                 dict(readings=["Table 7: .00065 + .000006 dF + .0004 CL", "text: .00065 + .000006 dF - .0004 CL"], chosen="text: - .0004 CL",
                      why="The rudder's side force acts about 20 ft above the roll axis (C_l_dr/C_Y_dr = .165 b). In stability axes that height shrinks as alpha, and with it CL, grows: the fin sits aft of the cg, so rotating the x-axis nose-up by alpha brings it toward the fin's centre of pressure. The rolling moment per rudder degree must therefore fall with CL, which is the text's minus sign."),
                 output=dict(name="c_l_dr", unit="1/deg"), inputs=[dict(name="flap", unit="deg", range=[0.0, 50.0]), dict(name="c_l", unit="1", range=[0.0, 2.0])], expr="0.00065 + 0.000006 * flap - 0.0004 * c_l"))
    write_file(os.path.join(OUT, "aero/roll.yaml"), "roll",
               "Rolling-moment build-up in stability axes (report Table 7): Cl = Cl_beta(beta) + (b/2V) Cl_phi-dot phi-dot + (b/2V) Cl_psi-dot psi-dot + (Re/Rr) dCl_s-bar + (Re/Rr)_i Cl_dai dai + (Re/Rr)_o Cl_dao dao + Cl_dr dr. Sign: positive rolling moment is right wing down; positive aileron, spoiler and wheel roll right (report: + wheel is right wheel motion and Cl_dai > 0).", e)


def side():
    e = []
    e.append(est("cy_sideslip", "table", "Side-force derivative C_Y_beta (multiplies beta in deg) versus CL and flap angle.", src(figure=22),
                 basis="CY_beta = -(.0125 + .001 CL)(1 + .001 dF) per deg (-.72/rad at cruise): fuselage plus fin of a 707-class body, between the FlightGear 707 (-1/rad) and scaled from the 747 (-1.08/rad with a much larger body).",
                 reference=LAT_REF, output=dict(name="c_y_beta", unit="1/deg"), axes=[dict(ref="cl_lateral", extrapolation="clamp"), dict(ref="flap_three", extrapolation="clamp")],
                 data=grid(lambda cl, f: -(0.0125 + 0.001 * cl) * (1 + 0.001 * f), CL5, F3)))
    M2, H2 = [0.2, 0.4], [0.0, 20000.0]
    e.append(est("cy_roll_rate", "table", "Side force due to roll rate C_Y_phi-dot, per deg (used as (b/2V) C_Y_phi-dot phi-dot), versus CL, flap angle, Mach and altitude.", src(figure=23),
                 basis="CY_p = (-.05 + .25 CL)(1 - .0004 q)/57.3 per deg with q = 0.7 p(h) M^2: the fin's side force from roll rate, turning positive with alpha as the fin moves below the stability x-axis' line of flight; mildly reduced by fin aeroelasticity at high q. Magnitude like the 747 set (0/rad) to the DATCOM fin estimate (about .2/rad).",
                 reference=LAT_REF, output=dict(name="c_y_p", unit="1/deg"),
                 axes=[dict(ref="cl_lateral", extrapolation="clamp"), dict(ref="flap_three", extrapolation="clamp"), dict(name="mach", unit="1", breakpoints=M2, extrapolation="clamp"), dict(name="h", unit="ft", breakpoints=H2, extrapolation="clamp")],
                 data=grid(lambda cl, f, m, h: (-0.05 + 0.25 * cl) * (1 - 0.0004 * qbar(m, h)) / 57.3, CL5, F3, M2, H2)))
    e.append(est("cy_yaw_rate", "table", "Side force due to yaw rate C_Y_psi-dot, per deg (used as (b/2V) C_Y_psi-dot psi-dot), versus CL.", src(figure=24),
                 basis="CY_r = (.22 + .05 CL)/57.3 per deg: fin lift from the yaw-rate-induced sideslip at the fin, CY_r = -2 (l_v/b) CY_beta,fin with l_v/b = .41 (from the report's Cn_dr/CY_dr) and CY_beta,fin about -.27/rad.",
                 reference="report Table 9 (Cn_dr/CY_dr = -.41 b gives the fin arm); " + LAT_REF, output=dict(name="c_y_r", unit="1/deg"),
                 axes=[dict(ref="cl_lateral", extrapolation="clamp")], data=[r6((0.22 + 0.05 * cl) / 57.3) for cl in CL5]))
    e.append(est("cy_wheel", "table", "Side force due to lateral control C_Y_dw, per deg of wheel, versus CL and flap angle.", src(figure=25),
                 basis="Small: spoiler and aileron side forces about 1e-5 per wheel degree (0.001 at full wheel), growing with CL and flaps as spoiler drag asymmetry grows.",
                 reference="report Table 8 (aileron side force negligible)", output=dict(name="c_y_dw", unit="1/deg"),
                 axes=[dict(ref="cl_lateral", extrapolation="clamp"), dict(ref="flap_three", extrapolation="clamp")],
                 data=grid(lambda cl, f: 0.000006 * (1 + cl) * (1 + 0.004 * f), CL5, F3)))
    e.append(rep("dcy_aileron", "constant", "Side force due to aileron, dC_Y_da: negligible over the flight regime.", src(table=8, section="SIDE FORCE CHARACTERISTICS"), value="0.0", unit="1/deg"))
    e.append(rep("cy_rudder", "constant", "Side force due to rudder C_Y_dr, per deg (positive rudder gives positive side force).", src(table=8, section="SIDE FORCE CHARACTERISTICS", text="C_Ydr = .00394 over the flight regime of interest"), value=".00394", unit="1/deg"))
    write_file(os.path.join(OUT, "aero/side.yaml"), "side",
               "Side-force build-up in stability axes (report text): CY = CY_beta beta + (b/2V) CY_phi-dot phi-dot + (b/2V) CY_psi-dot psi-dot + CY_dw dw + dCY_da da + CY_dr dr. Table 8 as extracted lists a C_Y_beta-dot row the text does not have and shifts the values by one row; the text's assignment (Figures 22-25 to beta, phi-dot, psi-dot, dw) is used.", e)


def yaw():
    e = []
    G2 = [0.0, 1.0]
    e.append(est("cn_sideslip", "table", "Directional stability derivative C_n_beta (multiplies beta in deg) versus CL, flap angle and gear (0 up, 1 down).", src(figure=26),
                 basis="Cn_beta = (.0020 - .0003 CL)(1 - .002 dF) - .0001 gear per deg (.11/rad at cruise): fin arm .41 b (report Cn_dr/CY_dr) with fuselage destabilising; flaps and gear reduce it slightly (side area ahead of the cg, wake at the fin). Between the FlightGear 707 (.12/rad) and the 747 approach set (.184/rad).",
                 reference=LAT_REF, output=dict(name="c_n_beta", unit="1/deg"),
                 axes=[dict(ref="cl_lateral", extrapolation="clamp"), dict(ref="flap_three", extrapolation="clamp"), dict(name="gear", unit="1", breakpoints=G2, extrapolation="clamp")],
                 data=grid(lambda cl, f, g: (0.0020 - 0.0003 * cl) * (1 - 0.002 * f) - 0.0001 * g, CL5, F3, G2)))
    e.append(rep("cn_sideslip_rate", "constant", "Yaw due to sideslip rate C_n_beta-dot, per deg (used as (b/2V) C_n_beta-dot beta-dot).", src(table=9, section="YAWING MOMENT CHARACTERISTICS"), value=".0003", unit="1/deg"))
    e.append(est("cn_roll_rate", "table", "Yaw due to roll rate C_n_phi-dot, per deg (used as (b/2V) C_n_phi-dot phi-dot), versus CL and flap angle.", src(figure=27),
                 basis="Cn_p = -(.02 + .10 CL)(1 + .004 dF)/57.3 per deg: wing adverse yaw -CL/8 per rad (strip theory, reduced by the fin's favourable part), stronger with flaps. -.22/rad at CL 1.76 in the 747 set for comparison.",
                 reference=LAT_REF, output=dict(name="c_n_p", unit="1/deg"), axes=[dict(ref="cl_lateral", extrapolation="clamp"), dict(ref="flap_three", extrapolation="clamp")],
                 data=grid(lambda cl, f: -(0.02 + 0.10 * cl) * (1 + 0.004 * f) / 57.3, CL5, F3)))
    e.append(est("cn_yaw_rate", "table", "Yaw damping C_n_psi-dot, per deg (used as (b/2V) C_n_psi-dot psi-dot), versus CL and flap angle.", src(figure=28),
                 basis="Cn_r = -(.16 + .04 CL^2)(1 + .002 dF)/57.3 per deg: fin damping -2 (l_v/b)^2 CY_beta,fin plus wing profile and induced parts growing with CL^2. FlightGear 707 -.15/rad, 747 approach -.36/rad.",
                 reference=LAT_REF, output=dict(name="c_n_r", unit="1/deg"), axes=[dict(ref="cl_lateral", extrapolation="clamp"), dict(ref="flap_three", extrapolation="clamp")],
                 data=grid(lambda cl, f: -(0.16 + 0.04 * cl * cl) * (1 + 0.002 * f) / 57.3, CL5, F3)))
    e.append(rep("cn_rudder", "constant", "Yaw due to rudder C_n_dr, per deg (positive rudder yaws nose left).", src(table=9, section="YAWING MOMENT CHARACTERISTICS"), value="-.001625", unit="1/deg"))
    e.append(est("cn_wheel", "table", "Yaw due to lateral control C_n_dw, per deg of wheel, versus CL and flap angle.", src(figure=29),
                 basis="Net adverse yaw of ailerons (Cn_da about -.1 CL Cl_da) partly cancelled by proverse spoiler yaw: -(4 CL - 1) 1e-6 (1 + .005 dF) per wheel degree, with wheel-to-inboard-aileron gearing .2 deg/deg (report Table 17: .366 x .56).",
                 reference="report Tables 7, 17; " + LAT_REF, output=dict(name="c_n_dw", unit="1/deg"),
                 axes=[dict(ref="cl_lateral", extrapolation="clamp"), dict(ref="flap_three", extrapolation="clamp")],
                 data=grid(lambda cl, f: -(4 * cl - 1) * 1e-6 * (1 + 0.005 * f), CL5, F3)))
    write_file(os.path.join(OUT, "aero/yaw.yaml"), "yaw",
               "Yawing-moment build-up in stability axes (report Table 9): Cn = Cn_beta beta + (b/2V) Cn_beta-dot beta-dot + (b/2V) Cn_phi-dot phi-dot + (b/2V) Cn_psi-dot psi-dot + Cn_dr dr + Cn_dw dw.", e)


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--out", required=True, help="directory to write into (never tables/ itself once it exists)")
    a = ap.parse_args()
    OUT = a.out
    for d in ("aero",):
        os.makedirs(os.path.join(OUT, d), exist_ok=True)
    lift(); ground_effect(); drag(); pitch(); roll(); side(); yaw()
    import transcription_systems
    transcription_systems.write_all(OUT)
