"""fsiwave.analysis."""
