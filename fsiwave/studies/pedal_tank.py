"""The pedal-tank studies' shared pieces: the overrides of a 2D pedal tank at a depth ratio and a spacing at
the library's defaults, the cost figures of a run, and a callback recording the surface along the tank."""

from __future__ import annotations

import numpy as np

from fsiwave.studies.hard_cases import pedal_overrides

__all__ = ["tank_overrides", "run_cost", "amplitude_figures", "SurfaceProfile", "depth_cases"]


def tank_overrides(depth_over_wavelength: float, dx: float, periods: float, fit: float, steepness: float = 0.01,
                   wavelength: float = 1.0, wavelengths: int = 1, profile_points: int = 0, settle: bool = True,
                   **extra) -> list[str]:
    """``--set`` overrides of a 2D pedal tank ``wavelengths`` wavelengths long (``wavelength`` m), depth
    ``depth_over_wavelength`` λ, spacing ``dx`` (m), wave steepness 2a/λ ``steepness``, ``periods`` run and the
    last ``fit`` fitted, four probes per wavelength, with ``profile_points`` > 0 a column of that many
    velocity probes at x = λ/2, and ``settle`` False for an unsettled start (a smoke run's); everything else
    (start, ramp, scheme, threads) at the library's defaults (:func:`fsiwave.studies.hard_cases.pedal_overrides`
    without its ramp and thread count); ``extra`` adds or replaces keys."""
    if profile_points > 0:
        extra = {"output.profile_x": 0.5 * wavelength, "output.profile_points": profile_points, **extra}
    if not settle:
        extra = {"sph.settle": "false", **extra}
    depth = round(depth_over_wavelength * wavelength, 12)  # 0.1 x 60 m is 6.000000000000001 m
    return pedal_overrides(depth, wavelength, steepness, dx, periods, ramp=None, fit=fit, wavelengths=wavelengths,
                           **{"sph.threads": None, **extra})


def run_cost(result) -> dict:
    """The cost of a finished run (a :class:`fsiwave.simulation.RunResult`): particles, steps, wall time of the
    time loop (s), particle-steps per second and the numba threads it ran on."""
    import numba

    rate = float(result.particle_steps_per_second)
    return {"particles": int(result.particles), "steps": int(result.steps), "wall_s": round(result.wall_seconds, 2),
            "particle_steps_per_s": round(rate) if np.isfinite(rate) else None, "threads": numba.get_num_threads()}


def amplitude_figures(result) -> dict:
    """The steady amplitude of a run (a :class:`fsiwave.simulation.RunResult`) against its theory: theory and
    mean (mm), every probe (mm), the mean's and the worst probe's relative error, the probe spread."""
    amplitude = np.asarray(result.amplitude, dtype=float)
    theory = float(result.theory_amplitude)
    errors = amplitude / theory - 1
    return {"theory_mm": 1e3 * theory, "mean_mm": 1e3 * float(np.mean(amplitude)),
            "probes_mm": (1e3 * amplitude).tolist(), "mean_error": float(np.mean(amplitude) / theory - 1),
            "worst_probe_error": float(errors[np.argmax(np.abs(errors))]),
            "probe_spread": float(np.ptp(amplitude) / np.mean(amplitude))}


class SurfaceProfile:
    """Simulation callback: the surface elevation η (m) at ``n`` points along the whole tank (cell centres,
    x in m) at the latest sample, its time ``t`` (s)."""

    def __init__(self, n: int = 120):
        self.n = n
        self.x = None
        self.eta = None
        self.t = None

    def __call__(self, sim, t):
        length = sim.config.tank.length
        self.x = (np.arange(self.n) + 0.5) * length / self.n
        self.eta = np.asarray(sim.solver.surface_elevation(self.x), dtype=float)
        self.t = float(t)


def depth_cases(args, depths: dict, smoke_dx: float = 0.1 / 4) -> list:
    """The (h/λ, dx m) runs of a study that scans ``depths`` ({h/λ: spacings over the depth}): those of
    ``args.depths`` (all when None), each at ``args.dx`` or its own spacing; in smoke mode one run at h/λ = 0.1
    and ``smoke_dx``."""
    if args.smoke:
        return [(0.1, smoke_dx)]
    chosen = getattr(args, "depths", None)
    return [(ratio, dx) for ratio, n in depths.items() if chosen is None or ratio in chosen
            for dx in args.dx or [ratio / n]]
