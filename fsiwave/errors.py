"""Exceptions shared by every layer of fsiwave."""


class FsiwaveError(Exception):
    """Base class of errors that fsiwave reports to the user (CLI exit code 2)."""


class ConfigError(FsiwaveError, ValueError):
    """A configuration key or value is invalid; the message names the key."""


class SimulationError(FsiwaveError, RuntimeError):
    """A run stopped because its state became unphysical (NaN, particle escape, ...).

    The message names the cause, the step number and the physical time.
    """
