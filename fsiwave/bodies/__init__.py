"""fsiwave.bodies."""
