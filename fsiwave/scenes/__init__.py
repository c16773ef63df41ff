"""fsiwave.scenes."""
