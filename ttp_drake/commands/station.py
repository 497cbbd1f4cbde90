"""`ttp-drake simulate` and `ttp-drake diagram`: run the station, draw its diagram."""

from __future__ import annotations

from ttp_drake.cli_types import SECONDS, int_in
from ttp_drake.learning.cli_args import add_device_argument


def register(sub) -> None:
    p = sub.add_parser("simulate", help="simulate the station (arm holding its pose, dishes resting)")
    p.add_argument("--scenario", metavar="YAML", help="scenario file (default: diagrams/default.yaml)")
    p.add_argument("--scenario-name", metavar="NAME", default="default",
                   help="which scenario of the file (default: default)")
    p.add_argument("--meshcat", action="store_true",
                   help="serve the scene on Meshcat (localhost only) and keep it open at the end")
    p.add_argument("--record", metavar="OUT.html",
                   help="save a self-contained Meshcat recording (default: none)")
    p.add_argument("--duration", type=SECONDS, default=2.0, metavar="S", help="simulated seconds")
    p.add_argument("--images", metavar="DIR",
                   help="also save each camera's RGB and depth at the end (default: not saved)")
    p.add_argument("--json", metavar="OUT",
                   help="write the report as one JSON object (default: printed only)")
    p.add_argument("--prompt", metavar="FILE",
                   help="a demonstration (session or snapshots file): add perception and the planner, "
                        "and report the planner's decision on what the cameras see at the end "
                        "(default: none, the station alone)")
    p.add_argument("--checkpoint", metavar="DIR", default=None,
                   help="planner checkpoint for --prompt (default: models/ttp)")
    add_device_argument(p)
    p.set_defaults(run=run_simulate)

    d = sub.add_parser("diagram", help="write the station's system diagram as SVG (graphviz)")
    d.add_argument("--scenario", metavar="YAML", help="scenario file (default: diagrams/default.yaml)")
    d.add_argument("--scenario-name", metavar="NAME", default="default", help="which scenario of the file")
    d.add_argument("--out", metavar="FILE.svg", required=True, help="the SVG file to write")
    d.add_argument("--depth", type=int_in(0, 16), default=1, help="how many levels of subdiagrams to expand")
    d.set_defaults(run=run_diagram)


def run_simulate(args) -> int:
    import time

    import numpy as np
    from pydrake.systems.analysis import Simulator

    from ttp_drake.errors import UserError
    from ttp_drake.hardware.station import measured_start
    from ttp_drake.io import write_bytes_atomic, write_json_atomic, write_text_atomic
    from ttp_drake.outputs import check_outputs
    from ttp_drake.scenario import load_scenario
    from ttp_drake.station import (
        MakeStation,
        dish_poses,
        fix_commands,
        make_meshcat,
        meshcat_visualizer,
        station_dishes,
    )

    check_outputs({"--json": args.json, "--record": args.record},
                  {"--scenario": args.scenario, "--prompt": args.prompt, "--checkpoint": args.checkpoint})
    scenario = load_scenario(args.scenario, args.scenario_name)
    if args.images:
        from pathlib import Path

        check_outputs({f"--images {c.name}_{kind}.png": Path(args.images) / f"{c.name}_{kind}.png"
                       for c in scenario.cameras for kind in ("rgb", "depth")},
                      {"--scenario": args.scenario, "--prompt": args.prompt, "--checkpoint": args.checkpoint})
    if scenario.hardware and (args.meshcat or args.record):
        raise UserError("--meshcat/--record show the simulated plant; a hardware scenario has none")
    meshcat = make_meshcat() if (args.meshcat or args.record) else None
    t0 = time.perf_counter()
    if args.prompt:
        from ttp_drake.learning.evaluate import LearnedPolicy
        from ttp_drake.perception.demo import load_prompt
        from ttp_drake.planning import MakePlanningDiagram
        from ttp_drake.resources import TTP_CHECKPOINT

        prompt = load_prompt(args.prompt)
        policy = LearnedPolicy.load(args.checkpoint or TTP_CHECKPOINT, device=args.device)
        parts = MakePlanningDiagram(scenario, policy, prompt, meshcat)
        root, station = parts.diagram, parts.station
    else:
        root = station = MakeStation(scenario, meshcat)
    build_s = time.perf_counter() - t0
    sim = Simulator(root)
    root_ctx = sim.get_mutable_context()
    if args.prompt:
        root.GetInputPort("timestep").FixValue(root_ctx, [0])
    ctx = station.GetMyContextFromRoot(root_ctx)
    # The planning diagram exports the same input names. The real arm and hand hold where
    # they are measured (never moved to the scenario's start by a simulate).
    fix_commands(root, root_ctx, scenario, *(measured_start(station, ctx) if scenario.hardware else ()))
    if meshcat is not None:
        meshcat.SetCameraPose([-0.9, 1.4, 1.5], [0.45, 0.1, 0.45])
        if args.meshcat:
            print(f"Meshcat: {meshcat.web_url()}")
        if args.record:
            meshcat_visualizer(station).StartRecording()
    start = {} if scenario.hardware else dish_poses(station, root_ctx)
    t0 = time.perf_counter()
    if scenario.hardware:
        sim.set_target_realtime_rate(1.0)
    sim.AdvanceTo(args.duration)
    sim_s = time.perf_counter() - t0
    end = {} if scenario.hardware else dish_poses(station, root_ctx)
    report = {
        "scenario": str(args.scenario or "diagrams/default.yaml") + f"[{args.scenario_name}]",
        "duration_s": args.duration,
        "build_s": build_s,
        "wall_s": sim_s,
        "realtime_factor": args.duration / sim_s if sim_s > 0 else float("inf"),
        "dishes": [
            {"name": d.name, "category": d.category,
             "p_WO_start": start[d.name].translation().tolist(),
             "p_WO_end": end[d.name].translation().tolist(),
             "drift_m": float(np.linalg.norm(end[d.name].translation()
                                             - start[d.name].translation()))}
            for d in ([] if scenario.hardware else station_dishes(station))
        ],
        "dishwasher_q": station.GetOutputPort("dishwasher.state").Eval(ctx)[:3].tolist(),
        "panda_q": station.GetOutputPort("panda.position_measured").Eval(ctx).tolist(),
        "hand_width_m": float(station.GetOutputPort("hand.state").Eval(ctx)[0]),
    }
    if args.prompt:
        perceived = root.GetOutputPort("observation").Eval(root_ctx)
        decision = root.GetOutputPort("decision").Eval(root_ctx)
        report["perceived"] = sorted(d.category for d in perceived.observation.dishes)
        report["decision"] = str(decision.action)
        print(f"perceived: {', '.join(report['perceived']) or 'nothing'}")
        print(f"planner's next action: {decision.action}")
    if args.images:
        from pathlib import Path

        from ttp_drake.scene.images import depth_png, rgb_png

        for cam in scenario.cameras:
            rgb = station.GetOutputPort(f"{cam.name}.rgb_image").Eval(ctx)
            depth = station.GetOutputPort(f"{cam.name}.depth_image").Eval(ctx)
            write_bytes_atomic(Path(args.images) / f"{cam.name}_rgb.png", rgb_png(rgb))
            write_bytes_atomic(Path(args.images) / f"{cam.name}_depth.png", depth_png(depth))
        report["images"] = str(args.images)
    if args.record:
        vis = meshcat_visualizer(station)
        vis.StopRecording()
        vis.PublishRecording()
        write_text_atomic(args.record, meshcat.StaticHtml())
        report["record"] = str(args.record)
    for d in report["dishes"]:
        print(f"{d['name']:<20} drift {1000 * d['drift_m']:.2f} mm")
    print(f"simulated {args.duration:g} s in {sim_s:.2f} s (real-time factor "
          f"{report['realtime_factor']:.2f}); build {build_s:.2f} s")
    if args.json:
        write_json_atomic(args.json, report)
        print(f"report written to {args.json}")
    if args.record:
        print(f"recording written to {args.record}")
    if args.meshcat:
        try:
            input("Meshcat is serving the scene; press Enter to quit. ")
        except EOFError:
            pass
    return 0


def run_diagram(args) -> int:
    import shutil
    import subprocess

    from ttp_drake.errors import UserError
    from ttp_drake.io import write_bytes_atomic
    from ttp_drake.outputs import check_outputs
    from ttp_drake.scenario import load_scenario
    from ttp_drake.station import MakeStation

    check_outputs({"--out": args.out}, {"--scenario": args.scenario})
    dot = shutil.which("dot")
    if dot is None:
        raise UserError("graphviz's `dot` is not installed (Debian package graphviz; `make setup`)")
    scenario = load_scenario(args.scenario, args.scenario_name)
    if scenario.hardware:  # drawn offline: nothing connects to the robot or the cameras
        from ttp_drake.hardware.station import MakeHardwareStation

        station = MakeHardwareStation(scenario, offline=True)
    else:
        station = MakeStation(scenario)
    text = station.GetGraphvizString(max_depth=args.depth)
    done = subprocess.run([dot, "-Tsvg"], input=text.encode(), capture_output=True)
    if done.returncode != 0:
        from ttp_drake.errors import UserError

        raise UserError(f"graphviz dot failed: {done.stderr.decode().strip().splitlines()[-1:]}")
    svg = done.stdout
    write_bytes_atomic(args.out, svg)
    print(f"diagram written to {args.out}")
    return 0
