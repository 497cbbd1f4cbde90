"""`ttp-drake demo`: the main job with the whole diagram the project has today.

The default station (diagrams/default.yaml) settles; its three cameras are fused and
segmented into instance tokens; the shipped TTP checkpoint (models/ttp), conditioned on the
default prompt (diagrams/prompt_default.json, one expert demonstration of a preference never
seen in training), chooses the next action from what the cameras saw. From that perceived
scene the planner then loads the dishwasher in the task domain, its own actions changing the
state, and the plan is scored against the expert on the same scene.

The default prompt was made with
    ttp-drake generate --out out/prompt --preferences diagrams/prompt_preference.yaml \
        --sessions-per-preference 1 --seed 12 --workers 1
(seed 12: the first whose scene holds all seven categories).

Then the arm carries the plan out in the physics simulation, one decision at a time on
what the cameras see after the last one (`ttp_drake.closed_loop`): grasps chosen on the
perceived dishes, pick-and-place, sink drops, door and rack primitives. Where each dish ended
is reported from the plant; an action the arm cannot do ends the run with the reason (closing
the flat door is out of reach in this layout). `--no-execute` stops at the plan.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from ttp_drake.cli_types import int_in
from ttp_drake.learning.cli_args import add_device_argument
from ttp_drake.resources import DEFAULT_PROMPT, TTP_CHECKPOINT

SETTLE_S = 0.5


def register(sub) -> None:
    p = sub.add_parser("demo", help="the main job: cameras -> tokens -> TTP -> a loaded dishwasher plan")
    add_episode_arguments(p)
    p.add_argument("--out", default="out/demo", metavar="DIR", help="where the report goes")
    p.add_argument("--no-execute", action="store_true",
                   help="stop at the plan: do not carry it out with the arm in the physics simulation")
    p.add_argument("--max-steps", type=int_in(1, 1000), default=40, metavar="N",
                   help="decisions the arm carries out at most")
    p.add_argument("--meshcat", action="store_true",
                   help="show the episode live in Meshcat (served on localhost only)")
    p.add_argument("--record", metavar="OUT.html", default=None,
                   help="save the whole episode as a self-contained Meshcat page "
                        "(default: DIR/episode.html when the arm carries the plan out)")
    p.add_argument("--no-record", action="store_true", help="save no recording")
    p.set_defaults(run=run)


def add_episode_arguments(p: argparse.ArgumentParser,
                          prompt_help: str = "the demonstration: a session file or a snapshots file") -> None:
    """The flags of an episode on the closed-loop diagram (`demo`, `bench episode`)."""
    p.add_argument("--scenario", metavar="YAML", help="scenario file (default: diagrams/default.yaml)")
    p.add_argument("--scenario-name", default="default", metavar="NAME", help="which scenario of the file")
    p.add_argument("--prompt", default=str(DEFAULT_PROMPT), metavar="FILE", help=prompt_help)
    p.add_argument("--checkpoint", default=str(TTP_CHECKPOINT), metavar="DIR",
                   help="the planner's checkpoint directory")
    p.add_argument("--policy", choices=("ttp", "expert"), default="ttp",
                   help="expert: the scripted upper bound (needs a prompt with a preference)")
    add_device_argument(p)


def run(args) -> int:
    import numpy as np
    from pydrake.systems.analysis import Simulator

    from ttp_drake.closed_loop import MakeClosedLoopDiagram, print_step, run_episode
    from ttp_drake.io import write_json_atomic, write_text_atomic
    from ttp_drake.outputs import check_outputs
    from ttp_drake.perception.demo import load_prompt
    from ttp_drake.perception.observation import state_from_observation
    from ttp_drake.scenario import load_scenario
    from ttp_drake.station import dish_poses, make_meshcat, meshcat_visualizer, station_dishes
    from ttp_drake.task import metrics as M
    from ttp_drake.task.rollout import rollout_batch
    from ttp_drake.task.session import record_expert

    record = None
    if not (args.no_record or args.no_execute):
        record = Path(args.record or Path(args.out) / "episode.html")
    check_outputs({"--out report.json": Path(args.out) / "report.json", "--record": record},
                  {"--scenario": args.scenario, "--prompt": args.prompt, "--checkpoint": args.checkpoint})
    prompt = load_prompt(args.prompt)
    policy = make_policy(args.policy, args.checkpoint, prompt, args.prompt, args.device)
    scenario = load_scenario(args.scenario, args.scenario_name)

    print(f"building the diagram: station ({len(scenario.cameras)} cameras) -> perception -> {policy.name}"
          " -> grasps -> arm")
    if scenario.hardware:
        record = None  # a recording shows the simulated plant; a hardware station has none
    meshcat = make_meshcat() if (args.meshcat or record) and not scenario.hardware else None
    parts = MakeClosedLoopDiagram(scenario, policy, prompt, meshcat)
    diagram = parts.diagram
    if meshcat is not None:
        meshcat.SetCameraPose([-0.45, 0.95, 1.55], [0.45, -0.35, 0.35])
        if args.meshcat:
            print(f"Meshcat: {meshcat.web_url()}")
        if record:
            meshcat_visualizer(parts.station).StartRecording()
    sim = Simulator(diagram)
    if scenario.hardware:  # the real arm in real time (its driver paces the diagram too)
        sim.set_target_realtime_rate(1.0)
    ctx = sim.get_mutable_context()
    diagram.GetInputPort("timestep").FixValue(ctx, [0])
    sim.AdvanceTo(SETTLE_S)

    perceived = diagram.GetOutputPort("observation").Eval(ctx)
    # A hardware station has no ground truth: what perception found is all there is.
    truth = {} if scenario.hardware else dish_poses(parts.station, ctx)
    cats = {} if scenario.hardware else {d.name: d.category for d in station_dishes(parts.station)}
    print(f"\nperceived {len(perceived.observation.dishes)}"
          f"{'' if scenario.hardware else f' of {len(truth)}'} dishes ({len(perceived.left_out)} left out):")
    rows = []
    for od in perceived.observation.dishes:
        if not truth:
            rows.append({"category": od.category, "p_WO": od.pose_W[:3].round(4).tolist()})
            print(f"  {od.category:12s} at ({od.pose_W[0]:+.3f}, {od.pose_W[1]:+.3f}, {od.pose_W[2]:+.3f})")
            continue
        name, X = min(truth.items(), key=lambda kv: np.linalg.norm(kv[1].translation() - od.pose_W[:3]))
        err = float(np.linalg.norm(X.translation() - od.pose_W[:3]))
        ok = cats[name] == od.category
        rows.append({"category": od.category, "p_WO": od.pose_W[:3].round(4).tolist(),
                     "true_category": cats[name], "position_error_m": err})
        print(f"  {od.category:12s} at ({od.pose_W[0]:+.3f}, {od.pose_W[1]:+.3f}, {od.pose_W[2]:+.3f}) "
              f"{'ok' if ok else 'WRONG: ' + cats[name]}, {1000 * err:.1f} mm from the truth")
    for det, why in perceived.left_out:
        print(f"  left out: {det.category} ({why})")

    decision = diagram.GetOutputPort("decision").Eval(ctx)
    top = [i for i in np.argsort(decision.pick_probs)[::-1][:3] if decision.pick_probs[i] > 0]
    described = [_describe(decision.pick.refs[i], perceived) for i in top]
    print(f"\nfirst decision: {decision.action}   (p = "
          + ", ".join(f"{d} {decision.pick_probs[i]:.2f}" for d, i in zip(described, top)) + ")")

    state = state_from_observation(perceived)
    (result,) = rollout_batch(policy, [prompt], [state], "full", [0])
    print(f"\nplan from the perceived scene: {result.trace.num_actions} actions, "
          f"{'complete' if result.trace.failure is None else 'FAILED: ' + result.trace.failure}")
    for t, a in enumerate(result.actions):
        print(f"  {t + 1:2d}. {_action_text(a, state)}")
    final = result.trace.final_state
    for where, label in (("top", "top rack"), ("bottom", "bottom rack"), ("sink", "sink")):
        c = sorted(d.category for d in final.dishes if d.location == where)
        print(f"  {label + ':':12s} {', '.join(c) or '-'}")
    metrics = {}
    if prompt.preference is not None:
        expert = record_expert(state, prompt.preference, "full", np.random.default_rng(0))
        et = M.Trace([M.action_symbol(s.state, s.action) for s in expert.steps], expert.final_state)
        metrics = M.episode_metrics(prompt.preference, et, result.trace)
        print("against the expert on the same scene: "
              + ", ".join(f"{k} {v:.3f}" for k, v in metrics.items()))
    report = {"policy": policy.name, "prompt": str(args.prompt), "perceived": rows,
              "left_out": [why for _, why in perceived.left_out],
              "first_decision": str(decision.action),
              "plan": [str(a) for a in result.actions], "failure": result.trace.failure, **metrics}
    if not args.no_execute:
        print(f"\ncarrying the plan out with the arm, one decision at a time on what the cameras see "
              f"(at most {args.max_steps}):")
        names = {} if scenario.hardware else {d.name: d.category for d in station_dishes(parts.station)}
        ep = run_episode(parts, sim, args.max_steps, on_step=print_step)
        print(f"the arm carried out {sum(s.ok for s in ep.steps)} actions in {ep.sim_time_s:.0f} s of "
              f"simulated time; {'complete' if ep.complete else 'stopped: ' + str(ep.failure)}")
        for where in ("top", "bottom", "sink", "counter", "floor", "elsewhere"):
            c = sorted(names[n] for n, w in ep.where.items() if w == where)
            if c:
                print(f"  {where + ':':12s} {', '.join(c)}")
        report["execution"] = {**ep.summary(), "where": {n: w for n, w in ep.where.items()},
                               "steps": [vars(st) for st in ep.steps]}
        if record:
            vis = meshcat_visualizer(parts.station)
            vis.StopRecording()
            vis.PublishRecording()
            report["record"] = str(write_text_atomic(record, meshcat.StaticHtml()))
            print(f"recording of the episode: {record}")
    else:
        print("\nnot carried out with the arm (--no-execute)")
    path = write_json_atomic(Path(args.out) / "report.json", report)
    print(f"report: {path}")
    return 0 if result.trace.failure is None else 1


def make_policy(kind: str, checkpoint: str, prompt, prompt_file: str, device: str = "cpu"):
    """The shipped TTP (or any checkpoint) on `device` (`--device`), or the scripted expert for
    a prompt that records its preference."""
    from ttp_drake.errors import UserError
    from ttp_drake.task.policy import ExpertPolicy

    if kind == "expert":
        if prompt.preference is None:
            raise UserError(f"{prompt_file}: --policy expert needs a prompt that records its preference")
        return ExpertPolicy()
    from ttp_drake.learning.evaluate import LearnedPolicy

    if not (Path(checkpoint) / "config.yaml").exists():
        raise UserError(f"{checkpoint}: no checkpoint there (config.yaml missing); "
                        "train one with `ttp-drake train` or pass --policy expert")
    return LearnedPolicy.load(checkpoint, device=device)


def _describe(ref, perceived) -> str:
    if isinstance(ref, str):
        return ref if ref == "door" else f"{ref} rack"
    for od in perceived.observation.dishes:
        if od.ref == ref:
            return od.category
    return str(ref)


def _action_text(a, state) -> str:
    if a.kind == "toggle":
        return f"toggle the {a.target}" + (" rack" if a.target != "door" else "")
    cat = state.dish(int(a.target)).category
    return f"{cat} -> {a.rack} rack (candidate {a.candidate})" if a.kind == "place" else f"{cat} -> sink"
