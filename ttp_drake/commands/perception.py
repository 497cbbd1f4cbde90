"""`ttp-drake calibrate` (real-to-sim maps from corresponding points) and `ttp-drake perceive`
(the station's cameras -> detections and tokens, printed)."""

from __future__ import annotations

import argparse


def register(sub) -> None:
    c = sub.add_parser(
        "calibrate", help="fit the real-to-sim maps of the work areas from corresponding points",
        description="Fits, per work area, X_sim = A X_hw (scale and offset per horizontal axis, "
                    "least squares, docs/paper.md §4) and keeps the height look-up table; prints "
                    "each area's residuals and writes the maps as YAML.",
        formatter_class=argparse.RawDescriptionHelpFormatter,
        epilog="points file (YAML), per area hardware and simulation (x, y) pairs in metres:\n"
               "  areas:\n"
               "    counter:\n"
               "      hw: [[0.41, 0.52], [0.93, 0.50], [0.40, 1.10]]\n"
               "      sim: [[-0.40, 0.35], [0.70, 0.33], [-0.42, 1.10]]\n"
               "      heights: [{hw: 0.02, sim: 0.45}]\n")
    c.add_argument("--points", required=True, metavar="FILE", help="corresponding points (YAML)")
    c.add_argument("--out", required=True, metavar="FILE", help="where to write the maps (YAML)")
    c.set_defaults(run=run_calibrate)

    p = sub.add_parser("perceive", help="render the station's cameras once and print what perception sees")
    p.add_argument("--scenario", metavar="YAML", help="scenario file (default: diagrams/default.yaml)")
    p.add_argument("--scenario-name", metavar="NAME", default="default", help="which scenario of the file")
    p.add_argument("--maps", metavar="FILE", help="real-to-sim maps (default: identity, as in simulation)")
    p.add_argument("--snapshot", metavar="FILE",
                   help="append what was seen to a snapshots file (a demonstration, one snapshot per "
                        "step of a person's loading; `simulate --prompt FILE` reads it; default: none)")
    p.add_argument("--json", metavar="OUT",
                   help="write the detections as one JSON object (default: printed only)")
    p.set_defaults(run=run_perceive)


def run_calibrate(args) -> int:
    from ttp_drake.outputs import check_outputs
    from ttp_drake.perception import real2sim

    check_outputs({"--out": args.out}, {"--points": args.points})
    maps, residuals = real2sim.calibrate(real2sim.load_points(args.points))
    for r in residuals:
        A = maps.areas[r.area].A
        print(f"{r.area}: {r.points} points, residual rms {1000 * r.rms_m:.2f} mm, "
              f"max {1000 * r.max_m:.2f} mm; "
              f"scale ({A[0][0]:.5f}, {A[1][1]:.5f}), offset ({A[0][2]:+.4f}, {A[1][2]:+.4f}) m")
    maps.save(args.out)
    print(f"maps written to {args.out}")
    return 0


def run_perceive(args) -> int:
    import time

    from pydrake.systems.framework import DiagramBuilder

    from ttp_drake.io import write_json_atomic
    from ttp_drake.outputs import check_outputs
    from ttp_drake.perception.real2sim import Real2SimMaps
    from ttp_drake.scenario import load_scenario
    from ttp_drake.station import MakeStation, fix_commands
    from ttp_drake.systems.perception import add_perception

    check_outputs({"--json": args.json, "--snapshot": args.snapshot},
                  {"--scenario": args.scenario, "--maps": args.maps})
    check_outputs({"--json": args.json}, {"--snapshot": args.snapshot})
    scenario = load_scenario(args.scenario, args.scenario_name)
    maps = Real2SimMaps.load(args.maps) if args.maps else None
    b = DiagramBuilder()
    station = b.AddSystem(MakeStation(scenario))
    ps = add_perception(b, station, scenario.cameras, maps)
    diagram = b.Build()
    ctx = diagram.CreateDefaultContext()
    fix_commands(station, station.GetMyContextFromRoot(ctx), scenario)
    t0 = time.perf_counter()
    perceived = ps.tokenizer.GetOutputPort("observation").Eval(ps.tokenizer.GetMyContextFromRoot(ctx))
    seconds = time.perf_counter() - t0
    result = ps.segmenter.GetOutputPort("detections").Eval(ps.segmenter.GetMyContextFromRoot(ctx))
    for i, d in enumerate(result.detections):
        why = f"  ({d.reason})" if d.reason else ""
        print(f"[{i}] {d.category:12s} {d.area:8s} p_WO = ({d.pose_W[0]:+.3f}, {d.pose_W[1]:+.3f}, "
              f"{d.pose_W[2]:+.3f}) m, {d.points} points{why}")
    for r in result.rejected:
        print(f"rejected in {r.area}: {r.points} points, {r.reason}")
    for d, why in perceived.left_out:
        print(f"not a token: {d.category} in {d.area}: {why}")
    o = perceived.observation
    print(f"door {'open' if o.door_open else 'closed'}, top rack {'out' if o.rack_out['top'] else 'in'}, "
          f"bottom rack {'out' if o.rack_out['bottom'] else 'in'}; {len(o.dishes)} dish tokens; "
          f"first evaluation (includes the first render) {seconds:.2f} s")
    if args.snapshot:
        from pathlib import Path

        from ttp_drake.outputs import writer_lock
        from ttp_drake.perception.demo import load_snapshots, save_snapshots, snapshot_from_perceived

        with writer_lock(args.snapshot):  # read, append, write: one perceive at a time
            old = load_snapshots(args.snapshot, min_count=0) if Path(args.snapshot).exists() else []
            save_snapshots(args.snapshot, old + [snapshot_from_perceived(perceived)])
        print(f"snapshot {len(old)} appended to {args.snapshot}")
    if args.json:
        write_json_atomic(args.json, {
            "detections": [{"category": d.category, "area": d.area, "pose_W": [float(v) for v in d.pose_W],
                            "points": d.points, "reason": d.reason} for d in result.detections],
            "rejected": [{"area": r.area, "points": r.points, "reason": r.reason} for r in result.rejected],
            "door_open": o.door_open, "rack_out": o.rack_out})
        print(f"report written to {args.json}")
    return 0
