"""fsiwave.sph."""
