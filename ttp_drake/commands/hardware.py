"""`ttp-drake hardware check`: the robot, the hand and the cameras of a hardware scenario."""

from __future__ import annotations


def register(sub) -> None:
    p = sub.add_parser("hardware", help="the real robot and cameras (a scenario with hardware: true)")
    hw = p.add_subparsers(dest="hardware_command", required=True, metavar="SUBCOMMAND")
    c = hw.add_parser("check", help="connect and report robot, hand and cameras; moves nothing "
                                    "without --move-home")
    c.add_argument("--scenario", metavar="YAML", required=True, help="a hardware scenario file")
    c.add_argument("--scenario-name", metavar="NAME", default="default", help="which scenario of the file")
    c.add_argument("--json", metavar="OUT",
                   help="also write the report as one JSON object (default: printed only)")
    c.add_argument("--move-home", action="store_true",
                   help="move the arm to the scenario's panda.q0 (checked by the envelope, at "
                        "driver.motion_factors.home of the dynamics factor)")
    c.add_argument("--recover", action="store_true",
                   help="call franky's recover_from_errors if the robot reports errors")
    c.set_defaults(run=run_check)


def run_check(args) -> int:
    from ttp_drake.errors import UserError
    from ttp_drake.hardware.check import print_report, run_check
    from ttp_drake.io import write_json_atomic
    from ttp_drake.scenario import load_scenario

    scenario = load_scenario(args.scenario, args.scenario_name)
    if not scenario.hardware:
        raise UserError(f"{args.scenario}[{args.scenario_name}]: hardware: false: not a hardware scenario")
    if scenario.driver.interface == "lcm" and (args.move_home or args.recover):
        flag = "--move-home" if args.move_home else "--recover"
        raise UserError(f"{args.scenario}[{args.scenario_name}]: driver.interface: lcm: "
                        f"{flag} is drake-franka-driver's to do there")
    report = run_check(scenario, move_home=args.move_home, recover=args.recover)
    print_report(report)
    if args.json:
        write_json_atomic(args.json, report)
        print(f"report written to {args.json}")
    return 0 if report["ok"] else 1
