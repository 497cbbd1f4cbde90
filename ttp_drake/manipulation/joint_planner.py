"""A collision-free joint move where neither the straight one nor the one through home is:
bidirectional RRT-Connect in the arm's joint space, then shortcut.

The checks are the workcell's (`ArmModel.clear`, `ArmModel.edge_clear`: the kitchen and the
dishwasher with its joints where they are now). The sampler is seeded, so the same request
gives the same path in every process (the episode's determinism).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from ttp_drake.scene import panda

STEP_RAD = 0.35  # the largest joint's travel per tree extension
MAX_SAMPLES = 400
SHORTCUT_TRIES = 60


class _Tree:
    def __init__(self, root: np.ndarray):
        self.q = [root]
        self.parent = [-1]

    def nearest(self, q: np.ndarray) -> int:
        return int(np.argmin(np.max(np.abs(np.asarray(self.q) - q), axis=1)))

    def add(self, q: np.ndarray, parent: int) -> int:
        self.q.append(q)
        self.parent.append(parent)
        return len(self.q) - 1

    def path_to_root(self, i: int) -> list[np.ndarray]:
        out = []
        while i >= 0:
            out.append(self.q[i])
            i = self.parent[i]
        return out


def _steer(q_from: np.ndarray, q_to: np.ndarray) -> np.ndarray:
    d = q_to - q_from
    m = float(np.max(np.abs(d)))
    return q_to if m <= STEP_RAD else q_from + d * (STEP_RAD / m)


def _connect(tree: _Tree, q: np.ndarray, edge_clear) -> tuple[int, bool]:
    """Extend the tree towards q until it is reached (True) or blocked."""
    i = tree.nearest(q)
    while True:
        q_new = _steer(tree.q[i], q)
        if not edge_clear(tree.q[i], q_new):
            return i, False
        i = tree.add(q_new, i)
        if np.array_equal(q_new, q):
            return i, True


def rrt_connect(q_start, q_goal, clear: Callable[[np.ndarray], bool],
                edge_clear: Callable[[np.ndarray, np.ndarray], bool], seed: int = 0,
                q_min=panda.Q_MIN, q_max=panda.Q_MAX) -> list[np.ndarray] | None:
    """Postures from q_start to q_goal (both included) whose straight joint moves all keep
    clear, or None if MAX_SAMPLES samples found none."""
    q_start, q_goal = np.asarray(q_start, float), np.asarray(q_goal, float)
    rng = np.random.default_rng(seed)
    # samples keep the margin the hardware's envelope keeps from the joint stops
    lo = np.asarray(q_min, float) + panda.JOINT_MARGIN_RAD
    hi = np.asarray(q_max, float) - panda.JOINT_MARGIN_RAD
    a, b = _Tree(q_start), _Tree(q_goal)
    swapped = False  # a grows from the goal
    for _ in range(MAX_SAMPLES):
        q_rand = rng.uniform(lo, hi)
        if not clear(q_rand):
            continue
        i, _ = _connect(a, q_rand, edge_clear)
        j, met = _connect(b, a.q[i], edge_clear)
        if met:
            path = a.path_to_root(i)[::-1] + b.path_to_root(b.parent[j])
            if swapped:
                path = path[::-1]
            return shortcut(path, edge_clear, rng)
        a, b, swapped = b, a, not swapped
    return None


def _dense(path: list[np.ndarray]) -> list[np.ndarray]:
    out = [path[0]]
    for a, b in zip(path, path[1:]):
        n = max(1, int(np.ceil(np.max(np.abs(b - a)) / STEP_RAD)))
        out += [a + (b - a) * (k / n) for k in range(1, n)] + [b]
    return out


def shortcut(path: list[np.ndarray], edge_clear, rng: np.random.Generator) -> list[np.ndarray]:
    """Drop the postures between two of the path's whose straight move keeps clear: from each
    kept posture on to the farthest one it reaches straight (the tree's detours gone, so a
    carried dish is not swung round the workcell), on the path cut every STEP_RAD so that its
    corners can be cut too; then random pairs."""
    path = _dense(path)
    out, i = [path[0]], 0
    while i < len(path) - 1:
        j = next(j for j in range(len(path) - 1, i, -1) if j == i + 1 or edge_clear(path[i], path[j]))
        out.append(path[j])
        i = j
    path = out
    for _ in range(SHORTCUT_TRIES):
        if len(path) <= 2:
            break
        i, j = sorted(rng.choice(len(path), size=2, replace=False))
        if j - i > 1 and edge_clear(path[i], path[j]):
            path = path[:i + 1] + path[j:]
    return path
