"""HDF5 run files: one self-describing file per tank run, written atomically.

Layout (SI units; n_t samples, n_p probes; documented in ``docs/tank.md``)::

    /time                   (n_t,)       sample times (s)
    /probes/x               (n_p,)       probe positions along the tank (m)
    /probes/eta             (n_t, n_p)   surface elevation above the still level (m)
    /probes/amplitude       (n_p,)       steady amplitude fitted at ω over the last fit periods (m)
    /probes/phase           (n_p,)       phase of that fit, arg A of Re(A e^{-iωt}) (rad)
    /diagnostics/<name>     (n_t,)       scalar histories (volume m^3 or m^2, mean_level m, energy J, ...)
    /profile/y              (n_y,)       heights of a vertical column of velocity probes (m), attribute x (m)
    /profile/vel            (n_t, n_y, dim)  velocity at those probes (m/s)
    /snapshots/NNNN/{pos, vel, pressure, kind}   particle state, attribute time (s)
    /body/<name>            (n_b, ...)   a floating body's recorder arrays (time, motion, forces; see
                                         docs/bodies.md), column names in each dataset's attribute columns;
                                         /body_1, ... for further bodies
    root attributes: particles, steps, wall_seconds, particle_steps_per_second, version, config (TOML
    text), target_amplitude (m), theory_amplitude (m), omega (rad/s), status ("complete" or
    "interrupted") and any further scalars the run adds.

The file is first written under a hidden temporary name in the destination directory and moved into
place with ``os.replace`` only when complete, so a reader never sees a partial file and a failed run
leaves none behind.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path

import h5py
import numpy as np

__all__ = ["RunWriter", "RunFile", "read_run", "read_snapshot", "SCHEMA_VERSION"]

SCHEMA_VERSION = 1
"""Layout version stored in the root attribute ``schema``; bumped on incompatible layout changes."""


class RunWriter:
    """Writes one run file through a temporary file; :meth:`finish` moves it into place atomically.

    Use as a context manager: leaving the block without :meth:`finish` (an exception) deletes the
    temporary file, so nothing is left at ``path``. Snapshots are streamed to disk as they come; the
    histories are written once, in :meth:`finish`.
    """

    def __init__(self, path: str | os.PathLike):
        self.path = Path(path)
        if self.path.is_dir():
            raise ValueError(f"output file: {str(self.path)!r} is a directory")
        if not self.path.parent.exists():
            raise ValueError(f"output file: directory {str(self.path.parent)!r} does not exist")
        self.temp_path = self.path.with_name(f".{self.path.name}.{os.getpid()}.tmp")
        self._file = h5py.File(self.temp_path, "w")
        self._snapshots = self._file.create_group("snapshots")
        self.n_snapshots = 0
        self.finished = False

    def __enter__(self):
        return self

    def __exit__(self, exc_type, exc, tb):
        if not self.finished:
            self.abort()
        return False

    def write_snapshot(self, time: float, pos, vel, pressure, kind=None):
        """Append a particle snapshot at physical time ``time`` (s): pos, vel (N, dim), pressure (N,) Pa."""
        group = self._snapshots.create_group(f"{self.n_snapshots:04d}")
        group.attrs["time"] = float(time)
        group.create_dataset("pos", data=np.asarray(pos, dtype=np.float32), compression="gzip", compression_opts=1)
        group.create_dataset("vel", data=np.asarray(vel, dtype=np.float32), compression="gzip", compression_opts=1)
        group.create_dataset("pressure", data=np.asarray(pressure, dtype=np.float32), compression="gzip",
                             compression_opts=1)
        if kind is not None:
            group.create_dataset("kind", data=np.asarray(kind, dtype=np.int8), compression="gzip", compression_opts=1)
        self.n_snapshots += 1

    def finish(self, time, probes_x, eta, amplitude, attrs: dict, phase=None, diagnostics: dict | None = None,
               profile: dict | None = None, groups: dict | None = None, columns: dict | None = None) -> Path:
        """Write the histories and root attributes, close, and move the file to ``path``; return it.

        ``time`` (n_t,) s; ``probes_x`` (n_p,) m; ``eta`` (n_t, n_p) m; ``amplitude``/``phase`` (n_p,);
        ``attrs`` root attributes (numbers or strings); ``diagnostics`` {name: (n_t,)}; ``profile``
        {"x": float, "y": (n_y,), "vel": (n_t, n_y, dim)}; ``groups`` {"/body": {name: array}} for other
        writers' datasets, with ``columns`` {"/body": {name: column names}} stored as each dataset's
        ``columns`` attribute.
        """
        f = self._file
        time = np.asarray(time, dtype=float)
        eta = np.asarray(eta, dtype=float).reshape(time.size, -1)
        f.create_dataset("time", data=time)
        probes = f.create_group("probes")
        probes.create_dataset("x", data=np.asarray(probes_x, dtype=float))
        probes.create_dataset("eta", data=eta)
        probes.create_dataset("amplitude", data=np.asarray(amplitude, dtype=float))
        if phase is not None:
            probes.create_dataset("phase", data=np.asarray(phase, dtype=float))
        if diagnostics:
            diag = f.create_group("diagnostics")
            for name, values in diagnostics.items():
                diag.create_dataset(name, data=np.asarray(values, dtype=float))
        if profile:
            prof = f.create_group("profile")
            prof.attrs["x"] = float(profile["x"])
            prof.create_dataset("y", data=np.asarray(profile["y"], dtype=float))
            prof.create_dataset("vel", data=np.asarray(profile["vel"], dtype=float))
        for group_name, datasets in (groups or {}).items():
            group = f.require_group(group_name)
            for name, values in datasets.items():
                ds = group.create_dataset(name, data=np.asarray(values))
                names = (columns or {}).get(group_name, {}).get(name)
                if names is not None:
                    ds.attrs["columns"] = [str(c) for c in names]
        f.attrs["schema"] = SCHEMA_VERSION
        for key, value in attrs.items():
            f.attrs[key] = value
        f.close()
        os.replace(self.temp_path, self.path)
        self.finished = True
        return self.path

    def abort(self):
        """Close and delete the temporary file; nothing is left at ``path``."""
        try:
            self._file.close()
        except Exception:  # the file may already be closed by a failed finish
            pass
        self.temp_path.unlink(missing_ok=True)


@dataclass(frozen=True)
class RunFile:
    """The contents of a run file except the particle snapshots (read them with :func:`read_snapshot`).

    time (n_t,) s; probes_x (n_p,) m; eta (n_t, n_p) m; amplitude, phase (n_p,) m, rad; attrs: root
    attributes; config_text: the resolved TOML scene; diagnostics {name: (n_t,)}; profile_y (n_y,) m,
    profile_vel (n_t, n_y, dim) m/s or None; snapshot_times (n_s,) s.
    """

    path: Path
    time: np.ndarray
    probes_x: np.ndarray
    eta: np.ndarray
    amplitude: np.ndarray
    phase: np.ndarray | None
    attrs: dict
    config_text: str
    diagnostics: dict = field(default_factory=dict)
    profile_x: float | None = None
    profile_y: np.ndarray | None = None
    profile_vel: np.ndarray | None = None
    snapshot_times: np.ndarray = field(default_factory=lambda: np.zeros(0))

    @property
    def target_amplitude(self) -> float:
        """Requested wave amplitude (m)."""
        return float(self.attrs.get("target_amplitude", np.nan))

    @property
    def theory_amplitude(self) -> float:
        """Amplitude predicted by the linear theory for the prescribed drive (m)."""
        return float(self.attrs.get("theory_amplitude", np.nan))


def _attr(value):
    if isinstance(value, bytes):
        return value.decode()
    if isinstance(value, np.generic):
        return value.item()
    return value


def read_run(path: str | os.PathLike) -> RunFile:
    """Read a run file written by :class:`RunWriter`; raises ValueError if it is missing or not a run file."""
    path = Path(path)
    if not path.is_file():
        raise ValueError(f"run file {str(path)!r} not found")
    try:
        f = h5py.File(path, "r")
    except OSError as exc:
        raise ValueError(f"run file {str(path)!r} is not an HDF5 file ({exc})") from None
    with f:
        if "time" not in f or "probes" not in f:
            raise ValueError(f"run file {str(path)!r} lacks /time or /probes: not an fsiwave run file")
        attrs = {key: _attr(value) for key, value in f.attrs.items()}
        probes = f["probes"]
        diagnostics = {name: ds[()] for name, ds in f["diagnostics"].items()} if "diagnostics" in f else {}
        profile = f.get("profile")
        snaps = f.get("snapshots")
        times = np.array([snaps[name].attrs["time"] for name in sorted(snaps)]) if snaps is not None else np.zeros(0)
        return RunFile(
            path=path, time=f["time"][()], probes_x=probes["x"][()], eta=probes["eta"][()],
            amplitude=probes["amplitude"][()], phase=probes["phase"][()] if "phase" in probes else None,
            attrs=attrs, config_text=str(attrs.get("config", "")), diagnostics=diagnostics,
            profile_x=float(profile.attrs["x"]) if profile is not None else None,
            profile_y=profile["y"][()] if profile is not None else None,
            profile_vel=profile["vel"][()] if profile is not None else None,
            snapshot_times=times)


def read_snapshot(path: str | os.PathLike, index: int = -1) -> dict:
    """Particle snapshot ``index`` (negative counts from the last) as {time, pos, vel, pressure[, kind]}."""
    with h5py.File(path, "r") as f:
        snaps = f.get("snapshots")
        names = sorted(snaps) if snaps is not None else []
        if not names:
            raise ValueError(f"run file {str(path)!r} holds no snapshots")
        try:
            group = snaps[names[index]]
        except IndexError:
            raise ValueError(f"snapshot index {index} out of range: the file holds {len(names)}") from None
        out = {"time": float(group.attrs["time"])}
        for name in ("pos", "vel", "pressure", "kind"):
            if name in group:
                out[name] = group[name][()]
        return out
