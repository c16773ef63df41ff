"""What made a result: package version, git commit, machine and, where given, the resolved configuration.

Every result file the package or its studies write carries :func:`provenance`'s dict, so that a number
can be traced to the code and the settings that produced it.
"""

from __future__ import annotations

import datetime
import os
import platform
import subprocess
from pathlib import Path

__all__ = ["provenance", "git_commit"]

_ROOT = Path(__file__).resolve().parents[2]


def git_commit() -> str:
    """The commit of the source tree the package runs from (``+dirty`` when it has uncommitted changes), or
    ``unknown`` outside a git checkout (an installed wheel)."""
    try:
        commit = subprocess.run(["git", "-C", str(_ROOT), "rev-parse", "HEAD"], capture_output=True, text=True,
                                timeout=10, check=True).stdout.strip()
        dirty = subprocess.run(["git", "-C", str(_ROOT), "status", "--porcelain", "--untracked-files=no"],
                               capture_output=True, text=True, timeout=10, check=True).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return "unknown"
    return commit + ("+dirty" if dirty else "")


def provenance(config_toml: str | None = None) -> dict:
    """Version, commit, date (UTC), machine, Python and numba versions and, where given, the resolved
    configuration as TOML text (:func:`fsiwave.scenes.config.dump_toml`)."""
    from importlib import metadata

    from fsiwave import __version__

    out = {"version": __version__, "commit": git_commit(),
           "date": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
           "machine": f"{platform.machine()}, {os.cpu_count()} cores, {platform.system()} {platform.release()}",
           "python": platform.python_version(), "numba": metadata.version("numba")}
    if config_toml is not None:
        out["config"] = config_toml
    return out
