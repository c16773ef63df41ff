"""The 3D linear reference (Capytaine, ``pip install -e ".[bem]"``) for the RAO studies (theory only).

1. ``quasi2d``: how close to 2D a long prism is: the RAO box section (0.3 m along the wave, 0.16 m high,
   draft 0.08 m, G 0.05 m above the keel, heave and pitch free, water 0.3 m deep) extruded across the tank
   to widths W = 0.6 and 1.2 m (2 and 4 hull lengths), in beam seas (the wave along the section), against
   ``fsiwave.theory.bem2d.section_rao`` per metre: heave and pitch RAOs, heave added mass and damping per
   metre, at λ/L = 2.5 … 6 (finite-depth incident wave, open water).
2. ``box``: the 3D box of the floating-box checks (0.32 × 0.2 × 0.2 m, draft 0.1 m, G 0.05 m above the keel,
   depth 0.3 m) in head seas, heave and pitch free: RAOs at λ/L = 2.5 … 6 and its undamped heave natural
   period from C33 / (m + A33(ω)) = ω².

Rows are stamped with the TOML text of the hull and panels. Smoke: W = 0.6 m and the box at λ/L = 3 with
coarse panels.
"""

from __future__ import annotations

import math
import time

import numpy as np
from scipy.optimize import brentq

from fsiwave.bodies.hullforms import box_mesh
from fsiwave.constants import WATER_DENSITY
from fsiwave.studies import runner
from fsiwave.scenes.config import tables_toml
from fsiwave.theory.bem2d import rectangle, section_rao
from fsiwave.theory.bem3d import hull_rao
from fsiwave.theory.dispersion import dispersion_omega

DEPTH = 0.3
SECTION = dict(length=0.3, height=0.16, draft=0.08, cog_above_keel=0.05)
WIDTHS = (0.6, 1.2)
LAMBDA_OVER_L = (2.5, 3.0, 3.5, 4.0, 4.5, 5.0, 5.5, 6.0)
PANEL = 0.04


def box(length, height, width, draft):
    """A box along x (``length``), y up (``height``), z across (``width``) floating at ``draft`` (m)."""
    return box_mesh(length, width, height).apply_translation((0.0, -draft, 0.0))


def quasi_2d_rows(widths, ratios, panel):
    """The extruded section at each width of ``widths`` (m) and λ/L of ``ratios`` against bem2d per metre,
    body panels of ``panel`` (m)."""
    s = SECTION
    omegas = np.array([dispersion_omega(2 * math.pi / (r * s["length"]), DEPTH) for r in ratios])
    mass_2d = WATER_DENSITY * s["length"] * s["draft"]
    y_g = -s["draft"] + s["cog_above_keel"]
    inertia_2d = mass_2d * (s["length"] ** 2 + s["height"] ** 2) / 12  # per metre, about G (uniform block)
    ref = section_rao(rectangle(s["length"], s["draft"], freeboard=s["height"] - s["draft"]), omegas, DEPTH,
                      mass_2d, (0.0, y_g), inertia_2d, dofs=("heave", "pitch"))
    for width in widths:
        start = time.perf_counter()
        mass = mass_2d * width
        inertia = np.diag([mass * (s["height"] ** 2 + width ** 2) / 12, mass * (s["length"] ** 2 + width ** 2) / 12,
                           inertia_2d * width])
        r = hull_rao(box(s["length"], s["height"], width, s["draft"]), omegas, DEPTH, mass, (0.0, y_g, 0.0),
                     inertia, dofs=("heave", "pitch"), panel_size=panel)
        wall = time.perf_counter() - start
        for i, ratio in enumerate(ratios):
            config = tables_toml(bem3d={"hull": "box", **SECTION, "width": width, "depth": DEPTH,
                                            "wavelength_over_length": ratio, "panel_size": panel, "seas": "beam"})
            yield runner.stamp({
                "table": "quasi2d", "width": width, "width_over_length": width / s["length"],
                "wavelength_over_length": ratio, "omega": float(omegas[i]), "heave_3d": float(r.heave_rao[i]),
                "heave_2d": float(ref.heave_rao[i]), "pitch_3d": float(r.pitch_rao_per_ka[i]),
                "pitch_2d": float(ref.pitch_rao_per_ka[i]),
                "heave_added_mass_per_m_3d": float(r.added_mass[i, 1, 1] / width),
                "heave_added_mass_2d": float(ref.added_mass[i, 1, 1]),
                "heave_damping_per_m_3d": float(r.damping[i, 1, 1] / width),
                "heave_damping_2d": float(ref.damping[i, 1, 1]), "panels": int(r.panels), "wall_s": round(wall, 1)},
                config)


def box_rows(ratios, panel, xtol=1e-3):
    """The 3D box's RAOs at each λ/L of ``ratios`` with body panels of ``panel`` (m), and its undamped heave
    natural period (found to ``xtol`` rad/s)."""
    length, height, width, draft = 0.32, 0.2, 0.2, 0.1
    mass = WATER_DENSITY * length * width * draft
    y_g = -draft + 0.05
    inertia = np.diag([mass * (height ** 2 + width ** 2) / 12, mass * (length ** 2 + width ** 2) / 12,
                       mass * (length ** 2 + height ** 2) / 12])
    omegas = np.array([dispersion_omega(2 * math.pi / (r * length), DEPTH) for r in ratios])
    mesh = box(length, height, width, draft)
    r = hull_rao(mesh, omegas, DEPTH, mass, (0.0, y_g, 0.0), inertia, dofs=("heave", "pitch"), panel_size=panel)
    c33 = r.stiffness[1, 1]

    def natural(omega):  # ω² (m + A33(ω)) = C33, A33 from a solve at that ω
        a33 = hull_rao(mesh, [omega], DEPTH, mass, (0.0, y_g, 0.0), inertia, dofs=("heave",),
                       panel_size=panel).added_mass[0, 1, 1]
        return omega ** 2 * (mass + a33) - c33

    period = 2 * math.pi / brentq(natural, 5.0, 10.0, xtol=xtol)
    for i, ratio in enumerate(ratios):
        config = tables_toml(bem3d={"hull": "box", "length": length, "height": height, "width": width,
                                        "draft": draft, "cog_above_keel": 0.05, "depth": DEPTH,
                                        "wavelength_over_length": ratio, "panel_size": panel, "seas": "head"})
        yield runner.stamp({
            "table": "box", "wavelength_over_length": ratio, "omega": float(omegas[i]), "heave": float(r.heave_rao[i]),
            "heave_phase_deg": math.degrees(np.angle(r.rao[i, 1])), "pitch_per_ka": float(r.pitch_rao_per_ka[i]),
            "pitch_phase_deg": math.degrees(np.angle(r.rao[i, 4])), "heave_added_mass": float(r.added_mass[i, 1, 1]),
            "heave_damping": float(r.damping[i, 1, 1]), "panels": int(r.panels), "natural_heave_period": period},
            config)


def run(args):
    """The box, then the prisms (smoke: one wavelength each, coarse panels)."""
    ratios = (3.0,) if args.smoke else LAMBDA_OVER_L
    yield from box_rows(ratios, 0.06 if args.smoke else 0.03, xtol=0.3 if args.smoke else 1e-3)
    yield from quasi_2d_rows(WIDTHS[:1] if args.smoke else WIDTHS, ratios, 0.08 if args.smoke else PANEL)
