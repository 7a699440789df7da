"""`match`: two teams on a pitch, headless by default (also what `run_agent.py` alone runs)."""
from __future__ import annotations

import argparse
from pathlib import Path

from sim.commands import CommandError
from sim.commands.common import (add_common, check_record, positive_float, positive_int,
                                 write_json)
from sim.match import MATCH_CONFIG, SIM_CONFIG, MatchSettings, play


def add_parser(subparsers) -> argparse.ArgumentParser:
    parser = subparsers.add_parser("match", help="play a match (the default command)",
                                   description=__doc__)
    add_options(parser)
    return parser


def add_options(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--field", default=None, help="field preset in configs/field/ "
                        "(spl, sim3d) or a YAML file; default from configs/match.yaml")
    parser.add_argument("--team-size", type=positive_int, default=None,
                        help="players per team (default from configs/match.yaml)")
    parser.add_argument("--halves", type=positive_int, default=None,
                        help="number of halves (default from configs/match.yaml referee)")
    parser.add_argument("--half-duration", type=positive_float, default=None, metavar="S",
                        help="game time per half, seconds (default from configs/match.yaml)")
    parser.add_argument("--duration", type=positive_float, default=None,
                        help="stop after this much game time, seconds (default: the whole match)")
    parser.add_argument("--opponent", choices=("omni", "keyframe"), default=None,
                        help="the second team's kick (default from configs/match.yaml)")
    parser.add_argument("--record", type=Path, metavar="FILE",
                        help="write a video (.mp4 or .gif) rendered headless")
    parser.add_argument("--sim-config", type=Path, default=SIM_CONFIG, metavar="FILE",
                        help="physics and sensor settings (default configs/sim.yaml)")
    parser.add_argument("--params", type=Path, metavar="FILE",
                        help="the agents' kick parameter file (default configs/kick.yaml), "
                             "e.g. one written by optimize kick")
    parser.add_argument("--agent-processes", type=positive_int, default=None, metavar="N",
                        help="processes stepping the agents, this one included (default from "
                             "configs/match.yaml; 1: all in this one; the game is the same)")
    parser.add_argument("--pipelined", action=argparse.BooleanOptionalAction, default=None,
                        help="the physics runs while the agents think, each Action acting one "
                             "cycle (20 ms) late: faster, and not the same game (default from "
                             "configs/match.yaml)")
    parser.add_argument("--match-config", type=Path, default=MATCH_CONFIG, metavar="FILE",
                        help="match settings (default configs/match.yaml)")
    add_common(parser)


def run(args: argparse.Namespace) -> int:
    from configs import load, preset_path
    from configs.schema import MatchSpec, SimSpec

    defaults = load(MatchSpec, args.match_config)
    load(SimSpec, args.sim_config)
    if args.params is not None:  # a bad file is reported before the simulation starts
        from configs.kick_schema import KickSpec

        load(KickSpec, args.params)
    preset_path("field", args.field or defaults.field)
    settings = MatchSettings(
        field=args.field or defaults.field, team_size=args.team_size or defaults.team_size,
        duration_s=args.duration, halves=args.halves, half_duration_s=args.half_duration,
        seed=args.seed, gui=args.gui,
        record=args.record, sim_config=args.sim_config, match_config=args.match_config,
        opponent=args.opponent, params=args.params, agent_processes=args.agent_processes,
        pipelined=args.pipelined)
    check_record(settings.record)
    processes = settings.agent_processes or defaults.agent_processes
    if (defaults.pipelined if settings.pipelined is None else settings.pipelined) and processes < 2:
        raise CommandError(f"--pipelined: the agents run in worker processes, so "
                           f"--agent-processes must be at least 2, got {processes}")
    if settings.team_size > len(defaults.formation):
        raise CommandError(f"--team-size: at most {len(defaults.formation)} players per team "
                           f"(the formation in {args.match_config} has that many slots)")
    halves = settings.halves or defaults.referee.halves
    half_s = settings.half_duration_s or defaults.referee.half_duration_s
    kickers = (defaults.kickers[0], settings.opponent or defaults.kickers[1])
    print(f"match: {settings.team_size} vs {settings.team_size} on '{settings.field}', "
          f"{halves} x {half_s:g} s" + (f" (stopping at {settings.duration_s:g} s)"
                                        if settings.duration_s else "")
          + f", {kickers[0]} vs {kickers[1]} kicks, seed {settings.seed}")
    result = play(settings)
    s = result["summary"]
    print(f"final score {s['score']['left']}-{s['score']['right']}  goals {s['goals']}  "
          f"passes {s['passes_completed']}/{s['passes_attempted']} completed  shots {s['shots']}  "
          f"falls {s['falls']}  max torso tilt {s['max_torso_tilt_deg']:.2f} deg  "
          f"errors {s['errors']}  rtf {s['rtf']:.2f}")
    write_json(args.json, result)
    return 0
