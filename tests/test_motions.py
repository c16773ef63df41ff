"""Prescribed motions against closed forms: ramps, pedal orbits (continuous and plates), piston, flap."""

import dataclasses
import math

import numpy as np
import pytest

from fsiwave.motions import FlapPaddle, PedalBottom, PistonPaddle, Ramp, pedal_displacement, segment_index

G = 9.81


def _central(f, t, dt):
    return (f(t + dt) - f(t - dt)) / (2 * dt)


def _bottom(n=40, wavelength=2.0, depth=0.2, amplitude=0.02, ramp_periods=2.0, plate=0.0, dim=2,
            x_b=None, y_b=None):
    k = 2 * math.pi / wavelength
    omega = math.sqrt(G * k)
    x = (np.arange(n) + 0.5) * wavelength / n
    ref = np.zeros((n, dim))
    ref[:, 0] = x
    ref[:, 1] = -depth
    if dim == 3:
        ref[:, 2] = np.linspace(0, 0.3, n)
    orbit = amplitude * math.exp(-k * depth)  # Airy orbit radius at depth h in deep water
    return PedalBottom(indices=np.arange(n), reference_pos=ref, k=k, omega=omega,
                       x_b=orbit if x_b is None else x_b, y_b=orbit if y_b is None else y_b,
                       ramp=Ramp(ramp_periods * 2 * math.pi / omega), plate_length=plate)


@pytest.mark.parametrize("shape", ["cosine", "quintic"])
def test_ramp_limits_and_derivatives(shape):
    ramp = Ramp(3.0, shape)
    assert ramp.factor(0.0) == (0.0, 0.0, 0.0)
    assert ramp.factor(3.0) == (1.0, 0.0, 0.0)
    assert ramp.factor(10.0) == (1.0, 0.0, 0.0)
    assert ramp.factor(1.5)[0] == pytest.approx(0.5)  # both shapes are symmetric about mid-ramp
    h = 1e-5
    for t in np.linspace(0.1, 2.9, 15):
        r, dr, ddr = ramp.factor(t)
        assert dr == pytest.approx((ramp.factor(t + h)[0] - ramp.factor(t - h)[0]) / (2 * h), rel=1e-6, abs=1e-9)
        assert ddr == pytest.approx((ramp.factor(t + h)[1] - ramp.factor(t - h)[1]) / (2 * h), rel=1e-5, abs=1e-7)


def test_quintic_ramp_has_continuous_acceleration():
    ramp = Ramp(2.0, "quintic")
    assert abs(ramp.factor(1e-9)[2]) < 1e-6 and abs(ramp.factor(2.0 - 1e-9)[2]) < 1e-6


def test_bad_ramp_rejected():
    with pytest.raises(ValueError, match="duration"):
        Ramp(-1.0)
    with pytest.raises(ValueError, match="shape"):
        Ramp(1.0, "linear")


@pytest.mark.parametrize("plate", [0.0, 0.25])
@pytest.mark.parametrize("t", [0.13, 0.77, 1.9, 3.1, 5.2])  # during and after the 2-period ramp (T ≈ 1.13 s)
def test_pedal_velocity_and_acceleration_are_time_derivatives(plate, t):
    bottom = _bottom(plate=plate)
    dt = 1e-5
    pos, vel, acc = bottom.kinematics(t)
    fd_vel = _central(lambda s: bottom.kinematics(s)[0], t, dt)
    fd_acc = _central(lambda s: bottom.kinematics(s)[1], t, dt)
    scale = abs(bottom.x_b) * bottom.omega
    np.testing.assert_allclose(vel, fd_vel, atol=1e-7 * scale)
    np.testing.assert_allclose(acc, fd_acc, atol=1e-6 * scale * bottom.omega)


def test_deep_water_orbit_is_the_airy_orbit_at_the_bottom():
    """x_b = y_b = a e^{-kh}: χ = −a e^{−kh} sin(kx − ωt), ζ = a e^{−kh} cos(kx − ωt) after the ramp."""
    bottom = _bottom()
    radius = 0.02 * math.exp(-bottom.k * 0.2)
    x = bottom.reference_pos[:, 0]
    for t in np.linspace(2.5, 6.0, 7):  # after the ramp of 2 periods ≈ 2.27 s
        pos, vel, _ = bottom.kinematics(t)
        theta = bottom.k * x - bottom.omega * t
        np.testing.assert_allclose(pos[:, 0] - x, -radius * np.sin(theta), atol=1e-15)
        np.testing.assert_allclose(pos[:, 1] + 0.2, radius * np.cos(theta), atol=1e-15)
        # A clockwise circle (seen with y up) of constant speed a e^{−kh} ω, like Airy particles under a crest.
        np.testing.assert_allclose(np.hypot(pos[:, 0] - x, pos[:, 1] + 0.2), radius, rtol=1e-12)
        np.testing.assert_allclose(np.hypot(vel[:, 0], vel[:, 1]), radius * bottom.omega, rtol=1e-12)


def test_elliptic_orbit_with_unequal_real_amplitudes():
    bottom = _bottom(x_b=0.004, y_b=0.010)
    x = bottom.reference_pos[:, 0]
    for t in np.linspace(2.5, 4.0, 5):
        pos, _, _ = bottom.kinematics(t)
        chi, zeta = pos[:, 0] - x, pos[:, 1] + 0.2
        np.testing.assert_allclose((chi / 0.004) ** 2 + (zeta / 0.010) ** 2, 1.0, rtol=1e-12)


def test_complex_amplitudes_shift_the_phase():
    """x_b = i|x_b| turns χ = Re(i x_b E) into −|x_b| cos(kx − ωt)."""
    disp, _, _ = pedal_displacement(np.array([0.0, 0.3]), 0.7, 0.01j, 0.0, 2.0, 3.0)
    np.testing.assert_allclose(disp[:, 0], -0.01 * np.cos(2.0 * np.array([0.0, 0.3]) - 2.1), atol=1e-15)
    np.testing.assert_allclose(disp[:, 1], 0.0)


def test_orbits_close_after_the_ramp_and_start_at_rest():
    bottom = _bottom()
    period = 2 * math.pi / bottom.omega
    pos0, vel0, _ = bottom.kinematics(0.0)
    np.testing.assert_array_equal(pos0, bottom.reference_pos)
    np.testing.assert_array_equal(vel0, 0.0)
    t = 2.5 * period
    for n in (1, 7, 50):
        for a, b in zip(bottom.kinematics(t), bottom.kinematics(t + n * period)):
            np.testing.assert_allclose(a, b, atol=1e-12)
    # No drift: the orbit-averaged displacement over one period after the ramp is zero.
    ts = t + np.arange(200) * period / 200
    mean_disp = np.mean([bottom.kinematics(s)[0] - bottom.reference_pos for s in ts], axis=0)
    np.testing.assert_allclose(mean_disp, 0.0, atol=1e-15)


def test_segments_translate_rigidly_on_the_orbit_of_their_centre():
    plate = 0.25
    bottom = _bottom(n=40, plate=plate)  # 8 plates of 5 particles
    x = bottom.reference_pos[:, 0]
    plate_of = segment_index(x, plate)
    assert np.array_equal(np.bincount(plate_of), np.full(8, 5))
    t = 3.3
    pos, vel, _ = bottom.kinematics(t)
    centre_disp, centre_vel, _ = pedal_displacement((np.arange(8) + 0.5) * plate, t, bottom.x_b, bottom.y_b,
                                                    bottom.k, bottom.omega)
    np.testing.assert_allclose(pos[:, :2] - bottom.reference_pos[:, :2], centre_disp[plate_of], atol=1e-15)
    np.testing.assert_allclose(vel[:, :2], centre_vel[plate_of], atol=1e-15)


def test_segment_index_on_plate_edges():
    np.testing.assert_array_equal(segment_index([0.0, 0.25 * 3, 0.7499999], 0.25), [0, 3, 2])
    with pytest.raises(ValueError, match="plate_length"):
        segment_index([0.0], 0.0)


def test_pedal_3d_is_uniform_across_z():
    bottom = _bottom(dim=3)
    pos, vel, acc = bottom.kinematics(2.9)
    np.testing.assert_array_equal(pos[:, 2], bottom.reference_pos[:, 2])
    assert np.all(vel[:, 2] == 0) and np.all(acc[:, 2] == 0)
    flat = _bottom(dim=2)
    np.testing.assert_allclose(pos[:, :2], flat.kinematics(2.9)[0])


def test_fixed_lattice_moves_vertically_and_reports_the_full_orbit_as_surface_velocity():
    """lattice = "fixed": particles keep their mean x and follow ζ(x, t); the surface velocity is the
    orbit's (∂χ/∂t, ∂ζ/∂t), the same as a material lattice's particle velocity."""
    material = _bottom()
    fixed = dataclasses.replace(material, lattice="fixed")
    for t in (0.4, 1.7, 3.9):  # during and after the ramp
        pos_m, vel_m, acc_m = material.kinematics(t)
        pos_f, vel_f, acc_f = fixed.kinematics(t)
        np.testing.assert_array_equal(pos_f[:, 0], material.reference_pos[:, 0])
        np.testing.assert_array_equal(vel_f[:, 0], 0.0)
        np.testing.assert_array_equal(acc_f[:, 0], 0.0)
        np.testing.assert_allclose(pos_f[:, 1], pos_m[:, 1], atol=1e-15)
        np.testing.assert_allclose(vel_f[:, 1], vel_m[:, 1], atol=1e-15)
        np.testing.assert_allclose(acc_f[:, 1], acc_m[:, 1], atol=1e-15)
        np.testing.assert_allclose(fixed.surface_velocity(t), vel_m, atol=1e-15)
        np.testing.assert_allclose(material.surface_velocity(t), vel_m, atol=1e-15)


def test_pedal_rejects_bad_input():
    with pytest.raises(ValueError, match="reference_pos"):
        PedalBottom(indices=np.arange(3), reference_pos=np.zeros(3), k=1.0, omega=1.0)
    with pytest.raises(ValueError, match="indices"):
        PedalBottom(indices=np.arange(2), reference_pos=np.zeros((3, 2)), k=1.0, omega=1.0)
    with pytest.raises(ValueError, match="omega"):
        PedalBottom(indices=np.arange(3), reference_pos=np.zeros((3, 2)), k=1.0, omega=0.0)
    with pytest.raises(ValueError, match="lattice"):
        PedalBottom(indices=np.arange(3), reference_pos=np.zeros((3, 2)), k=1.0, omega=1.0, lattice="eulerian")
    with pytest.raises(ValueError, match="lattice"):
        PedalBottom(indices=np.arange(3), reference_pos=np.zeros((3, 2)), k=1.0, omega=1.0, lattice="fixed",
                    plate_length=0.25)


def _paddle_particles(depth=0.5, n=11, x0=0.0):
    ref = np.zeros((n, 2))
    ref[:, 0] = x0
    ref[:, 1] = np.linspace(-depth, 0.05, n)
    return ref


def test_piston_displacement_and_derivatives():
    omega = 4.0
    piston = PistonPaddle(indices=np.arange(11), reference_pos=_paddle_particles(), stroke=0.1, omega=omega,
                          ramp=Ramp(3.0))
    t_peak = 4 * 2 * math.pi / omega + 0.25 * 2 * math.pi / omega  # quarter period after the ramp
    pos, _, _ = piston.kinematics(t_peak)
    np.testing.assert_allclose(pos[:, 0], 0.05, atol=1e-12)
    np.testing.assert_array_equal(pos[:, 1], piston.reference_pos[:, 1])
    for t in (0.4, 2.2, 5.0):
        _, vel, acc = piston.kinematics(t)
        np.testing.assert_allclose(vel, _central(lambda s: piston.kinematics(s)[0], t, 1e-5), atol=1e-8)
        np.testing.assert_allclose(acc, _central(lambda s: piston.kinematics(s)[1], t, 1e-5), atol=1e-7)


def test_flap_rotates_rigidly_about_the_hinge():
    depth, omega, stroke = 0.5, 5.0, 0.08
    ref = _paddle_particles(depth, x0=0.1)
    flap = FlapPaddle(indices=np.arange(11), reference_pos=ref, stroke=stroke, omega=omega, hinge_x=0.1,
                      hinge_y=-depth, ramp=Ramp(2.0))
    hinge = np.array([0.1, -depth])
    for t in (0.3, 1.1, 2.5, 4.0):
        pos, vel, acc = flap.kinematics(t)
        np.testing.assert_allclose(np.linalg.norm(pos - hinge, axis=1), np.linalg.norm(ref - hinge, axis=1),
                                   rtol=1e-12)
        np.testing.assert_allclose(vel, _central(lambda s: flap.kinematics(s)[0], t, 1e-5), atol=1e-8)
        np.testing.assert_allclose(acc, _central(lambda s: flap.kinematics(s)[1], t, 1e-5), atol=1e-6)
    # At full stroke the flap face crosses the still-water level y = 0 at S/2 from its mean position.
    t_peak = 2 * 2 * math.pi / omega + 0.25 * 2 * math.pi / omega
    theta, dtheta, _ = flap.angle(t_peak)
    assert dtheta == pytest.approx(0.0, abs=1e-12)
    assert depth * math.tan(theta) == pytest.approx(stroke / 2, rel=1e-12)


def test_paddles_reject_bad_input():
    with pytest.raises(ValueError, match="stroke"):
        PistonPaddle(indices=np.arange(11), reference_pos=_paddle_particles(), stroke=-1.0, omega=1.0)
    with pytest.raises(ValueError, match="hinge_y"):
        FlapPaddle(indices=np.arange(11), reference_pos=_paddle_particles(), stroke=0.1, omega=1.0, hinge_y=0.2)
