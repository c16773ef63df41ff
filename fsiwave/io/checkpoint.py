"""Atomic, verified HDF5 checkpoints of the SPH solver state.

A checkpoint is written to a temporary file in the target directory, flushed to disk
and renamed over the target (``os.replace``), so a run killed at any moment leaves either
the previous checkpoint or the new one, never a partial file. Every array carries a
SHA-256 digest that is checked on load.
"""

from __future__ import annotations

import hashlib
import json
import os
import tempfile

import h5py
import numpy as np

FORMAT = "fsiwave-sph-checkpoint"
VERSION = 1


def _digest(arr: np.ndarray) -> str:
    a = np.ascontiguousarray(arr)
    h = hashlib.sha256()
    h.update(str(a.dtype).encode())
    h.update(str(a.shape).encode())
    h.update(a.tobytes())
    return h.hexdigest()


def _encode_group_state(state):
    """Split a driven group's state dict into JSON-able scalars and numpy arrays."""
    if state is None:
        return None, {}
    meta, arrays = {}, {}
    for k, v in state.items():
        if isinstance(v, np.ndarray):
            arrays[k] = v
        else:
            meta[k] = v
    return meta, arrays


def write_checkpoint(path, arrays: dict, params: dict, scalars: dict, groups: list) -> None:
    """Write ``arrays`` (name -> ndarray; '/' makes sub-groups), ``params`` and ``scalars`` (JSON-able dicts)
    and the driven-group states ``groups`` (list of dicts of scalars/arrays, or None) to ``path`` atomically."""
    path = os.fspath(path)
    directory = os.path.dirname(os.path.abspath(path))
    os.makedirs(directory, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=".ckpt-", suffix=".h5.tmp", dir=directory)
    os.close(fd)
    try:
        with h5py.File(tmp, "w") as f:
            f.attrs["format"] = FORMAT
            f.attrs["version"] = VERSION
            f.attrs["params"] = json.dumps(params)
            f.attrs["scalars"] = json.dumps(scalars)
            digests = {}
            for name, arr in arrays.items():
                f.create_dataset("state/" + name, data=np.ascontiguousarray(arr))
                digests["state/" + name] = _digest(arr)
            metas = []
            for k, state in enumerate(groups):
                meta, garrays = _encode_group_state(state)
                metas.append(meta)
                for name, arr in garrays.items():
                    key = f"groups/{k}/{name}"
                    f.create_dataset(key, data=np.ascontiguousarray(arr))
                    digests[key] = _digest(arr)
            f.attrs["groups"] = json.dumps(metas)
            f.attrs["digests"] = json.dumps(digests)
            f.flush()
        with open(tmp, "rb+") as fh:
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def read_checkpoint(path):
    """Read and verify a checkpoint; returns (arrays, params, scalars, groups) as given to
    :func:`write_checkpoint`. Raises ValueError naming the file if it is not a valid, intact checkpoint."""
    path = os.fspath(path)
    if not os.path.exists(path):
        raise ValueError(f"path: checkpoint {path} does not exist")
    try:
        f = h5py.File(path, "r")
    except OSError as exc:
        raise ValueError(f"path: {path} is not a readable HDF5 checkpoint ({exc})") from None
    with f:
        if f.attrs.get("format") != FORMAT:
            raise ValueError(f"path: {path} is not an fsiwave SPH checkpoint")
        digests = json.loads(f.attrs["digests"])
        arrays = {}
        for key, digest in digests.items():
            if key not in f:
                raise ValueError(f"path: checkpoint {path} lacks dataset {key}")
            arr = f[key][()]
            if _digest(arr) != digest:
                raise ValueError(f"path: checkpoint {path} is corrupt (checksum mismatch in {key})")
            arrays[key] = arr
        params = json.loads(f.attrs["params"])
        scalars = json.loads(f.attrs["scalars"])
        metas = json.loads(f.attrs["groups"])
    state = {k[len("state/"):]: v for k, v in arrays.items() if k.startswith("state/")}
    groups = []
    for k, meta in enumerate(metas):
        if meta is None:
            groups.append(None)
            continue
        g = dict(meta)
        prefix = f"groups/{k}/"
        for key, arr in arrays.items():
            if key.startswith(prefix):
                g[key[len(prefix):]] = arr
        groups.append(g)
    return state, params, scalars, groups
