"""Every validation study in ``experiments/<study>/run.py`` runs in its smoke mode (one coarse spacing, a few
periods), so that none can rot, and stamps what it writes with the version, commit and configuration."""

import json
import os
import pathlib
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
STUDIES = sorted(p.parent.name for p in (ROOT / "experiments").glob("*/run.py"))


def test_there_are_studies():
    assert "defaults" in STUDIES


@pytest.mark.slow
@pytest.mark.parametrize("study", STUDIES)
def test_a_study_runs_in_smoke_mode_and_stamps_its_results(study, tmp_path):
    env = {**os.environ, "FSIWAVE_CACHE_DIR": str(tmp_path / "cache"), "NUMBA_NUM_THREADS": "1"}
    out = tmp_path / "out"
    run = subprocess.run([sys.executable, str(ROOT / "experiments" / study / "run.py"), "all", "--smoke", "--out",
                          str(out)], capture_output=True, text=True, env=env, timeout=1200)
    assert run.returncode == 0, run.stderr[-3000:]
    summaries = sorted(out.glob("*_smoke.json"))
    assert summaries, "the study wrote no summary"
    for path in summaries:
        rows = json.loads(path.read_text())
        assert rows, path
        for row in rows:
            stamp = row["provenance"]
            assert stamp["version"] and stamp["commit"] and stamp["config"].lstrip().startswith("["), path
