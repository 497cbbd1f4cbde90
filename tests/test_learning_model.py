"""The TTP model's pieces: encoders, masks, slot attention, pointer head, loss."""

import math

import numpy as np
import pytest
import torch

from ttp_drake.learning import model as M
from ttp_drake.learning import tensors as T
from ttp_drake.learning.config import ModelConfig
from ttp_drake.task import preferences, scenes
from ttp_drake.task.categories import CATEGORY_NAMES, extents_m
from ttp_drake.task.policy import prompt_from_steps
from ttp_drake.task.session import record_expert
from ttp_drake.task.tokens import MARKER_ACT

SMALL = ModelConfig(category_dim=16, pose_dim=32, temporal_dim=8, marker_dim=8, ff_dim=64, num_slots=6)


@pytest.fixture(scope="module")
def demo():
    rng = np.random.default_rng(3)
    pref = preferences.training()[0]
    s = record_expert(scenes.random_scene(rng, 9), pref, "full", rng)
    return prompt_from_steps([x.state for x in s.steps], s.actions, pref)


def test_default_config_is_the_papers():
    c = ModelConfig()
    assert (c.category_dim, c.pose_dim, c.temporal_dim, c.marker_dim) == (64, 128, 32, 32)
    assert c.d_model == 256 and c.num_layers == 2 and c.num_heads == 2 and c.ff_dim == 512
    assert (c.num_slots, c.slot_iters) == (50, 3)


def test_fourier_features_separate_close_inputs_a_plain_mlp_input_barely_moves():
    f = M.FourierFeatures(1, 10, 8)
    x = torch.tensor([[0.300], [0.302]])
    feats = x.unsqueeze(-1) * f.freqs
    s = torch.cat([feats.sin().flatten(-2), feats.cos().flatten(-2)], -1)
    # the highest band (2^9 pi) turns a 2 mm step into a large change of the features
    assert (s[0] - s[1]).abs().max() > 0.5
    assert f(x).shape == (2, 8)


def test_onehot_category_maps_each_category_to_its_own_label():
    enc = M.CategoryOneHot(4)
    ext = torch.tensor(np.array([extents_m(c) for c in CATEGORY_NAMES]), dtype=torch.float32)
    d = (ext.unsqueeze(-2) - enc.known).abs().amax(-1)
    assert d.argmin(-1).tolist() == list(range(len(CATEGORY_NAMES)))
    unknown = enc(torch.tensor([[0.9, 0.9, 0.9]]))
    assert torch.allclose(unknown, enc.emb.weight[0:1])


@pytest.mark.parametrize("kind", ["learned", "fourier", "none"])
def test_timestep_encoding(kind):
    enc = M.timestep_encoder(kind, 8, 16)
    out = enc(torch.tensor([0, 3, 99]))
    assert out.shape == (3, 8)
    if kind == "none":
        assert out.abs().sum() == 0
    else:
        assert not torch.allclose(out[0], out[1])
        assert torch.allclose(out[2], enc(torch.tensor([15]))[0])  # clamped to max_timestep - 1


def test_attention_mask_is_autoregressive_by_timestep_and_hides_padding():
    valid = torch.tensor([[True, True, True, False]])
    ts = torch.tensor([[0, 0, 1, 0]])
    m = M.attention_mask(valid, ts, num_heads=2)
    assert m.shape == (2, 4, 4)
    allowed = ~m[0]
    assert allowed[0].tolist() == [True, True, False, False]  # step 0 sees step 0 only
    assert allowed[2].tolist() == [True, True, True, False]  # step 1 sees steps 0, 1
    assert not allowed[:3, 3].any()  # no real token attends to padding
    assert allowed[3, 3]  # every row attends to something (itself)


def test_prompt_encoder_is_causal(demo):
    torch.manual_seed(0)
    m = M.TTP(ModelConfig(**{**SMALL.__dict__, "use_slots": False})).eval()
    seq = T.prompt_seq(demo)
    b1 = T.collate([seq])
    seq2 = {k: v.copy() for k, v in seq.items()}
    last = seq2["timestep"] == seq2["timestep"].max()
    seq2["pose"][last] += 0.3  # change only the last step of the demonstration
    b2 = T.collate([seq2])
    with torch.no_grad():
        h1, _, _ = m.encode_prompt(b1)
        h2, _, _ = m.encode_prompt(b2)
    assert torch.allclose(h1[0, ~torch.from_numpy(last)], h2[0, ~torch.from_numpy(last)], atol=1e-5)
    assert not torch.allclose(h1[0, torch.from_numpy(last)], h2[0, torch.from_numpy(last)])


def test_slot_attention_ignores_padding():
    torch.manual_seed(0)
    sa = M.SlotAttention(8, 5, 3, 16)
    x = torch.randn(1, 4, 8)
    valid = torch.tensor([[True, True, True, False]])
    padded = x.clone()
    padded[0, 3] = 100.0
    out1 = sa(x, valid)
    out2 = sa(padded, valid)
    assert out1.shape == (1, 5, 8)
    assert torch.allclose(out1, out2, atol=1e-5)


def test_pointer_logits_only_on_choosable_tokens_and_batches_agree(demo):
    torch.manual_seed(0)
    m = M.TTP(SMALL).eval()
    prompt = T.collate([T.prompt_seq(demo)])
    seqs = [d for st in demo.steps[:4] for d in T.decision_seqs(st)]
    b = T.collate(seqs)
    with torch.no_grad():
        logits = m(prompt, b, torch.zeros(len(seqs), dtype=torch.long))
        single = m(prompt, T.collate(seqs[:1]), torch.zeros(1, dtype=torch.long))
    assert torch.isinf(logits[~b.choosable]).all() and torch.isfinite(logits[b.choosable]).all()
    n = len(seqs[0]["marker"])
    assert torch.allclose(single[0, :n], logits[0, :n], atol=1e-5)  # padding does not leak
    # the <act> token is never a choice
    act = b.marker == MARKER_ACT
    assert torch.isinf(logits[act]).all()


def test_set_loss_is_minus_log_of_the_target_mass():
    logits = torch.tensor([[0.0, 0.0, 0.0, float("-inf")]])
    target = torch.tensor([[True, True, False, False]])
    assert M.set_loss(logits, target).item() == pytest.approx(-math.log(2 / 3))


def test_gnn_baseline_uses_the_one_hot_preference(demo):
    torch.manual_seed(0)
    g = M.GNN(ModelConfig(kind="gnn", num_preferences=3, gnn_hidden=16)).eval()
    seqs = [T.decision_seqs(demo.steps[2])[0]]
    b = T.collate(seqs)
    idx = torch.zeros(1, dtype=torch.long)
    with torch.no_grad():
        a = g(None, b, idx, torch.tensor([0]))
        c = g(None, b, idx, torch.tensor([1]))
        unknown = g(None, b, idx, torch.tensor([-1]))
    assert not torch.allclose(a[b.choosable], c[b.choosable])
    assert torch.isfinite(unknown[b.choosable]).all()


def test_category_bias_favours_prompt_tokens_of_the_same_bounding_box(demo):
    torch.manual_seed(0)
    cfg = ModelConfig(**{**SMALL.__dict__, "memory": "slots+tokens", "category_bias": True})
    m = M.TTP(cfg).eval()
    prompt = T.collate([T.prompt_seq(demo)])
    mem, valid, ext = m.encode_prompt(prompt)
    assert mem.shape[1] == cfg.num_slots + prompt.marker.shape[1]
    assert torch.isnan(ext[0, : cfg.num_slots]).all()  # slots have no bounding box
    s = T.collate([T.decision_seqs(demo.steps[2])[0]])
    bias = m._memory_bias(ext, s).view(1, cfg.num_heads, s.marker.shape[1], -1)
    assert (bias[..., : cfg.num_slots] == 0).all()
    same = torch.isclose(s.extents[0].unsqueeze(1), ext[0, cfg.num_slots:].unsqueeze(0)).all(-1)
    tok = bias[0, 0, :, cfg.num_slots:]
    assert torch.allclose(tok[same], torch.full_like(tok[same], 4.0))
    assert (tok[~same] < 4.0).all()
    with torch.no_grad():
        logits = m(prompt, s, torch.zeros(1, dtype=torch.long))
    assert torch.isfinite(logits[s.choosable]).all()
