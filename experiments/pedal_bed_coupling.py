"""How the SPH bed passes its horizontal motion to the fluid: circular orbit vs vertical-only bed vs free slip.

Steady-start 2D pedal tanks (λ = 1 m, 2a/λ = 0.01, ω̄ = 1 deep-water design, h_sml = 2 dx, 6 periods, fit
over the last 4) at h/λ = 0.05 (h/dx = 6) and 0.1 (h/dx = 8), run three ways: (i) the designed circular
orbit (x_b = y_b) with the no-slip wall, against the viscous pedal theory; (ii) the same y_b with x_b = 0
(the bed moves vertically only), against the viscous theory for that orbit; (iii) the circular orbit with
a free-slip wall, against the inviscid theory (in which x_b does nothing). In the viscous theory the
horizontal bed motion acts only through the Stokes layer (a few % of the amplitude); the difference between
(i) and (ii) in the SPH tank shows how much more strongly the particle wall drags the fluid.

Writes experiments/results/pedal_bed_coupling.csv.
"""

import dataclasses
import sys
import time

from pedal_common import tank_overrides, write_csv
from fsiwave.scenes import build_scene, load_config
from fsiwave.scenes.pedal import steady_wave_particles
from fsiwave.simulation import Simulation
from fsiwave.theory import pedal_response

CASES = ((0.05, 6), (0.10, 8))
H_FACTOR = 2.0


def run(ratio, n, variant, lattice="material"):
    """One case; returns (theory amplitude m, SPH amplitude m, probe spread, wall s)."""
    over = tank_overrides(ratio, n, periods=6.0, ramp=0.0, fit=4.0) + [f"sph.h_factor={H_FACTOR!r}",
                                                                        f"wave.bed_lattice={lattice}"]
    scene = build_scene(load_config(overrides=over + ["wave.start=steady"]))
    d = scene.theory
    if variant == "vertical-bed":
        # The rest lattice at the steady start's own c0, placed in the wave of the vertical-only orbit.
        rest = build_scene(load_config(overrides=over + [f"sph.c0={scene.params.c0!r}"]))
        resp = pedal_response(d.h, d.wavelength, d.omega, d.nu, 0j, d.y_b)
        particles = steady_wave_particles(rest.particles, resp, float(d.k), scene.config.tank.length, scene.params.c0)
        scene = dataclasses.replace(scene, particles=particles,
                                    driven=tuple(dataclasses.replace(g, x_b=0j) for g in scene.driven))
        theory = float(abs(resp.eta))
    elif variant == "free-slip":
        theory = float(abs(pedal_response(d.h, d.wavelength, d.omega, 0.0, d.x_b, d.y_b).eta))
        scene = dataclasses.replace(scene, params=dataclasses.replace(scene.params, slip="free-slip"))
    else:
        theory = float(abs(d.response.eta))
    start = time.perf_counter()
    result = Simulation(scene, write=False, progress=False).run()
    return theory, result.mean_amplitude, result.probe_spread, time.perf_counter() - start


def main(variants=("circle", "vertical-bed", "free-slip"), lattice="material", cases=CASES):
    rows = []
    for ratio, n in cases:
        for variant in variants:
            theory, sph, spread, wall = run(ratio, n, variant, lattice)
            rows.append([ratio, n, variant, theory * 1e3, sph * 1e3, 100 * (sph / theory - 1), 100 * spread, wall])
            print(rows[-1], flush=True)
    write_csv("pedal_bed_coupling" + ("" if lattice == "material" else f"_{lattice}"), ["h_over_lambda", "h_over_dx", "variant", "theory_mm", "sph_mm", "error_pct",
                                     "probe_spread_pct", "wall_s"], rows)


if __name__ == "__main__":
    args = sys.argv[1:]
    options = {}
    for flag in ("--lattice", "--cases"):
        if flag in args:
            i = args.index(flag)
            options[flag] = args[i + 1]
            del args[i:i + 2]
    cases = CASES
    if "--cases" in options:
        cases = tuple((float(c.split(":")[0]), int(c.split(":")[1])) for c in options["--cases"].split(","))
    main(tuple(args) or ("circle", "vertical-bed", "free-slip"), options.get("--lattice", "material"), cases)
