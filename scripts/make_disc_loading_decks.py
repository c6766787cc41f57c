#!/usr/bin/env python3
"""Write the Table VII disc-loading decks examples/d270a/disc_loading_12/ and disc_loading_20/aircraft.yaml.

Each deck is a derived aircraft file: it names the D270A deck (examples/d270a/aircraft.yaml, DL 16.8) as its
base and overrides what Table VII (AFFDL-TR-71-7 l. 3135-3151) changes, as tabulated, plus a documented
scaling of what the table does not give (docs/THEORY.md, Disc-loading family). Run from the repository root:
    python3 scripts/make_disc_loading_decks.py          # prints the factors and the case values
    python3 scripts/make_disc_loading_decks.py --write  # (re)writes the two aircraft files
"""
import sys

# Table VII (l. 3135-3151): DL psf, gross weight lb, rotor radius ft, blade chord in, wing span ft, wing area
# ft^2, wing root and tip stiffness lb-in^2, rotor, pylon and wing weights lb (whole aircraft: two of each).
TABLE_VII = {
    12.0: dict(gw=82500, radius_ft=33.0, chord=30.3, span_ft=80.25, area=1101, ei_root=133e9, ei_tip=15.6e9,
               rotor=9005, pylon=4601, wing=8016),
    16.8: dict(gw=66000, radius_ft=25.0, chord=40.0, span_ft=64.25, area=706, ei_root=68e9, ei_tip=10e9,
               rotor=7521, pylon=3849, wing=5137),
    20.0: dict(gw=69300, radius_ft=23.5, chord=42.5, span_ft=61.25, area=641, ei_root=65e9, ei_tip=10e9,
               rotor=7819, pylon=4002, wing=4963),
}
LOCK_REPORT = {12.0: 8.7, 16.8: 6.2, 20.0: 5.0}  # l. 3113
LOCK_COMPUTED = {12.0: 5.357, 16.8: 4.860, 20.0: 4.389}  # `featherfold show` (sea level, a 5.7): 4.860 x kappa lambda / mu

# The D270A deck's values that the scaling starts from (examples/d270a/aircraft.yaml).
BASE = dict(wing_length=387.36, gj_root=4.027e10, gj_tip=2.014e10, wpl_root=7.89, wpl_tip=5.38, cg_root=-15.7,
            cg_tip=-10.7, ti_root=36.5, ti_tip=11.6, chord_root=157.0, chord_tip=107.0, engine_spans=(174.3, 271.2),
            engine_weight=1100, engine_cg=30.0, fuselage_weight=45093, fuselage_pitch=7.27e6, fuselage_roll=2.69e5,
            blade_outboard_of_fold=577.4, rpm=225.0, stability_rpm=(225, 262, 298), locked_rpm=(0, 25, 100, 200, 300),
            shaft_inertia=5.0e4, strip_chord=157.0, strip_tip_chord=107.0, strip_ac=5.35)


def g(x):
    """Six significant digits, as typed in the decks."""
    return float(f"{x:.6g}")


def factors(dl):
    b, t = TABLE_VII[16.8], TABLE_VII[dl]
    lam = t["radius_ft"] / b["radius_ft"]  # rotor length scale
    kap = t["chord"] / b["chord"]  # blade chord scale
    sig = t["span_ft"] / b["span_ft"]  # wing length scale (the planform is similar: aspect ratio 5.85 in all three)
    wr = t["rotor"] / b["rotor"]  # rotor group weight ratio
    mu = wr / lam  # blade weight per length: blades the same share of the rotor group
    muw = (t["wing"] / b["wing"]) / sig  # wing weight per length
    return dict(lam=lam, kap=kap, sig=sig, wr=wr, mu=mu, muw=muw, wp=t["pylon"] / b["pylon"],
                chord_area=(t["area"] / t["span_ft"]) / (b["area"] / b["span_ft"]))


def deck(dl):
    t, f, B = TABLE_VII[dl], factors(dl), BASE
    lam, kap, sig, mu, muw = f["lam"], f["kap"], f["sig"], f["mu"], f["muw"]
    L = g(B["wing_length"] * sig)
    gj_r, gj_t = g(B["gj_root"] * t["ei_root"] / 68e9), g(B["gj_tip"] * t["ei_tip"] / 10e9)
    rows = [[0.0, t["ei_root"], 4 * t["ei_root"], gj_r, g(B["wpl_root"] * muw), g(B["cg_root"] * sig),
             g(B["ti_root"] * muw * sig**2), g(B["chord_root"] * sig), 0.30, 0.15],
            [L, t["ei_tip"], 4 * t["ei_tip"], gj_t, g(B["wpl_tip"] * muw), g(B["cg_tip"] * sig),
             g(B["ti_tip"] * muw * sig**2), g(B["chord_tip"] * sig), 0.30, 0.15]]
    rotor_side = t["rotor"] / 2
    others = t["wing"] / 2 + t["pylon"] / 2 + rotor_side + 2 * B["engine_weight"]
    fuselage = t["gw"] - 2 * others
    fus_ratio = fuselage / B["fuselage_weight"]
    hub = rotor_side - 3 * B["blade_outboard_of_fold"] * mu * lam
    case = dict(rpm=g(B["rpm"] / lam), stability_rpm=[g(r / lam) for r in B["stability_rpm"]],
                locked_rpm=[g(r / lam) for r in B["locked_rpm"]], shaft_inertia=g(B["shaft_inertia"] * mu * lam**3),
                strip_chord=g(B["strip_chord"] * sig), strip_tip_chord=g(B["strip_tip_chord"] * sig),
                strip_ac=g(B["strip_ac"] * sig), tip_span=L)
    return dict(rows=rows, L=L, fuselage=fuselage, fus_ratio=fus_ratio, hub=hub, case=case, f=f, t=t)


def fmt_row(r):
    return "[" + ", ".join(f"{v:.6g}" if isinstance(v, float) and abs(v) < 1e6 else f"{v:.4g}" for v in r) + "]"


def text(dl):
    d = deck(dl)
    t, f, c = d["t"], d["f"], d["case"]
    lam, kap, sig, mu = f["lam"], f["kap"], f["sig"], f["mu"]
    name = f"{dl:g}"
    s = f"""# The D270A family at disc loading {name} psf (AFFDL-TR-71-7 IV.B.1, Table VII l. 3135-3151), a derived aircraft
# file: examples/d270a/aircraft.yaml (the D270A, DL 16.8: every source and assumption in its header) with the
# overrides below. Written by scripts/make_disc_loading_decks.py (change it there); the scaling is documented
# in docs/THEORY.md (Disc-loading family). Line numbers refer to shared/reference/AFFDL-TR-71-7-vol1.txt.
#
# FROM TABLE VII (used as tabulated): gross weight {t['gw']} lb (rotor.design_gross_weight, two rotors);
#   rotor radius {t['radius_ft']:g} ft; blade chord {t['chord']:g} in; wing span {t['span_ft']:g} ft between rotor
#   centrelines (wing area {t['area']} ft^2: mean chord {f['chord_area']:.4f} x the D270A's, the span ratio
#   {sig:.4f} within 0.2 %: the planform is similar, aspect ratio 5.85 in all three); wing root and tip beamwise
#   stiffness {t['ei_root']:.4g} and {t['ei_tip']:.4g} lb-in^2; rotor, pylon and wing weights {t['rotor']}, {t['pylon']},
#   {t['wing']} lb, whole-aircraft values as the D270A deck reads them (per side {t['rotor']/2:g}, {t['pylon']/2:g}, {t['wing']/2:g}).
# SCALED (Table VII does not give it; "design factors such as placement of the blade natural frequencies were
#   the same regardless of disc loading", l. 3109). Scales: rotor lambda = R / 25 ft = {lam:.5f}, blade chord
#   kappa = c / 40 in = {kap:.5f}, wing sigma = span / 64.25 ft = {sig:.5f}. Same tip speed (589 ft/s at the D270A's
#   225 rpm), so Omega ~ 1/lambda.
#   Blade: weight per length x mu = (rotor weight ratio {f['wr']:.5f}) / lambda = {mu:.5f} (the blades keep their
#     62 % share of the rotor group); EI_flap, EI_lag x mu lambda^2 (bending frequencies per rev kept: EI / (m R^4
#     Omega^2) fixed at a fixed tip speed); chord, cg offset and torsional gyration radius x kappa; GJ x mu
#     kappa^2 (torsion per rev kept); pitch control stiffness x mu kappa^2 / lambda (the control-system torsion
#     mode at 4.5/rev kept); hub restraint x mu lambda (the gimbal's flap frequency per rev kept); twist,
#     stations (fractions of R), elastic axis, precone and delta-3 unchanged. Lock number x kappa lambda / mu
#     = {kap*lam/mu:.4f} (kappa lambda = {kap*lam:.4f}: the blade area N c R is the same in the three designs).
#   Wing: length (elastic axis) x sigma = {d['L']:g} in; chord, cg offset, conversion-axis offset and engine
#     positions x sigma; GJ / EI_beam of the D270A kept at the root and at the tip (a torque box of the same
#     proportions: GJ {d['rows'][0][3]:.4g} and {d['rows'][1][3]:.4g} lb-in^2); EI_chord = 4 EI_beam as the D270A; weight per length
#     x (wing weight ratio) / sigma = {f['muw']:.5f}, proportional to the chord; torsional inertia per length
#     x that / sigma^2 (radius of gyration 0.25 chord); engines as the D270A's (two of 1100 lb per side).
#   Pylon: weight as tabulated; cg offset 30 in and radius of gyration 40 in x lambda (the pylon carries the
#     rotor); mast length (conversion axis to flap axis) x lambda (wing-rotor spacing / R kept).
#   Rotor group: weight as tabulated; diametral inertia x mu lambda^3 (half the blades' polar inertia).
#   Fuselage: the rest of the gross weight, {d['fuselage']:g} lb; its length kept (same payload): inertias x weight
#     ratio {d['fus_ratio']:.5f}.
#   Folding structure: hub weight = rotor group per side - three blades outboard of the fold hinge (577.4 lb
#     x mu lambda) = {d['hub']:.1f} lb; fold hinge radius x lambda; fold spring and mast torsion spring x mu lambda
#     (their frequencies per rev kept: mast GJ x mu lambda^2 over the lambda-longer mast).
# CASE VALUES (not in an aircraft file; the studies of examples/d270a/studies/ type them per deck): rotor speed
#   {c['rpm']:g} rpm (the D270A's 225 at the same tip speed), stability rotor speeds {', '.join(f'{r:g}' for r in c['stability_rpm'])}
#   (the D270A's 225, 262, 298) and, locked, {', '.join(f'{r:g}' for r in c['locked_rpm'])}; wing tip at span {d['L']:g} in.
# FEATHER-STOP HARDWARE (below): drive shaft inertia {c['shaft_inertia']:g} lbf*s^2*in (x mu lambda^3: 10 % of the blades'
#   polar inertia); wing strips chord {c['strip_chord']:g} -> {c['strip_tip_chord']:g} in (the airframe wing's chords),
#   aerodynamic centre {c['strip_ac']:g} in ahead of the elastic axis (airframe.wing.strip_ac_offset x sigma).
# LOCK NUMBER: {LOCK_COMPUTED[dl]:.3f} (`featherfold show`, sea level, a 5.7 /rad; the D270A deck's 4.860 x {kap*lam/mu:.4f}); report
#   {LOCK_REPORT[dl]:.1f} (l. 3113; its D270A 6.2): the report's ratio would need blade weight per length x
#   {kap*lam*LOCK_REPORT[16.8]/LOCK_REPORT[dl]:.4f} instead of x {mu:.4f} (docs/VALIDATION.md, Rotor summary quantities).
units: in-lbf-s
title: D270A family, disc loading {name} psf (Table VII), derived
aircraft: ../aircraft.yaml
overrides:
  rotor.radius: {g(300.0 * lam)}
  rotor.design_gross_weight: {t['gw']}
  rotor.hub_restraint: {{scale: {g(mu * lam)}}}                 # mu lambda
  rotor.pitch_control_stiffness: {{scale: {g(mu * kap**2 / lam)}}}       # mu kappa^2 / lambda (also folding's outboard spring)
  rotor.blade.sections.weight_per_length: {{scale: {g(mu)}}}   # mu
  rotor.blade.sections.ei_flap: {{scale: {g(mu * lam**2)}}}              # mu lambda^2
  rotor.blade.sections.ei_lag: {{scale: {g(mu * lam**2)}}}
  rotor.blade.sections.gj: {{scale: {g(mu * kap**2)}}}                  # mu kappa^2
  rotor.blade.sections.torsional_gyration_radius: {{scale: {g(kap)}}}  # kappa
  rotor.blade.sections.cg_offset: {{scale: {g(kap)}}}
  rotor.blade.sections.chord: {{scale: {g(kap)}}}
  airframe.name: D270A family (DL {name}), symmetric
  airframe.wing.length: {d['L']:g}                       # sigma x 387.36 (also the folding wing)
  airframe.wing.sections:                        # also the folding wing (one table, aliased in the base)
    columns: [span, ei_beam, ei_chord, gj, weight_per_length, cg_offset, torsional_inertia, chord, elastic_axis, thickness_ratio]
    rows:
      - {fmt_row(d['rows'][0])}
      - {fmt_row(d['rows'][1])}
  airframe.wing.lumped_masses:                   # also the folding wing's
    - {{name: inboard engine, span: {g(BASE['engine_spans'][0] * sig)}, weight: 1100, cg_offset: {g(30.0 * sig)}, torsional_inertia: 0}}
    - {{name: outboard engine, span: {g(BASE['engine_spans'][1] * sig)}, weight: 1100, cg_offset: {g(30.0 * sig)}, torsional_inertia: 0}}
  airframe.wing.strip_ac_offset: {{scale: {g(sig)}}}          # sigma (the feather-stop wing strips' aerodynamic centre)
  drive.shaft_inertia: {c['shaft_inertia']:g}                     # 5.0e4 x mu lambda^3 (10 % of the blades' polar inertia)
  airframe.fuselage.weight: {d['fuselage']:g}
  airframe.fuselage.pitch_inertia: {{scale: {g(d['fus_ratio'])}}}
  airframe.fuselage.yaw_inertia: {{scale: {g(d['fus_ratio'])}}}
  airframe.fuselage.roll_inertia: {{scale: {g(d['fus_ratio'])}}}
  airframe.pylon.weight: {t['pylon'] / 2:g}                   # also the folding pylon
  airframe.pylon.z_p: {{scale: {g(lam)}}}                     # lambda (also the folding pylon's cg_ahead)
  airframe.pylon.pitch_inertia: {{scale: {g(f['wp'] * lam**2)}}}          # weight ratio x lambda^2 (also yaw, folding)
  airframe.pylon.ca_offset_x: {{scale: {g(sig)}}}             # sigma (also the folding pylon)
  airframe.hub.mast_length: {{scale: {g(lam)}}}               # lambda (also the folding mast)
  airframe.rotor.weight: {t['rotor'] / 2:g}
  airframe.rotor.diametral_inertia: {{scale: {g(mu * lam**3)}}}         # mu lambda^3
  folding.name: D270A family (DL {name})
  folding.hub.weight: {d['hub']:.1f}
  folding.hub.fold_hinge_radius: {{scale: {g(lam)}}}          # lambda
  folding.hub.fold_spring: {{scale: {g(mu * lam)}}}                # mu lambda
  folding.mast.gj: {{scale: {g(mu * lam**2)}}}                      # mu lambda^2
"""
    return s


def main():
    for dl in (12.0, 20.0):
        d = deck(dl)
        f = d["f"]
        print(f"DL {dl:g}: lambda {f['lam']:.5f} kappa {f['kap']:.5f} sigma {f['sig']:.5f} mu {f['mu']:.5f} "
              f"Lock x {f['kap'] * f['lam'] / f['mu']:.4f} (report {LOCK_REPORT[dl] / LOCK_REPORT[16.8]:.4f}: "
              f"implies mu {f['kap'] * f['lam'] * LOCK_REPORT[16.8] / LOCK_REPORT[dl]:.4f}); case {d['case']}")
        if "--write" in sys.argv:
            path = f"examples/d270a/disc_loading_{dl:g}/aircraft.yaml"
            import os
            os.makedirs(os.path.dirname(path), exist_ok=True)
            with open(path, "w") as out:
                out.write(text(dl))
            print("wrote", path)


if __name__ == "__main__":
    main()
