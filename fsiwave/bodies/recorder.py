"""Time histories of a rigid body's motion and loads, for the run file's ``/body/`` group.

Columns (see docs/bodies.md): ``motion`` (x, y, z, roll, pitch, yaw) — G in
m, attitude angles in rad; ``velocity`` (u, v, w, roll_rate, pitch_rate,
yaw_rate) — m/s and rad/s about x, z, y; ``fluid_force`` (Fx, Fy, Fz) N and
``fluid_moment`` (M_roll, M_pitch, M_yaw) N m about G, i.e. about x, z, y —
the pairwise SPH force sum; ``pressure_force``/``pressure_moment`` the same
from the surface pressure integral (of the pressure the solver last gave the body,
``RigidBody.receive_pressure``, or of ``pressure_source``; NaN when there is none);
``spring_force`` (6 columns, N or N m) of the moorings.  2D values are per
metre of breadth and their z, roll and yaw columns are zero.
"""

from __future__ import annotations

import numpy as np

from .rigid import COLUMNS, VELOCITY_COLUMNS, _angular_columns

FORCE_COLUMNS = ("Fx", "Fy", "Fz")
MOMENT_COLUMNS = ("M_roll", "M_pitch", "M_yaw")


class BodyRecorder:
    """Collects one row per sample (every ``every``-th call of ``sample``) of a body's state and loads.

    ``pressure_source`` (optional callable returning the solver pressure (n,) Pa at the
    body's particles, or None when not available yet) replaces the pressure the solver hands
    the body (``RigidBody.wall_pressure``) in the pressure-integral columns.
    """

    def __init__(self, every: int = 1, pressure_source=None):
        if int(every) != every or every < 1:
            raise ValueError(f"every: must be a positive integer, got {every!r}")
        self.every = int(every)
        self.pressure_source = pressure_source
        self._calls = 0
        self._rows = {name: [] for name in ("time", "motion", "velocity", "fluid_force", "fluid_moment",
                                            "pressure_force", "pressure_moment", "spring_force")}

    def sample(self, t: float, body) -> None:
        """Record the state of ``body`` (a :class:`RigidBody`) at time ``t`` (s) if this call is due."""
        self._calls += 1
        if (self._calls - 1) % self.every:
            return
        rows = self._rows
        rows["time"].append(float(t))
        rows["motion"].append(body.motion())
        rows["velocity"].append(body.velocity())
        rows["fluid_force"].append(body.fluid_force.copy())
        rows["fluid_moment"].append(_angular_columns(body.fluid_moment))
        pressure = (self.pressure_source() if self.pressure_source is not None
                    else getattr(body, "wall_pressure", None))
        if pressure is not None:
            force, moment = body.pressure_integral(pressure)
            rows["pressure_force"].append(force)
            rows["pressure_moment"].append(_angular_columns(moment))
        else:
            rows["pressure_force"].append(np.full(3, np.nan))
            rows["pressure_moment"].append(np.full(3, np.nan))
        total_f, total_m = body.total_force_and_moment()
        spring = np.concatenate([total_f - body.fluid_force - np.array([0.0, -body.mass * body.gravity, 0.0]),
                                 _angular_columns(total_m - body.fluid_moment)])
        rows["spring_force"].append(spring)

    def __len__(self) -> int:
        return len(self._rows["time"])

    def arrays(self) -> dict:
        """Dictionary name -> array: ``time`` (n,) s and the (n, 3) or (n, 6) column groups above."""
        out = {}
        for name, rows in self._rows.items():
            width = 6 if name in ("motion", "velocity", "spring_force") else 3
            out[name] = np.asarray(rows, dtype=float).reshape(-1, width) if name != "time" else np.asarray(rows)
        return out

    @staticmethod
    def columns() -> dict:
        """Column names of each array (stored as HDF5 attributes by the run writer)."""
        return {"motion": COLUMNS, "velocity": VELOCITY_COLUMNS, "fluid_force": FORCE_COLUMNS,
                "fluid_moment": MOMENT_COLUMNS, "pressure_force": FORCE_COLUMNS,
                "pressure_moment": MOMENT_COLUMNS, "spring_force": COLUMNS}

    def write_hdf5(self, group) -> None:
        """Write the arrays into an open h5py group (e.g. ``file.require_group("body")``), with column attributes."""
        cols = self.columns()
        for name, arr in self.arrays().items():
            ds = group.create_dataset(name, data=arr)
            if name in cols:
                ds.attrs["columns"] = ",".join(cols[name])
