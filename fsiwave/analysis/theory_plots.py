"""Figures of the linear pedal theory: particle orbits through the depth and velocity-amplitude profiles."""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure  # no pyplot: no global backend state, safe in headless runs


def draw_orbits(ax, response, n_depths=11, fill=0.45, label=None, airy_reference=None):
    """Draw the particle orbits of a ``PedalResponse`` at ``n_depths`` mean depths from the bottom to the surface
    on ``ax`` in coordinates (x/h, y/h). All orbits share one scale, chosen so that the largest spans ``fill``
    of the depth spacing, so that their relative sizes are true; the major axis of each is drawn as a line (its
    tilt shows the rotation of the ellipses). ``airy_reference`` (an AiryWave or None) is drawn dashed at the
    same scale. Returns the scale factor used (plot units per metre of displacement)."""
    h = float(response.h)
    y = np.linspace(-h, 0.0, n_depths)
    xi_x, xi_y = (np.asarray(a) for a in response.displacement(y))
    major, _, angle = (np.asarray(a) for a in response.orbit_ellipse(y))
    spacing = 1.0 / max(n_depths - 1, 1)
    scale = fill * spacing / max(float(np.max(major)), 1e-300)
    tau = np.linspace(0.0, 2.0 * np.pi, 121)
    phase = np.exp(-1j * tau)
    for j, yj in enumerate(y):
        ex = scale * np.real(xi_x[j] * phase)
        ey = yj / h + scale * np.real(xi_y[j] * phase)
        ax.plot(ex, ey, color="C0", lw=1.0)
        dx, dy = scale * major[j] * np.cos(angle[j]), scale * major[j] * np.sin(angle[j])
        ax.plot([-dx, dx], [yj / h - dy, yj / h + dy], color="C3", lw=0.7)
    if airy_reference is not None:
        ref_x, ref_y = (np.asarray(a) for a in airy_reference.displacement(y))
        for j, yj in enumerate(y):
            ax.plot(scale * np.real(ref_x[j] * phase), yj / h + scale * np.real(ref_y[j] * phase),
                    color="0.5", lw=0.6, ls="--")
    ax.set_aspect("equal")
    ax.set_ylim(-1.0 - spacing, spacing)
    ax.set_xlim(-1.2 * spacing, 1.2 * spacing)
    ax.set_xticks([])
    if label:
        ax.set_title(label, fontsize=8)
    return scale


def orbit_figure(responses, labels, path, title=None, n_depths=11, airy_references=None):
    """Save a row of orbit panels (one per ``PedalResponse`` in ``responses``, titled by ``labels``) to the PNG
    file ``path``, in the manner of the paper's Fig. 7. ``airy_references`` optionally gives a deep-water
    AiryWave per panel, drawn dashed. Returns the path."""
    n = len(responses)
    fig = Figure(figsize=(1.3 * n + 0.8, 4.2))
    axes = fig.subplots(1, n, sharey=True, squeeze=False)
    for i, (resp, lab) in enumerate(zip(responses, labels)):
        ref = None if airy_references is None else airy_references[i]
        draw_orbits(axes[0, i], resp, n_depths=n_depths, label=lab, airy_reference=ref)
    axes[0, 0].set_ylabel("y / h")
    if title:
        fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    return path


def velocity_profile_figure(response, path, airy_reference=None, n_points=201, title=None):
    """Save the through-depth amplitude profiles |u|(y) and |v|(y), normalised by their surface values, of a
    ``PedalResponse`` (and of an optional AiryWave ``airy_reference``, dashed) to the PNG ``path`` (the kind of
    the paper's Fig. 6(i)). Returns the path."""
    h = float(response.h)
    y = np.linspace(-h, 0.0, n_points)
    u, v = np.abs(response.u(y)), np.abs(response.v(y))
    fig = Figure(figsize=(6.4, 3.6))
    ax = fig.subplots(1, 2, sharey=True)
    ax[0].plot(u / u[-1], y / h, label="viscous pedal theory")
    ax[1].plot(v / v[-1], y / h, label="viscous pedal theory")
    if airy_reference is not None:
        ua, va = np.abs(airy_reference.u(y)), np.abs(airy_reference.v(y))
        ax[0].plot(ua / ua[-1], y / h, "--", color="0.4", label="Airy deep water")
        ax[1].plot(va / va[-1], y / h, "--", color="0.4", label="Airy deep water")
    ax[0].set_xlabel("|u| / |u(0)|")
    ax[1].set_xlabel("|v| / |v(0)|")
    ax[0].set_ylabel("y / h")
    ax[0].legend(fontsize=7)
    for a in ax:
        a.grid(alpha=0.3)
    if title:
        fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    return path
