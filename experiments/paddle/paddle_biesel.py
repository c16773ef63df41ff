"""The paddle tank's generated wave and near field at kh ≈ 1.5, ten particles per wave height: the amplitude
one to two wavelengths from a piston and a bottom-hinged flap against Biésel's transfer function, and the
evanescent near field of the first wavelength against ``PaddleDesign.near_field`` (Biésel's series).

λ = 1 m, h = 0.24 m (kh = 1.508), H = 75 mm (H/λ = 0.075, 59 % of the breaking limit), dx = 7.5 mm
(H/dx = 10, λ/dx = 133, h/dx = 32), fluid 2.6 m long with a 0.6 m damping zone, 6 periods (1 period ramp,
fit over the last 1.5: the fully ramped wave has passed 2 λ by then), at the library's defaults. Each row
also gives how the amplitudes move with the fit window (its start, 1 or 3 harmonics). Draws
``paddle_near_field.png`` (amplitude against distance, both paddles, with the near-field theory).

Smoke: the piston at dx = 40 mm for 2 periods, unsettled.
"""

from __future__ import annotations

import numpy as np

from fsiwave.analysis.harmonics import fit_harmonic
from fsiwave.analysis.paddle_decay import decay_fit
from fsiwave.studies import runner
from fsiwave.studies.paddle_tank import paddle_tank_toml, run_in_memory

WAVELENGTH, DEPTH, AMPLITUDE, DX, LENGTH, ABSORBER = 1.0, 0.24, 0.0375, 0.0075, 2.6, 0.6
PERIODS = 6.0
REFITS = ((2.0, 3), (1.5, 1), (1.5, 3), (1.0, 1), (1.0, 3))
"""(window length in periods before the end, harmonics fitted together) of the fit-sensitivity check."""


def probes() -> np.ndarray:
    """Gauge positions (m): every 0.025 λ over the first wavelength, every 0.1 λ from 1 to 2 λ."""
    return np.concatenate([np.arange(0.075, 1.0, 0.025), np.arange(1.0, 2.0001, 0.1)])


def _refit(result, target) -> list[dict]:
    """The amplitudes over 1-2 λ, extrapolated to the paddle and at the first probe (over ``target``, m) for
    each window and harmonic count of ``REFITS``."""
    t, x = result.time, np.asarray(result.probes_x)
    period = 2 * np.pi / result.omega
    band = (x >= WAVELENGTH) & (x <= 2 * WAVELENGTH)
    out = []
    for window, harmonics in REFITS:
        a = np.asarray(fit_harmonic(t, result.eta, result.omega, t_start=t[-1] - window * period, t_end=t[-1],
                                    harmonics=harmonics).amplitude)
        a0, delta = decay_fit(x, a, 0.5, 2.0)
        out.append({"window_periods": window, "harmonics": harmonics,
                    "mean_1_2_over_biesel": float(np.mean(a[band]) / target), "x0_over_biesel": a0 / target,
                    "decay_per_m": delta, "first_probe_over_biesel": float(a[0] / target)})
    return out


def row(paddle: str, dx: float, smoke: bool = False) -> dict:
    """The stamped row of one ``paddle`` (piston or flap) at spacing ``dx`` (m)."""
    gauges = probes()
    if smoke:  # the coarse spacing's paddle excursion (S/2 + 2 dx) would reach the first gauges
        gauges = gauges[gauges >= 0.15 * WAVELENGTH]
    text = paddle_tank_toml(paddle, DEPTH, WAVELENGTH, AMPLITUDE, LENGTH, gauges, periods=2.0 if smoke else PERIODS,
                            fit=1.0 if smoke else 1.5, dx=dx, ramp=1.0, beach_length=ABSORBER,
                            settle=False if smoke else None)
    scene, result, wall = run_in_memory(text)
    x, amp = np.asarray(result.probes_x), np.asarray(result.amplitude)
    design = scene.theory
    near = design.near_field(x)
    band = (x >= WAVELENGTH) & (x <= 2 * WAVELENGTH)
    mean_band = float(np.mean(amp[band]))
    a0, delta = decay_fit(x, amp, 0.5, 2.0)
    return runner.stamp({
        "paddle": paddle, "dx": dx, "kh": design.k * DEPTH, "height_to_stroke": design.height_to_stroke,
        "stroke": design.stroke, "biesel_amplitude": design.amplitude, "mean_1_2": mean_band,
        "error_1_2": mean_band / design.amplitude - 1, "extrapolated_x0": a0, "error_x0": a0 / design.amplitude - 1,
        "decay_per_m": delta, "wave_height_over_dx": 2 * AMPLITUDE / dx,
        "x": x.tolist(), "amplitude": amp.tolist(), "phase": np.asarray(result.phase).tolist(),
        "theory_abs": np.abs(near).tolist(), "theory_phase": np.angle(near).tolist(),
        "refit": _refit(result, design.amplitude),
        "particles": int(result.particles), "steps": int(result.steps), "wall_s": round(wall, 1)}, scene.config)


def plot(rows, path) -> None:
    """The near-field figure of ``rows`` (amplitude over the far-field theory against x/λ), written to ``path``."""
    from matplotlib.figure import Figure

    fig = Figure(figsize=(10, 4))
    axes = fig.subplots(1, 2)
    for r, colour in zip(rows, ("C0", "C1", "C2", "C3")):
        x, a, th = (np.asarray(r[k]) for k in ("x", "amplitude", "theory_abs"))
        for ax in axes:
            ax.plot(x / WAVELENGTH, a / th[-1], "o", ms=3, color=colour,
                    label=f"{r['paddle']}: SPH (H/dx = {r['wave_height_over_dx']:.0f})")
            ax.plot(x / WAVELENGTH, th / th[-1], "-", color=colour, label=f"{r['paddle']}: Biésel near field")
    axes[0].set_xlim(0, 1.0)
    axes[0].set_title("first wavelength: evanescent near field", fontsize=9)
    axes[1].set_title("amplitude against distance from the paddle", fontsize=9)
    for ax in axes:
        ax.set_xlabel("x / λ")
        ax.set_ylabel("a / a_Biésel (far field)")
        ax.legend(fontsize=7)
    stamp = rows[0]["provenance"]
    fig.suptitle(f"paddle_biesel: fsiwave {stamp['version']}, commit {stamp['commit'][:12]}", fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=100)


def run(args):
    """Each paddle of ``--paddle`` at dx = 7.5 mm or each of ``--dx`` (smoke: the piston at 40 mm); draws
    ``paddle_near_field.png`` in ``--out`` from the rows of this run."""
    rows = []
    for dx in ((0.04,) if args.smoke else args.dx or (DX,)):
        for paddle in (("piston",) if args.smoke else args.paddle):
            rows.append(row(paddle, dx, args.smoke))
            yield rows[-1]
    plot(rows, args.out / f"paddle_near_field{'_smoke' if args.smoke else ''}.png")
