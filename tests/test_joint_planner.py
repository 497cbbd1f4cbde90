"""The sampled joint move (`manipulation.joint_planner`): around what blocks the straight one."""

import numpy as np

from ttp_drake.manipulation.joint_planner import rrt_connect, shortcut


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


def test_shortcut_takes_the_detours_out_of_a_path():
    rng = np.random.default_rng(0)
    loop = [Q_A, Q_A + 1.5, Q_B - 1.5, Q_A + 0.2, Q_B]
    assert [list(q) for q in shortcut(loop, lambda a, b: True, rng)] == [list(Q_A), list(Q_B)]
    # Round the block: the corners cut, the way still clear and no longer than before.
    around = [Q_A, Q_A + [0, 0.9, 0, 0, 0, 0, 0], Q_A + [1.0, 1.5, 0, 0, 0, 0, 0],
              Q_B + [0, 0.9, 0, 0, 0, 0, 0], Q_B]
    cut = shortcut(around, _edge, rng)
    assert all(_edge(a, b) for a, b in zip(cut, cut[1:]))
    assert np.array_equal(cut[0], Q_A) and np.array_equal(cut[-1], Q_B)

    def length(p):
        return sum(float(np.linalg.norm(b - a)) for a, b in zip(p, p[1:]))

    assert length(cut) < length(around) - 0.3
