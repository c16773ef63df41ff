"""A figure saved with what made it (the analysis layer is the one that imports matplotlib)."""

from __future__ import annotations

from pathlib import Path

__all__ = ["save_figure"]


def save_figure(fig, path: Path, provenance: dict, dpi: int = 90) -> Path:
    """Save the matplotlib figure ``fig`` as ``path`` (PNG) stamped with what made it: the version and the
    commit (its first 12 digits) in a corner of the figure, the full ``provenance`` commit in the file's
    metadata; closes the figure and returns ``path``."""
    import matplotlib.pyplot as plt

    commit = provenance["commit"]
    short = commit[:12] + ("+dirty" if commit.endswith("+dirty") else "")
    fig.text(0.995, 0.005, f"fsiwave {provenance['version']}, {short}", ha="right", va="bottom", fontsize=6,
             color="0.4")
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=dpi, metadata={"Comment": f"fsiwave {provenance['version']} commit {commit}"})
    plt.close(fig)
    return path
