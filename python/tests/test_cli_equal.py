# Python results equal the command line's CSV files for the same case: the same command table, readers,
# solvers and writers, so every number is the same double (its %.10g text is the CSV cell).
import featherfold as ff
from conftest import assert_result_equals_cli_folder, example, run_cli


def test_airframe_modes_equal_cli(tmp_path):
    case = example("semispan", "airframe.yaml")
    run_cli("modes", "airframe", case, "--out", str(tmp_path / "cli"), "--jobs", "1")
    r = ff.run(case, "modes airframe", jobs=1)
    assert r.ok and r.exit_code == 0 and r.out is None
    assert_result_equals_cli_folder(r, tmp_path / "cli")
    freq = r["airframe_frequencies"]
    assert freq.unit("frequency") == "Hz" and len(freq) == 5


def test_flutter_equal_cli_and_jobs(tmp_path, small_flutter_case):
    run_cli("flutter", small_flutter_case, "--out", str(tmp_path / "cli"), "--jobs", "1")
    r = ff.run(small_flutter_case, "flutter", jobs=2, out=tmp_path / "py")
    assert_result_equals_cli_folder(r, tmp_path / "cli")
    # with out=, the files are those the command line writes, byte for byte
    for f in sorted(p.name for p in (tmp_path / "cli").iterdir()):
        assert (tmp_path / "py" / f).read_bytes() == (tmp_path / "cli" / f).read_bytes(), f
    assert r.out == str(tmp_path / "py")
    loaded = ff.load_results(tmp_path / "py", "flutter")
    assert loaded["boundaries"].columns == r["boundaries"].columns


def test_airfoil_options_as_keywords(tmp_path):
    run_cli("airfoil", "report_fig11", "--mach", "0,0.5", "--step", "5", "--out", str(tmp_path / "cli"))
    r = ff.run("report_fig11", "airfoil", mach=[0, 0.5], step=5)
    assert_result_equals_cli_folder(r, tmp_path / "cli")


def test_log_and_commands():
    r = ff.run(example("semispan", "airframe.yaml"), "modes airframe", jobs=1)
    assert "airframe modes at conversion angle" in r.log
    assert "flutter" in ff.commands() and "modes blade" in ff.commands() and "study" in ff.commands()


def test_pandas_frame_where_pandas_is_present():
    pd = __import__("pytest").importorskip("pandas")
    r = ff.run(example("semispan", "airframe.yaml"), "modes airframe", jobs=1)
    df = r.to_pandas("airframe_frequencies")
    assert isinstance(df, pd.DataFrame)
    assert list(df.columns) == r["airframe_frequencies"].columns
    assert (df["frequency [Hz]"].to_numpy() == r["airframe_frequencies"]["frequency"]).all()
