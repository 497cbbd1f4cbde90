"""Model and training configs: YAML with a schema, errors that name file, key and value."""

import pytest

from ttp_drake.errors import UserError
from ttp_drake.learning import config as C


def test_defaults_are_the_papers_recipe():
    t = C.TrainConfig()
    assert (t.optimizer, t.lr, t.momentum, t.dampening, t.weight_decay) == ("sgd", 0.01, 0.9, 0.1, 1e-4)
    assert (t.lr_decay, t.lr_decay_every, t.patience) == (0.9995, 10, 100)


def test_yaml_round_trip(tmp_path):
    cfg = C.Config(C.ModelConfig(pose_dim=64, timestep_encoding="fourier"), C.TrainConfig(lr=0.5))
    p = tmp_path / "c.yaml"
    p.write_text(C.to_yaml(cfg))
    assert C.load(p) == cfg


@pytest.mark.parametrize("text, names", [
    ("model: {pose_dims: 3}\n", ["model.pose_dims", "unknown key"]),
    ("model: {pose_dim: big}\n", ["model.pose_dim", "'big'", "must be int"]),
    ("train: {optimizer: rmsprop}\n", ["train.optimizer", "'rmsprop'", "sgd"]),
    ("optim: {}\n", ["optim", "unknown section"]),
    ("model: {num_heads: 3}\n", ["model.num_heads", "3", "256"]),
    ("train: {batch_pairs: 0}\n", ["train.batch_pairs", "must be in [1, 4096]"]),
    ("model: {dropout: 2.0}\n", ["model.dropout", "2.0", "[0, 1)"]),
    ("model: {num_heads: 0}\n", ["model.num_heads", "0", "[1, 64]"]),
    ("train: {val_fraction: 5.0}\n", ["train.val_fraction", "5.0"]),
    ("train: {lr: .nan}\n", ["train.lr", ".nan", "not a finite number"]),
    ("train: {lr: 1e999}\n", ["train.lr", "not a finite number"]),
    ("train: {lr: 1.0}\ntrain: {lr: 2.0}\n", ["train", "repeated key"]),
])
def test_bad_config_names_file_key_and_value(tmp_path, text, names):
    p = tmp_path / "bad.yaml"
    p.write_text(text)
    with pytest.raises(UserError) as e:
        C.load(p)
    msg = str(e.value)
    assert str(p) in msg
    for n in names:
        assert n in msg


def test_int_is_accepted_for_a_float_field():
    assert C.from_dict({"train": {"lr": 1}}).train.lr == 1.0
