"""The paired-session dataset: a session as prompt, another session of the same preference
as situation, streamed and deterministic for a seed.

Sessions are read from `DIR/<preference canonical name>/sess_*.json` (what `ttp-drake
generate` writes) and turned into token sequences once. The stream never materialises the
pairs: epoch e visits every session once as situation, in the order of a permutation drawn
from (seed, e); the prompt of each is another session of its preference drawn from
(seed, e, position); of the situation's decisions, `decisions_per_pair` are sampled. The
batch of update u is a pure function of (seed, u), so a resumed run sees exactly the data
an uninterrupted one would.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch
from torch import Tensor
from tqdm import tqdm

from ttp_drake.errors import UserError
from ttp_drake.learning.tensors import Seq, TokenBatch, collate, decision_seqs, prompt_seq, shift_counter
from ttp_drake.task import preferences as prefs_mod
from ttp_drake.task.generate import session_files
from ttp_drake.task.policy import prompt_from_session
from ttp_drake.task.session import Session


@dataclass
class SessionSample:
    preference: str  # canonical name
    path: str
    prompt: Seq  # this session's choices, as a prompt
    decisions: list[Seq]  # this session's decisions, as a situation
    categories: frozenset = frozenset()  # the dish categories of the session
    # The expert's sessions are situations (their decisions are the targets) and prompts; a
    # person's (`generate --setting person`) are prompts only: they show the preference in
    # another style, and the planner is to load as the expert would.
    situation: bool = True


def prompt_candidates(sessions: list[SessionSample], i: int) -> list[int]:
    """Sessions that may prompt situation i: every other session of the preference that shows
    all the categories the situation holds; if none does, those that show the most of them
    (a prompt that never shows a category cannot teach where it goes)."""
    others = [j for j in range(len(sessions)) if j != i]
    if not others:
        return [i]
    need = sessions[i].categories
    cover = [len(need & sessions[j].categories) for j in others]
    best = max(cover)
    return [j for j, c in zip(others, cover) if c == best]


def sample_of(session: Session, path: str = "", by_category: bool = True) -> SessionSample:
    prompt = prompt_from_session(session, path or "<session>")
    decisions = [d for st in prompt.steps for d in decision_seqs(st, by_category)]
    cats = frozenset(d.category for d in session.initial_state.dishes)
    return SessionSample(session.preference.canonical_name, path, prompt_seq(prompt), decisions, cats,
                         session.source == "expert")


def load_samples(data_dir: str | Path, by_category: bool = True,
                 progress: bool = True) -> dict[str, list[SessionSample]]:
    files = session_files(data_dir)
    total = sum(len(v) for v in files.values())
    out: dict[str, list[SessionSample]] = {}
    with tqdm(total=total, desc="loading sessions", unit="session", disable=not progress,
              leave=False) as bar:
        for pref, paths in files.items():
            samples = []
            for p in paths:
                s = Session.load(p)
                if s.preference.canonical_name != pref:
                    raise UserError(f"{p}: preference {s.preference.canonical_name!r} does not match "
                                    f"its directory {pref!r}")
                samples.append(sample_of(s, str(p), by_category))
                bar.update()
            out[pref] = samples
    return out


@dataclass
class Pair:
    prompt: SessionSample
    situation: SessionSample
    decisions: list[int]  # indices into situation.decisions
    prompt_shift_m: tuple[float, float, float] = (0.0, 0.0, 0.0)  # of the prompt's counter dishes


class PairStream:
    """Deterministic, streamed prompt-situation pairs (see the module docstring)."""

    def __init__(self, samples: dict[str, list[SessionSample]], seed: int, batch_pairs: int,
                 decisions_per_pair: int, shift_m: float = 0.0, shift_fraction: float = 0.0):
        """`shift_m`, `shift_fraction`: that fraction of the prompts has its counter dishes moved
        by an offset uniform in [-shift_m, shift_m] along x and y and half that along z (a
        demonstration recorded in another kitchen's frame, as the authors' are)."""
        self.shift_m, self.shift_fraction = shift_m, shift_fraction
        self.samples = samples
        self.items = [(p, i) for p in sorted(samples) for i in range(len(samples[p]))
                      if samples[p][i].situation]
        if not self.items:
            raise UserError("no training sessions (of the expert: a person's sessions are prompts only)")
        self.seed, self.batch_pairs, self.k = seed, batch_pairs, decisions_per_pair
        self._perm_cache: dict[int, np.ndarray] = {}
        self.candidates = {p: [prompt_candidates(ss, i) if ss[i].situation else [] for i in range(len(ss))]
                           for p, ss in samples.items()}

    def __len__(self) -> int:
        return len(self.items)

    def _perm(self, epoch: int) -> np.ndarray:
        if epoch not in self._perm_cache:
            self._perm_cache = {epoch: np.random.default_rng([self.seed, epoch]).permutation(len(self.items))}
        return self._perm_cache[epoch]

    def pair_at(self, position: int) -> Pair:
        """The pair at a global stream position."""
        epoch, pos = divmod(position, len(self.items))
        pref, i = self.items[self._perm(epoch)[pos]]
        rng = np.random.default_rng([self.seed, epoch, pos])
        sessions = self.samples[pref]
        cands = self.candidates[pref][i]
        j = cands[int(rng.integers(len(cands)))]
        sit = sessions[i]
        n = len(sit.decisions)
        dec = sorted(rng.choice(n, size=min(self.k, n), replace=False).tolist())
        shift = (0.0, 0.0, 0.0)
        if self.shift_m > 0 and rng.random() < self.shift_fraction:
            shift = tuple(float(v) for v in rng.uniform(-1, 1, 3) * self.shift_m * np.array([1, 1, 0.5]))
        return Pair(sessions[j], sit, dec, shift)

    def batch(self, update: int) -> list[Pair]:
        return [self.pair_at(update * self.batch_pairs + b) for b in range(self.batch_pairs)]

    def epoch_of(self, update: int) -> float:
        return update * self.batch_pairs / len(self.items)


def validation_pairs(samples: dict[str, list[SessionSample]], seed: int, limit: int) -> list[Pair]:
    """Fixed validation pairs: every session as situation (all its decisions) with a prompt
    drawn once from (seed, 'val') among its `prompt_candidates`; at most `limit`, spread over
    the preferences."""
    rng = np.random.default_rng([seed, 7919])
    pairs = []
    prefs = sorted(samples)
    longest = max(len(samples[p]) for p in prefs) if prefs else 0
    for i in range(longest):
        for p in prefs:
            ss = samples[p]
            if i >= len(ss) or not ss[i].situation:
                continue
            cands = prompt_candidates(ss, i)
            j = cands[int(rng.integers(len(cands)))]
            pairs.append(Pair(ss[j], ss[i], list(range(len(ss[i].decisions)))))
            if len(pairs) >= limit:
                return pairs
    return pairs


@dataclass
class Batch:
    prompt: TokenBatch
    decisions: TokenBatch
    pair_index: Tensor  # (N,) which prompt each decision belongs to
    pref_index: Tensor  # (B,) index of the pair's preference in the vocabulary, -1 if unknown

    def to(self, device: torch.device) -> Batch:
        return Batch(self.prompt.to(device), self.decisions.to(device), self.pair_index.to(device),
                     self.pref_index.to(device))


def make_batch(pairs: list[Pair], vocab: dict[str, int]) -> Batch:
    prompts = collate([shift_counter(p.prompt.prompt, p.prompt_shift_m) if any(p.prompt_shift_m)
                       else p.prompt.prompt for p in pairs])
    seqs, owner = [], []
    for b, p in enumerate(pairs):
        for i in p.decisions:
            seqs.append(p.situation.decisions[i])
            owner.append(b)
    return Batch(prompts, collate(seqs), torch.tensor(owner, dtype=torch.long),
                 torch.tensor([vocab.get(p.situation.preference, -1) for p in pairs], dtype=torch.long))


def split(samples: dict[str, list[SessionSample]], mode: str, fraction: float, seed: int):
    """(train, val): by held-out preferences, or by held-out sessions of every preference."""
    prefs = sorted(samples)
    if mode == "preferences":
        # The seen-test preferences (the paper's seven) always stay in training.
        seen = {p.canonical_name for p in prefs_mod.seen_test()}
        candidates = [p for p in prefs if p not in seen]
        n_val = max(1, round(fraction * len(prefs)))
        if n_val >= len(prefs) or len(candidates) < n_val:
            raise UserError(f"val_split preferences: needs {n_val} preference(s) to hold out besides "
                            f"the seen-test ones, the data has {len(candidates)} of {len(prefs)}; "
                            f"use val_split: sessions")
        order = np.random.default_rng([seed, 31]).permutation(len(candidates))
        val_names = {candidates[i] for i in order[:n_val]}
        return ({p: samples[p] for p in prefs if p not in val_names},
                {p: samples[p] for p in prefs if p in val_names})
    train, val = {}, {}
    for p in prefs:
        # held out: the last expert sessions (situations); a person's stay in training as prompts
        sit = [s for s in samples[p] if s.situation]
        n_val = max(1, round(fraction * len(sit))) if len(sit) >= 3 else 0
        held = {id(s) for s in sit[len(sit) - n_val:]}
        train[p] = [s for s in samples[p] if id(s) not in held]
        if n_val:
            val[p] = sit[len(sit) - n_val:]
    if not val:
        val = {p: [s for s in ss if s.situation][-1:] for p, ss in samples.items()}
    return train, val
