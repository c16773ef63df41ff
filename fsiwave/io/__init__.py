"""fsiwave.io: HDF5 run files (:mod:`fsiwave.io.runfile`) and solver checkpoints (:mod:`fsiwave.io.checkpoint`)."""

from fsiwave.io.runfile import RunFile, RunWriter, read_run, read_snapshot

__all__ = ["RunFile", "RunWriter", "read_run", "read_snapshot"]
