"""The sampled joint move (`manipulation.joint_planner`): around what blocks the straight one."""

import numpy as np

from ttp_drake.manipulation.joint_planner import rrt_connect


def _wall(q) -> bool:
    """Clear unless joints 1 and 2 are both inside a block across the straight move."""
    return not (abs(q[0]) < 0.3 and q[1] < 0.5)


def _edge(a, b) -> bool:
    n = int(np.ceil(np.max(np.abs(np.asarray(b) - a)) / 0.01)) + 1
    return all(_wall((1 - s) * np.asarray(a) + s * np.asarray(b)) for s in np.linspace(0, 1, n))


Q_A = np.array([-1.0, 0.0, 0.0, -2.0, 0.0, 1.5, 0.0])
Q_B = np.array([1.0, 0.0, 0.0, -2.0, 0.0, 1.5, 0.0])


def test_finds_a_clear_path_around_the_block():
    assert not _edge(Q_A, Q_B)
    path = rrt_connect(Q_A, Q_B, _wall, _edge)
    assert path is not None
    assert np.array_equal(path[0], Q_A) and np.array_equal(path[-1], Q_B)
    assert all(_edge(a, b) for a, b in zip(path, path[1:]))
    assert max(q[1] for q in path) >= 0.5  # over the block, the only way round it


def test_the_same_request_gives_the_same_path():
    a, b = rrt_connect(Q_A, Q_B, _wall, _edge), rrt_connect(Q_A, Q_B, _wall, _edge)
    assert len(a) == len(b) and all(np.array_equal(x, y) for x, y in zip(a, b))


def test_none_when_the_goal_is_walled_in():
    def boxed(q):
        return np.max(np.abs(q - Q_B)) < 0.05 or np.max(np.abs(q - Q_B)) > 0.4

    def edge(a, b):
        n = int(np.ceil(np.max(np.abs(np.asarray(b) - a)) / 0.01)) + 1
        return all(boxed((1 - s) * np.asarray(a) + s * np.asarray(b)) for s in np.linspace(0, 1, n))

    assert rrt_connect(Q_A, Q_B, boxed, edge) is None
