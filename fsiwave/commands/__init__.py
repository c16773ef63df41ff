"""fsiwave.commands."""
