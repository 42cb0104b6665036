"""What a scene shows: its dimensional outputs from the dimensionless ones, and which epsilon
values its figure draws and its summary lists (used by roughdisks.scene and roughdisks.figure)."""

from __future__ import annotations

import numpy as np

#: the dimensional outputs (N/m) and the dimensionless ones they scale
DIMENSIONAL = {"T21": "T21_star", "T22": "T22_star"}
#: epsilon values drawn in the figure and listed in the summary, at most
SHOWN_EPSILONS = 10


def scene_outputs(scene, raw: dict, E, C) -> dict:
    """The scene's outputs from evaluated dimensionless ones on the grid (E, C): T21, T22
    scaled by rho_s d C D^2 gamma^2, each broadcast to the grid (some depend on epsilon only)."""
    out = {}
    for o in scene.outputs:
        value = raw[DIMENSIONAL.get(o, o)]
        if o in DIMENSIONAL:
            value = scene.rho_s * scene.d * C * scene.D**2 * scene.shear_rate**2 * value
        out[o] = value + 0 * E
    return out


def shown_epsilons(scene) -> np.ndarray:
    """Indices of the epsilon values drawn and listed: all, or SHOWN_EPSILONS spread evenly (ends included)."""
    n = scene.epsilon.size
    return np.arange(n) if n <= SHOWN_EPSILONS else np.unique(np.linspace(0, n - 1, SHOWN_EPSILONS).round().astype(int))


def _shown_note(scene) -> str:
    n, k = scene.epsilon.size, shown_epsilons(scene).size
    return "" if k == n else f"{k} of {n} epsilon values shown, evenly spread; all are in results.csv"
