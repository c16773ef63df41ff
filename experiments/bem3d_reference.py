"""The 3D linear reference (Capytaine, ``pip install -e ".[bem]"``) for the RAO experiments.

(1) How close to 2D a long prism is: the RAO box section (0.3 m along the wave, 0.16 m high, draft 0.08 m,
G 0.05 m above the keel, heave and pitch free, water 0.3 m deep, as ``rao_box.toml``) extruded across the
tank to widths W = 0.6 and 1.2 m (2 and 4 hull lengths; 8 would take about an hour on one core), in beam
seas (the wave along the section), against ``fsiwave.theory.bem2d.section_rao`` per metre: heave and pitch RAOs, heave added mass
and damping per metre, at the eight λ/L = 2.5 … 6 of the 2D sweep (finite-depth incident wave, open water).
(2) The 3D box of the floating-box checks (0.32 × 0.2 × 0.2 m, draft 0.1 m, G 0.05 m above the keel,
depth 0.3 m) in head seas, heave and pitch free: RAOs at λ/L = 2.5 … 6 and its undamped heave natural
period from C33 / (m + A33(ω)) = ω².

Writes results/bem3d_quasi2d.csv (and one file per width), results/bem3d_box.csv and results/bem3d_quasi2d.png.
Run: ``python experiments/bem3d_reference.py`` (about 10 min on one core).
"""

from __future__ import annotations

import csv
import math
import time

import numpy as np
from scipy.optimize import brentq

from fsiwave.bodies.hullforms import box_mesh
from fsiwave.constants import WATER_DENSITY
from fsiwave.theory.bem2d import rectangle, section_rao
from fsiwave.theory.bem3d import hull_rao
from fsiwave.theory.dispersion import dispersion_omega
from paddle_common import RESULTS, write_rows

DEPTH = 0.3
SECTION = dict(length=0.3, height=0.16, draft=0.08, cog_above_keel=0.05)
WIDTHS = (0.6, 1.2)
LAMBDA_OVER_L = (2.5, 3.0, 3.5, 4.0, 4.5, 5.0, 5.5, 6.0)
PANEL = 0.04


def box(length, height, width, draft):
    """A box along x (``length``), y up (``height``), z across (``width``) floating at ``draft`` (m)."""
    return box_mesh(length, width, height).apply_translation((0.0, -draft, 0.0))


def quasi_2d():
    s = SECTION
    omegas = np.array([dispersion_omega(2 * math.pi / (r * s["length"]), DEPTH) for r in LAMBDA_OVER_L])
    mass_2d = WATER_DENSITY * s["length"] * s["draft"]
    y_g = -s["draft"] + s["cog_above_keel"]
    inertia_2d = mass_2d * (s["length"] ** 2 + s["height"] ** 2) / 12  # per metre, about G (uniform block)
    ref = section_rao(rectangle(s["length"], s["draft"], freeboard=s["height"] - s["draft"]), omegas, DEPTH,
                      mass_2d, (0.0, y_g), inertia_2d, dofs=("heave", "pitch"))
    rows = []
    for width in WIDTHS:
        cache = RESULTS / f"bem3d_quasi2d_W{width:g}.csv"
        if cache.exists():  # one file per width, so that an interrupted run keeps what it finished
            rows += [{k: float(v) for k, v in r.items()} for r in csv.DictReader(open(cache))]
            continue
        start = time.perf_counter()
        part = []
        mass = mass_2d * width
        inertia = np.diag([mass * (s["height"] ** 2 + width ** 2) / 12, mass * (s["length"] ** 2 + width ** 2) / 12,
                           inertia_2d * width])
        r = hull_rao(box(s["length"], s["height"], width, s["draft"]), omegas, DEPTH, mass, (0.0, y_g, 0.0),
                     inertia, dofs=("heave", "pitch"), panel_size=PANEL)
        wall = time.perf_counter() - start
        for i, ratio in enumerate(LAMBDA_OVER_L):
            part.append(dict(width=width, width_over_length=width / s["length"], wavelength_over_length=ratio,
                             omega=omegas[i], heave_3d=r.heave_rao[i], heave_2d=ref.heave_rao[i],
                             pitch_3d=r.pitch_rao_per_ka[i], pitch_2d=ref.pitch_rao_per_ka[i],
                             heave_added_mass_per_m_3d=r.added_mass[i, 1, 1] / width,
                             heave_added_mass_2d=ref.added_mass[i, 1, 1],
                             heave_damping_per_m_3d=r.damping[i, 1, 1] / width, heave_damping_2d=ref.damping[i, 1, 1],
                             panels=r.panels, wall_seconds=wall))
        write_rows(cache, part)
        rows += part
        print(f"W = {width:g} m: {r.panels} panels, {wall:.0f} s; heave 3D/2D "
              + " ".join(f"{a / b:.3f}" for a, b in zip(r.heave_rao, ref.heave_rao)), flush=True)
    write_rows(RESULTS / "bem3d_quasi2d.csv", rows)
    return rows


def box_3d():
    length, height, width, draft = 0.32, 0.2, 0.2, 0.1
    mass = WATER_DENSITY * length * width * draft
    y_g = -draft + 0.05
    inertia = np.diag([mass * (height ** 2 + width ** 2) / 12, mass * (length ** 2 + width ** 2) / 12,
                       mass * (length ** 2 + height ** 2) / 12])
    omegas = np.array([dispersion_omega(2 * math.pi / (r * length), DEPTH) for r in LAMBDA_OVER_L])
    mesh = box(length, height, width, draft)
    r = hull_rao(mesh, omegas, DEPTH, mass, (0.0, y_g, 0.0), inertia, dofs=("heave", "pitch"), panel_size=0.03)
    c33 = r.stiffness[1, 1]

    def natural(omega):  # ω² (m + A33(ω)) = C33, A33 from a solve at that ω
        a33 = hull_rao(mesh, [omega], DEPTH, mass, (0.0, y_g, 0.0), inertia, dofs=("heave",),
                       panel_size=0.03).added_mass[0, 1, 1]
        return omega ** 2 * (mass + a33) - c33

    omega_n = brentq(natural, 5.0, 10.0, xtol=1e-3)
    rows = [dict(wavelength_over_length=ratio, omega=omegas[i], heave=r.heave_rao[i],
                 heave_phase_deg=math.degrees(np.angle(r.rao[i, 1])), pitch_per_ka=r.pitch_rao_per_ka[i],
                 pitch_phase_deg=math.degrees(np.angle(r.rao[i, 4])), heave_added_mass=r.added_mass[i, 1, 1],
                 heave_damping=r.damping[i, 1, 1], panels=r.panels, natural_heave_period=2 * math.pi / omega_n)
            for i, ratio in enumerate(LAMBDA_OVER_L)]
    write_rows(RESULTS / "bem3d_box.csv", rows)
    print(f"3D box: undamped heave natural period {2 * math.pi / omega_n:.4f} s (ω = {omega_n:.3f} rad/s), "
          f"{r.panels} panels", flush=True)
    return rows


def plot(rows):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(9, 3.6))
    for ax, name, label in zip(axes, ("heave", "pitch"), ("|heave| / a", "|pitch| / (k a)")):
        first = [r for r in rows if r["width"] == WIDTHS[0]]
        ax.plot([r["wavelength_over_length"] for r in first], [r[f"{name}_2d"] for r in first], "k-",
                label="2D (bem2d)")
        for width, style in zip(WIDTHS, ("o:", "s--", "^-.")):
            sel = [r for r in rows if r["width"] == width]
            ax.plot([r["wavelength_over_length"] for r in sel], [r[f"{name}_3d"] for r in sel], style, ms=4,
                    label=f"3D prism, W/L = {width / SECTION['length']:.0f}")
        ax.set_xlabel("λ / L")
        ax.set_ylabel(label)
    axes[0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(RESULTS / "bem3d_quasi2d.png", dpi=120)


def main():
    RESULTS.mkdir(parents=True, exist_ok=True)
    box_3d()
    rows = quasi_2d()
    plot(rows)


if __name__ == "__main__":
    main()
