"""The pedal-wavemaker tank: scene assembly against closed forms, and a reduced SPH run against linear theory."""

import math

import numpy as np
import pytest

from fsiwave.scenes import build_scene, load_config
from fsiwave.sph.state import FLUID, MOVING, WALL

G = 9.81


def _scene(*overrides):
    return build_scene(load_config(overrides=list(overrides)))


def test_particle_blocks_fill_the_tank():
    scene = _scene("sph.dx=0.02", "sph.settle=false", "wave.start=rest")  # the lattice as built
    p = scene.particles
    nx, ny = 100, 10  # L/dx, h/dx
    hf = scene.config.sph.h_factor
    layers = math.ceil(2 * hf * 0.02 / 0.02)  # rows of bottom particles covering the kernel support 2h
    assert np.count_nonzero(p.kind == FLUID) == nx * ny
    assert np.count_nonzero(p.kind == MOVING) == nx * layers
    fluid = p.pos[p.kind == FLUID]
    assert fluid[:, 1].min() == pytest.approx(-0.2 + 0.01) and fluid[:, 1].max() == pytest.approx(-0.01)
    bottom = p.pos[p.kind == MOVING]
    assert bottom[:, 1].max() == pytest.approx(-0.2 - 0.01)
    assert -0.2 - bottom[:, 1].min() + 0.01 >= 2 * hf * 0.02  # support covered below the bed
    # Hydrostatic start: mass ρ(p) dx² with p = ρ0 g |y| and ρ ≈ ρ0 (1 + p/(ρ0 c0²)) (Tait, to first order),
    # so the column weighs ρ0 L h (1 + g h / (2 c0²)).
    c0 = scene.params.c0
    assert p.mass[p.kind == FLUID].sum() == pytest.approx(1000 * 2.0 * 0.2 * (1 + G * 0.2 / (2 * c0 ** 2)), rel=1e-4)
    lo, hi = np.array(scene.params.domain_min), np.array(scene.params.domain_max)
    assert np.all(p.pos >= lo) and np.all(p.pos <= hi)
    assert scene.params.periodic == (True, False)
    assert hi[1] >= 3 * 0.02  # room for the crest
    assert lo[1] <= bottom[:, 1].min() - max(abs(scene.theory.x_b), abs(scene.theory.y_b))


def test_inviscid_deep_water_orbit_is_airy_at_the_bottom():
    """α = ν = 0: the design is the Airy deep-water orbit x_b = y_b = a e^{-kh} and η = a (e^{kh} gain)."""
    scene = _scene("sph.alpha=0", "sph.nu=0", "wave.start=rest")  # the ramped start
    k = 2 * math.pi / 2.0
    assert scene.omega == pytest.approx(math.sqrt(G * k))
    assert scene.theory.x_b == pytest.approx(0.02 * math.exp(-k * 0.2), rel=1e-9)
    assert scene.theory.y_b == pytest.approx(0.02 * math.exp(-k * 0.2), rel=1e-9)
    assert scene.theory_amplitude == pytest.approx(0.02, rel=1e-9)
    motion = scene.driven[0]
    assert motion.x_b == scene.theory.x_b and motion.k == pytest.approx(k)
    assert motion.ramp.duration == pytest.approx(3 * scene.period)


def test_theory_gets_the_viscosity_the_sph_scheme_has():
    scene = _scene("sph.alpha=0.02", "sph.nu=1e-6", "sph.dx=0.02", "wave.start=rest")  # c0 of the still column
    c0 = 10 * math.sqrt(G * 0.2)  # sound_speed(h): the long-wave speed dominates 2aω here
    assert scene.params.c0 == pytest.approx(c0)
    hf = scene.config.sph.h_factor
    nu = 0.02 * hf * 0.02 * c0 / 8 + 1e-6  # α h c0 / 8 (2D) + laminar
    assert scene.theory.nu == pytest.approx(nu)
    assert scene.info["nu_effective"] == pytest.approx(nu)
    explicit = _scene("sph.c0=30", "sph.dx=0.02", "wave.start=rest")
    assert explicit.params.c0 == 30 and explicit.theory.nu == pytest.approx(explicit.config.sph.alpha * hf * 0.02 * 30 / 8)


def test_orbit_phase_is_continuous_across_the_periodic_boundary():
    for lattice in ("material", "fixed"):
        scene = _scene("tank.length=4.0", "sph.dx=0.02", "output.probes_x=[1.0]", f"wave.bed_lattice={lattice}")
        motion = scene.driven[0]
        assert motion.lattice == lattice
        ref = motion.reference_pos
        t = 5 * scene.period
        pos, vel, _ = motion.kinematics(t)
        first = np.isclose(ref[:, 0], 0.01)
        last = np.isclose(ref[:, 0], 4.0 - 0.01)
        # x = dx/2 and x = L - dx/2 are one spacing apart through the boundary: same orbit, phase shifted by k dx.
        k, dx = motion.k, 0.02
        rot = np.array([[math.cos(k * dx), -math.sin(k * dx)], [math.sin(k * dx), math.cos(k * dx)]])
        surface = motion.surface_velocity(t)
        np.testing.assert_allclose(surface[last] @ rot.T, surface[first], atol=1e-12)
        if lattice == "material":
            disp_first, disp_last = pos[first] - ref[first], pos[last] - ref[last]
            np.testing.assert_allclose(disp_last @ rot.T, disp_first, atol=1e-12)
        else:  # only the height moves; it is the orbit's vertical component
            np.testing.assert_array_equal(pos[:, 0], ref[:, 0])
            np.testing.assert_allclose(vel[:, 1], surface[:, 1], atol=1e-15)


def test_segments_are_plates_of_one_eighth_wavelength():
    scene = _scene("wave.bottom=segments", "wave.segments=8", "sph.dx=0.025")
    motion = scene.driven[0]
    assert motion.plate_length == pytest.approx(0.25)
    pos, _, _ = motion.kinematics(4 * scene.period)
    disp = pos - motion.reference_pos
    plate = np.floor(motion.reference_pos[:, 0] / 0.25 + 1e-9).astype(int)
    for j in range(8):
        assert np.ptp(disp[plate == j], axis=0).max() < 1e-15  # rigid translation


def test_free_wave_mode_forces_at_the_dispersion_frequency():
    from fsiwave.theory import dispersion_omega

    scene = _scene("wave.mode='free-wave'", "wave.omega_bar=0", "sph.dx=0.02")
    assert scene.omega == pytest.approx(float(dispersion_omega(math.pi, 0.2)))
    assert abs(scene.theory.x_b) < 0.02 * math.exp(-math.pi * 0.2)  # resonant: a smaller orbit suffices
    assert abs(scene.theory.response.eta) == pytest.approx(0.02, rel=1e-9)


@pytest.mark.parametrize("sides", ["periodic", "walls"])
def test_3d_extrusion(sides):
    # 0.35 m across: a periodic axis must hold three neighbour cells (3 x 1.15 x 2h = 0.345 m at h = 2 dx)
    scene = _scene("tank.dim=3", "tank.width=0.35", f"tank.sides={sides}", "sph.dx=0.025", "sph.settle=false")
    p = scene.particles
    assert p.dim == 3
    assert np.count_nonzero(p.kind == FLUID) == 80 * 8 * 14
    assert scene.params.periodic == (True, False, sides == "periodic")
    assert scene.probe_z == pytest.approx(0.175)
    walls = p.pos[p.kind == WALL]
    if sides == "walls":
        assert walls.shape[0] > 0 and np.all((walls[:, 2] < 0) | (walls[:, 2] > 0.35))
        assert walls[:, 1].max() > 0.0  # side walls reach above the still surface
    else:
        assert walls.shape[0] == 0
    lo, hi = np.array(scene.params.domain_min), np.array(scene.params.domain_max)
    assert np.all(p.pos >= lo) and np.all(p.pos <= hi)


@pytest.mark.slow
def test_reduced_pedal_tank_matches_linear_theory():
    """A coarse 2D tank (λ = 1 m, h = 0.1 m, dx = 0.02 m: 5 particles over the depth, 400 particles), started
    inside its steady wave (``wave.start = "steady"``: no ramp, so no free wave beats with the forced one
    and 4 periods suffice).

    Forcing at ω̄ = 2 (ω = 2√(gk)), far above the free-wave frequency ω₀ = √(gk tanh kh): the linear response
    η/y_b = 1 / (cosh kh (1 − ω₀²/ω²)) is then only weakly sensitive to how well the coarse SPH tank
    reproduces the free-wave dispersion (δη/η ≈ 2 δω₀/ω₀ · (ω₀²/ω²)/(1 − ω₀²/ω²) ≈ 0.33 δω₀/ω₀), while at
    ω̄ = 1 (the deep-water design) the same dispersion error is amplified 2.5 times (docs/tank.md). At
    h_sml = 1.3 dx the free wave runs 8 % fast at this resolution (experiments/pedal/sph_dispersion.py), worth
    0.33 × 8 % ≈ 3 %, and the under-resolved bottom layer passes on little of the viscous theory's
    Stokes-layer effect (docs/tank.md, "Bed coupling"). Measured at the defaults: −2.3 %, probe spread 0.5 %;
    the 5 % and 2 % tolerances hold that with room for the coarse tank's noise, and the spread's excludes
    the former default (h = 1.3 dx, α = 0.01, lattice start: −3.7 %, spread 5.7 %). The volume and mean
    level are conservation checks independent of the wave.
    """
    from fsiwave.simulation import Simulation

    config = load_config(overrides=[
        "tank.depth=0.1", "tank.length=1.0", "wave.wavelength=1.0", "wave.amplitude=0.01", "wave.omega_bar=2.0",
        "run.periods=4", "output.fit_periods=3", "sph.dx=0.02",
        "output.probes_x=[0.125, 0.375, 0.625, 0.875]"])
    scene = build_scene(config)
    result = Simulation(scene, write=False, progress=False).run()
    assert scene.info["start"] == "steady"  # the default start of a pedal tank
    assert result.theory_amplitude == pytest.approx(0.01, rel=1e-9)
    assert result.mean_amplitude == pytest.approx(result.theory_amplitude, rel=0.05)
    assert result.probe_spread < 0.02
    volume = result.diagnostics["volume"]
    assert np.max(np.abs(volume / volume[0] - 1)) < 1e-3  # weakly compressible: ρ varies by ~(u/c0)² and g h/c0²
    level = result.diagnostics["mean_level"]
    assert np.max(np.abs(level - level[0])) < 0.1 * 0.01  # mean level constant to 10 % of the amplitude
    assert np.all(result.diagnostics["leaked"] == 0)
    assert np.all(np.isfinite(result.eta))


@pytest.mark.parametrize("lattice, tolerance", [("fixed", 0.04), ("material", None)])
def test_deep_water_design_matches_theory_on_the_fixed_bed_lattice(lattice, tolerance):
    """The paper's deep-water design at ω̄ = 1 in a shallow tank (h/λ = 0.05, 8 particles over the depth,
    steady start, 6 periods). The forced response there multiplies a free-wave frequency error by 0.9, and
    this scheme's free wave is 2.3 % fast at 5 particles over the depth (docs/tank.md), so about +2 % is the
    expected error and 4 % the tolerance; measured +1.5 %, probe spread 1.5 % (at 4 particles over the depth,
    where the kernel spans the whole depth, +1.8 % but a spread that grows to 5 % by the sixth period). On the
    material lattice the stretching of the bed's particle spacing acts through the continuity equation over a
    whole kernel support and the tank is well above the tolerance (+10.3 % at 4 particles over the depth)."""
    from fsiwave.simulation import Simulation

    config = load_config(overrides=[
        "tank.depth=0.05", "tank.length=1.0", "wave.wavelength=1.0", "wave.amplitude=0.005", "sph.dx=0.00625",
        "run.periods=6", "output.fit_periods=4",
        "output.probes_x=[0.125, 0.375, 0.625, 0.875]", f"wave.bed_lattice={lattice}", "sph.threads=1"])
    result = Simulation(build_scene(config), write=False, progress=False).run()
    error = result.mean_amplitude / result.theory_amplitude - 1
    if tolerance is None:
        assert error > 0.04, error
    else:
        assert abs(error) < tolerance, error
        assert result.probe_spread < 0.03
        assert np.all(result.diagnostics["leaked"] == 0)


def test_periodic_width_below_three_neighbour_cells_is_a_config_error():
    from fsiwave.errors import ConfigError

    with pytest.raises(ConfigError, match="tank.width: periodic"):
        _scene("tank.dim=3", "tank.width=0.1", "sph.dx=0.025")


def test_prescribed_orbit_diameter_lets_the_theory_predict_the_amplitude():
    """ν = 0, ω̄ = 1: a circle of radius r under depth h gives η = r e^{kh} (inviscid deep-water gain)."""
    scene = _scene("sph.alpha=0", "wave.pedal_diameter=0.01")
    k = math.pi
    assert scene.theory.x_b == pytest.approx(0.005) and scene.theory.y_b == pytest.approx(0.005)
    assert scene.theory_amplitude == pytest.approx(0.005 * math.exp(k * 0.2), rel=1e-9)
    assert scene.target_amplitude == scene.theory_amplitude


def test_inviscid_free_wave_design_is_a_config_error():
    from fsiwave.errors import ConfigError

    with pytest.raises(ConfigError, match="wave.mode"):
        _scene("sph.alpha=0", "wave.mode='free-wave'", "wave.omega_bar=0")


@pytest.mark.slow
def test_interrupted_run_restarts_to_the_uninterrupted_result(tmp_path):
    """SIGINT → final checkpoint → restart from it gives the same surface history as one uninterrupted run."""
    import os
    import signal

    from fsiwave.simulation import Simulation

    base = ["tank.depth=0.1", "tank.length=1.0", "wave.wavelength=1.0", "wave.amplitude=0.005", "sph.dx=0.025",
            "wave.ramp_periods=1", "run.periods=2.5", "output.fit_periods=1", "output.probes_x=[0.3, 0.8]"]
    whole = Simulation(build_scene(load_config(overrides=base)), write=False, progress=False).run()

    def interrupt(sim, t):
        if t >= 1.2 * sim.period and not getattr(sim, "sent", False):
            sim.sent = True
            os.kill(os.getpid(), signal.SIGINT)

    first = load_config(overrides=base + [f"output.file='{tmp_path / 'a.h5'}'"])
    with pytest.raises(KeyboardInterrupt):
        Simulation(build_scene(first), progress=False, callbacks=[interrupt]).run()
    checkpoint = tmp_path / "a.checkpoint.h5"
    assert checkpoint.is_file()
    second = load_config(overrides=base + [f"output.file='{tmp_path / 'b.h5'}'", f"run.restart='{checkpoint}'"])
    resumed = Simulation(build_scene(second), progress=False).run()
    np.testing.assert_allclose(resumed.time, whole.time, rtol=0, atol=1e-12)
    np.testing.assert_allclose(resumed.eta, whole.eta, rtol=0, atol=1e-9)
    assert resumed.steps == whole.steps


def test_steady_start_places_the_fluid_on_the_airy_wave_with_its_lagrangian_pressure():
    """wave.start = "steady", ν = 0, ω̄ = 1, deep enough that the pedal solution is Airy's deep-water wave:
    particles are displaced by ξ = a e^{ky}(−sin kx, cos kx),
    move with u = aω e^{ky}(cos kx, sin kx), and keep the hydrostatic pressure of their mean depth (the
    deep-water paths are isobars: p_dyn = ρ g ξ_y). In finite depth (h/λ = 0.1, Airy as the reference) the
    Lagrangian pressure differs from −ρ g y by ρ g a (cosh k(y+h)/cosh kh − sinh k(y+h)/sinh kh) cos kx."""
    from fsiwave.scenes.pedal import steady_wave_particles
    from fsiwave.sph.eos import density_from_pressure
    from fsiwave.theory import airy

    # on the lattice, whose rest pressure is -ρ g y (a settled start adds the same wave to its own rest state)
    rest = _scene("sph.alpha=0", "sph.nu=0", "tank.depth=1.0", "sph.dx=0.05", "output.probes_x=[1.0]", "sph.settle=false",
                  "wave.start=rest")
    warm = _scene("sph.alpha=0", "sph.nu=0", "tank.depth=1.0", "sph.dx=0.05", "output.probes_x=[1.0]",
                  "wave.start=steady", "run.periods=2", "output.fit_periods=2", "sph.settle=false")
    k, a, omega = math.pi, 0.02, math.sqrt(G * math.pi)
    assert warm.driven[0].ramp.duration == 0.0 and warm.info["start"] == "steady"
    fluid = rest.particles.kind == FLUID
    x0, y0 = rest.particles.pos[fluid, 0], rest.particles.pos[fluid, 1]
    # kh = π: the finite-depth pedal solution is within e^{-2kh} ≈ 0.2 % of the deep-water wave.
    decay = a * np.exp(k * y0)
    disp = warm.particles.pos[fluid] - rest.particles.pos[fluid]
    disp[:, 0] = (disp[:, 0] + 1.0) % 2.0 - 1.0  # periodic wrap
    np.testing.assert_allclose(disp[:, 0], -decay * np.sin(k * x0), atol=5e-3 * a)
    np.testing.assert_allclose(disp[:, 1], decay * np.cos(k * x0), atol=5e-3 * a)
    np.testing.assert_allclose(warm.particles.vel[fluid, 0], omega * decay * np.cos(k * x0), atol=5e-3 * a * omega)
    np.testing.assert_allclose(warm.particles.vel[fluid, 1], omega * decay * np.sin(k * x0), atol=5e-3 * a * omega)
    rho_g = 1000.0 * G
    np.testing.assert_allclose(warm.particles.pressure[fluid], -rho_g * y0, atol=5e-3 * rho_g * a)
    # Mass is that of the hydrostatic lattice (at the steady start's own c0), one cell of fluid each.
    hydro = density_from_pressure(-rho_g * y0, "tait", 1000.0, warm.params.c0, 7.0)
    np.testing.assert_allclose(warm.particles.mass[fluid], hydro * 0.05 ** 2, rtol=1e-12)
    assert np.all(warm.particles.pos[~fluid] == rest.particles.pos[~fluid])

    h, c0 = 0.1, 20.0
    shallow = _scene("tank.depth=0.1", "tank.length=1.0", "wave.wavelength=1.0", "wave.amplitude=0.005",
                     "sph.dx=0.02", "output.probes_x=[0.5]", "sph.settle=false", "wave.start=rest")
    k = 2 * math.pi
    p = steady_wave_particles(shallow.particles, airy(h, k, 0.005, g=G), k, 1.0, c0)
    fluid = shallow.particles.kind == FLUID
    x0, y0 = shallow.particles.pos[fluid, 0], shallow.particles.pos[fluid, 1]
    expected = -rho_g * y0 + rho_g * 0.005 * (np.cosh(k * (y0 + h)) / np.cosh(k * h)
                                              - np.sinh(k * (y0 + h)) / np.sinh(k * h)) * np.cos(k * x0)
    np.testing.assert_allclose(p.pressure[fluid], expected, rtol=1e-10, atol=1e-9)
    np.testing.assert_allclose(p.rho[fluid], density_from_pressure(expected, "tait", 1000.0, c0, 7.0), rtol=1e-12)


def test_steady_start_key_is_validated():
    from fsiwave.errors import ConfigError

    with pytest.raises(ConfigError, match="wave.start"):
        load_config(overrides=["wave.start=warm"])
    with pytest.raises(ConfigError, match="wave.start"):
        load_config(overrides=["tank.kind=paddle", "tank.length=6.0", "wave.start=steady"])
    # Without a ramp, a fit window may start at t = 0; a rest start still needs it after the ramp.
    load_config(overrides=["wave.start=steady", "run.periods=3", "output.fit_periods=3"])
    with pytest.raises(ConfigError, match="output.fit_periods"):
        load_config(overrides=["wave.start=rest", "run.periods=3", "output.fit_periods=3"])
    # auto (the default): steady in a pedal tank, rest in a paddle tank and in still water
    assert load_config().start == "steady"
    assert load_config(overrides=["tank.kind=paddle", "tank.length=6.0"]).start == "rest"
    assert load_config(overrides=["wave.amplitude=0"]).start == "rest"
