"""`kick`: a standing robot kicks a ball toward a direction, from its own noisy perception.

The ball is put at (X, Y) metres in the robot's pelvis-ground frame (x forward, y left),
optionally rolling; the robot sees it, plans and kicks, and the run waits until the ball rests.
"""
from __future__ import annotations

import argparse
from pathlib import Path

from sim.commands import CommandError, parse_floats
from sim.commands.common import add_common, check_record, write_json

KICKERS = ("omni", "keyframe")


def add_parser(subparsers) -> argparse.ArgumentParser:
    parser = subparsers.add_parser("kick", help="one kick from a standing robot",
                                   description=__doc__)
    add_kick_options(parser)
    parser.add_argument("--record", type=Path, metavar="FILE",
                        help="write a video (.mp4 or .gif) rendered headless")
    add_common(parser)
    return parser


def add_kick_options(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--ball", required=True, metavar="X,Y",
                        help="ball position (m) in the robot's pelvis-ground frame")
    parser.add_argument("--direction", required=True, metavar="DEG",
                        help="target direction (deg), 0 = forward, positive to the left")
    parser.add_argument("--distance", metavar="M", help="requested rolling distance (m)")
    parser.add_argument("--foot", choices=("auto", "left", "right"), default="auto")
    parser.add_argument("--ball-velocity", metavar="VX,VY", default="0,0",
                        help="the ball rolls at this velocity (m/s, robot frame) once seen")
    parser.add_argument("--kicker", choices=KICKERS, default="omni")
    parser.add_argument("--params", type=Path, metavar="FILE",
                        help="the kicker's parameter file (default configs/kick.yaml, or "
                             "configs/keyframe_kick.yaml with --kicker keyframe)")
    parser.add_argument("--no-noise", action="store_true", help="switch sensor noise off")
    parser.add_argument("--no-walk", action="store_true",
                        help="kick only from where the robot stands: no walk to a ball spot "
                             "when the kick cannot be done from here")


def trial_from_args(args: argparse.Namespace):
    from sim.kick_trial import KickTrial

    ball = parse_floats(args.ball, "--ball", (2,))
    (direction,) = parse_floats(args.direction, "--direction", (1,))
    distance = None
    if args.distance is not None:
        (distance,) = parse_floats(args.distance, "--distance", (1,))
        if distance <= 0:
            raise CommandError(f"--distance: expected a positive number of metres, got {distance}")
    velocity = parse_floats(args.ball_velocity, "--ball-velocity", (2,))
    if args.params is not None:  # a bad file is reported before the simulation starts
        from configs import load
        from configs.keyframe_schema import KeyframeKickSpec
        from configs.kick_schema import KickSpec

        load(KeyframeKickSpec if args.kicker == "keyframe" else KickSpec, args.params)
    check_record(getattr(args, "record", None))
    if args.kicker == "keyframe" and args.distance is not None:
        raise CommandError("--distance: the keyframe kick has one power (its motion); "
                           "use --kicker omni to ask for a distance")
    return KickTrial(ball_xy=tuple(ball), direction_deg=direction, distance_m=distance,
                     foot=args.foot, ball_velocity_xy=tuple(velocity), seed=args.seed,
                     gui=getattr(args, "gui", False), noise=not args.no_noise,
                     params_path=str(args.params) if args.params else None,
                     reposition=not args.no_walk, kicker=args.kicker,
                     record=str(args.record) if getattr(args, "record", None) else None)


def run(args: argparse.Namespace) -> int:
    from sim.kick_trial import run_kick_trial

    trial = trial_from_args(args)
    result = run_kick_trial(trial)
    print(f"kick toward {trial.direction_deg:g} deg, ball at ({trial.ball_xy[0]:.3f}, "
          f"{trial.ball_xy[1]:.3f}) m")
    if not result["kicked"]:
        print(f"  not kicked: {result['reason']}")
    elif result["kicker"] == "keyframe":
        prep = result["preparation"]
        print(f"  prepared in {prep['approaches']} approach(es), walking {prep['walk_s']:.1f} s; "
              f"foot {result['foot']}, contact {result['contact_time_s']:.2f} s after the decision")
    else:
        walk = result["reposition"]
        if walk["walks"]:
            why = (f"refused from where it stood ({walk['first_refusal'][:120]}...)"
                   if walk["first_refusal"] else "a far kick, from its ball spot")
            print(f"  {why}: walked {walk['walk_m']:.3f} m in {walk['walk_s']:.1f} s "
                  f"({walk['walks']} walk(s)) first")
        print(f"  foot {result['foot']} (footOrientation {result['foot_orientation_deg']} deg), "
              f"contact {result['contact_time_s']:.2f} s after the command")
    where = "is still rolling at the timeout, at" if result["timed_out"] else "rests at"
    print(f"  ball {where} ({result['ball_rest_m'][0]:.3f}, {result['ball_rest_m'][1]:.3f}) m: "
          f"{result['distance_m']:.2f} m toward {result['resulting_direction_deg']} deg "
          f"(error {result['error_deg']} deg); fell: {'yes' if result['fell'] else 'no'}")
    write_json(args.json, result)
    return 0 if result["kicked"] or result["reason"] else 1
