# An aircraft built from Python runs (checked against the Euler-Bernoulli cantilever), and a study built from
# Python gives the table of its cases.
import math

import numpy as np
import pytest

import featherfold as ff
from small_blade import EI_FLAP, LENGTH, MASS_PER_LENGTH, small_blade_aircraft, small_blade_case

# First bending frequency of a uniform cantilever, (beta L)^2 sqrt(EI / (m L^4)), beta L = 1.87510407
# (Blevins, Formulas for Natural Frequency and Mode Shape, Table 8-1).
CANTILEVER_HZ = 1.87510407**2 * math.sqrt(EI_FLAP / (MASS_PER_LENGTH * LENGTH**4)) / (2 * math.pi)


def test_aircraft_built_from_python_runs(tmp_path):
    case = small_blade_case(tmp_path / "case.yaml")
    assert (tmp_path / "aircraft.yaml").exists() and case["rotor.radius"] == LENGTH
    r = case.run("modes blade", jobs=1)
    f = r["frequencies"]
    first = f["frequency"][0]
    assert f.unit("frequency") == "Hz" and f["dominant"][0].startswith("flap")
    # Myklestad on 40 lumped segments: the lumping error of the first mode is 1.4e-4 here (docs/VALIDATION.md)
    assert first == pytest.approx(CANTILEVER_HZ, rel=1e-3)
    # the Aircraft changed by key path: EI x 4 doubles the (decoupled) flap frequency
    a = small_blade_aircraft()
    a["rotor.blade.sections.ei_flap"] = [4 * EI_FLAP, 4 * EI_FLAP]
    (tmp_path / "stiff").mkdir()
    stiff = a.case(tmp_path / "stiff" / "case.yaml", blade_modes=case["blade_modes"])
    assert stiff.run("modes blade", jobs=1)["frequencies"]["frequency"][0] == pytest.approx(2 * first, rel=1e-9)


def test_unknown_aircraft_key_is_reported_in_the_written_file():
    a = small_blade_aircraft()
    a["rotor.blade_cout"] = 3
    case = a.case(blade_modes={"solver": "myklestad", "mode_count": 2, "segments": 10, "rotor_speed_rpm": [0],
                               "collective_deg": [0], "mode_sets": ["collective"]})
    with pytest.raises(ff.InputError) as e:
        case.run("modes blade", jobs=1)
    issue = next(i for i in e.value.issues if i.key_path == "rotor.blade_cout")
    assert issue.file.endswith("aircraft.yaml") and issue.line > 0
    with open(issue.file) as f:
        assert '"blade_cout"' in f.read().splitlines()[issue.line - 1]


def test_study_from_python(tmp_path):
    base = small_blade_case(tmp_path / "case.yaml", segments=20)
    base["blade_modes.mode_count"] = 1
    r = ff.study(base, "modes blade", jobs=2, out=tmp_path / "study",
                 sweeps=[{"key": "rotor.blade.sections.ei_flap", "name": "ei", "scale": [1, 4, 9]}],
                 collect=[{"name": "f1", "path": "cases[0].modes[0].frequency_hz", "unit": "Hz"}])
    assert r.exit_code == 0
    t = r["study"]
    assert t.columns == ["case", "ei [x]", "f1 [Hz]", "status", "message"]
    assert t["case"] == ["ei=1x", "ei=4x", "ei=9x"] and t["status"] == ["ok"] * 3
    # frequency proportional to sqrt(EI) for the decoupled flap mode
    assert np.allclose(t["f1"] / t["f1"][0], [1, 2, 3], rtol=1e-9, atol=0)
    one = r.case("ei=4x")
    assert one["frequencies"]["frequency"][0] == pytest.approx(t["f1"][1], rel=1e-9)
    assert ff.load_results(tmp_path / "study" / "ei=1x").summary["cases"][0]["modes"][0]["frequency_hz"] == t["f1"][0]
