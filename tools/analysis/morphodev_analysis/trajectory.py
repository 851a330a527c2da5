"""Reads a trajectory CSV written by `morphodev evaluate --trajectory` and turns poses into boxes."""

import numpy as np

from .results import read_csv
from .errors import InputError

COLUMNS = ["time", "body", "x", "y", "z", "qw", "qx", "qy", "qz", "sx", "sy", "sz"]


def read_trajectory(path):
    """The trajectory as a DataFrame (one row per body and step), checked and sorted by time."""
    df = read_csv(path, COLUMNS, text_columns=("body",))
    if df.empty:
        raise InputError(path, "line 2", "no rows: expected one row per body per control step")
    df["body"] = df["body"].astype(str)
    bad = df[COLUMNS[2:]].isna().any(axis=1)
    if bad.any():
        line = int(np.flatnonzero(bad.to_numpy())[0]) + 2
        raise InputError(path, f"line {line}", "expected a number in every pose and size column")
    return df.sort_values(["time", "body"], kind="stable").reset_index(drop=True)


def rotation(qw, qx, qy, qz):
    """Rotation matrix of a (w, x, y, z) quaternion, normalised first."""
    q = np.array([qw, qx, qy, qz], dtype=float)
    n = np.linalg.norm(q)
    w, x, y, z = q / n if n > 0 else (1.0, 0.0, 0.0, 0.0)
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
    ])


_SIGNS = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)], float)
_FACES = [[0, 1, 3, 2], [4, 5, 7, 6], [0, 1, 5, 4], [2, 3, 7, 6], [0, 2, 6, 4], [1, 3, 7, 5]]


def box_corners(row):
    """The 8 world-frame corners of a body's box (row: x, y, z, qw..qz, sx, sy, sz = full sizes)."""
    half = 0.5 * np.array([row["sx"], row["sy"], row["sz"]], dtype=float)
    r = rotation(row["qw"], row["qx"], row["qy"], row["qz"])
    centre = np.array([row["x"], row["y"], row["z"]], dtype=float)
    return centre + (_SIGNS * half) @ r.T


def box_faces(row):
    """The 6 faces of a body's box, each a list of 4 corners."""
    c = box_corners(row)
    return [[c[i] for i in face] for face in _FACES]


def main_body(df):
    """The body the camera follows: one named body/torso/base/chassis, else the largest box."""
    names = list(dict.fromkeys(df["body"]))
    for n in names:
        if n.lower() in ("body", "torso", "base", "chassis", "trunk"):
            return n
    first = df[df["time"] == df["time"].iloc[0]]
    volume = first["sx"] * first["sy"] * first["sz"]
    return str(first["body"].iloc[int(np.argmax(volume.to_numpy()))])
