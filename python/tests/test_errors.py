# Bad input raises the command line's message: the same file:line: key path: expected ..., found ...
import inspect

import pytest

import featherfold as ff
from conftest import example, run_cli


def test_bad_case_file_raises_the_cli_message(tmp_path, small_flutter_case):
    bad = tmp_path / "bad.yaml"
    bad.write_text(open(small_flutter_case).read().replace("structural_damping: 0.0", "structural_dampin: 0.0"))
    rc, _, stderr = run_cli("flutter", str(bad), "--out", str(tmp_path / "cli"), check=False)
    assert rc == 2
    with pytest.raises(ff.InputError) as e:
        ff.run(str(bad), "flutter", jobs=1)
    assert "featherfold: " + str(e.value) + "\n" == stderr
    issue = next(i for i in e.value.issues if i.key_path == "flutter.structural_dampin")
    assert issue.file == str(bad) and issue.line == 11 and "unknown" in issue.expected + issue.found
    assert str(issue) in str(e.value)
    assert not (tmp_path / "cli").exists()


def test_bad_value_set_from_python_is_reported_at_the_python_line(small_flutter_case):
    case = ff.load(small_flutter_case)
    line = inspect.currentframe().f_lineno + 1
    case["flutter.structural_damping"] = "lots"
    with pytest.raises(ff.InputError) as e:
        case.run("flutter", jobs=1)
    (issue,) = e.value.issues
    assert (issue.file, issue.line, issue.key_path) == (__file__, line, "flutter.structural_damping")
    assert issue.found == "'lots'"


def test_missing_key_path_raises_where_it_is_set(small_flutter_case):
    case = ff.load(small_flutter_case)
    line = inspect.currentframe().f_lineno + 2
    with pytest.raises(ff.InputError) as e:
        case["folding.wnig.gj"] = 1
    (issue,) = e.value.issues
    assert (issue.file, issue.line) == (__file__, line)
    assert issue.found == "no key 'wnig' under 'folding'"
    assert case.overrides == {}  # not kept


def test_missing_file_unknown_command_and_bad_option(tmp_path):
    with pytest.raises(ff.InputError):
        ff.load(tmp_path / "none.yaml")
    with pytest.raises(ff.OptionError, match="no command 'fluter'"):
        ff.run(example("semispan", "airframe.yaml"), "fluter")
    with pytest.raises(ff.OptionError):
        ff.run(example("semispan", "featherstop_feather.yaml"), "featherstop", end_time=-1.0)
    with pytest.raises(ff.OptionError):
        ff.run(example("semispan", "airframe.yaml"), "modes airframe", no_such_option=1)


def test_bad_output_folder_is_an_output_error(tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("")
    with pytest.raises(ff.OutputError, match="is a file"):
        ff.run(example("semispan", "airframe.yaml"), "modes airframe", out=blocker / "out", jobs=1)
