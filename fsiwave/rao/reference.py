"""The linear potential-flow reference of an RAO study: bem2d in 2D, Capytaine (optional) in 3D."""

from __future__ import annotations

import dataclasses
import time as wallclock

import numpy as np

from fsiwave.constants import GRAVITY

__all__ = ["reference_points"]


def reference_points(inputs: dict, omegas, depth: float, incident: str, method: str) -> list:
    """RAOPoints of the linear reference for a body (``inputs`` from
    :func:`fsiwave.scenes.body.body_reference_inputs`) at ``omegas`` (rad/s) in ``depth`` (m), rows named
    ``method``. 2D: ``fsiwave.theory.bem2d.section_rao`` with ``incident`` "deep" (pedal) or "airy"
    (paddle). 3D: ``fsiwave.theory.bem3d.hull_rao`` (Capytaine) in head seas with panels a third of the
    hull's smallest wetted extent (and at most a tenth of the shortest wavelength), ``incident`` "airy"
    only (the panel solver's incident wave is the finite-depth one)."""
    from fsiwave.analysis.rao import points_from_section

    start = wallclock.perf_counter()
    omegas = np.asarray(omegas, dtype=float)
    if "mesh" in inputs:
        from fsiwave.theory.bem3d import hull_rao

        if incident != "airy":
            raise ValueError(f"incident: the 3D reference has the finite-depth (airy) incident wave only, got "
                             f"{incident!r}")
        from fsiwave.theory import dispersion_k

        mesh = inputs["mesh"]
        extent = np.ptp(mesh.vertices, axis=0)
        shortest = 2 * np.pi / float(dispersion_k(float(np.max(omegas)), depth, GRAVITY))
        # Panels a third of the smallest wetted extent: hull_rao's default, a sixth, takes four times the
        # panels and ten times as long for RAOs within 2.6 % of these on the 0.3 m box
        # (docs/archive/rao_measurements.md).
        panel = min(min(extent[0], extent[2], -float(mesh.bounds[0, 1])) / 3.0, shortest / 10.0)
        res = hull_rao(mesh, omegas, depth, inputs["mass"], inputs["cog"], inputs["inertia"],
                       dofs=inputs["dofs"], springs=inputs["springs"], panel_size=panel)
    else:
        from fsiwave.theory.bem2d import section_rao

        dofs = tuple(d for d in inputs["dofs"] if d in ("surge", "heave", "pitch"))
        res = section_rao(inputs["polygon"], omegas, depth, inputs["mass"], inputs["cog"], inputs["inertia_pitch"],
                          dofs=dofs, incident=incident)
    points = points_from_section(res, method=method, wall_seconds=wallclock.perf_counter() - start)
    # plain floats, so that the CSV holds numbers and not numpy scalar reprs
    return [dataclasses.replace(p, **{f.name: float(getattr(p, f.name)) for f in dataclasses.fields(p)
                                      if f.type == "float"}) for p in points]
