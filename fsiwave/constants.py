"""Physical constants shared by every layer (SI units); each has its one home here."""

GRAVITY = 9.81
"""Gravitational acceleration (m/s^2)."""
WATER_DENSITY = 1000.0
"""Density of the water in every tank and of the reference fluid of the theories (kg/m^3)."""
TAIT_GAMMA = 7.0
"""Exponent of the Tait (Cole) equation of state p = rho0 c0^2 / gamma ((rho/rho0)^gamma - 1) of water."""
