"""Closed-loop evaluation: `ttp-drake evaluate --checkpoint CKPT --setting S ...`.

For every preference and episode: the expert demonstrates the preference in one scene (the
prompt; a full-visibility scene holding every category, so the demonstration shows the
whole preference), and every policy loads a different scene (the situation) with its own
actions changing the state. Metrics (docs/paper.md §3, `ttp_drake.task.metrics`) compare
each policy's episode with the expert's on the same situation (same dishes, same order of
appearance in `dynamic`); category accuracy is teacher-forced along the expert's states.
An invalid action (a toggle the rules forbid) ends the episode as a failure, counted in
`invalid_rate`, never repaired; so does running out of steps.

Next to the paper's inverse edit distance, `consistent_inverse_edit_distance` scores each
episode against the closest of the expert's plans for every preference of the Table 1 space
that agrees with what the prompt shows (`ttp_drake.task.evidence`): where a prompt does not
show an order (a dish handed over later, a category it lacks or only drops in the sink), no
planner can know it, and the paper's number counts that against the planner. Each report
also gives `consistent_preferences`, the mean number of such preferences per prompt.

Settings: `seen` (the training preferences, new scenes), `unseen_preferences` (held-out
preferences, never trained on), `more_objects` (held-out preferences, 15-20 dishes: more
than training ever had), `dynamic` (held-out preferences, partial visibility: dishes appear
one per step). `--preferences FILE` evaluates any preferences instead.
"""

from __future__ import annotations

import shlex
import sys
import zlib
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch
from tqdm import tqdm

from ttp_drake.errors import UserError
from ttp_drake.io import write_json_atomic
from ttp_drake.learning import checkpoint as ck
from ttp_drake.learning.config import ModelConfig
from ttp_drake.learning.device import resolve
from ttp_drake.learning.tensors import collate, pick_seq, place_seq, prompt_seq
from ttp_drake.task import demonstrations as demos
from ttp_drake.task import evidence as ev_mod
from ttp_drake.task import metrics as M
from ttp_drake.task import preferences as prefs_mod
from ttp_drake.task.policy import (
    Decision,
    ExpertPolicy,
    History,
    Prompt,
    RandomFeasiblePolicy,
    place_choices,
    prompt_from_session,
    returning_toggles,
    without_refs,
)
from ttp_drake.task.preferences import Preference
from ttp_drake.task.rollout import rollout_batch
from ttp_drake.task.scenes import DISHES_RANGE
from ttp_drake.task.session import Session, record_expert
from ttp_drake.task.state import Action, State
from ttp_drake.task.tokens import Tokens, observe, pick_tokens

# Beside the paper's metrics (`M.METRIC_KEYS`), averaged the same way.
EXTRA_KEYS = ("consistent_inverse_edit_distance", "consistent_preferences")
SCENE_KIND = {"seen": "full", "unseen_preferences": "full", "more_objects": "more_objects",
              "dynamic": "dynamic"}


def env_of(setting: str) -> str:
    return "dynamic" if setting == "dynamic" else "full"


class LearnedPolicy:
    """A trained TTP (or GNN) model as a policy: greedy pointer choices (`_choose`; the
    REINFORCE trainer's subclass samples instead), batched, under `torch.inference_mode`; the
    prompt is encoded once and cached. No toggle that would return to the scene before the last
    action is chosen (`task.policy.returning_toggles`) where `no_toggle_back` is set."""

    no_toggle_back = True

    def __init__(self, model: torch.nn.Module, cfg: ModelConfig, name: str = "ttp",
                 vocabulary: Sequence[str] = ()):
        """The model runs where its parameters are (`load(..., device=)` puts them there)."""
        self.model, self.cfg, self.name = model.eval(), cfg, name
        self.device = next(model.parameters()).device
        self.vocab = {p: i for i, p in enumerate(vocabulary)}
        self._cache: dict[int, tuple] = {}

    @classmethod
    def load(cls, ckpt: str | Path, name: str | None = None,
             device: str | torch.device = "cpu") -> LearnedPolicy:
        """The policy of a checkpoint on a device (`--device`), named `ttp`, `gnn_il` or (a GNN
        trained by REINFORCE, as its card says) `gnn_rl` unless `name` is given."""
        model, cfg, card = ck.load_model(ckpt)
        model = model.to(resolve(device))
        vocab = card.get("data", {}).get("preference_vocabulary", [])
        return cls(model, cfg, name or policy_name(cfg, card), vocab)

    def _choose(self, probs: np.ndarray) -> int:
        """The token a decision takes among its probabilities: the most probable."""
        return int(probs.argmax())

    def _memory(self, prompts: Sequence[Prompt]):
        if len(self._cache) > 4096:  # before choosing what to encode: every prompt must be in it after
            self._cache.clear()
        missing = [p for p in prompts if id(p) not in self._cache or self._cache[id(p)][0] is not p]
        if missing:
            enc = self.model.encode_prompt(collate([prompt_seq(p) for p in missing]).to(self.device))
            for i, p in enumerate(missing):
                self._cache[id(p)] = (p, *(e[i] for e in enc))
        # prompts differ in length: pad the cached memories to the longest
        S = max(self._cache[id(p)][1].shape[0] for p in prompts)

        def pad(x, value):
            return torch.nn.functional.pad(x, (0, 0) * (x.dim() - 1) + (0, S - x.shape[0]), value=value)

        return (torch.stack([pad(self._cache[id(p)][1], 0.0) for p in prompts]),
                torch.stack([pad(self._cache[id(p)][2], False) for p in prompts]),
                torch.stack([pad(self._cache[id(p)][3], 0.0) for p in prompts]))

    def _logits(self, prompts: Sequence[Prompt], seqs) -> torch.Tensor:
        """(N, L) logits on the CPU (the caller reads them with numpy)."""
        b = collate(seqs).to(self.device)
        if self.cfg.kind == "ttp":
            mem, valid, ext = self._memory(prompts)
            return self.model.decode(mem, valid, b, ext).cpu()
        idx = torch.arange(len(seqs), device=self.device)
        pref = torch.tensor([self.vocab.get(p.preference.canonical_name, -1) if p.preference else -1
                             for p in prompts], dtype=torch.long, device=self.device)
        return self.model(None, b, idx, pref).cpu()

    def pick_probs(self, prompts: Sequence[Prompt], picks: Sequence[Tokens]) -> list[np.ndarray]:
        with torch.inference_mode():
            probs = self._logits(prompts, [pick_seq(t) for t in picks]).softmax(-1).numpy()
        return [probs[i, : len(t)] for i, t in enumerate(picks)]

    def act(self, prompts: Sequence[Prompt], histories: Sequence[History]) -> list[Decision]:
        picks = [pick_tokens(observe(h.state), h.timestep) for h in histories]
        pprobs = self.pick_probs(prompts, picks)
        if self.no_toggle_back:
            pprobs = [without_refs(pr, t, returning_toggles(h)) for pr, t, h in zip(pprobs, picks, histories)]
        out: list[Decision | None] = [None] * len(histories)
        place_jobs = []
        for i, (h, t, pr) in enumerate(zip(histories, picks, pprobs)):
            k = self._choose(pr)
            ref = t.refs[k]
            if isinstance(ref, str):
                out[i] = Decision(Action("toggle", ref), t, k, pr)
            else:
                qt, acts = place_choices(h.state, int(ref), h.timestep)
                place_jobs.append((i, k, qt, acts))
        if place_jobs:
            with torch.inference_mode():
                lg = self._logits([prompts[j[0]] for j in place_jobs], [place_seq(j[2]) for j in place_jobs])
                qprobs = lg.softmax(-1).numpy()
            for row, (i, k, qt, acts) in enumerate(place_jobs):
                q = qprobs[row, : len(qt)]
                c = self._choose(q)
                out[i] = Decision(acts[c], picks[i], k, pprobs[i], qt, c, q)
        return out  # type: ignore[return-value]


def policy_name(cfg: ModelConfig, card: dict) -> str:
    if cfg.kind == "ttp":
        return "ttp"
    return "gnn_rl" if card.get("training", {}).get("algorithm") == "reinforce" else "gnn_il"


def pick_symbol(t: Tokens, index: int, state: State) -> str:
    ref = t.refs[index]
    if isinstance(ref, str):
        return "door" if ref == "door" else f"{ref}_rack"
    return state.dish(int(ref)).category


def teacher_forced_accuracy(policy, prompts: Sequence[Prompt], sessions: Sequence[Session]) -> list[float]:
    """Per episode: the fraction of the expert's states where the policy's pick has the
    category (or the dishwasher part) the expert picked."""
    hs, owners, targets = [], [], []
    for e, s in enumerate(sessions):
        for t, st in enumerate(s.steps):
            hs.append(History(st.state, t))
            owners.append(e)
            targets.append(M.action_symbol(st.state, st.action))
    preds: list[str] = []
    for i in range(0, len(hs), 512):
        chunk = hs[i:i + 512]
        pr = [prompts[owners[j]] for j in range(i, i + len(chunk))]
        if hasattr(policy, "pick_probs"):
            picks = [pick_tokens(observe(h.state), h.timestep) for h in chunk]
            probs = policy.pick_probs(pr, picks)
            preds += [pick_symbol(t, int(p.argmax()), h.state) for t, p, h in zip(picks, probs, chunk)]
        else:
            ds = policy.act(pr, chunk)
            preds += [pick_symbol(d.pick, d.pick_index, h.state) for d, h in zip(ds, chunk)]
    out = []
    for e in range(len(sessions)):
        idx = [j for j, o in enumerate(owners) if o == e]
        out.append(M.category_accuracy([preds[j] for j in idx], [targets[j] for j in idx]))
    return out


@dataclass
class Case:
    preference: Preference
    episode: int
    prompt: Prompt
    situation: State
    expert: Session
    appear_seed: int
    prompt_source: str = ""  # the session file of an `imported:` prompt
    consistent_preferences: int = 1  # of the Table 1 space, agreeing with what the prompt shows
    consistent_plans: list[list[str]] | None = None  # the expert's plans for them on the situation


def situation_of(setting: str, rng: np.random.Generator, categories=None) -> State:
    """The scene to load in a setting (`DISHES_RANGE`), of `categories` only if given; fewer
    dishes when those drawn do not fit the counter's reachable part (at 15-18 they may not)."""
    lo, hi = DISHES_RANGE[SCENE_KIND[setting]]
    return demos.fitting_scene(rng, int(rng.integers(lo, hi + 1)), categories)


def _case(p: Preference, e: int, prompt: Prompt, demo: Session, situation: State, setting: str,
          rng: np.random.Generator, source: str = "") -> Case:
    appear_seed = int(rng.integers(2**31))
    expert = record_expert(situation, p, env_of(setting), np.random.default_rng(appear_seed))
    shown = ev_mod.shown([st.state for st in demo.steps], demo.actions)
    n, plans = ev_mod.consistent_plans(shown, situation, env_of(setting), appear_seed, p, prefs_mod.space())
    return Case(p, e, prompt, situation, expert, appear_seed, source, n, plans)


def make_cases(prefs: Sequence[Preference], episodes: int, setting: str, seed: int,
               prompt_style: str = "expert_full") -> list[Case]:
    """Per preference and episode a prompt of the style and a situation of the setting. An
    `imported:DIR` style takes its preferences from the sessions (`prefs` is not used): each
    session prompts `episodes` situations holding only the categories it picks (a prompt
    cannot teach where a category it never shows goes)."""
    cases = []
    if prompt_style.startswith(demos.IMPORTED):
        for path, rel, sess in demos.imported_sessions(prompt_style):
            prompt = prompt_from_session(sess, str(path))
            cats = sorted({M.action_symbol(st.state, st.action) for st in sess.steps
                           if st.action.kind != "toggle"})
            for e in range(episodes):
                rng = np.random.default_rng([seed, zlib.crc32(rel.encode()), e, 991])
                situation = situation_of(setting, rng, cats)
                cases.append(_case(sess.preference, e, prompt, sess, situation, setting, rng, str(path)))
        return cases
    demos.check_style(prompt_style)
    for p in prefs:
        for e in range(episodes):
            rng = np.random.default_rng([seed, zlib.crc32(p.canonical_name.encode()), e, 991])
            demo = demos.demonstrate(prompt_style, p, rng)
            cases.append(_case(p, e, prompt_from_session(demo), demo, situation_of(setting, rng), setting,
                               rng))
    return cases


def evaluate_policy(policy, cases: Sequence[Case], setting: str) -> dict:
    env = env_of(setting)
    prompts = [c.prompt for c in cases]
    results = rollout_batch(policy, prompts, [c.situation for c in cases], env,
                            [c.appear_seed for c in cases])
    accs = teacher_forced_accuracy(policy, prompts, [c.expert for c in cases])
    rows = []
    for c, r, a in zip(cases, results, accs):
        et = M.Trace([M.action_symbol(s.state, s.action) for s in c.expert.steps], c.expert.final_state)
        m = M.episode_metrics(c.preference, et, r.trace)
        plans = c.consistent_plans if c.consistent_plans is not None else [et.symbols]
        m["consistent_inverse_edit_distance"] = max(M.inverse_edit_distance(t, r.trace.symbols)
                                                    for t in plans)
        m["consistent_preferences"] = c.consistent_preferences
        rows.append({"preference": c.preference.canonical_name, "episode": c.episode,
                     **({"prompt": c.prompt_source} if c.prompt_source else {}), **m,
                     "category_accuracy": a, "invalid": r.invalid,
                     "failure": r.trace.failure, "policy_actions": r.trace.num_actions,
                     "expert_actions": et.num_actions})
    return summarize(rows)


def summarize(rows: list[dict]) -> dict:
    def mean(rs, k):
        return float(np.mean([r[k] for r in rs])) if rs else float("nan")

    out = {k: mean(rows, k) for k in (*M.METRIC_KEYS, *EXTRA_KEYS)}
    out["invalid_rate"] = mean([{"v": float(r["invalid"])} for r in rows], "v")
    out["failure_rate"] = mean([{"v": float(r["failure"] is not None)} for r in rows], "v")
    out["episodes"] = len(rows)
    per = {}
    for r in rows:
        per.setdefault(r["preference"], []).append(r)
    out["per_preference"] = [
        {"preference": p, **{k: mean(rs, k) for k in (*M.METRIC_KEYS, *EXTRA_KEYS)},
         "invalid": sum(r["invalid"] for r in rs), "failures": sum(r["failure"] is not None for r in rs),
         "episodes": len(rs)}
        for p, rs in per.items()]
    out["episodes_detail"] = rows
    return out


def setting_preferences(setting: str, n: int, card: dict, file: str | None) -> list[Preference]:
    if file:
        return list(prefs_mod.load(file))
    if n < 1:
        raise UserError(f"--num-preferences: {n}: must be at least 1")
    if setting == "seen":
        trained = set(card.get("data", {}).get("train_preferences", []))
        if not trained:
            return list(prefs_mod.seen_test())[:n]
        return [p for p in prefs_mod.training_pool() if p.canonical_name in trained][:n]
    return list(prefs_mod.unseen_test())[:n]


def evaluate(checkpoint: str | Path, setting: str, preferences_file: str | None = None,
             num_preferences: int = 20, episodes: int = 5, seed: int = 0, baselines: bool = False,
             gnn_checkpoint: str | Path | None = None, progress: bool = True,
             gnn_rl_checkpoint: str | Path | None = None, prompt_style: str = "expert_full",
             device: str = "cpu") -> dict:
    """The report of one setting and prompt style. With `baselines`: the expert,
    random-feasible and, where their checkpoints exist, GNN-IL and GNN-RL (named from their
    cards), on the same cases."""
    if episodes < 1:
        raise UserError(f"--episodes: {episodes}: must be at least 1")
    device = resolve(device)
    demos.check_style(prompt_style)
    imported = prompt_style.startswith(demos.IMPORTED)
    if imported and preferences_file:
        raise UserError("--preferences: not with --prompt-style imported:DIR (each session's own "
                        "preference is evaluated)")
    policy = LearnedPolicy.load(checkpoint, device=device)
    card = ck.read_card(Path(checkpoint))
    prefs = [] if imported else setting_preferences(setting, num_preferences, card, preferences_file)
    trained = set(card.get("data", {}).get("train_preferences", []))
    cases = make_cases(prefs, episodes, setting, seed, prompt_style)
    if imported:
        prefs = list({c.preference.canonical_name: c.preference for c in cases}.values())
    policies = [policy]
    if baselines:
        policies += [ExpertPolicy(), RandomFeasiblePolicy(seed)]
        for flag, path in (("--gnn-checkpoint", gnn_checkpoint), ("--gnn-rl-checkpoint", gnn_rl_checkpoint)):
            if path and (Path(path) / ck.MODEL_FILE).is_file():
                pol = LearnedPolicy.load(path, device=device)
                if pol.name in {p.name for p in policies}:
                    raise UserError(f"{flag}: {path}: a second {pol.name} policy (its card names it so)")
                policies.append(pol)
    reports = {}
    for pol in tqdm(policies, desc=f"evaluating {setting}", disable=not progress, leave=False):
        reports[pol.name] = evaluate_policy(pol, cases, setting)
    main = reports[policy.name]
    report = {
        "setting": setting, "prompt_style": prompt_style, "checkpoint": str(checkpoint), "seed": seed,
        "num_preferences": len(prefs), "episodes_per_preference": episodes,
        "preferences_trained_on": sum(p.canonical_name in trained for p in prefs),
        **{k: main[k] for k in (*M.METRIC_KEYS, *EXTRA_KEYS)}, "invalid_rate": main["invalid_rate"],
        "failure_rate": main["failure_rate"], "episodes": main["episodes"],
        "per_preference": main["per_preference"],
        "policies": {n: {k: v for k, v in r.items() if k not in ("per_preference", "episodes_detail")}
                     for n, r in reports.items()},
        "baselines": {n: {k: v for k, v in r.items() if k != "episodes_detail"}
                      for n, r in reports.items() if n != policy.name},
        "episodes_detail": main["episodes_detail"],
    }
    return report


def run(args) -> int:
    from ttp_drake.outputs import check_outputs

    check_outputs({"--json": args.json},
                  {"--checkpoint": args.checkpoint, "--preferences": args.preferences,
                   "--gnn-checkpoint": args.gnn_checkpoint, "--gnn-rl-checkpoint": args.gnn_rl_checkpoint})
    torch.set_num_threads(args.threads)
    rep = evaluate(args.checkpoint, args.setting, args.preferences, args.num_preferences, args.episodes,
                   args.seed, args.baselines, args.gnn_checkpoint, not args.no_progress,
                   args.gnn_rl_checkpoint, args.prompt_style, args.device)
    rep["command"] = "ttp-drake evaluate " + " ".join(shlex.quote(a) for a in sys.argv[2:]) \
        if len(sys.argv) > 1 and sys.argv[1] == "evaluate" else "ttp-drake evaluate"
    keys = list(M.METRIC_KEYS) + ["consistent_inverse_edit_distance", "invalid_rate", "failure_rate"]
    print(f"setting {rep['setting']}, prompt style {rep['prompt_style']}: {rep['num_preferences']} "
          f"preferences, {rep['episodes']} episodes ({rep['preferences_trained_on']} of the "
          f"preferences were trained on)")
    print(f"{'policy':<10}" + "".join(f"{k:>{len(k) + 2}}" for k in keys))
    for name, r in rep["policies"].items():
        print(f"{name:<10}" + "".join(f"{r[k]:>{len(k) + 2}.4f}" for k in keys))
    if args.json:
        write_json_atomic(args.json, rep)
        print(f"report written to {args.json}")
    if args.update_card:
        from ttp_drake.outputs import staged_dir, writer_lock

        with writer_lock(args.checkpoint), staged_dir(args.checkpoint) as d:  # card.json and .md as one
            card = ck.read_card(Path(args.checkpoint))
            style = args.prompt_style
            key = args.setting if style == "expert_full" else f"{args.setting}/{style}"
            card.setdefault("evaluations", {})[key] = {
                "command": rep["command"], "policies": rep["policies"],
                "num_preferences": rep["num_preferences"],
                "episodes_per_preference": rep["episodes_per_preference"]}
            ck.write_card(d, card)
        print(f"card updated: {Path(args.checkpoint) / ck.CARD_MD}")
    return 0
