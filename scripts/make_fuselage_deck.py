#!/usr/bin/env python3
"""Write examples/d270a/elastic_fuselage/aircraft.yaml: the D270A with a reconstructed elastic beam fuselage.

AFFDL-TR-71-7's Figure II-4 (the D270A fuselage stiffness and mass distribution) is lost; this script rebuilds
the beam from what Appendix II's text gives (l. 4087-4099: semi-monocoque, 72 ft, 10 ft circular, 7075-T6,
frames on 18-in centres, stringers every 9 deg; Table II-I stations; the three-view's weights) plus the
assumptions printed in the deck's header. The deck is a derived aircraft file of examples/d270a/aircraft.yaml:
only the fuselage changes, so the total mass stays the deck's 66,000 lb. Run from the repository root:
    python3 scripts/make_fuselage_deck.py          # prints the derivation
    python3 scripts/make_fuselage_deck.py --write  # (re)writes the aircraft file
"""
import math
import os
import sys

G0 = 386.08858  # in/s^2 (standard gravity)

# ---------------------------------------------------------------- from the report (line numbers of the text)
FS_NOSE = 130.0      # Table II-I l. 3936: fuselage station 0 is 130 in ahead of the nose
LENGTH = 72 * 12.0   # l. 4089: 72 ft
RADIUS = 60.0        # l. 4089: circular, 10 ft diameter
STRINGERS = 40       # l. 4091: stringers every 9 deg
FS_WING_QMAC = 514.0     # l. 3977 (not used for the wing node: see wing_station())
FS_CA = 526.0            # l. 3997: conversion axis-shaft intersection
FS_VT_QMAC, FS_HT_QMAC = 954.0, 1004.5  # l. 3948, 3961
WL_VT_ROOT, WL_VT_TIP, WL_VT_MAC = 192.0, 408.0, 291.0  # l. 3948-3951
S_HT, AR_HT, S_VT = 250.0, 4.5, 205.0   # ft^2 (l. 3957-3958, 3941)
C_HT_MAC, C_VT_MAC = 92.0, 139.18       # in (l. 3960, 3947)
GROSS, EMPTY, CREW, OIL = 66000.0, 43505.0, 1200.0, 624.0  # three-view table l. 4166-4169
N_LIMIT = 3.0        # airplane positive limit load factor, l. 4009
SINK = 12.0          # ft/s, l. 4014
V_C_KT = 340.0       # Table II-II's best-range speed (given at altitude; flown here at sea-level density: conservative)
# the deck's other groups (examples/d270a/aircraft.yaml, from Table VII l. 3149-3151 and its engine assumption), per side
WING_SIDE, PYLON_SIDE, ROTOR_SIDE, ENGINES_SIDE = 2568.5, 1924.5, 3760.5, 2200.0
WING_L, SWEEP_DEG, DIHEDRAL_DEG, CA_OFFSET_X = 387.36, -6.0, 2.0, -6.2
PYLON_ZP, MAST = 30.0, 122.0
ENGINE_SPANS, ENGINE_CG = (174.3, 271.2), 30.0

# ---------------------------------------------------------------- assumed (stated in the deck's header)
E, G_SHEAR, RHO = 10.3e6, 3.9e6, 0.101   # 7075-T6: psi, psi, lb/in^3 (MIL-HDBK-5 handbook values)
T_SKIN = 0.040        # in, minimum-gauge skin (transport practice: 737 fuselage skin 0.036-0.040 in)
A_STRINGER = 0.12     # in^2, a 0.050-in zee of 2.4 in developed width (0.9-in web, two 0.75-in flanges)
A_FRAME = 0.25        # in^2, rolled zee frame (only for the shell-weight share printed below)
SIGMA_ULT = 45000.0   # psi, ultimate allowable of the stiffened 7075-T6 shell in compression (crippling, F_cy 70 ksi)
ULT = 1.5             # ultimate factor
STRUCT_PSF, TAIL_PSF = 5.0, 5.5  # Raymer, Aircraft Design: A Conceptual Approach, Table 15.2 (transport)
U_DE, A_STROKE, ETA = 50.0, 15.0, 0.8   # ft/s gust; landing-gear stroke in, efficiency
# radius profile: blunt nose fairing of 1.2 D, cylinder, tail cone of 2.4 D to a 5-ft end under the fin
PROFILE = [(130.0, 15.0), (160.0, 40.0), (190.0, 52.0), (220.0, 58.0), (250.0, 60.0), (754.0, 60.0),
           (814.0, 52.5), (874.0, 45.0), (934.0, 37.5), (994.0, 30.0)]
FS_CREW = 230.0       # crew station: pilot seat 100 in aft of the nose
COCKPIT = (180.0, 280.0)  # the crew's 1200 lb spread over the cockpit
FORWARD = (130.0, 280.0)  # forward equipment: avionics, cockpit furnishing, nose gear
CABIN = (280.0, 754.0)    # cabin: fuel, payload, systems and main gear
RAMP = 20.0           # half-width of the linear ramps that replace steps of the mass blocks (integral unchanged)
K2_REST = 0.5         # roll radius of gyration^2 / R^2 of the non-structural mass (a uniform disc); structure: 1


def interp(pts, x):
    for (x0, y0), (x1, y1) in zip(pts, pts[1:]):
        if x0 <= x <= x1:
            return y0 + (y1 - y0) * (x - x0) / (x1 - x0)
    raise ValueError(x)


def radius(x):
    return interp(PROFILE, x)


def integrate(f, a, b, n=4000):
    h = (b - a) / n
    return h * (0.5 * f(a) + 0.5 * f(b) + sum(f(a + k * h) for k in range(1, n)))


def block(x, lo, hi, w):
    """Uniform w/(hi-lo) on [lo, hi], its steps replaced by linear ramps of half-width RAMP (the table's end
    rows are not ramped)."""
    d = w / (hi - lo)
    lo_r = 0.0 if lo <= FS_NOSE else RAMP
    hi_r = 0.0 if hi >= FS_NOSE + LENGTH else RAMP

    def edge(x, e, r, rising):
        if r == 0.0:
            return (1.0 if (x >= e if rising else x <= e) else 0.0)
        u = min(max((x - (e - r)) / (2 * r), 0.0), 1.0)
        return u if rising else 1.0 - u

    return d * edge(x, lo, lo_r, True) * edge(x, hi, hi_r, False)


def wing_station():
    """Fuselage station of the wing's elastic-axis origin: the pylon's conversion axis (the mass that drives
    the dynamics) at its Table II-I station FS 526, through the deck's geometry (tip 40.47 in forward of the
    root on the 6-deg forward-swept elastic axis; CA 6.2 in aft of the tip elastic axis)."""
    sx = -math.sin(math.radians(SWEEP_DEG)) * math.cos(math.radians(DIHEDRAL_DEG))
    return FS_CA + WING_L * sx + CA_OFFSET_X, sx


def derive():
    d = {}
    fs_wing, sx = wing_station()
    d["fs_wing"], d["sx"] = fs_wing, sx
    fs_tail = FS_NOSE + LENGTH
    int_r = integrate(radius, FS_NOSE, fs_tail)
    d["wetted_ft2"] = 2 * math.pi * int_r / 144.0
    d["structure"] = STRUCT_PSF * d["wetted_ft2"]
    d["empennage_ht"], d["empennage_vt"] = TAIL_PSF * S_HT, TAIL_PSF * S_VT
    d["empennage"] = d["empennage_ht"] + d["empennage_vt"]
    d["fs_emp"] = (d["empennage_ht"] * FS_HT_QMAC + d["empennage_vt"] * FS_VT_QMAC) / d["empennage"]
    others_side = WING_SIDE + PYLON_SIDE + ROTOR_SIDE + ENGINES_SIDE
    d["fuselage_group"] = GROSS - 2 * others_side
    d["empty_in_fuselage"] = EMPTY - 2 * others_side
    d["systems"] = d["empty_in_fuselage"] - d["structure"] - d["empennage"]
    d["useful"] = GROSS - EMPTY
    distributed = d["fuselage_group"] - d["structure"] - d["empennage"] - CREW  # forward + cabin blocks

    # wing group moments (both sides): hover (pylon and rotor over the conversion axis) and airplane mode
    def wing_moment():
        wl = lambda s: WING_SIDE / WING_L * 0  # placeholder (replaced below)
        w0, w1 = 7.89, 5.38
        c0, c1 = -15.7, -10.7
        m = integrate(lambda s: (w0 + (w1 - w0) * s / WING_L) * (fs_wing - s * sx - (c0 + (c1 - c0) * s / WING_L)),
                      0.0, WING_L)
        w = integrate(lambda s: w0 + (w1 - w0) * s / WING_L, 0.0, WING_L)
        return m, w
    mw, ww = wing_moment()
    d["wing_table_weight"] = ww
    eng = sum(ENGINES_SIDE / 2 * (fs_wing - s * sx - ENGINE_CG) for s in ENGINE_SPANS)
    hover = 2 * (mw + eng + (PYLON_SIDE + ROTOR_SIDE) * FS_CA)
    airplane = 2 * (mw + eng + PYLON_SIDE * (FS_CA - PYLON_ZP) + ROTOR_SIDE * (FS_CA - MAST))
    wgroup = 2 * (ww + ENGINES_SIDE + PYLON_SIDE + ROTOR_SIDE)
    d["wing_group"], d["wing_group_fs_hover"], d["wing_group_fs_airplane"] = wgroup, hover / wgroup, airplane / wgroup
    # the fuselage group's moment that puts the hover cg on the conversion axis (FS 526)
    target = GROSS * FS_CA - hover
    d["fuselage_group_fs"] = target / d["fuselage_group"]
    k_s = d["structure"] / int_r
    m_struct = integrate(lambda x: k_s * radius(x) * x, FS_NOSE, fs_tail)
    m_crew = integrate(lambda x: block(x, *COCKPIT, CREW) * x, FS_NOSE, fs_tail)
    unit_f = integrate(lambda x: block(x, *FORWARD, 1.0) * x, FS_NOSE, fs_tail)
    unit_c = integrate(lambda x: block(x, *CABIN, 1.0) * x, FS_NOSE, fs_tail)
    rest = target - m_struct - m_crew - d["empennage"] * d["fs_emp"]
    # W_f unit_f + (distributed - W_f) unit_c = rest
    d["forward"] = (rest - distributed * unit_c) / (unit_f - unit_c)
    d["cabin"] = distributed - d["forward"]
    d["k_struct"] = k_s

    def w_per_length(x):
        return (k_s * radius(x) + block(x, *COCKPIT, CREW) + block(x, *FORWARD, d["forward"])
                + block(x, *CABIN, d["cabin"]))
    d["w"] = w_per_length
    d["fs_cg_airplane"] = (airplane + d["fuselage_group"] * d["fuselage_group_fs"]) / GROSS

    # strength sizing of the bending material (per the whole fuselage; moments per unit load factor)
    def moment_1g(x):
        if x >= fs_wing:
            return (integrate(lambda u: w_per_length(u) * (u - x), x, fs_tail, 1000)
                    + d["empennage"] * max(d["fs_emp"] - x, 0.0))
        return integrate(lambda u: w_per_length(u) * (x - u), FS_NOSE, x, 1000)
    a_t = 2 * math.pi * AR_HT / (2 + math.sqrt(AR_HT ** 2 + 4))
    v_c = V_C_KT * 1.68781
    d["tail_gust"] = 0.5 * 0.0023769 * v_c * U_DE * a_t * S_HT
    d["n_landing"] = (SINK * 12) ** 2 / (2 * G0 * ETA * A_STROKE) + 1 - 2.0 / 3.0
    d["a_t"] = a_t
    d["ar_w"] = 64.25 ** 2 / 706.0
    d["a_w"] = 2 * math.pi * d["ar_w"] / (2 + math.sqrt(d["ar_w"] ** 2 + 4))
    d["downwash"] = 2 * d["a_w"] / (math.pi * d["ar_w"])

    def m_limit(x):
        a = N_LIMIT * moment_1g(x)
        b = moment_1g(x) + (d["tail_gust"] * max(FS_HT_QMAC - x, 0.0) if x >= fs_wing else 0.0)
        return max(a, b), a, b
    d["m_limit"] = m_limit

    def t_stringers(x):
        return STRINGERS * A_STRINGER / (2 * math.pi * radius(x))

    def t_required(x):
        return ULT * m_limit(x)[0] / (math.pi * radius(x) ** 2 * SIGMA_ULT)

    def t_skin(x):  # the minimum gauge everywhere (the sizing cases need at most 4 % more, at the wing: see text)
        return T_SKIN

    def t_eff(x):
        return t_skin(x) + t_stringers(x)
    d["t_required"], d["t_eff"], d["t_skin"], d["t_stringers"] = t_required, t_eff, t_skin, t_stringers

    def ei(x):
        return E * math.pi * radius(x) ** 3 * t_eff(x)

    def gj(x):
        return G_SHEAR * 2 * math.pi * radius(x) ** 3 * t_skin(x)

    def roll(x):  # weight-based roll inertia per length [lbf s^2 in / in = lbf s^2]
        ws = k_s * radius(x)
        return (ws + K2_REST * (w_per_length(x) - ws)) * radius(x) ** 2 / G0
    d["ei"], d["gj"], d["roll"] = ei, gj, roll

    # the table's rows: the profile's and the ramps' ends
    rows = {x for x, _ in PROFILE}
    for lo, hi in (COCKPIT, FORWARD, CABIN):
        for e in (lo, hi):
            if FS_NOSE < e < fs_tail:
                rows.update({e - RAMP, e + RAMP})
    d["stations"] = sorted(rows)

    # empennage inertias about its own cg (slender surfaces, mass uniform over span and chord)
    m_ht, m_vt = d["empennage_ht"] / G0, d["empennage_vt"] / G0
    b_ht = math.sqrt(AR_HT * S_HT) * 12
    h_vt = WL_VT_TIP - WL_VT_ROOT
    wl_ht = 0.5 * (WL_VT_ROOT + WL_VT_TIP)  # "approximately at the midspan of the vertical tail" (l. 4069)
    wl_c = (m_ht * wl_ht + m_vt * WL_VT_MAC) / (m_ht + m_vt)
    dx_ht, dx_vt = FS_HT_QMAC - d["fs_emp"], FS_VT_QMAC - d["fs_emp"]
    dz_ht, dz_vt = wl_ht - wl_c, WL_VT_MAC - wl_c
    d["emp_roll"] = m_ht * b_ht ** 2 / 12 + m_vt * h_vt ** 2 / 12 + m_ht * dz_ht ** 2 + m_vt * dz_vt ** 2
    d["emp_pitch"] = (m_ht * C_HT_MAC ** 2 / 12 + m_vt * (h_vt ** 2 + C_VT_MAC ** 2) / 12
                      + m_ht * (dx_ht ** 2 + dz_ht ** 2) + m_vt * (dx_vt ** 2 + dz_vt ** 2))
    d["emp_yaw"] = (m_ht * (b_ht ** 2 + C_HT_MAC ** 2) / 12 + m_vt * C_VT_MAC ** 2 / 12
                    + m_ht * dx_ht ** 2 + m_vt * dx_vt ** 2)
    d["emp_wl"] = wl_c
    return d


def fe_total(d, n=20):
    """The airframe FE's lumped total (airframe_modes.cpp: uniform stations, the special stations snapped, the
    table sampled at element midpoints), to show the table discretisation error."""
    st = [d["stations"][0] + (d["stations"][-1] - d["stations"][0]) * k / n for k in range(n + 1)]
    claimed = [False] * len(st)
    extra = []
    for x in (d["fs_wing"], d["fs_emp"], FS_CREW, d["fs_cg_airplane"]):
        best = min(range(len(st)), key=lambda k: abs(st[k] - x))
        if abs(st[best] - x) < 1e-6 * LENGTH:
            claimed[best] = True
        elif not claimed[best] and 0 < best < len(st) - 1:
            st[best], claimed[best] = x, True
        else:
            extra.append(x)
    st = sorted(st + extra)
    tab = [(x, d["w"](x)) for x in d["stations"]]
    return sum(interp(tab, 0.5 * (a + b)) * (b - a) for a, b in zip(st, st[1:]))


def pitch_properties(d):
    """Whole-aircraft cg (FS) and pitch inertia about it [lbf s^2 in] in airplane mode, from the deck's masses (the
    base deck's wing, engines, pylons and rotors, both sides; this deck's fuselage table and empennage)."""
    fs_wing, sx = d["fs_wing"], d["sx"]
    items = []  # (weight lb, FS, own pitch inertia lbf s^2 in)
    n = 400
    w0, w1, c0, c1, t0, t1 = 7.89, 5.38, -15.7, -10.7, 36.5, 11.6
    h = WING_L / n
    for k in range(n):
        s_ = (k + 0.5) * h
        f = s_ / WING_L
        items.append((2 * (w0 + (w1 - w0) * f) * h, fs_wing - s_ * sx - (c0 + (c1 - c0) * f), 0.0))
    for s_ in ENGINE_SPANS:
        items.append((ENGINES_SIDE, fs_wing - s_ * sx - ENGINE_CG, 0.0))
    items.append((2 * PYLON_SIDE, FS_CA - PYLON_ZP, 2 * 7972.0))
    items.append((2 * ROTOR_SIDE, FS_CA - MAST, 2 * 91000.0))
    m = 2000
    lo, hi = FS_NOSE, FS_NOSE + LENGTH
    hh = (hi - lo) / m
    for k in range(m):
        x = lo + (k + 0.5) * hh
        items.append((d["w"](x) * hh, x, 0.0))
    items.append((d["empennage"], d["fs_emp"], d["emp_pitch"]))
    wt = sum(w for w, _, _ in items)
    cg = sum(w * x for w, x, _ in items) / wt
    iyy = sum(w / G0 * (x - cg) ** 2 + j for w, x, j in items)
    return wt, cg, iyy


def rigid_body_estimate(d, history, thrust_arm=0.0):
    """One-way estimate of the rigid-body (plunge and pitch) vertical acceleration at the crew station from the two
    rotors' hub loads of a feather-stop history (the airframe basis has no rigid-body modes): a = 2 F_up / M +
    (nose-up pitch acceleration) x (crew ahead of the cg); loads less their initial (trimmed) values; no
    aerodynamic rigid-body damping or stiffness (wing, tail), so an upper-bound-like estimate of the short pulse.
    thrust_arm: the thrust line's height above the cg (the program puts them at one height)."""
    import csv
    wt, cg, iyy = pitch_properties(d)
    mass = wt / G0
    hub_ahead = cg - (FS_CA - MAST)
    crew_ahead = cg - FS_CREW
    r = list(csv.reader(open(history)))
    names = [c.split(" [")[0] for c in r[0]]
    rows = [list(map(float, x)) for x in r[1:]]
    col = lambda n: [x[names.index(n)] for x in rows]
    t, fx, my, thrust = col("time"), col("hub_force_X"), col("hub_moment_Y"), col("rotor_thrust")
    acc = col("crew_acc_z")  # elastic, Z down
    out = []
    for k in range(len(t)):
        f_up = fx[k] - fx[0]  # pylon X is up in airplane mode (conversion angle 0)
        m_nose_up = (my[k] - my[0]) + f_up * hub_ahead - (thrust[k] - thrust[0]) * thrust_arm
        a_rigid_up = 2 * f_up / mass + 2 * m_nose_up / iyy * crew_ahead
        out.append((t[k], a_rigid_up, -acc[k]))
    return dict(weight=wt, cg=cg, iyy=iyy, series=out)


def g6(x):
    return float(f"{x:.6g}")


def fmt4(x):
    return f"{x:.4g}"


def text(d):
    rows = []
    for x in d["stations"]:
        rows.append(f"        - [{x:g}, {d['ei'](x):.4g}, {d['ei'](x):.4g}, {d['gj'](x):.4g}, {d['w'](x):.5g}, "
                    f"{d['roll'](x):.4g}]")
    table_total = 0.0
    tab = [(x, g6(float(f"{d['w'](x):.5g}"))) for x in d["stations"]]
    for (x0, y0), (x1, y1) in zip(tab, tab[1:]):
        table_total += 0.5 * (y0 + y1) * (x1 - x0)
    fs_wing = d["fs_wing"]
    mw = d["m_limit"](fs_wing)
    cyl_ei = E * math.pi * RADIUS ** 3 * (T_SKIN + d["t_stringers"](400.0))
    shell = RHO * (2 * math.pi * RADIUS * (T_SKIN + d["t_stringers"](400.0)) + 2 * math.pi * RADIUS * A_FRAME / 18.0)
    s = f"""# The D270A with an elastic beam fuselage, a derived aircraft file: examples/d270a/aircraft.yaml (the D270A,
# DL 16.8: every source and assumption of the wing, pylon and rotor in its header) with its rigid fuselage
# replaced. FIGURE II-4 (the D270A fuselage stiffness and mass distribution) IS LOST: THIS IS A RECONSTRUCTION
# from Appendix II's text. Written by scripts/make_fuselage_deck.py (change it there; it prints the derivation).
# Line numbers refer to shared/reference/AFFDL-TR-71-7-vol1.txt. Whole-aircraft values (the semispan model
# carries half of each). Stations are fuselage stations (in, aft positive).
#
# FROM THE REPORT: semi-monocoque, 72 ft long, circular 10 ft diameter, 7075-T6 skins, zee frames on 18-in
#   centres, zee stringers every 9 deg (40 around), strength set by flight gust and landing loads (l. 4089-4093);
#   fuselage station 0 is 130 in ahead of the nose (l. 3936): nose FS 130, aft end FS {FS_NOSE + LENGTH:g}; conversion
#   axis FS 526 (l. 3997); horizontal and vertical tail 1/4 MAC at FS 1004.5 and 954 (l. 3961, 3948), areas 250
#   and 205 ft^2 (l. 3957, 3941), the horizontal tail at about the fin's midspan (l. 4069); gross weight 66,000 lb,
#   empty 43,505, crew 1,200, oil and trapped fuel 624 (l. 4166-4169; Table VII l. 3139 gives empty 44,900, not
#   used: the gross weight fixes the total); airplane limit load factor 3.0 g (l. 4009), sink speed 12 ft/s (l. 4014).
# MASS (total fixed by the base deck): the fuselage group is the base deck's rigid fuselage, 66,000 lb less the
#   wing, pylons, rotors and engines typed there (2 x {WING_SIDE + PYLON_SIDE + ROTOR_SIDE + ENGINES_SIDE:g} lb) = {d['fuselage_group']:.0f} lb,
#   so the aircraft still weighs 66,000 lb. Split (statistical group weights: Raymer, Aircraft Design: A
#   Conceptual Approach, Table 15.2, transport: fuselage 5.0 lb/ft^2 of wetted area, tails 5.5 lb/ft^2):
#   fuselage structure {d['structure']:.0f} lb (wetted area {d['wetted_ft2']:.0f} ft^2 of the profile below), distributed with the
#   local perimeter; empennage {d['empennage']:.1f} lb (horizontal {d['empennage_ht']:.1f}, vertical {d['empennage_vt']:.1f}) lumped at FS {d['fs_emp']:.1f}
#   (the area-weighted 1/4 MACs); crew 1,200 lb spread over the cockpit FS {COCKPIT[0]:g}-{COCKPIT[1]:g}; the rest,
#   {d['forward'] + d['cabin']:.0f} lb (systems and landing gear {d['systems']:.0f} lb = empty weight in the fuselage {d['empty_in_fuselage']:.0f} - structure -
#   empennage; fuel, payload, oil and trapped fuel {d['useful'] - CREW:.0f} lb), as two uniform blocks: forward equipment
#   {d['forward']:.0f} lb over FS {FORWARD[0]:g}-{FORWARD[1]:g} (avionics, nose gear) and the cabin {d['cabin']:.0f} lb over FS {CABIN[0]:g}-{CABIN[1]:g}. Their split
#   puts the hover cg on the conversion axis, FS 526 (a tilt rotor's hover trim: the thrust line passes through
#   the conversion axis with the mast vertical; wing group at FS {d['wing_group_fs_hover']:.1f} in hover): fuselage group cg FS
#   {d['fuselage_group_fs']:.1f}; in airplane mode (rotors 122 in forward) the aircraft cg is FS {d['fs_cg_airplane']:.1f} ({100 * (d['fs_cg_airplane'] - (FS_WING_QMAC - 133.4 / 4)) / 133.4:.0f} % MAC), the
#   cg_station below. Block edges are linear ramps of +-{RAMP:g} in (same integral). Table integral {table_total:.0f} lb
#   + empennage = {table_total + d['empennage']:.0f} lb (the FE model's 20 midpoint-sampled elements: {fe_total(d) + d['empennage']:.0f} lb).
# STIFFNESS: thin-walled circular section, I = pi R^3 t_eff (skin) plus the 40 stringers (40 A_s R^2 / 2 =
#   pi R^3 x 40 A_s / (2 pi R)), E = 10.3e6 psi, G = 3.9e6 psi, 0.101 lb/in^3 (7075-T6, MIL-HDBK-5). Assumed
#   minimum-gauge construction: skin 0.040 in (transport practice; the Boeing 737's fuselage skin is 0.036-0.040
#   in), stringers 0.12 in^2 (a 0.050-in zee, 0.9-in web, 0.75-in flanges): t_eff = 0.040 + 40 x 0.12 / (2 pi 60)
#   = {T_SKIN + d['t_stringers'](400.0):.4f} in on the cylinder, EI = 10.3e6 pi 60^3 {T_SKIN + d['t_stringers'](400.0):.4f} = {cyl_ei:.4g} lb-in^2 (vertical and lateral: circular);
#   GJ = G 2 pi R^3 t_skin (the skin carries the shear) = {d['gj'](400.0):.4g} (cutouts, which lower it, not modelled).
#   Sizing check (strength by gust and landing loads, l. 4093): ultimate = 1.5 x limit; allowable {SIGMA_ULT / 1000:g} ksi for
#   the stiffened shell in compression (assumed: crippling below F_cy = 70 ksi); t_req = M_ult / (pi R^2 sigma).
#   Limit cases: (a) 3.0 g on the fuselage's own weight with the wing as support (M at the wing station
#   {mw[1]:.3g} lb-in aft); (b) 1 g plus a 50-ft/s gust on the horizontal tail at {V_C_KT:g} kt (Table II-II's best-range
#   speed, given at altitude) with sea-level density (conservative), 1/2 rho V U a_t S_t = {d['tail_gust']:.0f} lb with a_t = {d['a_t']:.2f} /rad (AR 4.5), no alleviation:
#   {mw[2]:.3g} lb-in; landing (12 ft/s, an assumed 15-in stroke at 80 % efficiency, 2/3 of the weight on the
#   rotors) gives {d['n_landing']:.2f} g, below (a). The largest t_req is {d['t_required'](fs_wing):.4f} in, at the wing station in case (b) (with a
#   typical gust alleviation factor of 0.8: {0.8 * d['t_required'](fs_wing):.4f}), falling to {d['t_required'](754.0):.4f} at FS 754 and {d['t_required'](300.0):.4f} at FS 300:
#   the minimum-gauge shell meets the sizing cases within {100 * (d['t_required'](fs_wing) / (T_SKIN + d['t_stringers'](fs_wing)) - 1):.0f} % and is kept everywhere (R^3 scaling in the nose and
#   tail cones, the 40 stringers kept). The shell (skin, stringers, frames of 0.25 in^2 on 18 in) weighs
#   {shell:.2f} lb/in on the cylinder, {100 * shell / (d['k_struct'] * RADIUS):.0f} % of the statistical structure ({d['k_struct'] * RADIUS:.2f} lb/in; the rest:
#   floor, bulkheads, doors, ramp, fittings).
# ASSUMED (the report is silent): radius profile (FS: R in) {', '.join(f'{x:g}: {r:g}' for x, r in PROFILE[:6])},
#   {', '.join(f'{x:g}: {r:g}' for x, r in PROFILE[6:])} (a blunt 1.2-D nose fairing, the 10-ft cylinder, a 2.4-D tail cone
#   to a 5-ft end under the fin, whose root runs to about FS 1055); crew station FS {FS_CREW:g} (pilot seat 100 in aft
#   of the nose; the inboard profile, Figure II-6, is lost); wing station FS {fs_wing:.2f}: the base deck's conversion
#   axis (6.2 in aft of its tip elastic axis, the tip {WING_L * d['sx']:.2f} in ahead of the root on the forward-swept axis)
#   at its Table II-I FS 526 (the planform's root chord at 30 % would give FS 547.6); roll inertia per length:
#   structure on the skin radius, the rest a uniform disc
#   (R^2 / 2); empennage inertias of slender surfaces about the empennage cg (roll {d['emp_roll']:.4g}, pitch {d['emp_pitch']:.4g},
#   yaw {d['emp_yaw']:.4g} lbf*s^2*in); the program puts the fuselage axis, the wing root and the empennage cg at one
#   height (a high wing: the root elastic axis near WL 187, about 60 in above a fuselage axis near WL 125; the
#   empennage cg at WL {d['emp_wl']:.0f}, about 170 in above it:
#   not modelled), no shear deformation or rotary inertia.
# HORIZONTAL TAIL (the feather-stop's tail airload on the modes in a case with rigid-body modes; not used by the modes): area
#   250 ft^2 = {S_HT * 144:.0f} in^2 (l. 3957), lift slope {d['a_t']:.2f} /rad (Helmbold, AR 4.5, as the sizing above), downwash
#   gradient {d['downwash']:.2f} = 2 a_w / (pi A_w) (the far-field value of an elliptic wing, an upper bound at the tail; wing
#   AR {d['ar_w']:.2f} from the 64.25-ft span between rotor centrelines and 706 ft^2, Table VII l. 3144-3145, a_w {d['a_w']:.2f} /rad by Helmbold),
#   at the empennage station (its own 1/4 MAC at FS 1004.5 not modelled: 23 in further aft).
units: in-lbf-s
title: D270A with a reconstructed elastic fuselage (DL 16.8)
aircraft: ../aircraft.yaml
overrides:
  airframe.name: D270A (DL 16.8), elastic fuselage, symmetric
  airframe.fuselage:              # replaces the base's rigid fuselage (weight {d['fuselage_group']:.0f} lb and its inertias)
    elastic:
      sections:
        columns: [station, ei_vertical, ei_lateral, gj, weight_per_length, roll_inertia]
        rows:
{chr(10).join(rows)}
      wing_station: {fs_wing:.2f}
      crew_station: {FS_CREW:g}
      cg_station: {d['fs_cg_airplane']:.1f}
      empennage: {{station: {d['fs_emp']:.1f}, weight: {d['empennage']:.1f}, roll_inertia: {d['emp_roll']:.4g},
                  pitch_inertia: {d['emp_pitch']:.4g}, yaw_inertia: {d['emp_yaw']:.4g},
                  horizontal_tail: {{area: {S_HT * 144:.0f}, lift_slope: {d['a_t']:.3f}, downwash_gradient: {d['downwash']:.2f}}}}}
"""
    return s


def main():
    d = derive()
    for k in ("fs_wing", "wetted_ft2", "structure", "empennage", "fs_emp", "fuselage_group", "empty_in_fuselage",
              "systems", "useful", "forward", "cabin", "wing_group", "wing_group_fs_hover", "wing_group_fs_airplane",
              "fuselage_group_fs", "fs_cg_airplane", "tail_gust", "n_landing", "emp_roll", "emp_pitch", "emp_yaw",
              "wing_table_weight"):
        print(f"{k:24s} {d[k]:.6g}")
    print("FE total (20 elements) + empennage", fe_total(d) + d["empennage"])
    for x in d["stations"]:
        ml, ma, mb = d["m_limit"](x)
        print(f"FS {x:7.1f} R {radius(x):5.1f} w {d['w'](x):8.3f} lb/in  M_lim a {ma:10.4g} b {mb:10.4g}  "
              f"t_req {d['t_required'](x):.4f} t_eff {d['t_eff'](x):.4f}  EI {d['ei'](x):.4g} GJ {d['gj'](x):.4g}")
    if "--rigid-body" in sys.argv:
        path = sys.argv[sys.argv.index("--rigid-body") + 1]
        for arm in (0.0, 50.0):
            e = rigid_body_estimate(d, path, arm)
            ser = e["series"]
            pk = max(ser, key=lambda v: abs(v[1]))
            tot = max(ser, key=lambda v: abs(v[1] + v[2]))
            el = max(ser, key=lambda v: abs(v[2]))
            print(f"aircraft {e['weight']:.0f} lb, cg FS {e['cg']:.1f}, I_yy {e['iyy']:.4g} lbf*s^2*in; thrust arm {arm:g} in: "
                  f"rigid-body crew acc peak {abs(pk[1]) / G0:.3f} g at {pk[0]:.3f} s; elastic {abs(el[2]) / G0:.3f} g at "
                  f"{el[0]:.3f} s; sum {abs(tot[1] + tot[2]) / G0:.3f} g at {tot[0]:.3f} s")
        return
    if "--write" in sys.argv:
        path = "examples/d270a/elastic_fuselage/aircraft.yaml"
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "w") as out:
            out.write(text(d))
        print("wrote", path)
    else:
        print(text(d))


if __name__ == "__main__":
    main()
