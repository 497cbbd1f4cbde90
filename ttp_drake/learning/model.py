"""The TTP model (prompt encoder with slot attention, situation decoder, pointer head) and
the GNN-IL baseline (attention over the situation's instances with a one-hot preference).

Instance embedding (docs/paper.md §2): category (bounding-box extents through Fourier
features and an MLP), pose (7-D through Fourier features and an MLP), timestep (learned,
Fourier or none) and the reality marker, concatenated to `d_model`.

Masks: a token attends to the tokens of its own and of earlier timesteps (the paper's
autoregressive masks), never to padding. In the prompt that makes step t see steps <= t; a
situation decision holds one timestep, so it sees all of itself.

Pointer head: logits over the decision's tokens = scaled dot product between the `<act>`
token's output and every token's output; tokens that are not choosable get -inf.
"""

from __future__ import annotations

import dataclasses
import math

import torch
from torch import Tensor, nn

from ttp_drake.learning.config import ModelConfig
from ttp_drake.learning.tensors import TokenBatch
from ttp_drake.task.tokens import TokenSpec, token_spec


class FourierFeatures(nn.Module):
    """x -> [x, sin(2^k pi x), cos(2^k pi x)] for k < num_bands, then a 2-layer MLP."""

    def __init__(self, in_dim: int, num_bands: int, out_dim: int):
        super().__init__()
        self.register_buffer("freqs", math.pi * 2.0 ** torch.arange(num_bands, dtype=torch.float32))
        n = in_dim * (1 + 2 * num_bands)
        self.mlp = nn.Sequential(nn.Linear(n, out_dim), nn.ReLU(), nn.Linear(out_dim, out_dim))

    def forward(self, x: Tensor) -> Tensor:  # (..., in_dim) -> (..., out_dim)
        xf = x.unsqueeze(-1) * self.freqs  # (..., in_dim, bands)
        feats = torch.cat([x, xf.sin().flatten(-2), xf.cos().flatten(-2)], dim=-1)
        return self.mlp(feats)


class PlainMLP(nn.Module):
    def __init__(self, in_dim: int, out_dim: int):
        super().__init__()
        self.mlp = nn.Sequential(nn.Linear(in_dim, out_dim), nn.ReLU(), nn.Linear(out_dim, out_dim))

    def forward(self, x: Tensor) -> Tensor:  # (..., in_dim) -> (..., out_dim)
        return self.mlp(x)


class CategoryOneHot(nn.Module):
    """Discrete category labels (the ablation): extents matched to the known ones, embedded."""

    def __init__(self, out_dim: int, spec: TokenSpec | None = None):
        super().__init__()
        known = (spec or token_spec()).known_extents
        self.register_buffer("known", torch.tensor(known, dtype=torch.float32))
        self.emb = nn.Embedding(len(known) + 1, out_dim)

    def forward(self, x: Tensor) -> Tensor:  # (..., 3) -> (..., out_dim)
        d = (x.unsqueeze(-2) - self.known).abs().amax(-1)  # (..., K)
        best = d.argmin(-1)
        idx = torch.where(d.gather(-1, best.unsqueeze(-1)).squeeze(-1) < 1e-4, best + 1, 0)
        return self.emb(idx)


class LearnedTimestep(nn.Module):
    def __init__(self, dim: int, max_timestep: int):
        super().__init__()
        self.max_t = max_timestep
        self.emb = nn.Embedding(max_timestep, dim)

    def forward(self, t: Tensor) -> Tensor:  # (...,) long -> (..., dim)
        return self.emb(t.clamp(0, self.max_t - 1))


class FourierTimestep(nn.Module):
    """Sinusoids of geometric frequencies and the raw t / max_timestep, projected."""

    def __init__(self, dim: int, max_timestep: int):
        super().__init__()
        self.max_t = max_timestep
        half = dim // 2
        freqs = torch.exp(-math.log(4.0 * max_timestep) * torch.arange(half) / max(half, 1))
        self.register_buffer("freqs", freqs)
        self.proj = nn.Linear(2 * half + 1, dim)

    def forward(self, t: Tensor) -> Tensor:
        tf = t.clamp(0, self.max_t - 1).unsqueeze(-1).float()
        a = tf * self.freqs
        return self.proj(torch.cat([a.sin(), a.cos(), tf / self.max_t], -1))


class NoTimestep(nn.Module):
    def __init__(self, dim: int, max_timestep: int):
        super().__init__()
        self.dim = dim

    def forward(self, t: Tensor) -> Tensor:
        return t.new_zeros(*t.shape, self.dim, dtype=torch.float32)


TIMESTEP_ENCODINGS: dict[str, type[nn.Module]] = {
    "learned": LearnedTimestep, "fourier": FourierTimestep, "none": NoTimestep}


def timestep_encoder(kind: str, dim: int, max_timestep: int) -> nn.Module:
    """The timestep encoding of a kind (`ModelConfig.timestep_encoding`)."""
    return TIMESTEP_ENCODINGS[kind](dim, max_timestep)


def category_encoder(cfg: ModelConfig, spec: TokenSpec) -> nn.Module:
    """Bounding-box extents -> category features (`ModelConfig.category_encoding`)."""
    if cfg.category_encoding == "onehot":
        return CategoryOneHot(cfg.category_dim, spec)
    if cfg.category_encoding == "mlp":
        return PlainMLP(spec.extents_dim, cfg.category_dim)
    return FourierFeatures(spec.extents_dim, cfg.category_bands, cfg.category_dim)


def pose_encoder(cfg: ModelConfig, spec: TokenSpec) -> nn.Module:
    """7-D pose -> pose features (`ModelConfig.pose_encoding`)."""
    if cfg.pose_encoding == "mlp":
        return PlainMLP(spec.pose_dim, cfg.pose_dim)
    return FourierFeatures(spec.pose_dim, cfg.pose_bands, cfg.pose_dim)


class InstanceEncoder(nn.Module):
    """Token attributes -> instance embedding of size d_model."""

    def __init__(self, cfg: ModelConfig, spec: TokenSpec):
        super().__init__()
        self.category = category_encoder(cfg, spec)
        self.pose = pose_encoder(cfg, spec)
        self.timestep = timestep_encoder(cfg.timestep_encoding, cfg.temporal_dim, cfg.max_timestep)
        self.marker = nn.Embedding(spec.num_markers, cfg.marker_dim)
        self.norm = nn.LayerNorm(cfg.d_model)

    def forward(self, b: TokenBatch) -> Tensor:  # -> (B, L, d_model)
        x = torch.cat([self.category(b.extents), self.pose(b.pose), self.timestep(b.timestep),
                       self.marker(b.marker)], dim=-1)
        return self.norm(x) * b.valid.unsqueeze(-1)


def attention_mask(valid: Tensor, timestep: Tensor, num_heads: int) -> Tensor:
    """(B*heads, L, L) bool, True = may NOT attend: keys of later timesteps or padding.
    Every token may attend to itself, so no row is empty."""
    allowed = valid.unsqueeze(1) & (timestep.unsqueeze(1) <= timestep.unsqueeze(2))
    allowed |= torch.eye(valid.shape[1], dtype=torch.bool, device=valid.device)
    return (~allowed).repeat_interleave(num_heads, dim=0)


class SlotAttention(nn.Module):
    """Slot attention (Locatello et al. 2020) with learned initial slots (deterministic)."""

    def __init__(self, dim: int, num_slots: int, iters: int, hidden: int):
        super().__init__()
        self.iters = iters
        self.slots0 = nn.Parameter(torch.randn(1, num_slots, dim) / math.sqrt(dim))
        self.norm_in, self.norm_slots, self.norm_mlp = nn.LayerNorm(dim), nn.LayerNorm(dim), nn.LayerNorm(dim)
        self.q = nn.Linear(dim, dim, bias=False)
        self.k = nn.Linear(dim, dim, bias=False)
        self.v = nn.Linear(dim, dim, bias=False)
        self.gru = nn.GRUCell(dim, dim)
        self.mlp = nn.Sequential(nn.Linear(dim, hidden), nn.ReLU(), nn.Linear(hidden, dim))
        self.scale = dim ** -0.5

    def forward(self, x: Tensor, valid: Tensor) -> Tensor:  # (B, L, d), (B, L) -> (B, S, d)
        B, _, d = x.shape
        x = self.norm_in(x)
        k, v = self.k(x), self.v(x)
        slots = self.slots0.expand(B, -1, -1)
        w_valid = valid.unsqueeze(-1).float()
        for _ in range(self.iters):
            prev = slots
            q = self.q(self.norm_slots(slots))
            attn = torch.einsum("bld,bsd->bls", k, q).mul(self.scale).softmax(-1) * w_valid
            attn = attn / (attn.sum(1, keepdim=True) + 1e-8)  # weighted mean over the inputs
            updates = torch.einsum("bls,bld->bsd", attn, v)
            slots = self.gru(updates.reshape(-1, d), prev.reshape(-1, d)).reshape(B, -1, d)
            slots = slots + self.mlp(self.norm_mlp(slots))
        return slots


class PointerHead(nn.Module):
    def __init__(self, dim: int):
        super().__init__()
        self.q = nn.Linear(dim, dim)
        self.k = nn.Linear(dim, dim)
        self.scale = dim ** -0.5

    def forward(self, h: Tensor, b: TokenBatch) -> Tensor:  # (N, L, d) -> (N, L) logits
        act = h[torch.arange(h.shape[0], device=h.device), b.act_index]  # (N, d)
        logits = torch.einsum("nd,nld->nl", self.q(act), self.k(h)) * self.scale
        return logits.masked_fill(~b.choosable, float("-inf"))


def slots_memory(slots: nn.Module, h: Tensor, p: TokenBatch) -> tuple[Tensor, Tensor, Tensor]:
    """The slots alone (the paper): no bounding box, so no category bias."""
    m = slots(h, p.valid)
    return m, m.new_ones(m.shape[:2], dtype=torch.bool), m.new_zeros(*m.shape[:2], 3)


def slots_and_tokens_memory(slots: nn.Module, h: Tensor, p: TokenBatch) -> tuple[Tensor, Tensor, Tensor]:
    """The slots, then the encoded prompt tokens with their bounding boxes (NaN for slots)."""
    m = slots(h, p.valid)
    return (torch.cat([m, h], 1), torch.cat([m.new_ones(m.shape[:2], dtype=torch.bool), p.valid], 1),
            torch.cat([m.new_full((*m.shape[:2], 3), float("nan")), p.extents], 1))


def tokens_memory(slots: None, h: Tensor, p: TokenBatch) -> tuple[Tensor, Tensor, Tensor]:
    """The encoded prompt tokens alone (the no-slot-attention ablation)."""
    return h, p.valid, p.extents


MEMORIES = {"slots": slots_memory, "slots+tokens": slots_and_tokens_memory}


def category_bias(scale: Tensor, width_m: float, s_extents: Tensor, mem_extents: Tensor) -> Tensor:
    """(N*heads, L, S) bonus on the cross-attention logits, per head `scale` x
    exp(-|extents difference|^2 / width^2); memory entries without a bounding box get 0."""
    d2 = (s_extents.unsqueeze(2) - mem_extents.unsqueeze(1)).pow(2).sum(-1)  # (N, L, S)
    sim = torch.exp(-d2 / width_m ** 2).nan_to_num(0.0)
    return (scale.view(1, -1, 1, 1) * sim.unsqueeze(1)).flatten(0, 1)


class TTP(nn.Module):
    """Prompt encoder (+ slot attention) and situation decoder with a pointer head."""

    def __init__(self, cfg: ModelConfig, spec: TokenSpec | None = None):
        super().__init__()
        self.cfg = cfg
        d = cfg.d_model
        self.embed = InstanceEncoder(cfg, spec or token_spec())
        enc = nn.TransformerEncoderLayer(d, cfg.num_heads, cfg.ff_dim, cfg.dropout, batch_first=True,
                                         norm_first=True)
        self.encoder = nn.TransformerEncoder(enc, cfg.num_layers, enable_nested_tensor=False)
        self.slots = SlotAttention(d, cfg.num_slots, cfg.slot_iters, cfg.ff_dim) if cfg.use_slots else None
        self.memory = MEMORIES[cfg.memory] if cfg.use_slots else tokens_memory
        dec = nn.TransformerDecoderLayer(d, cfg.num_heads, cfg.ff_dim, cfg.dropout, batch_first=True,
                                         norm_first=True)
        self.decoder = nn.TransformerDecoder(dec, cfg.num_layers)
        self.pointer = PointerHead(d)
        # per head: bonus = scale * exp(-|extents difference|^2 / width^2) (`category_bias`)
        self.bias_scale = nn.Parameter(torch.full((cfg.num_heads,), 4.0)) if cfg.category_bias else None
        self.bias_width_m = 0.02
        # "now": every situation token carries the last timestep, so only the prompt's order is in time
        self.now = cfg.max_timestep - 1 if cfg.situation_timestep == "now" else None

    def encode_prompt(self, p: TokenBatch) -> tuple[Tensor, Tensor, Tensor]:
        """(B, Lp) prompt tokens -> memory (B, S, d), its validity (B, S) and the extents of
        its entries (B, S, 3; NaN or zeros where an entry has no bounding box)."""
        h = self.encoder(self.embed(p), mask=attention_mask(p.valid, p.timestep, self.cfg.num_heads))
        return self.memory(self.slots, h, p)

    def _memory_bias(self, mem_extents: Tensor, s: TokenBatch) -> Tensor:
        """(N*heads, L, S) float mask of the cross-attention: the category bias, if any."""
        if self.bias_scale is None:
            return s.extents.new_zeros(s.extents.shape[0] * self.cfg.num_heads, s.extents.shape[1],
                                       mem_extents.shape[1])
        return category_bias(self.bias_scale, self.bias_width_m, s.extents, mem_extents)

    def decode(self, memory: Tensor, memory_valid: Tensor, s: TokenBatch,
               memory_extents: Tensor) -> Tensor:
        """memory (N, S, d) per decision, decisions (N, L) -> logits (N, L)."""
        if self.now is not None:
            s = dataclasses.replace(s, timestep=torch.full_like(s.timestep, self.now))
        x = self.embed(s)
        padding = ~memory_valid.repeat_interleave(self.cfg.num_heads, 0).unsqueeze(1)
        bias = self._memory_bias(memory_extents, s).masked_fill(padding, float("-inf"))
        h = self.decoder(x, memory, tgt_mask=attention_mask(s.valid, s.timestep, self.cfg.num_heads),
                         memory_mask=bias)
        return self.pointer(h, s)

    def forward(self, prompt: TokenBatch, decisions: TokenBatch, pair_index: Tensor,
                pref_index: Tensor | None = None) -> Tensor:
        mem, mvalid, mext = self.encode_prompt(prompt)
        return self.decode(mem[pair_index], mvalid[pair_index], decisions, mext[pair_index])


class GNN(nn.Module):
    """GNN-IL baseline: per instance the token's attributes (timestep, extents, pose,
    is-object: 12 numbers) plus a one-hot of the training preference (zeros for one it was
    not trained on); graph attention over the fully connected instance graph; the same
    pointer head."""

    def __init__(self, cfg: ModelConfig, spec: TokenSpec | None = None):
        super().__init__()
        self.cfg = cfg
        spec = spec or token_spec()
        h = cfg.gnn_hidden
        n_attrs = 1 + spec.extents_dim + spec.pose_dim + 1
        self.inp = nn.Sequential(nn.Linear(n_attrs + cfg.num_preferences, h), nn.ReLU(), nn.Linear(h, h))
        layer = nn.TransformerEncoderLayer(h, 1, 2 * h, 0.0, batch_first=True, norm_first=True)
        self.layers = nn.TransformerEncoder(layer, cfg.gnn_layers, enable_nested_tensor=False)
        self.pointer = PointerHead(h)

    def forward(self, prompt: TokenBatch | None, decisions: TokenBatch, pair_index: Tensor,
                pref_index: Tensor) -> Tensor:
        s = decisions
        N, L = s.marker.shape
        onehot = s.pose.new_zeros(N, self.cfg.num_preferences)
        pi = pref_index[pair_index]
        known = pi >= 0
        onehot[known.nonzero().squeeze(-1), pi[known]] = 1.0
        attrs = torch.cat([
            s.timestep.float().unsqueeze(-1) / self.cfg.max_timestep, s.extents, s.pose,
            (s.marker == 1).float().unsqueeze(-1), onehot.unsqueeze(1).expand(N, L, -1)], -1)
        x = self.inp(attrs) * s.valid.unsqueeze(-1)
        h = self.layers(x, src_key_padding_mask=~s.valid)
        return self.pointer(h, s)


MODELS: dict[str, type[nn.Module]] = {"ttp": TTP, "gnn": GNN}


def build(cfg: ModelConfig, spec: TokenSpec | None = None) -> nn.Module:
    """The model of a config (`ModelConfig.kind`) for the task domain's tokens."""
    return MODELS[cfg.kind](cfg, spec or token_spec())


def set_loss(logits: Tensor, target: Tensor) -> Tensor:
    """-log of the probability mass on the target set, per row: (N, L), (N, L) bool -> (N,)."""
    lse_all = torch.logsumexp(logits, -1)
    lse_t = torch.logsumexp(logits.masked_fill(~target, float("-inf")), -1)
    return lse_all - lse_t
