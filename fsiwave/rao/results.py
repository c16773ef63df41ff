"""The result files of an RAO study: rao.csv, rao.h5 and rao.png."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

__all__ = ["write_outputs"]


def write_outputs(out_dir: Path, rows: list, reference: list, body_length: float) -> dict:
    """Write rao.csv, rao.h5 and rao.png under ``out_dir`` from SPH ``rows`` (dicts) and ``reference``
    RAOPoints; return their paths."""
    import h5py

    from fsiwave.analysis.rao import CSV_COLUMNS, RAOPoint, write_rao_csv
    from fsiwave.analysis.rao_plots import plot_rao

    points = [RAOPoint(**{c: r[c] for c in CSV_COLUMNS}) for r in rows] + list(reference)
    csv_path = out_dir / "rao.csv"
    write_rao_csv(csv_path, points)
    h5_path = out_dir / "rao.h5"
    tmp = out_dir / ".rao.h5.tmp"
    with h5py.File(tmp, "w") as f:
        grp = f.create_group("rao")
        for c in CSV_COLUMNS:
            values = [getattr(p, c) for p in points]
            if c == "method":
                grp.create_dataset(c, data=np.array(values, dtype=h5py.string_dtype()))
            else:
                grp.create_dataset(c, data=np.asarray(values))
        extra = sorted({k for r in rows for k in r} - set(CSV_COLUMNS))
        ex = f.create_group("sph_extra")
        ex.create_dataset("method", data=np.array([r["method"] for r in rows], dtype=h5py.string_dtype()))
        for name in extra:
            ex.create_dataset(name, data=np.asarray([float(r.get(name, math.nan)) for r in rows]))
        f.attrs["columns"] = ",".join(CSV_COLUMNS)
        f.attrs["body_length"] = float(body_length)
    tmp.replace(h5_path)
    png = plot_rao(points, body_length, path=out_dir / "rao.png",
                   reference_methods=("bem2d", "bem2d-pedal", "bem3d"))
    return {"csv": csv_path, "h5": h5_path, "png": Path(png)}
