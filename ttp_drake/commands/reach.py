"""`ttp-drake reach`: the workcell audit (`ttp_drake.manipulation.reach`), printed, as JSON and
as a top view."""

from __future__ import annotations

from ttp_drake.cli_types import float_in, int_in


def register(sub) -> None:
    p = sub.add_parser(
        "reach", help="audit which places of the workcell the arm reaches with collision-free postures",
        description="For each set of places the episode needs (counter spawn cells, each rack's "
                    "placement candidates per category, the door handle over its pull and its "
                    "lift, the push that shuts it, the rack handles over their travel, the sink "
                    "drop): the fraction with a collision-free "
                    "IK solution for the pose and its approach. Target: 1.0 for every set.")
    p.add_argument("--spacing", type=float_in(0.01, 0.5, lo_open=False), default=0.05, metavar="M",
                   help="counter grid spacing in metres (default: 0.05)")
    p.add_argument("--steps", type=int_in(2, 50), default=7, metavar="N",
                   help="door angles and rack positions checked per handle (default: 7)")
    p.add_argument("--stride", type=int_in(1, 50), default=1, metavar="K",
                   help="check every K-th rack candidate (default: 1, all)")
    p.add_argument("--json", metavar="OUT",
                   help="write every set, place by place, as JSON (default: printed only)")
    p.add_argument("--plot", metavar="OUT.png", help="write a top view coloured by reach (default: none)")
    p.set_defaults(run=run)


def run(args) -> int:
    from ttp_drake.io import write_json_atomic
    from ttp_drake.manipulation import reach


    def line(s: reach.ReachSet) -> None:
        missed = s.missed()
        tail = f"  missed: {', '.join(missed[:4])}{' ...' if len(missed) > 4 else ''}" if missed else ""
        print(f"  {s.name:38s} {s.fraction:6.3f}  ({sum(s.reached)}/{len(s.reached)}){tail}", flush=True)

    print("reach audit: collision-free IK for every place the episode needs")
    sets = reach.audit(args.spacing, args.steps, progress=line, candidate_stride=args.stride)
    worst = min(s.fraction for s in sets)
    print(f"lowest fraction: {worst:.3f} (target 1.0 for every set)")
    if args.json:
        write_json_atomic(args.json, {"spacing_m": args.spacing, "steps": args.steps,
                                      "candidate_stride": args.stride, "sets": [
            {"name": s.name, "fraction": s.fraction, "missed": s.missed(),
             "places": [{"label": lab, "p_W": list(p), "reached": ok}
                        for lab, p, ok in zip(s.labels, s.points_W, s.reached)]} for s in sets]})
        print(f"report written to {args.json}")
    if args.plot:
        reach.plot_top_view(sets, args.plot)
        print(f"top view written to {args.plot}")
    return 0
