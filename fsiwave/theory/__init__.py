"""Linear wave theory (numpy/scipy only)."""
