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
