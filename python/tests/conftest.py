# Shared helpers of the Python package tests: the command line next to the module, the examples, CSV cells.
import csv
import json
import os
import subprocess

import pytest

EXAMPLES = os.environ.get("FEATHERFOLD_EXAMPLES", os.path.join(os.path.dirname(__file__), "..", "..", "examples"))
CLI = os.environ.get("FEATHERFOLD_CLI", "featherfold")


def example(*parts):
    return os.path.join(EXAMPLES, *parts)


def run_cli(*args, check=True):
    """Runs the featherfold command line; returns (exit code, stdout, stderr)."""
    p = subprocess.run([CLI, *args], capture_output=True, text=True)
    if check and p.returncode != 0:
        raise AssertionError(f"featherfold {' '.join(args)} exited {p.returncode}: {p.stderr}")
    return p.returncode, p.stdout, p.stderr


def csv_cells(path):
    """(header, rows of cell text) of a CSV file."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def read_json(path):
    with open(path) as f:
        return json.load(f)


def assert_result_equals_cli_folder(result, folder):
    """Every CSV file of the CLI's folder is a table of the result with the same headers, every number the
    same to the digits the CSV prints (%.10g of the Python value is the cell's text) and the same text;
    summary.json equal."""
    files = sorted(f for f in os.listdir(folder) if f.endswith(".csv"))
    assert files, folder
    assert sorted(t.file for t in result.tables.values()) == files
    for f in files:
        header, rows = csv_cells(os.path.join(folder, f))
        table = result[f]
        assert table.columns == header, f
        assert len(table) == len(rows), f
        for c, h in enumerate(header):
            col = table[h]
            if table.is_text(h):
                assert list(col) == [r[c] for r in rows], (f, h)
            else:
                assert ["%.10g" % v for v in col] == [r[c] for r in rows], (f, h)
    assert result.summary == read_json(os.path.join(folder, "summary.json"))


@pytest.fixture
def small_flutter_case(tmp_path):
    """The semispan folding example cut to one fold angle and a coarse sweep (a fraction of a second)."""
    path = tmp_path / "flutter_small.yaml"
    path.write_text(f"""units: in-lbf-s
aircraft: {example('semispan', 'aircraft.yaml')}
folding:
  fold_angles_deg: [45]
  mode_count: 6
flutter:
  density: 1.1463e-7
  methods: [k, pk]
  reduced_frequencies: {{from: 3.0, to: 0.05, count: 25}}
  airspeeds: [400, 800, 1200, 1600]
  structural_damping: 0.0
  modal_basis: 6
""")
    return str(path)
