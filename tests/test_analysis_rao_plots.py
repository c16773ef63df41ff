"""The RAO figure draws every method on shared λ/L axes and rejects bad input."""

import numpy as np
import pytest

from fsiwave.analysis.rao import RAOPoint
from fsiwave.analysis.rao_plots import plot_rao


def _points(method, wavelengths, heave):
    return [RAOPoint(1.0, 6.28, lam, method, 0.01, h, -10.0, 0.8, 90.0, 0.01, 0, 0, 0.0)
            for lam, h in zip(wavelengths, heave)]


def test_plot_groups_methods_and_scales_by_length(tmp_path):
    pts = _points("sph", [2.0, 1.0, 3.0], [1.1, 0.4, 1.0]) + _points("bem2d", np.linspace(0.5, 3, 8), np.ones(8))
    fig = plot_rao(pts, body_length=0.5)
    heave_ax = fig.axes[0]
    lines = {line.get_label(): line for line in heave_ax.get_lines() if not line.get_label().startswith("_")}
    assert set(lines) == {"sph", "bem2d"}
    np.testing.assert_allclose(lines["sph"].get_xdata(), [2.0, 4.0, 6.0])  # sorted, divided by L
    np.testing.assert_allclose(lines["sph"].get_ydata(), [0.4, 1.1, 1.0])
    assert lines["sph"].get_linestyle() == "None" and lines["bem2d"].get_linestyle() == "-"
    assert len(fig.axes) == 4
    out = plot_rao(pts, 0.5, path=tmp_path / "rao.png", phases=False)
    assert out.stat().st_size > 1000


def test_plot_rejects_bad_input():
    with pytest.raises(ValueError, match="empty"):
        plot_rao([], 1.0)
    with pytest.raises(ValueError, match="body_length"):
        plot_rao(_points("sph", [1.0], [1.0]), 0.0)
