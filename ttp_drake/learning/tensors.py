"""Instance tokens -> padded tensors.

A *sequence* is a dict of numpy arrays over its tokens (`extents` (n,3), `pose` (n,7),
`marker` (n,), `timestep` (n,), `choosable` (n,) bool, and for training `target` (n,) bool).
Three kinds are built here:

- the prompt: for every step of the demonstration, the dishes that came into view at that
  step (marker SEEN), the token it picked and, for a dish, the place token it chose (the
  demonstration's choices, in order, with their timesteps). Without the dishes in view, a
  demonstration where dishes are handed over one at a time cannot tell "A before B by
  preference" from "B was not there yet"; `counter` marks the tokens of counter dishes;
- a pick decision: every pick token of the current observation, `<act>` last;
- a place decision: every place token of the picked dish, `<act>` last.

`collate` pads a list of sequences with zeros (marker 0 = padding) to the longest.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np
import torch
from torch import Tensor

from ttp_drake.task.policy import DemoStep, Prompt
from ttp_drake.task.tokens import MARKER_ACT, MARKER_PLACE, MARKER_SEEN, Tokens

Seq = dict[str, np.ndarray]


def token_rows(t: Tokens, rows: list[int] | slice, choosable: np.ndarray | None = None) -> Seq:
    out = {
        "extents": t.extents[rows],
        "pose": t.pose[rows],
        "marker": t.marker[rows],
        "timestep": t.timestep[rows],
    }
    out["choosable"] = np.zeros(len(out["marker"]), bool) if choosable is None else choosable[rows]
    return out


def concat(seqs: list[Seq]) -> Seq:
    if not seqs:
        return {"extents": np.zeros((0, 3), np.float32), "pose": np.zeros((0, 7), np.float32),
                "marker": np.zeros(0, np.int64), "timestep": np.zeros(0, np.int64),
                "choosable": np.zeros(0, bool), "counter": np.zeros(0, bool)}
    return {k: np.concatenate([s[k] for s in seqs]) for k in seqs[0]}


def prompt_seq(prompt: Prompt) -> Seq:
    """The dishes coming into view and the demonstration's chosen tokens, step after step."""
    parts, seen = [], set()
    for st in prompt.steps:
        t = st.pick
        new = [i for i, r in enumerate(t.refs) if t.pickable[i] and not isinstance(r, str) and r not in seen]
        seen.update(t.refs[i] for i in new)
        if new:
            rows = token_rows(t, new)
            rows["marker"] = np.full(len(new), MARKER_SEEN, np.int64)
            rows["counter"] = np.ones(len(new), bool)
            parts.append(rows)
        rows = token_rows(t, [st.pick_index])
        dish = bool(t.pickable[st.pick_index]) and not isinstance(t.refs[st.pick_index], str)
        rows["counter"] = np.array([dish])
        parts.append(rows)
        if st.place is not None:
            rows = token_rows(st.place, [st.place_index])
            rows["counter"] = np.zeros(1, bool)
            parts.append(rows)
    return concat(parts)


def shift_counter(seq: Seq, offset_m: np.ndarray) -> Seq:
    """A copy of a prompt with its counter dishes moved by `offset_m` (x, y, z): the same
    demonstration seen in another kitchen's frame."""
    pose = seq["pose"].copy()
    pose[seq["counter"], :3] += np.asarray(offset_m, np.float32)
    return {**seq, "pose": pose}


def pick_seq(t: Tokens) -> Seq:
    """All pick tokens (the `<act>` token is already last); choosable = pickable."""
    return token_rows(t, slice(None), t.pickable & (t.marker != MARKER_ACT))


def place_seq(t: Tokens) -> Seq:
    return token_rows(t, slice(None), t.marker == MARKER_PLACE)


def same_choice_mask(t: Tokens, index: int, by_category: bool) -> np.ndarray:
    """Tokens equivalent to token `index`: itself, or (by category) every choosable token
    with the same extents and marker (another dish of the same category)."""
    m = np.zeros(len(t), bool)
    m[index] = True
    if by_category and not isinstance(t.refs[index], str):
        same = np.all(np.isclose(t.extents, t.extents[index]), axis=1) & (t.marker == t.marker[index])
        m |= same & t.pickable
    return m


def decision_seqs(step: DemoStep, by_category: bool = True) -> list[Seq]:
    """Training sequences of one recorded step: the pick, and the place if a dish was picked.

    `target` marks the tokens the loss accepts (the chosen one, or by category every dish of
    its category); `cat_target` always marks by category (for category accuracy); `is_pick`
    tells a pick from a place decision."""
    s = pick_seq(step.pick)
    s["cat_target"] = same_choice_mask(step.pick, step.pick_index, True) & s["choosable"]
    s["target"] = same_choice_mask(step.pick, step.pick_index, by_category) & s["choosable"]
    s["is_pick"] = np.ones(len(s["marker"]), bool)
    out = [s]
    if step.place is not None:
        q = place_seq(step.place)
        tgt = np.zeros(len(step.place), bool)
        tgt[step.place_index] = True
        q["target"] = tgt
        q["cat_target"] = tgt.copy()
        q["is_pick"] = np.zeros(len(tgt), bool)
        out.append(q)
    return out


@dataclass
class TokenBatch:
    extents: Tensor  # (B, L, 3)
    pose: Tensor  # (B, L, 7)
    marker: Tensor  # (B, L) long, 0 = padding
    timestep: Tensor  # (B, L) long
    valid: Tensor  # (B, L) bool
    choosable: Tensor  # (B, L) bool
    target: Tensor | None = None  # (B, L) bool
    cat_target: Tensor | None = None  # (B, L) bool
    is_pick: Tensor | None = None  # (B,) bool

    @property
    def act_index(self) -> Tensor:  # (B,) position of the last valid token (`<act>`)
        return self.valid.sum(1) - 1

    def to(self, device: torch.device) -> TokenBatch:
        return TokenBatch(*(None if f is None else f.to(device) for f in (getattr(self, k.name) for k in
                                                                         dataclasses.fields(self))))


def collate(seqs: list[Seq], min_len: int = 1) -> TokenBatch:
    n = len(seqs)
    L = max([min_len] + [len(s["marker"]) for s in seqs])
    ext = np.zeros((n, L, 3), np.float32)
    pose = np.zeros((n, L, 7), np.float32)
    marker = np.zeros((n, L), np.int64)
    ts = np.zeros((n, L), np.int64)
    valid = np.zeros((n, L), bool)
    ch = np.zeros((n, L), bool)
    has_t = all("target" in s for s in seqs) and n > 0
    tgt = np.zeros((n, L), bool)
    ctgt = np.zeros((n, L), bool)
    is_pick = np.zeros(n, bool)
    for i, s in enumerate(seqs):
        k = len(s["marker"])
        ext[i, :k] = s["extents"]
        pose[i, :k] = s["pose"]
        marker[i, :k] = s["marker"]
        ts[i, :k] = s["timestep"]
        valid[i, :k] = True
        ch[i, :k] = s["choosable"]
        if has_t:
            tgt[i, :k] = s["target"]
            ctgt[i, :k] = s["cat_target"]
            is_pick[i] = bool(s["is_pick"][0]) if k else False
    return TokenBatch(
        torch.from_numpy(ext), torch.from_numpy(pose), torch.from_numpy(marker),
        torch.from_numpy(ts), torch.from_numpy(valid), torch.from_numpy(ch),
        torch.from_numpy(tgt) if has_t else None,
        torch.from_numpy(ctgt) if has_t else None,
        torch.from_numpy(is_pick) if has_t else None,
    )
