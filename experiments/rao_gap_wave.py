"""The wave a pedal RAO point's body meets: the body-free tank's wave along the whole tank, window by window.

An RAO point (``fsiwave rao``, pedal) holds the pedal theory's wave in a relaxation zone that covers the tank
except a gap of half a wavelength beyond each end of the hull; the RAO is per the body-free run's wave at the
body centre, in the middle of that gap. This script reruns such a body-free run — the rounded-bilge box's
``rao_rounded_box.py --resonance`` setting (α 0.002, h = 2 dx, ka = 0.012, pedal tank of at least 4 m,
24 periods) at one wavelength — with probes every λ/8 along the tank, and fits the wave amplitude and the
mean level at every probe over successive 6-period windows (3 periods apart). ``--no-zone`` runs the same
tank without the zone (the bare periodic pedal tank, warm-started as the RAO points are).

Writes ``results/rao_gap_wave_dx<mm>_L<λ>[_nozone]_T<N>.npz`` (the run's probe records; when it exists the
run is not repeated, only analysed), ``.csv`` (one row per window and probe: window start
and end in periods, x (m), amplitude / target, mean level (mm)), ``.md`` (per window: amplitude / target at
the body centre, its extremes over the tank, in the gap and inside the zone) and ``.png`` (amplitude /
target along the tank, one line per window, the zone shaded).
``--gap G``: the zone G wavelengths from the hull's ends instead of 0.5 (``sweep.relaxation_gap``; names get
``_gap<G>``).
Run: ``cd experiments && python rao_gap_wave.py [--dx 0.01] [--wavelength 0.75] [--periods 24] [--no-zone]
[--gap G]``.
"""

from __future__ import annotations

import csv
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
RESULTS = HERE / "results"
sys.path.insert(0, str(HERE))


def option(name: str, default: str) -> str:
    return sys.argv[sys.argv.index(name) + 1] if name in sys.argv else default


def body_free_run(dx: float, wavelength: float, periods: int, zone: bool, gap: float = 0.5):
    """Run the body-free tank of the rounded box's pedal RAO point at ``wavelength`` (m); returns its records:
    time (s), eta (n_t, n_probes) (m), probes (m), omega (rad/s), target amplitude (m), body_x, zone_half_width,
    tank_length, half_body (m), particles, steps."""
    from fsiwave.rao import (RELAXATION_RATE, RELAXED_MIN_WAVELENGTHS, hull_length, hull_on_cell_faces, point_config,
                                      relaxation_half_width)
    from fsiwave.scenes import build_scene
    from fsiwave.scenes.body import add_pedal_relaxation, hull_half_length, scene_body, start_with_pedal_wave
    from fsiwave.scenes.config import BodyConfig, load_config
    from fsiwave.simulation import Simulation
    from fsiwave.sweep import SweepPoint

    from rao_rounded_box import rounded_hull

    hull = rounded_hull(0.04)
    settings = [f'body.mesh="{hull.relative_to(HERE)}"', "sph.h_factor=2.0", 'body.slip="free-slip"',
                "tank.length=4.0", "sweep.steepness=0.00375", f"sweep.run_periods={periods}",
                f"sweep.fit_periods={periods / 2:g}", f"sweep.wavelengths=[{wavelength}]", f"sph.dx={dx}"]
    base = load_config(text=(HERE / "rao_box.toml").read_text(), overrides=settings, sweep_base=True)
    config, fig = point_config(base, SweepPoint("pedal", 0, wavelength=wavelength), RELAXED_MIN_WAVELENGTHS,
                               hull_length(base))  # as run_rao_point sizes it
    length, lam = config.tank.length, fig["wavelength"]
    half_body = hull_half_length(scene_body(build_scene(config)))
    x_b = hull_on_cell_faces(fig["body_x"], half_body, dx)  # where run_rao_point puts it
    probes = [round(float(x), 6) for x in np.arange(0.0, length - 1e-9, lam / 8)]
    scene = start_with_pedal_wave(build_scene(config.replace(body=BodyConfig()).with_values(
        {"output.probes_x": probes})))
    half_width = relaxation_half_width(length, half_body, lam, gap)
    if zone:
        scene = add_pedal_relaxation(scene, half_width, RELAXATION_RATE * fig["omega"],
                                     centre=(x_b + 0.5 * length) % length)
    result = Simulation(scene, write=False, progress=False).run()
    return {"time": result.time, "eta": result.eta, "probes": np.asarray(probes), "omega": fig["omega"],
            "target": float(scene.theory_amplitude), "body_x": x_b, "zone_half_width": half_width,
            "tank_length": length, "half_body": half_body, "particles": result.particles, "steps": result.steps}


def main():
    import os

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from fsiwave.analysis.harmonics import fit_harmonic

    os.chdir(HERE)
    dx, wavelength = float(option("--dx", "0.01")), float(option("--wavelength", "0.75"))
    periods, zone = int(option("--periods", "24")), "--no-zone" not in sys.argv
    gap = float(option("--gap", "0.5"))
    tag = (f"rao_gap_wave_dx{round(1e3 * dx)}_L{wavelength:g}{'' if zone else '_nozone'}"
           f"{f'_gap{gap:g}' if gap != 0.5 and zone else ''}_T{periods}")
    records = RESULTS / f"{tag}.npz"
    if not records.exists():  # a finished run is kept: rerunning only re-analyses it
        np.savez_compressed(records.with_name(f".{tag}.tmp.npz"), **body_free_run(dx, wavelength, periods, zone, gap))
        records.with_name(f".{tag}.tmp.npz").replace(records)
    with np.load(records) as data:
        fig = {name: data[name][()] for name in data.files}
    probes, target, omega = fig["probes"], float(fig["target"]), float(fig["omega"])
    x_b, length = float(fig["body_x"]), float(fig["tank_length"])
    period = 2 * np.pi / omega
    # periodic distance from the body centre: the gap is |d| < half_body + λ/2, the zone the rest
    distance = np.abs((probes - x_b + 0.5 * length) % length - 0.5 * length)
    in_gap = distance < 0.5 * length - fig["zone_half_width"]
    rows, lines = [], [f"Body-free pedal tank of the rounded box's RAO point, λ = {wavelength:g} m (λ/L = "
                       f"{wavelength / 0.3:.3g}), dx = {1e3 * dx:g} mm, {'with' if zone else 'without'} the "
                       f"relaxation zone; tank {length:g} m, body centre {x_b:.3f} m, target {1e3 * target:.4f} mm, "
                       f"{fig['particles']} particles, {fig['steps']} steps.", "",
                       "| periods | amplitude / target at the body centre | min / max in the gap | "
                       "min / max in the zone | mean level (mm, tank average) |", "|---|---|---|---|---|"]
    fig_plot, ax = plt.subplots(figsize=(8, 4))
    for start in range(3, periods - 5, 3):
        window = fit_harmonic(fig["time"], fig["eta"], omega, t_start=start * period, t_end=(start + 6) * period)
        amplitude = np.abs(np.asarray(window.complex_amplitude)) / target
        level = 1e3 * np.asarray(window.mean)
        rows += [(start, start + 6, f"{x:.5f}", f"{a:.5f}", f"{m:.4f}") for x, a, m in zip(probes, amplitude, level)]
        zone_part = amplitude[~in_gap] if np.any(~in_gap) else amplitude
        lines.append(f"| {start}–{start + 6} | {np.interp(x_b, probes, amplitude):.3f} | "
                     f"{amplitude[in_gap].min():.3f} / {amplitude[in_gap].max():.3f} | {zone_part.min():.3f} / "
                     f"{zone_part.max():.3f} | {level.mean():+.3f} |")
        ax.plot(probes, amplitude, label=f"periods {start}–{start + 6}")
    if zone:
        ax.axvspan(x_b - fig["half_body"] - gap * wavelength, x_b + fig["half_body"] + gap * wavelength,
                   color="0.9", label="gap (no relaxation)")
    ax.axvspan(x_b - fig["half_body"], x_b + fig["half_body"], color="0.7", label="hull (absent in this run)")
    ax.set(xlabel="x (m)", ylabel="wave amplitude / target", title=tag)
    ax.legend(fontsize=7)
    fig_plot.tight_layout()
    fig_plot.savefig(RESULTS / f"{tag}.png", dpi=120)
    with open(RESULTS / f"{tag}.csv", "w", newline="") as handle:
        writer = csv.writer(handle)
        writer.writerow(["period_start", "period_end", "x", "amplitude_over_target", "mean_level_mm"])
        writer.writerows(rows)
    text = "\n".join(lines) + "\n"
    (RESULTS / f"{tag}.md").write_text(text)
    print(text)


if __name__ == "__main__":
    main()
