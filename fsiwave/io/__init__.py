"""fsiwave.io."""
