"""The command-line front end: help works and bad arguments exit with code 2."""

import subprocess
import sys

from fsiwave.cli import main


def test_help_lists_commands(capsys):
    assert main([]) == 0
    out = capsys.readouterr().out
    for name in ("tank", "theory", "rao"):
        assert name in out


def test_unknown_command_exits_2():
    proc = subprocess.run([sys.executable, "-m", "fsiwave.cli", "no-such-command"], capture_output=True, text=True)
    assert proc.returncode == 2
    assert "invalid choice" in proc.stderr


def test_output_cut_short_by_the_reader_is_no_error():
    # stdout is a pipe whose reader has already gone (what `fsiwave theory | head -n 1` meets sooner or later)
    code = ("import os, sys; r, w = os.pipe(); os.close(r); os.dup2(w, 1); "
            "from fsiwave.cli import main; sys.exit(main(['theory']))")
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert proc.returncode == 0
    assert "Traceback" not in proc.stderr and "BrokenPipeError" not in proc.stderr
