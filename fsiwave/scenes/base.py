"""The assembled scene handed to the simulation: particles, solver parameters, driven groups, theory.

A scene builder (one module per tank kind in :mod:`fsiwave.scenes`, function ``build(config) -> Scene``)
turns a validated :class:`~fsiwave.scenes.config.Config` into this frozen record; the simulation only
reads it.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from fsiwave.scenes.config import Config
from fsiwave.sph.state import FLUID, Particles

__all__ = ["Scene"]


@dataclass(frozen=True)
class Scene:
    """Everything a run needs (SI units).

    config: the validated scene configuration; particles: the initial particle set; params: the
    solver's ``SPHParams``; driven: the driven groups (prescribed wall motions, bodies), in the order of
    the particles' ``group`` codes; omega (rad/s) and period (s) of the drive; t_end: run duration (s);
    probes_x (n_p,) m and probe_z (m, 3D only; None in 2D); target_amplitude: requested amplitude (m);
    theory_amplitude: linear-theory prediction for the prescribed drive (m); theory: the design
    record of the wavemaker (e.g. ``PedalDesign``); still_level: y of the still surface (m, 0);
    level_x: x positions (m) where the mean surface level is monitored; bottom_y: lowest y (m) a fluid
    particle may reach before it counts as leaked through the bottom; info: further scalars to store
    in the run file's root attributes.
    """

    config: Config
    particles: Particles
    params: object
    driven: tuple
    omega: float
    period: float
    t_end: float
    probes_x: np.ndarray
    target_amplitude: float
    theory_amplitude: float
    theory: object = None
    probe_z: float | None = None
    still_level: float = 0.0
    level_x: np.ndarray = field(default_factory=lambda: np.zeros(0))
    bottom_y: float = -np.inf
    info: dict = field(default_factory=dict)

    @property
    def n_fluid(self) -> int:
        """Number of fluid particles."""
        return int(np.count_nonzero(self.particles.kind == FLUID))

    def derived_spacing(self):
        """The :class:`~fsiwave.scenes.resolution.Spacing` the scene's ``sph.dx`` came from when it was derived
        (not given), else None."""
        import dataclasses

        from fsiwave.scenes.resolution import derived_spacing

        c = self.config
        try:
            spacing = derived_spacing(dataclasses.replace(c, sph=dataclasses.replace(c.sph, dx=0.0)))
        except ValueError:
            return None
        return spacing if spacing.dx == c.sph.dx else None

    def summary(self) -> str:
        """One line describing the scene (kind, size, particles, drive)."""
        c = self.config
        line = (f"{c.tank.kind} tank {c.tank.dim}D, L = {c.tank.length:g} m, h = {c.tank.depth:g} m, "
                f"λ = {c.wave.wavelength:g} m, T = {self.period:.4g} s, dx = {c.sph.dx:g} m, "
                f"h_sml = {c.sph.h_factor:g} dx, α = {c.sph.alpha:g}, {self.particles.n} particles ({self.n_fluid} fluid), "
                f"start {c.start}" + (" (auto)" if c.wave.start == "auto" and c.start != "rest" else ""))
        spacing = self.derived_spacing()
        if spacing is not None:
            line += f"; dx {spacing.describe()}"
        if "settle_time" in self.info:
            how = "loaded from the cache" if self.info.get("settle_cached") else \
                f"{self.info['settle_time']:.3g} s, {self.info['settle_steps']} steps"
            line += (f"; fluid settled ({how}; mean level moved {1e3 * self.info['settle_level_change']:+.3g} mm"
                     + ("" if self.info.get("settle_converged", True) else ", not converged") + ")")
        return line
