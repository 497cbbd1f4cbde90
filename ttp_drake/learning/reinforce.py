"""GNN-RL: the GNN baseline's network trained by REINFORCE in the task domain (no sessions, no
expert): `ttp-drake train --algorithm reinforce --out CKPT [--config FILE] [--preferences FILE]
[--resume]`.

Episodes: random counter scenes (`random_scene`) for training preferences, rolled out by
`rollout_batch` (the task's own rules change the state) with the pick and place pointers
*sampled* from the GNN's distributions. An infeasible action (a toggle the rules forbid) ends
its episode, as in evaluation: no reward after it, which is the only penalty it gets.

Reward (the paper, appendix C.1, docs/paper.md §2: "+1 every time it predicts the instance to
pick that has the category according to the preference order and whether it is placed on the
preferred rack"), judged from the state before the step, with the expert's reading of a `Preference`:

- "the category according to the preference order" is the one the expert would pick next: of
  the first rack in `pref.rack_order` that has one of its categories waiting (visible, on the
  counter), the highest-priority such category of `pref.order(rack)`; with no rack category
  waiting, any waiting category (those in neither list go to the sink). Any dish of that
  category counts (the metrics are by category too).
- "placed on the preferred rack" is `pref.rack_of(category)`, or the sink when that rack has no
  room left for the category (the expert sinks it then) or the category is in neither list.
- both must hold for +1; anything else, every toggle included, is 0. Toggles are neither paid
  nor punished: the door and racks the episode needs are paid for by the picks they make
  possible (the return), a needless one costs a step of the discount and of the step limit.

Shaping beyond the paper, one term (`reinforce.done_bonus`, 0 turns it off): on the step that
finishes the episode (every dish off the counter, racks in, door closed), + `done_bonus` x the
fraction of the episode's dishes that earned the paper's +1. The paper's reward never pays for
closing the dishwasher, without which an episode never ends (the evaluation counts it as out
of steps) and a policy that has loaded everything wanders among the toggles until one is
infeasible. The bonus is in proportion to the loading so that finishing fast by sinking every
dish earns nothing (a flat bonus of 1 taught exactly that in 25 updates).

Estimator: the return-to-go G_t (discount `gamma`) of each decision step; the baseline of step t
is the mean G_t of the other episodes of its group (`group_size` episodes share a scene and a
preference; the whole batch if 1; 0 beyond an episode's end); the advantages are divided by
their standard deviation over the batch; loss = -mean(A_t log pi(pick_t, place_t)) -
`entropy_coef` x mean entropy of the choices. The batch of update u is a function of (seed, u)
alone (scenes, preferences and action samples), so `--resume` performs the updates an
uninterrupted run would.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch

from ttp_drake.errors import UserError
from ttp_drake.learning import checkpoint as ck
from ttp_drake.learning import config as config_mod
from ttp_drake.learning.config import ReinforceConfig, RLConfig
from ttp_drake.learning.evaluate import LearnedPolicy
from ttp_drake.learning.loop import TrainingLoop, command_line
from ttp_drake.learning.tensors import collate, pick_seq, place_seq
from ttp_drake.outputs import check_outputs, writer_lock
from ttp_drake.task import preferences as prefs_mod
from ttp_drake.task.policy import Decision, History, Prompt, RandomFeasiblePolicy
from ttp_drake.task.preferences import Preference
from ttp_drake.task.rollout import rollout_batch
from ttp_drake.task.scenes import random_scene
from ttp_drake.task.state import Action, State

HISTORY_FIELDS = ("update", "elapsed_s", "episodes", "loss", "entropy", "train_reward",
                  "train_reward_fraction", "train_done_rate", "train_invalid_rate", "val_return",
                  "val_reward_fraction", "val_done_rate", "val_invalid_rate", "random_val_reward_fraction")
STOP_FIELDS = ("max_updates", "max_minutes", "threads")
PAPER_REWARD = ("+1 per pick whose category is the next in the preference order (the expert's next "
                "category) and whose placement is the preferred rack (the sink if that rack is full); "
                "0 otherwise, toggles included")


# ---------------------------------------------------------------------------------- reward
def next_categories(state: State, pref: Preference) -> frozenset[str]:
    """The categories the preference order says to pick next among the visible counter dishes
    (see the module docstring); empty when the counter is empty."""
    waiting = {d.category for d in state.counter_dishes()}
    for rack in pref.rack_order:
        for cat in pref.order(rack):
            if cat in waiting:
                return frozenset({cat})
    return frozenset(waiting)


def preferred_destination(state: State, pref: Preference, category_name: str) -> str:
    """Where the preference sends a dish of this category now: its rack, or `sink` when the
    rack has no free candidate for it (or the category is in neither list)."""
    rack = pref.rack_of(category_name)
    if rack is None or not state.remaining_candidates(rack, category_name):
        return "sink"
    return rack


def step_reward(state: State, action: Action, pref: Preference) -> float:
    """The paper's reward of one decision step, read in the state before it: 1.0 or 0.0."""
    if action.kind == "toggle":
        return 0.0
    d = state.dish(int(action.target))
    if d.category not in next_categories(state, pref):
        return 0.0
    where = action.rack if action.kind == "place" else "sink"
    return 1.0 if where == preferred_destination(state, pref, d.category) else 0.0


def discounted_returns(rewards: Sequence[float], gamma: float) -> np.ndarray:
    """G_t = r_t + gamma r_{t+1} + ... for every step of one episode."""
    out = np.zeros(len(rewards))
    g = 0.0
    for t in range(len(rewards) - 1, -1, -1):
        g = rewards[t] + gamma * g
        out[t] = g
    return out


def group_advantages(returns: Sequence[np.ndarray], group_size: int) -> list[np.ndarray]:
    """Per episode, G_t minus the mean G_t of the other episodes of its group (consecutive runs
    of `group_size`; all episodes if 1; an episode that has ended counts 0), divided by the
    standard deviation of all the advantages (no division when it is 0)."""
    n = len(returns)
    k = n if group_size == 1 else group_size
    if n < 2 or n % k:
        raise ValueError(f"{n} episodes do not form groups of {k} (at least 2)")
    T = max(len(r) for r in returns)
    G = np.zeros((n, T))
    for i, r in enumerate(returns):
        G[i, : len(r)] = r
    Gg = G.reshape(n // k, k, T)
    base = (Gg.sum(1, keepdims=True) - Gg) / (k - 1)
    A = (Gg - base).reshape(n, T)
    adv = [A[i, : len(r)] for i, r in enumerate(returns)]
    flat = np.concatenate(adv) if adv else np.zeros(0)
    std = float(flat.std()) if flat.size else 0.0
    return [a / std for a in adv] if std > 1e-8 else adv


# ---------------------------------------------------------------------------------- episodes
class SamplingPolicy(LearnedPolicy):
    """The GNN policy with its pick and place tokens drawn from its probabilities, all of them:
    the gradient is taken on the model's own log-probabilities, so the samples come from them
    too (the evaluated policy's no-toggle-back rule would sample from others)."""

    no_toggle_back = False

    def __init__(self, model: torch.nn.Module, cfg, vocabulary: Sequence[str], rng: np.random.Generator):
        super().__init__(model, cfg, "gnn_rl", vocabulary)
        self.rng = rng

    def _choose(self, probs: np.ndarray) -> int:
        p = probs.astype(np.float64)
        return int(self.rng.choice(len(p), p=p / p.sum()))


class RewardRecorder:
    """Wraps a policy and records every decision with its reward, per episode.

    `rollout_batch` hands the policy each episode's one state object (changed in place by the
    rules) and returns it as the trace's final state, so the state's identity keys the episode;
    `play` checks that every episode's record matches its actions."""

    def __init__(self, policy):
        self.policy, self.name = policy, policy.name
        self.steps: dict[int, list[tuple[Decision, float]]] = {}

    def act(self, prompts: Sequence[Prompt], histories: Sequence[History]) -> list[Decision]:
        ds = self.policy.act(prompts, histories)
        for p, h, d in zip(prompts, histories, ds):
            self.steps.setdefault(id(h.state), []).append((d, step_reward(h.state, d.action, p.preference)))
        return ds


@dataclass
class EpisodeSpec:
    preference: Preference
    scene: State
    setting: str  # full | dynamic
    appear_seed: int


@dataclass
class EpisodeRecord:
    preference: Preference
    decisions: list[Decision]
    rewards: np.ndarray  # the paper's reward per step, plus the finishing bonus on the last
    paper_reward: float  # sum of the paper's reward
    num_dishes: int
    done: bool
    invalid: bool


def play(policy, specs: Sequence[EpisodeSpec], done_bonus: float) -> list[EpisodeRecord]:
    """Roll a policy out on the specs (one batched rollout per setting); the records in order."""
    out: list[EpisodeRecord | None] = [None] * len(specs)
    for setting in ("full", "dynamic"):
        idx = [i for i, s in enumerate(specs) if s.setting == setting]
        if not idx:
            continue
        rec = RewardRecorder(policy)
        results = rollout_batch(rec, [Prompt([], specs[i].preference) for i in idx],
                                [specs[i].scene for i in idx], setting, [specs[i].appear_seed for i in idx])
        for i, r in zip(idx, results):
            steps = rec.steps.get(id(r.trace.final_state), [])
            if len(steps) != len(r.actions) + int(r.invalid):
                raise RuntimeError(f"recorded {len(steps)} decisions for an episode of {len(r.actions)} "
                                   "actions: rollout_batch no longer keeps one state per episode")
            rewards = np.array([w for _d, w in steps], dtype=float)
            paper = float(rewards.sum())
            done = r.trace.failure is None
            n = len(specs[i].scene.dishes)
            if done and len(rewards):
                rewards[-1] += done_bonus * paper / n
            out[i] = EpisodeRecord(specs[i].preference, [d for d, _w in steps], rewards, paper, n, done,
                                   r.invalid)
    return out  # type: ignore[return-value]


def draw_specs(rng: np.random.Generator, prefs: Sequence[Preference], groups: int, group_size: int,
               r: ReinforceConfig) -> list[EpisodeSpec]:
    """`groups` scenes, each repeated `group_size` times (consecutively)."""
    out = []
    for _ in range(groups):
        pref = prefs[int(rng.integers(len(prefs)))]
        scene = random_scene(rng, int(rng.integers(r.min_dishes, r.max_dishes + 1)))
        setting = "dynamic" if rng.random() < r.dynamic_fraction else "full"
        spec = EpisodeSpec(pref, scene, setting, int(rng.integers(2**31)))
        out += [spec] * group_size
    return out


def validation_specs(prefs: Sequence[Preference], r: ReinforceConfig) -> list[EpisodeSpec]:
    """Fixed validation episodes: the training preferences in turn, scenes from (seed, 'val')."""
    rng = np.random.default_rng([r.seed, 7919])
    out = []
    for i in range(r.val_episodes):
        scene = random_scene(rng, int(rng.integers(r.min_dishes, r.max_dishes + 1)))
        setting = "dynamic" if rng.random() < r.dynamic_fraction else "full"
        out.append(EpisodeSpec(prefs[i % len(prefs)], scene, setting, int(rng.integers(2**31))))
    return out


def summarize(records: Sequence[EpisodeRecord]) -> dict[str, float]:
    """Means over episodes: the paper's reward, that reward per dish (1.0 = every pick right),
    the shaped return per dish, the finished and invalid rates."""
    return {
        "reward": float(np.mean([e.paper_reward for e in records])),
        "reward_fraction": float(np.mean([e.paper_reward / e.num_dishes for e in records])),
        "return": float(np.mean([e.rewards.sum() / e.num_dishes for e in records])),
        "done_rate": float(np.mean([e.done for e in records])),
        "invalid_rate": float(np.mean([e.invalid for e in records])),
    }


# ---------------------------------------------------------------------------------- loss
def policy_gradient_loss(model: torch.nn.Module, records: Sequence[EpisodeRecord], vocab: dict[str, int],
                         gamma: float, group_size: int, entropy_coef: float,
                         chunk: int = 512) -> tuple[torch.Tensor, dict[str, float]]:
    """The REINFORCE loss of a batch of episodes (module docstring), with the log-probabilities
    of the sampled choices recomputed with gradients, in chunks of similar length."""
    adv = group_advantages([discounted_returns(e.rewards, gamma) for e in records], group_size)
    seqs, chosen, weight, pref = [], [], [], []
    for e, a in zip(records, adv):
        pi = vocab.get(e.preference.canonical_name, -1)
        for d, w in zip(e.decisions, a):
            seqs.append(pick_seq(d.pick))
            chosen.append(d.pick_index)
            weight.append(w)
            pref.append(pi)
            if d.place is not None:
                seqs.append(place_seq(d.place))
                chosen.append(d.place_index)
                weight.append(w)
                pref.append(pi)
    n_steps = sum(len(e.decisions) for e in records)
    order = sorted(range(len(seqs)), key=lambda i: len(seqs[i]["marker"]))
    device = next(model.parameters()).device
    pg = torch.zeros((), device=device)
    ent = torch.zeros((), device=device)
    for c in range(0, len(order), chunk):
        ids = order[c:c + chunk]
        b = collate([seqs[i] for i in ids]).to(device)
        logits = model(None, b, torch.arange(len(ids), device=device),
                       torch.tensor([pref[i] for i in ids], device=device))
        logp = torch.log_softmax(logits, -1)
        lp = logp.gather(1, torch.tensor([chosen[i] for i in ids], device=device).unsqueeze(1)).squeeze(1)
        pg = pg - (torch.tensor([weight[i] for i in ids], dtype=torch.float32, device=device) * lp).sum()
        finite = logp.masked_fill(~torch.isfinite(logp), 0.0)  # no 0 x inf in the backward pass
        ent = ent - (logp.exp() * finite).sum()
    pg = pg / max(n_steps, 1)
    ent = ent / max(len(seqs), 1)
    loss = pg - entropy_coef * ent
    return loss, {"loss": float(loss.detach()), "entropy": float(ent.detach())}


# ---------------------------------------------------------------------------------- training
def training_preferences(path: str | None) -> list[Preference]:
    return list(prefs_mod.load(path)) if path else list(prefs_mod.training())


class ReinforceTrainer(TrainingLoop):
    """One REINFORCE run (the loop, files and resuming are `loop.TrainingLoop`'s). A resumed run
    keeps the preferences it started with."""

    algorithm = "reinforce"
    section = "reinforce"
    history_fields = HISTORY_FIELDS
    stop_fields = STOP_FIELDS

    def __init__(self, out: str | Path, cfg: RLConfig, preferences: list[Preference], resume: bool = False,
                 progress: bool = True, command: str = "", config_given: bool = True,
                 preferences_given: bool = False, force: bool = False,
                 device: str | torch.device = "cpu", init: str | Path | None = None):
        super().__init__(out, cfg, resume, progress, command or None, config_given, None, device, force,
                         init)
        self.preferences = list(preferences)
        self.preferences_given = preferences_given

    def config_from_state(self, data: dict, where: str) -> RLConfig:
        return config_mod.rl_from_dict(data, where)

    def prepare(self, state: dict | None) -> None:
        r = self.cfg.reinforce
        if state is not None:
            kept = [prefs_mod.from_dict(d, str(self.out / ck.STATE_FILE)) for d in state["preferences"]]
            if self.preferences_given and ({p.canonical_name for p in self.preferences}
                                           != {p.canonical_name for p in kept}):
                raise UserError(f"--preferences: differ from those the run in {self.out} started with "
                                "(a resumed run keeps its preferences)")
            self.preferences = kept
        if not self.preferences:
            raise UserError("no training preferences")
        names = [p.canonical_name for p in self.preferences]
        self.vocab = {p: i for i, p in enumerate(sorted(set(names)))}
        self.cfg.model = dataclasses.replace(self.cfg.model, kind="gnn",
                                             num_preferences=max(len(self.vocab), 1))
        unseen = {p.canonical_name for p in prefs_mod.unseen_test()}
        self.unseen_used = sorted(unseen & set(names))
        self.episodes, self.decisions = 0, 0
        self.val_specs = validation_specs(self.preferences, r)
        if state is None:
            rnd = summarize(play(RandomFeasiblePolicy(r.seed), self.val_specs, r.done_bonus))
            self.random_val = {f"val_{k}": v for k, v in rnd.items()}

    def restore(self, state: dict) -> None:
        self.episodes, self.decisions = int(state["episodes"]), int(state["decisions"])
        self.random_val = dict(state["random_val"])

    def extra_state(self) -> dict:
        return {"episodes": self.episodes, "decisions": self.decisions, "random_val": self.random_val,
                "preferences": [p.to_json() for p in self.preferences]}

    def _policy(self, rng: np.random.Generator | None) -> LearnedPolicy:
        vocab = sorted(self.vocab, key=self.vocab.get)
        if rng is None:
            return LearnedPolicy(self.model, self.cfg.model, "gnn_rl", vocab)
        return SamplingPolicy(self.model, self.cfg.model, vocab, rng)

    def validate(self) -> dict[str, float]:
        """Greedy rollouts (as `ttp-drake evaluate` acts) on the fixed validation episodes."""
        s = summarize(play(self._policy(None), self.val_specs, self.cfg.reinforce.done_bonus))
        self.model.train()
        return {f"val_{k}": v for k, v in s.items()}

    def score(self, val):
        return val["val_return"]  # the shaped return per dish: what is optimised

    def loss(self):
        r = self.cfg.reinforce
        specs = draw_specs(np.random.default_rng([r.seed, self.update, 0]), self.preferences,
                           r.episodes_per_update // r.group_size, r.group_size, r)
        with torch.no_grad():
            records = play(self._policy(np.random.default_rng([r.seed, self.update, 1])), specs, r.done_bonus)
        self.model.train()
        loss, stats = policy_gradient_loss(self.model, records, self.vocab, r.gamma, r.group_size,
                                           r.entropy_coef)
        self.episodes += len(records)
        self.decisions += sum(len(e.decisions) for e in records)
        train = {f"train_{k}": v for k, v in summarize(records).items() if k != "return"}
        return loss, {**stats, **train}

    def progress_columns(self):
        return {"episodes": self.episodes,
                "random_val_reward_fraction": self.random_val["val_reward_fraction"]}

    def postfix(self, sums, n):
        return {"reward": f"{sums['train_reward_fraction'] / n:.3f}",
                "val": f"{self.best_val.get('val_reward_fraction', float('nan')):.3f}"}

    def result_extras(self) -> dict:
        return {"random_val": self.random_val}

    def plot(self, a1, a2) -> None:
        h = self.history
        u = [x["update"] for x in h]
        a1.plot(u, [x["train_reward_fraction"] for x in h], label="train (sampled)")
        a1.plot(u, [x["val_reward_fraction"] for x in h], label="validation (greedy)")
        a1.plot(u, [x["random_val_reward_fraction"] for x in h], "--", label="random-feasible")
        a1.set_xlabel("update"), a1.set_ylabel("paper reward per dish"), a1.set_ylim(0, 1.02), a1.legend()
        a2.plot(u, [x["val_done_rate"] for x in h], label="val finished")
        a2.plot(u, [x["val_invalid_rate"] for x in h], label="val invalid action")
        a2.plot(u, [x["entropy"] for x in h], label="train entropy (nats)")
        a2.set_xlabel("update"), a2.legend()

    def card(self) -> dict:
        old = self.old_card()
        r = self.cfg.reinforce
        names = sorted(self.vocab)
        shaping = (f"+{r.done_bonus} x (the fraction of the dishes rewarded) on the step that finishes "
                   "the episode (counter empty, dishwasher closed); the paper pays nothing for closing"
                   if r.done_bonus else "none")
        return {
            **self.card_common(old),
            "description": old.get("description", "GNN-RL baseline checkpoint: the GNN-IL network "
                                   "trained by REINFORCE in the task domain"),
            "data": {"dir": None, "episodes": self.episodes, "decisions": self.decisions,
                     "train_preferences": names, "val_preferences": [],
                     "unseen_test_used": self.unseen_used or "none",
                     "preference_vocabulary": sorted(self.vocab, key=self.vocab.get)},
            "reward": {"paper": PAPER_REWARD, "shaping": shaping,
                       "infeasible_action": "ends the episode (no further reward)"},
            "training": {"algorithm": "reinforce", "optimizer": r.optimizer, "recipe": dataclasses.asdict(r),
                         "updates": self.update, "elapsed_s": self.elapsed, "threads": r.threads,
                         "world_size": 1, "device": str(self.device), "stop_reason": self.stop_reason,
                         "best_val": self.best_val, "random_val": self.random_val,
                         "val_episodes": len(self.val_specs)},
        }


def run(args) -> int:
    import os

    if int(os.environ.get("WORLD_SIZE", "1")) > 1:
        raise UserError("--algorithm reinforce runs in one process (not under torchrun)")
    for flag, v in (("--data", args.data), ("--generate", args.generate)):
        if v:
            raise UserError(f"{flag}: not used by --algorithm reinforce, which trains on its own "
                            "rollouts in the task domain (pass --preferences FILE instead)")
    cfg = config_mod.load_rl(args.config) if args.config else RLConfig()
    check_outputs({"--out": args.out},
                  {"--config": args.config, "--preferences": args.preferences, "--init": args.init},
                  directories=("--out",))
    with writer_lock(args.out):
        res = ReinforceTrainer(Path(args.out), cfg, training_preferences(args.preferences),
                               resume=args.resume, progress=not args.no_progress, command=command_line(),
                               config_given=args.config is not None,
                               preferences_given=args.preferences is not None, force=args.force,
                               device=args.device, init=args.init).run()
    bv, rv = res["best_val"], res["random_val"]
    nan = float("nan")
    print(f"trained {res['updates']} updates in {res['elapsed_s']:.0f} s ({res['stop_reason']}); "
          f"best greedy validation (update {bv.get('update')}): reward per dish "
          f"{bv.get('val_reward_fraction', nan):.3f}, finished {bv.get('val_done_rate', nan):.2f}, "
          f"invalid {bv.get('val_invalid_rate', nan):.2f} (random-feasible: reward per dish "
          f"{rv['val_reward_fraction']:.3f}); checkpoint {res['out']}")
    return 0
