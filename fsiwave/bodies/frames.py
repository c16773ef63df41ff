"""Rotations in tank axes: DOF names, rotation matrices, quaternions and angle extraction.

Tank axes: x along the channel (bow towards +x), y up, z across.  The six
degrees of freedom are named

    surge (x), heave (y), sway (z), roll (about x), yaw (about y), pitch (about z),

with right-handed rotations: positive pitch (about +z) turns +x towards +y,
lifting the bow of a body whose bow points to +x; positive roll (about +x)
turns +y towards +z, so the +z side goes down; positive yaw (about +y) turns
+z towards +x.
Attitude angles are defined by R = R_y(yaw) R_z(pitch) R_x(roll) (applied
right to left: roll first), mapping body axes to tank axes.  Quaternions are
(w, x, y, z) with w the scalar part.
"""

from __future__ import annotations

import numpy as np

DOF_NAMES = ("surge", "heave", "sway", "roll", "pitch", "yaw")
"""Names of the six rigid-body degrees of freedom."""

DOF_AXIS = {"surge": 0, "heave": 1, "sway": 2, "roll": 0, "yaw": 1, "pitch": 2}
"""Tank axis index (0 = x, 1 = y, 2 = z) of each DOF: translation along it or rotation about it."""

TRANSLATIONS = ("surge", "heave", "sway")
ROTATIONS = ("roll", "yaw", "pitch")
DOFS_2D = ("surge", "heave", "pitch")
"""The three DOFs of a body in the x-y plane of a 2D tank."""


def rotation_x(angle: float) -> np.ndarray:
    """Rotation matrix about the tank x axis by ``angle`` (rad, right-handed: y towards z)."""
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def rotation_y(angle: float) -> np.ndarray:
    """Rotation matrix about the tank y axis (vertical) by ``angle`` (rad, right-handed: z towards x)."""
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def rotation_z(angle: float) -> np.ndarray:
    """Rotation matrix about the tank z axis by ``angle`` (rad, right-handed: x towards y, bow up)."""
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def attitude_matrix(roll: float = 0.0, pitch: float = 0.0, yaw: float = 0.0) -> np.ndarray:
    """Body-to-tank rotation R = R_y(yaw) R_z(pitch) R_x(roll) for angles in radians."""
    return rotation_y(yaw) @ rotation_z(pitch) @ rotation_x(roll)


def attitude_angles(matrix: np.ndarray) -> tuple[float, float, float]:
    """(roll, pitch, yaw) in radians of a body-to-tank rotation matrix (inverse of ``attitude_matrix``).

    Pitch is returned in [-pi/2, pi/2]; at |pitch| = pi/2 roll and yaw are not separable.
    """
    r = np.asarray(matrix)
    pitch = float(np.arcsin(np.clip(r[1, 0], -1.0, 1.0)))
    roll = float(np.arctan2(-r[1, 2], r[1, 1]))
    yaw = float(np.arctan2(-r[2, 0], r[0, 0]))
    return roll, pitch, yaw


def quaternion_multiply(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Hamilton product a ⊗ b of two (w, x, y, z) quaternions."""
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return np.array([aw * bw - ax * bx - ay * by - az * bz,
                     aw * bx + ax * bw + ay * bz - az * by,
                     aw * by - ax * bz + ay * bw + az * bx,
                     aw * bz + ax * by - ay * bx + az * bw])


def quaternion_from_rotation_vector(vector: np.ndarray) -> np.ndarray:
    """Unit quaternion of a rotation by |vector| (rad) about the axis vector/|vector|."""
    vector = np.asarray(vector, dtype=float)
    angle = float(np.linalg.norm(vector))
    if angle < 1e-300:
        return np.array([1.0, 0.0, 0.0, 0.0])
    half = 0.5 * angle
    return np.concatenate([[np.cos(half)], np.sin(half) * vector / angle])


def quaternion_to_matrix(q: np.ndarray) -> np.ndarray:
    """Rotation matrix of a (w, x, y, z) quaternion (normalised first)."""
    w, x, y, z = np.asarray(q, dtype=float) / np.linalg.norm(q)
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def quaternion_from_matrix(matrix: np.ndarray) -> np.ndarray:
    """Unit quaternion (w >= 0) of a rotation matrix (Shepperd's method)."""
    m = np.asarray(matrix, dtype=float)
    trace = np.trace(m)
    if trace > 0:
        s = 2.0 * np.sqrt(1.0 + trace)
        q = np.array([0.25 * s, (m[2, 1] - m[1, 2]) / s, (m[0, 2] - m[2, 0]) / s, (m[1, 0] - m[0, 1]) / s])
    else:
        i = int(np.argmax(np.diag(m)))
        j, k = (i + 1) % 3, (i + 2) % 3
        s = 2.0 * np.sqrt(1.0 + m[i, i] - m[j, j] - m[k, k])
        q = np.empty(4)
        q[0] = (m[k, j] - m[j, k]) / s
        q[1 + i] = 0.25 * s
        q[1 + j] = (m[j, i] + m[i, j]) / s
        q[1 + k] = (m[k, i] + m[i, k]) / s
    if q[0] < 0:
        q = -q
    return q / np.linalg.norm(q)


def rotation_vector_from_matrix(matrix: np.ndarray) -> np.ndarray:
    """Rotation vector (axis times angle, rad) of a rotation matrix; angle in [0, pi]."""
    q = quaternion_from_matrix(matrix)
    s = np.linalg.norm(q[1:])
    if s < 1e-300:
        return np.zeros(3)
    angle = 2.0 * np.arctan2(s, q[0])
    return angle * q[1:] / s
