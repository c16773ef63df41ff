"""fsiwave: SPH wave tanks (pedal-bottom and paddle) with floating rigid bodies, guided by linear wave theory.

Conventions used throughout the package: SI units; x along the channel, y up
(z across the channel in 3D), still water surface at y = 0, bottom at y = -h;
harmonic quantities are complex amplitudes of exp(i(kx - omega t)).
"""

__version__ = "0.1.0"
