"""Linear wave theory (numpy/scipy only): dispersion, Airy kinematics, paddle and pedal wavemakers.

Conventions (shared by every function here): SI units; x along the channel, y up, still surface y = 0,
bottom y = -h; harmonic quantities are complex amplitudes F of Re(F e^{i(kx - omega t)}). The pedal bottom
moves with (chi, zeta) = Re(i x_b e^{i(kx - omega t)}, y_b e^{i(kx - omega t)}).
"""

from fsiwave.theory.airy import AiryWave, airy, airy_deep, orbit_ellipse
from fsiwave.theory.dispersion import (
    dispersion_k,
    dispersion_omega,
    evanescent_wavenumbers,
    group_speed,
    phase_speed,
    wavelength_from_period,
)
from fsiwave.theory.groups import (
    PedalGroups,
    Theta_bar,
    k_bar,
    lambda_bar,
    omega_bar,
    pedal_dimensional,
    pedal_groups,
    sph_effective_viscosity,
    theta_bar,
)
from fsiwave.theory.pedal import (
    PEDAL_MODES,
    PedalDesign,
    PedalResponse,
    inviscid_pedal_gain,
    pedal_design,
    pedal_determinant,
    pedal_response,
    viscous_free_wave_omega,
)
from fsiwave.theory.paddles import (
    NEAR_FIELD_MODES_MIN,
    NEAR_FIELD_MODES_PER_KH,
    flap_height_to_stroke,
    paddle_near_field,
    piston_height_to_stroke,
)

__all__ = [
    "AiryWave", "airy", "airy_deep", "orbit_ellipse",
    "dispersion_k", "dispersion_omega", "evanescent_wavenumbers", "group_speed", "phase_speed",
    "wavelength_from_period",
    "PedalGroups", "Theta_bar", "k_bar", "lambda_bar", "omega_bar", "pedal_dimensional", "pedal_groups",
    "sph_effective_viscosity", "theta_bar",
    "NEAR_FIELD_MODES_MIN", "NEAR_FIELD_MODES_PER_KH", "flap_height_to_stroke", "paddle_near_field", "piston_height_to_stroke",
    "PEDAL_MODES", "PedalDesign", "PedalResponse", "inviscid_pedal_gain", "pedal_design", "pedal_determinant",
    "pedal_response", "viscous_free_wave_omega",
]
