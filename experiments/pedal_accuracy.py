"""Accuracy table of the pedal tank started inside its steady wave: amplitude, probe spread, velocity, cost.

2D pedal tank one wavelength long (λ = 1 m), deep-water design at ω̄ = 1 (orbit from the viscous pedal
theory at the SPH scheme's own viscosity α h c₀/8), steepness 2a/λ = 0.01, ``wave.start = "steady"``: the
fluid starts on the linear solution (displacement, velocity, pressure) and the bottom on its orbit without
a ramp, so the ramp's free wave of the rest start is absent. ``PERIODS`` periods, the amplitude fitted at ω
over the last ``FIT`` periods at four probes, at three or four resolutions (particles over the depth h/dx) per
depth, with the default smoothing length h_sml = 1.3 dx and with 2 dx, plus one steeper run (ka ≈ 0.1) at ten
particles per wave height (``STEEP_CASES``). Also: the two-frequency diagnostic
(forced part at ω and any free wave at the tank's own ω₀, ``forced_and_free``), the vertical-velocity
amplitude at mid-depth and near the surface against the pedal theory, wall time and particle-steps.

Usage: ``python pedal_accuracy.py --only 0.1 --h-factor 2.0`` runs (and caches) one depth and smoothing
length, ``--steep`` the steep case; without them every case is run (or read from the cache of
``pedal_common.run_case``) and experiments/results/pedal_accuracy.{csv,md} are written (``--no-steep``
leaves the steep case out). ``--ten-per-height [--only R]`` runs the acceptance cases at ten particles per
wave height (``TEN_PER_HEIGHT``) and, without ``--only``, also the small-wave control and writes
pedal_accuracy_ten_per_height.{csv,md}. ``--lattice fixed`` runs the bed on the fixed lattice (``wave.bed_lattice``)
and writes pedal_accuracy_fixed.{csv,md}; ``--lattice material`` (the table before that option existed)
is the default.
"""

import sys

import numpy as np

from fsiwave.analysis.harmonics import fit_last_periods
from fsiwave.theory import dispersion_omega
from pedal_common import RESULTS, forced_and_free, run_case, tank_overrides, write_csv

CASES = {0.05: (4, 6, 8), 0.10: (4, 8, 12), 0.15: (6, 9, 12)}
FINE_CASES = {0.05: (12, 16), 0.10: (16, 24), 0.15: (18, 24)}
"""Further resolutions run with h_sml = 2 dx only."""
H_FACTORS = (1.3, 2.0)
"""Smoothing length / dx: 1.3 (the configuration default) and 2.0 (free waves within 2 % of linear theory)."""
PERIODS, FIT = 6.0, 4.0
HEADER = ["h_factor", "h_over_lambda", "h_over_dx", "dx_m", "H_over_dx", "particles", "steps", "theory_mm", "measured_mm",
          "error_pct", "probe_spread_pct", "forced_error_pct", "free_wave_mm", "v_mid_error_pct",
          "y_surface_m", "v_surface_error_pct", "nu_effective_m2s", "c0_ms", "wall_s", "particle_steps",
          "particle_steps_per_s"]


STEEP_CASES = ((2.0, 0.10, 24, 0.042, 3.0, 2.0), (2.0, 0.15, 36, 0.042, 3.0, 2.0))
"""(h_factor, h/λ, h/dx, 2a/λ, periods, fit periods) of the runs at ten particles per wave height (H/dx = 10.1,
ka = 0.13, 6 720 and 9 600 particles, so only 3 periods: what the shared machine allowed)."""
TEN_PER_HEIGHT = {0.05: (2.0, 0.05, 50, 0.01, 4.0, 3.0), 0.10: (2.0, 0.10, 24, 0.042, 12.0, 10.0),
                  0.15: (2.0, 0.15, 36, 0.042, 12.0, 10.0)}
"""The acceptance runs at ten particles per wave height on the fixed bed lattice (``--ten-per-height``): at
h/λ = 0.05 the small steepness 2a/λ = 0.01 itself at h/dx = 50 (λ/dx = 1000, about 51 000 particles, 4
periods); at 0.1 and 0.15 the steep cases over 12 periods, fitted over the last 10, so that the
two-frequency split separates the forced wave from the free wave the linear start launches (their beat
period is 7–40 wave periods)."""
SMALL_WAVE_CONTROL = (2.0, 0.15, 36, 0.01, 12.0, 10.0)
"""The h/λ = 0.15 case at the same 36 particles over the depth with a small wave (2a/λ = 0.01, H/dx = 2.4), over
the same 12 periods: how much of the steep case's error is the resolution and how much the steepness."""


def case(h_factor, ratio, n, steepness=0.01, periods=PERIODS, fit=FIT, lattice="material"):
    """Run one steady-start case (smoothing length / dx = h_factor, h/λ = ratio, h/dx = n, wave steepness
    2a/λ = steepness, over ``periods`` with the last ``fit`` fitted, bed particles ``lattice``) and return
    its table row."""
    overrides = tank_overrides(ratio, n, periods=periods, ramp=0.0, fit=fit, amplitude_steepness=steepness)
    overrides += ["wave.start=steady", f"sph.h_factor={h_factor!r}"]
    overrides += [f"wave.bed_lattice={lattice}"]
    scene, result, wall = run_case(overrides)
    k, h = 2 * np.pi, ratio
    theory = result.theory_amplitude
    forced, free, _ = forced_and_free(result.time, result.eta, result.omega, dispersion_omega(k, h),
                                      (periods - fit) * scene.period)
    # Column points above the trough see no fluid part of the time (NaN); only points wet throughout count.
    wet = np.all(np.isfinite(result.profile["vel"][:, :, 1]), axis=0)
    v = np.full(wet.shape, np.nan, dtype=complex)
    v[wet] = fit_last_periods(result.time, result.profile["vel"][:, wet, 1], result.omega, fit).complex_amplitude
    y = np.asarray(result.profile["y"])
    v_theory = np.abs(np.asarray(scene.theory.response.v(y)))
    mid = int(np.argmin(np.abs(y + 0.5 * h)))
    # The highest column point that stays in the water through the trough (y < -1.5 a).
    top = int(np.flatnonzero((y < -1.5 * theory) & wet)[-1])
    v_err = np.abs(v) / v_theory - 1
    return [h_factor, ratio, n, scene.config.sph.dx, 2 * scene.config.wave.amplitude / scene.config.sph.dx, result.particles,
            result.steps, theory * 1e3, result.mean_amplitude * 1e3, 100 * (result.mean_amplitude / theory - 1),
            100 * result.probe_spread, 100 * (float(np.mean(forced)) / theory - 1), float(np.mean(free)) * 1e3,
            100 * float(v_err[mid]), float(y[top]), 100 * float(v_err[top]), scene.info["nu_effective"],
            scene.info["c0"], wall, result.particles * result.steps, result.particle_steps_per_second]


def markdown(rows):
    """The table as Markdown text."""
    cols = ["h_sml/dx", "h/λ", "h/dx", "H/dx", "particles", "steps", "theory mm", "SPH mm", "error", "probe spread",
            "forced part", "free wave mm", "v amplitude mid-depth", "v amplitude near surface (y)", "wall s",
            "particle-steps"]
    lines = ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    for r in rows:
        d = dict(zip(HEADER, r))
        lines.append(
            f"| {d['h_factor']:g} | {d['h_over_lambda']:g} | {d['h_over_dx']} | {d['H_over_dx']:.1f} | {d['particles']} | {d['steps']} | "
            f"{d['theory_mm']:.3f} | {d['measured_mm']:.3f} | {d['error_pct']:+.1f} % | {d['probe_spread_pct']:.1f} % | "
            f"{d['forced_error_pct']:+.1f} % | {d['free_wave_mm']:.2f} | {d['v_mid_error_pct']:+.1f} % | "
            f"{d['v_surface_error_pct']:+.1f} % ({d['y_surface_m']:.3f} m) | {d['wall_s']:.0f} | "
            f"{d['particle_steps']:.3g} |")
    return "\n".join(lines) + "\n"


def main(only=None, h_factors=H_FACTORS, lattice="material"):
    rows = []
    for h_factor, (ratio, resolutions) in ((f, c) for f in h_factors for c in CASES.items()):
        if only is not None and ratio not in only:
            continue
        if h_factor == 2.0:
            resolutions = resolutions + FINE_CASES[ratio]
        for n in resolutions:
            row = case(h_factor, ratio, n, lattice=lattice)
            rows.append(row)
            print(" ".join(f"{v:.4g}" if isinstance(v, float) else str(v) for v in row), flush=True)
    if only is not None:
        return
    if "--no-steep" not in sys.argv:
        for spec in STEEP_CASES:
            rows.append(case(*spec, lattice=lattice))
    name = "pedal_accuracy" + ("" if lattice == "material" else f"_{lattice}")
    write_csv(name, HEADER, rows)
    text = ("# Pedal tank started in its steady wave: accuracy against the viscous linear theory\n\n"
            f"2D, λ = 1 m, 2a/λ = 0.01, ω̄ = 1 deep-water design, α = 0.01, δ = 0.1, Wendland, smoothing length "
            "h_sml = 1.3 dx (default) and 2 dx, "
            f"bed lattice {lattice} (wave.bed_lattice), {PERIODS:g} periods, fit at ω over the last {FIT:g}; error = SPH/theory − 1 (probe mean); "
            "|v| errors = fitted vertical-velocity amplitude at x = 0.5 m against the pedal theory"
            + ("" if "--no-steep" in sys.argv else f"; the last {len(STEEP_CASES)} rows: 2a/λ = "
               + ", ".join(f"{c[3]:g} ({c[4]:g} periods, fit over the last {c[5]:g})" for c in STEEP_CASES))
            + ".\n\n"
            + markdown(rows))
    (RESULTS / f"{name}.md").write_text(text)


if __name__ == "__main__":
    only = [float(v) for v in sys.argv[sys.argv.index("--only") + 1].split(",")] if "--only" in sys.argv else None
    factors = (tuple(float(v) for v in sys.argv[sys.argv.index("--h-factor") + 1].split(","))
               if "--h-factor" in sys.argv else H_FACTORS)
    lattice = sys.argv[sys.argv.index("--lattice") + 1] if "--lattice" in sys.argv else "material"
    if "--steep" in sys.argv:
        for spec in STEEP_CASES:
            print(case(*spec, lattice=lattice), flush=True)
        sys.exit(0)
    if "--ten-per-height" in sys.argv:
        # the cases of --only; without it all of them, the control, and the table
        rows = []
        for ratio, spec in TEN_PER_HEIGHT.items():
            if only is None or ratio in only:
                rows.append(case(*spec, lattice="fixed"))
                print(" ".join(f"{v:.4g}" if isinstance(v, float) else str(v) for v in rows[-1]), flush=True)
        if only is None:
            rows.append(case(*SMALL_WAVE_CONTROL, lattice="fixed"))
            write_csv("pedal_accuracy_ten_per_height", HEADER, rows)
            (RESULTS / "pedal_accuracy_ten_per_height.md").write_text(
                "# Pedal tank at ten particles per wave height (fixed bed lattice, h_sml = 2 dx, α = 0.01)\n\n"
                + "; ".join(f"h/λ = {c[1]:g}: 2a/λ = {c[3]:g}, {c[4]:g} periods, fit over the last {c[5]:g}"
                            for c in TEN_PER_HEIGHT.values())
                + "; last row: the small-wave control at h/λ = 0.15 (2a/λ = 0.01, 12 periods, fit over the last 10)"
                + ".\n\n" + markdown(rows))
        sys.exit(0)
    main(only, factors, lattice)
