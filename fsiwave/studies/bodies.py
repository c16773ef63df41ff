"""The 3D box scenes of the body studies: the box (0.32 m long, 0.2 m wide, draft 0.1 m) released in still water
of a periodic 3D pedal tank with its bottom at rest, sized so that the box's faces lie halfway between fluid
lattice nodes (:func:`box3d_tank`, :func:`box3d_scene`), or in the walled basin of its heave decay.
"""

from __future__ import annotations

import math

from fsiwave.constants import GRAVITY

__all__ = ["box3d_tank", "box3d_scene", "BOX3D_TANKS"]


BOX3D = (0.32, 0.2, 0.2)
"""Length (x), width (z) and height (m) of the 3D box; it floats at a draft of 0.1 m, G 0.05 m above the keel."""
BOX3D_TANKS = {"compact": (0.16, 0.1, 0.24), "tight": (0.04, 0.04, 0.16), "decay": (0.64, 0.5, 0.3)}
"""Per tank: the water beside each end (m, along x) and each side (m, across) of the box, and the depth (m).
compact: half a box length and half a box width; tight: 40 mm beside every face (one kernel support at dx =
10 mm); decay: the heave decay basin 1.6 x 1.2 m, walls across (their reflection is back at the box after
about twice its natural period)."""


def box3d_tank(dx: float, tank: str = "compact") -> tuple:
    """(length, width, depth) m of the ``tank`` of :data:`BOX3D_TANKS` at spacing ``dx`` (m): where a side of
    the box is a whole number of spacings the water beside it is rounded to whole spacings too, so that the
    box's faces lie halfway between fluid nodes (the fluid fills cell centres). Raises ValueError for an
    unknown tank."""
    if tank not in BOX3D_TANKS:
        raise ValueError(f"tank: one of {', '.join(BOX3D_TANKS)}, got {tank!r}")
    end, side, depth = BOX3D_TANKS[tank]

    def aligned(extent, margin):
        n = extent / dx
        return extent + 2 * dx * round(margin / dx) if abs(n - round(n)) < 1e-6 else extent + 2 * margin

    return round(aligned(BOX3D[0], end), 9), round(aligned(BOX3D[1], side), 9), depth


def box3d_scene(mesh: str, dx: float, seconds: float, tank: str = "compact", cog_offset=(0.0, 0.0),
                release: float = 0.0, settle: float = 0.0, heave_offset: float = 0.0, settled: bool = True) -> str:
    """Scene text of the 3D box (hull ``mesh``, 0.32 x 0.2 x 0.2 m) at draft 0.1 m on the centreline of the
    still ``tank`` (:func:`box3d_tank`) at spacing ``dx`` (m) for ``seconds`` (s). G 0.05 m above the keel,
    moved by ``cog_offset`` (m along and across the box: it then floats trimmed and heeled); heave, roll and
    pitch free (heave only in the walled ``decay`` basin, periodic along x). ``release`` (s) holds the box while
    the fluid settles, ``settle`` (1/s) damps the fluid meanwhile, ``heave_offset`` (m) releases it that far
    above its equilibrium; ``settled`` False starts the fluid on its lattice (no settling stage). The tank's
    wave has no amplitude: it sets the run's clock, the tank holding as many of its wavelengths as make a run
    of ``seconds`` last at least one of its periods."""
    length, width, depth = box3d_tank(dx, tank)
    decay = tank == "decay"
    # the idle wave (amplitude 0) only sets the run's clock: as long as the tank, or as many times shorter as
    # make a run shorter than its period hold one period, the least the scene's fit window takes
    waves = max(1, math.ceil((2 * math.pi / math.sqrt(GRAVITY * 2 * math.pi / length) / seconds) ** 2 - 1e-9))
    wavelength = length / waves
    periods = seconds / (2 * math.pi / math.sqrt(GRAVITY * 2 * math.pi / wavelength))
    return f"""[tank]
kind = "pedal"
dim = 3
depth = {depth}
length = {length}
width = {width}
sides = "{'walls' if decay else 'periodic'}"
[wave]
wavelength = {wavelength:.9g}
amplitude = 0.0
ramp_periods = 0.0
[sph]
dx = {dx}
{'' if settled else 'settle = false'}
[run]
periods = {periods:.9g}
[body]
mesh = "{mesh}"
draft = 0.1
x = {round(length / 2, 9)}
cog = [{cog_offset[0]}, 0.05, {cog_offset[1]}]
dofs = {'["heave"]' if decay else '["heave", "roll", "pitch"]'}
release = {release}
settle = {settle}
heave_offset = {heave_offset}
[output]
probes_x = [{round(length / 4, 9)}, {round(3 * length / 4, 9)}]
fit_periods = 1.0
"""
