"""(c) The velocity amplitudes through the depth: SPH against Airy deep water and the viscous pedal theory.

2D pedal tank, λ = 1 m, h/λ = 0.1 (the paper's Fig. 6 depth), h/dx = 8, deep-water design at ω̄ = 1,
2a/λ = 0.01, 8 periods; a column of 16 velocity probes at x = λ/2 records u, v, whose amplitudes |u|, |v|
(fitted at ω over the last 4 periods) are held against Airy deep water, |u| = |v| = aω e^{ky}, and the viscous
pedal theory of the designed orbit at the scheme's own ν. Reported: the largest errors over the inner 80 % of
the depth, as measured and scaled to the measured surface amplitude (the profile's shape, free of the
amplitude's error), the mean current, and the profiles. Draws them (``pedal_c_profiles.png``).

What it studies: the flow through the depth; every setting is the library's. Smoke: h/dx = 4, one period,
unsettled.
"""

from __future__ import annotations

import numpy as np

from fsiwave.analysis.pedal_waves import velocity_amplitudes
from fsiwave.scenes import build_scene, load_config
from fsiwave.simulation import Simulation
from fsiwave.analysis.stamped_figure import save_figure
from fsiwave.studies import runner
from fsiwave.studies.pedal_tank import amplitude_figures, run_cost, tank_overrides

RATIO = 0.1


def _values(a) -> list:
    """``a`` as a JSON list, None where there is no measurement."""
    return [float(x) if np.isfinite(x) else None for x in np.asarray(a, dtype=float)]


def _worst(measured, theory, inner):
    """The largest |measured/theory − 1| over the points ``inner`` that have a measurement."""
    err = np.abs(measured[inner] / theory[inner] - 1)
    return float(np.nanmax(err)) if np.any(np.isfinite(err)) else float("nan")


def run(args):
    """One row per spacing (default h/dx = 8), and the figure of the first."""
    spacings = [RATIO / 4] if args.smoke else args.dx or [RATIO / 8]
    periods, fit = (1.0, 1.0) if args.smoke else (8.0, 4.0)
    for i, dx in enumerate(spacings):
        scene = build_scene(load_config(overrides=tank_overrides(RATIO, dx, periods, fit, profile_points=16,
                                                                 settle=not args.smoke)))
        result = Simulation(scene, write=False, progress=False).run()
        u, v, u_mean = velocity_amplitudes(result.time, result.profile["vel"], result.omega, fit)
        y = np.asarray(result.profile["y"])
        a, omega, k = result.theory_amplitude, result.omega, float(scene.theory.k)
        response = scene.theory.response
        u_th, v_th = np.abs(np.asarray(response.u(y))), np.abs(np.asarray(response.v(y)))
        depth = scene.config.tank.depth
        inner = (y > -0.9 * depth) & (y < -0.1 * depth)
        scale = a / result.mean_amplitude
        row = runner.stamp({
            "depth_over_wavelength": RATIO, "depth_over_dx": round(RATIO / dx, 6), "dx": dx,
            **amplitude_figures(result),
            "u_max_error": _worst(np.abs(u), u_th, inner), "v_max_error": _worst(np.abs(v), v_th, inner),
            "u_shape_max_error": _worst(np.abs(u) * scale, u_th, inner),
            "v_shape_max_error": _worst(np.abs(v) * scale, v_th, inner),
            "u_mean_min_mm_s": 1e3 * float(np.nanmin(u_mean)), "u_mean_max_mm_s": 1e3 * float(np.nanmax(u_mean)),
            "y": y.tolist(), "u_sph": _values(np.abs(u)), "v_sph": _values(np.abs(v)),
            "airy_deep": (a * omega * np.exp(k * y)).tolist(), "u_theory": u_th.tolist(), "v_theory": v_th.tolist(),
            "u_mean": _values(u_mean), **run_cost(result)}, scene.config)
        if i == 0:
            _figure(row, depth, a * omega, scale, args.out / f"pedal_c_profiles{'_smoke' if args.smoke else ''}.png")
        yield row


def _figure(row: dict, depth: float, norm: float, scale: float, path) -> None:
    """|u|, |v| through the depth against the theories (velocities over a ω, m/s), stamped with the commit."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    stamp = row["provenance"]
    y = np.asarray(row["y"]) / depth
    u, v = (np.asarray(row[key], dtype=float) / norm for key in ("u_sph", "v_sph"))
    fig, ax = plt.subplots(figsize=(4.5, 4.5))
    ax.plot(u, y, "o", label="SPH |u|")
    ax.plot(v, y, "s", label="SPH |v|")
    ax.plot(u * scale, y, "o", mfc="none", label="SPH |u| × a/a_SPH")
    ax.plot(v * scale, y, "s", mfc="none", label="SPH |v| × a/a_SPH")
    ax.plot(np.asarray(row["airy_deep"]) / norm, y, "k-", label="Airy deep water e^{ky}")
    ax.plot(np.asarray(row["u_theory"]) / norm, y, "--", label="pedal theory |u|")
    ax.plot(np.asarray(row["v_theory"]) / norm, y, ":", label="pedal theory |v|")
    ax.set_xlabel("velocity amplitude / (a ω)")
    ax.set_ylabel("y / h")
    ax.set_title(f"h/λ = {row['depth_over_wavelength']:g}, h/dx = {row['depth_over_dx']:g}", fontsize=9)
    ax.legend(fontsize=7)
    fig.tight_layout()
    save_figure(fig, path, stamp)
