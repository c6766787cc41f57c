# A uniform blade built from Python (SI): a cantilever beam when it does not rotate.
import featherfold as ff

LENGTH = 5.0             # m (root at the shaft, stations as fractions of R)
MASS_PER_LENGTH = 10.0   # kg/m
EI_FLAP = 1.0e5          # N m^2 (the lag and torsion stiffnesses far above: the first mode is flap)


def small_blade_aircraft():
    return ff.Aircraft(units="SI", title="uniform blade", rotor={
        "type": "hingeless", "blade_count": 3, "radius": LENGTH, "root_radius": 0.0, "precone_deg": 0.0,
        "blade": {"interpolation": "linear", "stations": "fraction", "sections": {
            "columns": ["r", "mass_per_length", "ei_flap", "ei_lag", "gj", "torsional_inertia"],
            "rows": [[0.0, MASS_PER_LENGTH, EI_FLAP, 1.0e7, 1.0e7, 0.05],
                     [1.0, MASS_PER_LENGTH, EI_FLAP, 1.0e7, 1.0e7, 0.05]]}}})


def small_blade_case(path=None, segments=40, mode_count=2):
    return small_blade_aircraft().case(path, blade_modes={
        "solver": "myklestad", "mode_count": mode_count, "segments": segments, "rotor_speed_rpm": [0],
        "collective_deg": [0], "mode_sets": ["cyclic"]})
