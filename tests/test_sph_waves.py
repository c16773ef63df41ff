"""SPH gravity waves: a free progressive wave's frequency and decay against linear theory."""

import dataclasses
import math

import numpy as np
import pytest
from scipy.optimize import least_squares

from fsiwave.scenes import build_scene, load_config
from fsiwave.scenes.pedal import steady_wave_particles
from fsiwave.simulation import Simulation
from fsiwave.sph import sound_speed
from fsiwave.theory import airy, dispersion_omega, viscous_free_wave_omega

G = 9.81


def _free_wave(h_factor, periods=2.5, alpha=None):
    """λ = 1 m, h = 0.15 m, dx = h/6, a = 5 mm Airy wave over a bed held still; returns (ω, γ, ω₀, viscous ω)."""
    h, a, n, k = 0.15, 0.005, 6, 2 * math.pi
    dx = h / n
    omega0 = float(dispersion_omega(k, h, G))
    c0 = sound_speed(h + 2 * a + dx, 2 * a * omega0, G)
    config = load_config(overrides=[
        f"tank.depth={h}", "tank.length=1.0", "wave.wavelength=1.0", f"wave.amplitude={a}", f"sph.dx={dx!r}",
        f"sph.c0={c0!r}", f"sph.h_factor={h_factor}", "wave.ramp_periods=0", f"run.periods={periods}",
        "output.fit_periods=1", "output.probes_x=[0.125, 0.375, 0.625, 0.875]",
        "wave.start=rest"] + ([f"sph.alpha={alpha}"] if alpha is not None else []))  # Airy is placed below
    scene = build_scene(config)
    particles = steady_wave_particles(scene.particles, airy(h, k, a, g=G), k, 1.0, c0)
    still = tuple(dataclasses.replace(g, x_b=0j, y_b=0j) for g in scene.driven)
    period = 2 * math.pi / omega0
    scene = dataclasses.replace(scene, particles=particles, driven=still, omega=omega0, period=period,
                                t_end=periods * period)
    result = Simulation(scene, write=False, progress=False).run()
    t, eta = np.asarray(result.time), np.asarray(result.eta)
    sel = t >= 0.25 * period
    t, eta = t[sel], eta[sel]

    def residual(q):
        return np.concatenate([eta[:, j] - (q[2 + 3 * j] + np.exp(-q[1] * t) * (
            q[3 + 3 * j] * np.cos(q[0] * t) + q[4 + 3 * j] * np.sin(q[0] * t))) for j in range(eta.shape[1])])

    coef = np.linalg.lstsq(np.stack([np.ones_like(t), np.cos(omega0 * t), np.sin(omega0 * t)], 1), eta, rcond=None)[0]
    q = least_squares(residual, np.concatenate([[omega0, 0.0], coef.T.ravel()]), x_scale="jac").x
    return q[0], q[1], omega0, viscous_free_wave_omega(k, h, scene.info["nu_effective"], G)


@pytest.mark.slow
def test_free_wave_frequency_and_decay_at_two_smoothing_lengths():
    """h_sml = 2 dx, six particles over the depth: the free wave's frequency is √(gk tanh kh) within 3 %
    (measured +0.9 %; the viscous bottom layer's −1.6 % shift of the reference, which the under-resolved SPH
    wall reproduces only partly, bounds how close it can be) and its decay rate is that of the viscous
    no-slip free wave at ν = α h c₀/8 within a factor 1.5 (measured 1.31; a 2.5-period record pins γ to
    ~±20 %). h_sml = 1.3 dx (the default before 2 dx) misses the frequency by +7.0 % here (docs/sph.md),
    which this test would catch. The decay check runs at α = 0.01, where the artificial viscosity dominates;
    at the default α = 0.002 the wave decays less (measured 0.18 /s against 0.24 /s), but 2.9 times faster
    than ν = α h c₀/8 alone predicts: there the scheme's other dissipation sets the decay (docs/roadmap.md)."""
    omega, gamma, omega0, viscous = _free_wave(2.0, alpha=0.01)
    assert omega == pytest.approx(omega0, rel=0.03)
    assert 1 / 1.5 < gamma / -viscous.imag < 1.5
    omega_default, gamma_default, _, viscous_default = _free_wave(2.0)
    print(f"decay: {gamma:.4f} /s at α = 0.01 (viscous theory {-viscous.imag:.4f}), {gamma_default:.4f} /s at the "
          f"default α (viscous theory {-viscous_default.imag:.4f})")
    assert omega_default == pytest.approx(omega0, rel=0.03)
    assert 0 < gamma_default < 0.8 * gamma
