"""The validation studies' shared command line and result files (fsiwave.studies.runner)."""

import json

import pytest

from fsiwave.scenes import load_config
from fsiwave.studies import runner


def _cases(calls):
    def spacing(args):
        for dx in args.dx or (0.02, 0.01):
            calls.append(dx)
            yield runner.stamp({"dx": dx, "value": 1.0 / dx}, "[sph]\ndx = %g\n" % dx)

    def broken(args):
        yield runner.stamp({"dx": 0.5}, "[sph]\n")
        raise RuntimeError("stopped after its first row")

    return {"spacing": spacing, "broken": broken}


def _parse(cases, tmp_path, *argv):
    return runner.parser("test study", cases, tmp_path / "results").parse_args(list(argv))


def test_rows_are_written_stamped_and_a_rerun_replaces_only_its_own(tmp_path):
    calls = []
    cases = _cases(calls)
    assert runner.main(cases, _parse(cases, tmp_path, "spacing")) == 0
    rows = json.loads((tmp_path / "results" / "spacing.json").read_text())
    assert [r["dx"] for r in rows] == [0.02, 0.01]
    assert rows[0]["provenance"]["version"] and "dx = 0.02" in rows[0]["provenance"]["config"]
    runner.main(cases, _parse(cases, tmp_path, "spacing", "--dx", "0.01,0.005"))
    rows = json.loads((tmp_path / "results" / "spacing.json").read_text())
    assert sorted(r["dx"] for r in rows) == [0.005, 0.01, 0.02]  # 0.01 replaced, 0.02 kept, 0.005 added
    assert calls == [0.02, 0.01, 0.01, 0.005]


def test_an_interrupted_case_keeps_its_finished_rows(tmp_path):
    cases = _cases([])
    with pytest.raises(RuntimeError):
        runner.main(cases, _parse(cases, tmp_path, "broken", "--smoke"))
    rows = json.loads((tmp_path / "results" / "broken_smoke.json").read_text())
    assert [r["dx"] for r in rows] == [0.5]
    assert not list((tmp_path / "results").glob(".*.tmp"))


def test_all_runs_every_case_once(tmp_path):
    calls = []
    cases = {"spacing": _cases(calls)["spacing"]}
    runner.main(cases, _parse(cases, tmp_path, "all", "spacing"))
    assert calls == [0.02, 0.01]


@pytest.mark.parametrize("argv", [("nope",), ("spacing", "--dx", "0.01,x"), ()])
def test_bad_arguments_exit_2(tmp_path, argv, capsys):
    cases = _cases([])
    with pytest.raises(SystemExit) as stop:
        _parse(cases, tmp_path, *argv)
    assert stop.value.code == 2
    assert "usage" in capsys.readouterr().err


def test_stamp_takes_a_config_or_toml_text():
    row = runner.stamp({"a": 1}, load_config(text="[sph]\ndx = 0.02\n"))
    assert row["a"] == 1 and "[sph]" in row["provenance"]["config"] and "dx = 0.02" in row["provenance"]["config"]
    assert runner.stamp({}, "x = 1\n")["provenance"]["config"] == "x = 1\n"
