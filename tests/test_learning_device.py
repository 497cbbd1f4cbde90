"""`--device`: auto is the CPU here (no GPU in the test machine), cuda without a GPU is one
line, and every tensor of a batch moves with `.to`."""

import numpy as np
import pytest
import torch
from learning_fixtures import make_data

from ttp_drake import cli
from ttp_drake.errors import UserError
from ttp_drake.learning import data as D
from ttp_drake.learning.device import resolve


def test_resolve():
    assert resolve("cpu") == torch.device("cpu")
    assert resolve("auto") == torch.device("cuda" if torch.cuda.is_available() else "cpu")
    if not torch.cuda.is_available():
        with pytest.raises(UserError, match="--device: 'cuda': torch sees no CUDA device"):
            resolve("cuda")
    with pytest.raises(UserError, match="must be one of auto, cpu, cuda"):
        resolve("tpu")


def test_batch_moves_as_a_whole(tmp_path):
    samples = D.load_samples(make_data(tmp_path, 1, 3), progress=False)
    s = D.PairStream(samples, seed=0, batch_pairs=2, decisions_per_pair=2)
    b = D.make_batch(s.batch(0), {p: i for i, p in enumerate(samples)})
    meta = torch.device("meta")
    m = b.to(meta)
    for tb in (m.prompt, m.decisions):
        for f in ("extents", "pose", "marker", "timestep", "valid", "choosable"):
            assert getattr(tb, f).device == meta
    assert m.decisions.target.device == meta and m.pair_index.device == meta
    assert np.array_equal(b.prompt.pose.numpy(), b.to(torch.device("cpu")).prompt.pose.numpy())


@pytest.mark.skipif(torch.cuda.is_available(), reason="this machine has CUDA")
def test_cuda_without_a_gpu_is_one_line(tmp_path, capsys):
    assert cli.main(["evaluate", "--setting", "seen", "--device", "cuda", "--episodes", "1"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "torch sees no CUDA device" in err[0]
