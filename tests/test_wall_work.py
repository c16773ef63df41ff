"""The work a moving bed does on the fluid, as the energy budget counts it (``Solver.energy()["wall_work"]``).

The pressure part of a wall particle's force acts through the particle's own motion (the velocity the
continuity equation sees), the viscous part through the wall velocity of the viscous terms. A fixed bed
lattice moves its particles vertically only, while its horizontal orbital velocity reaches the fluid as
the surface velocity of the viscous terms: counting the whole force against the surface velocity, as the
budget once did, adds the horizontal pressure force times the orbital velocity, work the bed never does.
"""

import numpy as np

from fsiwave.scenes import build_scene, load_config
from fsiwave.sph import Solver

# the very shallow hard case (h/λ = 0.025, four particles over the depth), ramped up from rest on the
# default settled start, so that the bed's work builds the wave
SHALLOW = ["tank.depth=0.05", "tank.length=2.0", "wave.wavelength=2.0", "wave.amplitude=0.005", "sph.dx=0.0125",
           'wave.start="rest"', "sph.threads=1", "wave.ramp_periods=0.5", "run.periods=1.5",
           "output.fit_periods=1.0", "output.probes_x=[0.5, 1.5]"]


def _budget(lattice, tmp_path, monkeypatch):
    monkeypatch.setenv("FSIWAVE_CACHE_DIR", str(tmp_path / "cache"))
    scene = build_scene(load_config(overrides=SHALLOW + [f'wave.bed_lattice="{lattice}"']))
    solver = Solver(scene.particles, scene.params, driven=list(scene.driven))

    def surface_power():  # the whole force against the surface velocity
        ii = solver.inv[scene.driven[0].indices]
        return -float(np.sum(solver.force[ii] * solver.v_wall[ii]))

    start = solver.energy()
    surface_work, power = 0.0, surface_power()
    while solver.t < scene.t_end - 1e-12:
        dt = solver.step(min(solver.stable_dt(), scene.t_end - solver.t))
        new = surface_power()
        surface_work += 0.5 * dt * (power + new)
        power = new
    end = solver.energy()
    gained = sum(end[k] - start[k] for k in ("kinetic", "potential", "elastic"))
    return gained, end["wall_work"], surface_work


def test_the_fluid_gains_no_more_than_the_bed_does_on_it_on_either_bed_lattice(tmp_path, monkeypatch):
    fixed, material = _budget("fixed", tmp_path, monkeypatch), _budget("material", tmp_path, monkeypatch)
    for name, (gained, work, surface) in (("fixed", fixed), ("material", material)):
        print(f"{name} bed lattice: fluid gained {gained:.4g} J/m, bed work {work:.4g} J/m "
              f"(whole force x surface velocity: {surface:.4g} J/m)")
        assert 0 < gained <= work  # the scheme only dissipates
        assert gained > 0.8 * work  # and not much, over 1.5 periods of a long wave
    # the wrong answer this excludes: on the fixed lattice the surface-velocity budget counts less work
    # than the fluid received (0.085 against 0.092 J/m), as if the scheme made energy
    gained, work, surface = fixed
    assert surface < gained
