"""Speed against error of the 2D box's RAO points, pedal and paddle tanks, at three particle spacings.

The sweep of ``rao_box_sweep`` (``rao_box.toml`` at the default RAO protocol) at dx = 30, 20 and 10 mm (hull
10 / 15 / 30 spacings long, 2.7 / 4 / 8 over the draft), at λ/L = 3 (off both resonances) and 4 (the heave
peak and the pitch resonance), pedal and paddle. Each point's error of |heave|/a and |pitch|/(ka) against
bem2d (deep-water incident wave for the pedal points, Airy for the paddle ones) beside its cost: particle-steps
of both runs (the body-free incident-wave run and the body run) and their wall time. Writes the figure
``rao_speed_error.png`` (|error| against particle-steps).
"""

from __future__ import annotations

from pathlib import Path
from typing import Iterator

from fsiwave.studies import runner

HERE = Path(__file__).resolve().parent
SCENE = HERE / "rao_box.toml"
WAVELENGTHS = (0.9, 1.2)
SMOKE = ["sph.settle=false", "sweep.run_periods=1", "sweep.fit_periods=1", "sweep.wavelengths=[0.9]"]


def folder(method: str, dx: float, wavelengths, tag: str = "") -> str:
    """The raw sweep folder of one setting, named as ``rao_box_sweep`` names its own: the two cases share the
    points they have in common (a rerun resumes a folder's stored points)."""
    return f"rao_box_{method}_dx{1e3 * dx:g}_L{'-'.join(f'{w:g}' for w in wavelengths)}{tag}"


def figure(rows, path: Path) -> None:
    """|heave| and |pitch| error against particle-steps per point, per wavemaker and λ/L; the commit in the
    title."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from fsiwave.io.provenance import git_commit

    fig, axes = plt.subplots(1, 2, figsize=(10, 4), sharey=True)
    ratios = sorted({round(r["lambda_over_L"], 1) for r in rows})
    for ax, quantity in zip(axes, ("heave", "pitch")):
        for method, colour in (("pedal", "C0"), ("paddle", "C1")):
            for ratio, marker in zip(ratios, "osd^v"):
                sel = sorted((r for r in rows if r["method"] == method and round(r["lambda_over_L"], 1) == ratio),
                             key=lambda r: r["particle_steps"])
                if not sel:
                    continue
                ax.plot([r["particle_steps"] for r in sel], [100 * abs(r[f"{quantity}_error"]) for r in sel],
                        marker=marker, color=colour, label=f"{method}, λ/L = {ratio:g}")
                for r in sel:
                    ax.annotate(f"{1e3 * r['dx']:g} mm", (r["particle_steps"], 100 * abs(r[f"{quantity}_error"])),
                                fontsize=7, textcoords="offset points", xytext=(4, 3))
        ax.set_xscale("log")
        ax.set_xlabel("particle-steps per point (both runs)")
        ax.set_title(f"|{quantity} RAO error| against bem2d")
        ax.grid(True, which="both", alpha=0.3)
    axes[0].set_ylabel("error (%)")
    axes[0].legend(fontsize=8)
    fig.suptitle(f"2D box barge at the defaults: RAO error against cost (commit {git_commit()[:12]})")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def run(args) -> Iterator[dict]:
    """One row per point, wavemaker and spacing; then the figure (smoke: one pedal point at 50 mm over one
    period, the point of ``rao_box_sweep``'s smoke)."""
    from fsiwave.rao import load_study, point_summary, run_points

    rows = []
    for dx in (0.05,) if args.smoke else args.dx or (0.03, 0.02, 0.01):
        base = load_study(SCENE, overrides=[f"sph.dx={dx}", f"sweep.wavelengths={list(WAVELENGTHS)}",
                                            *(SMOKE if args.smoke else [])])
        for method in ("pedal",) if args.smoke else ("pedal", "paddle"):
            out = args.out / "raw" / folder(method, dx, base.sweep.wavelengths, "_smoke" if args.smoke else "")
            study = run_points(base, out, method=method)
            for row in study.rows:
                rows.append(runner.stamp({"dx": dx, **point_summary(row, study.reference, study.body_length)}, base))
                yield rows[-1]
    figure(rows, args.out / f"rao_speed_error{'_smoke' if args.smoke else ''}.png")
