"""`bench pass`: the pass drill. A passer stands with the ball 0.2 m ahead; a teammate stands
1, 2 or 3 m away at -90 to 90 degrees (30 degree steps) from the passer's heading and only
talks. The passer's decision layer (`agent.soccer_decision`) chooses what to do with the ball
and plays it; success = the ball, once rolling, passes within `pass_success_m` of the receiver
(ground truth). A kick that is refused or given up without touching the ball leaves the
decision layer to play the ball again within the trial's timeout; the first kick played is
judged. Settings: configs/match.yaml `pass_drill`, `pass_success_m`. Omnidirectional and
keyframe passers on the same trials.
"""
from __future__ import annotations

import argparse
import math
from dataclasses import dataclass

import numpy as np

from configs import load, preset_path
from configs.schema import FieldSpec, MatchSpec, SimSpec
from configs.soccer_schema import SoccerSpec
from sim.commands.common import add_common, positive_int, write_json
from sim.kick_trial import kick_contact, leg_links
from sim.parallel import run_many

KICKERS = ("omni", "keyframe")


def add_parser(subparsers) -> argparse.ArgumentParser:
    parser = subparsers.add_parser("pass", help="pass drill: 1-3 m, -90..90 deg, omni vs keyframe",
                                   description=__doc__)
    parser.add_argument("--workers", type=positive_int, default=2)
    parser.add_argument("--kickers", default="both", help="omni, keyframe, both (default) or omni,keyframe")
    add_common(parser, gui=False)
    return parser


@dataclass
class PassTrial:
    kicker: str
    distance_m: float
    angle_deg: float
    seed: int


def run_pass_trial(trial: PassTrial) -> dict:
    from agent.agent import Agent
    from agent.soccer_decision import SoccerDecision, StandAndTalk
    from behaviors.walk.library import FallGuard
    from sim.match import MATCH_CONFIG, SIM_CONFIG, SOCCER_CONFIG, load_agent_config
    from sim.match_events import PlayJudge
    from sim.nao_urdf import load_body
    from sim.referee import Referee
    from sim.simulation import Simulation

    sim_spec, match_spec = load(SimSpec, SIM_CONFIG), load(MatchSpec, MATCH_CONFIG)
    soccer, drill = load(SoccerSpec, SOCCER_CONFIG), match_spec.pass_drill
    field = load(FieldSpec, preset_path("field", drill.field))
    config = load_agent_config(sim_spec)
    simulation = Simulation(field, sim_spec, load_body(),
                            Referee(field, sim_spec.ball.radius, drill.timeout_s + 1.0),
                            seed=trial.seed)
    passer_pose = tuple(drill.passer_pose)
    a = math.radians(trial.angle_deg)
    receiver_xy = (passer_pose[0] + trial.distance_m * math.cos(a + passer_pose[2]),
                   passer_pose[1] + trial.distance_m * math.sin(a + passer_pose[2]))
    receiver_pose = (*receiver_xy, math.atan2(passer_pose[1] - receiver_xy[1],
                                              passer_pose[0] - receiver_xy[0]))
    stand = config.stand.posture_rad
    passer = SoccerDecision(soccer, 2, passer_pose, trial.kicker, config.kick_spec().reposition,
                            config.keyframe_kick_spec(), placed=True)
    simulation.add_player("blue", 2, "left", passer_pose, stand,
                          Agent(config, decision=FallGuard(passer)))
    simulation.add_player("blue", 3, "left", receiver_pose, stand,
                          Agent(config, decision=StandAndTalk(receiver_pose, soccer.say_every_s)))
    simulation.world.place_ball((passer_pose[0] + drill.ball_ahead_m * math.cos(passer_pose[2]),
                                 passer_pose[1] + drill.ball_ahead_m * math.sin(passer_pose[2])))
    judge = PlayJudge(match_spec.pass_success_m, match_spec.pass_watch_s, match_spec.rolling_mps)
    robot = simulation.players[0].robot
    contact = simulation.world.watch_contact(simulation.world.ball_id, robot.id)
    touches = []  # (cycle, time s, links) of the cycles in which the passer touched the ball
    while simulation.world.time_s < drill.timeout_s and not _trial_over(passer, judge):
        simulation.step()
        touch = contact.take()
        if touch is not None:
            touches.append((simulation.cycle, *touch))
        judge.update(simulation)
    played = [k for k in passer.kicks if k.kicked]
    first = played[0] if played else (passer.kicks[0] if passer.kicks else None)
    completed = bool(judge.completed)
    result = {"kicker": trial.kicker, "distance_m": trial.distance_m, "angle_deg": trial.angle_deg,
              "seed": trial.seed, "decision": first.kind if first else None,
              "reason": first.reason if first else None,
              "passed": bool(judge.attempted), "completed": completed,
              "attempts": len(passer.kicks),
              "nearest_m": (round(judge.attempted[0].nearest_m, 3) if judge.attempted else None),
              # from the trial's start to the first touch by the kicking leg after the kick
              # played was asked for (a touch by the walk to the ball before it does not
              # count; sim/kick_trial.py kick_contact); any link's if its foot is not known
              "time_to_kick_s": (kick_contact(touches, 0.0, played[0].requested_s,
                                              leg_links(robot, played[0].foot))[0]
                                 if played else None),
              "fell": simulation.players[0].falls > 0}
    simulation.close()
    return result


def _trial_over(passer, judge) -> bool:
    """The first kick played is over: a pass once judged, anything else once finished. A kick
    refused (not played) leaves the ball where it was, and the decision layer plays it again."""
    played = [k for k in passer.kicks if k.kicked]
    if not played:
        return False
    if played[0].kind != "pass":
        return True
    return all(w.judged for w in judge.passes if w.record is played[0])


def run_job(job: dict) -> dict:
    return run_pass_trial(PassTrial(**job))


def summarise(results: list[dict]) -> dict:
    summary = {}
    for kicker in KICKERS:
        mine = [r for r in results if r["kicker"] == kicker]
        if not mine:
            continue
        times = [r["time_to_kick_s"] for r in mine if r["time_to_kick_s"] is not None]
        summary[f"{kicker}_success_rate"] = round(sum(r["completed"] for r in mine) / len(mine), 3)
        summary[f"{kicker}_mean_time_to_kick_s"] = round(float(np.mean(times)), 3) if times else None
        summary[f"{kicker}_falls"] = sum(r["fell"] for r in mine)
        summary[f"{kicker}_passes_chosen"] = sum(r["decision"] == "pass" for r in mine)
        summary[f"{kicker}_trials"] = len(mine)
    return summary


def run(args: argparse.Namespace) -> int:
    from sim.commands import CommandError

    from sim.match import MATCH_CONFIG

    drill = load(MatchSpec, MATCH_CONFIG).pass_drill
    kickers = (list(KICKERS) if args.kickers.strip() == "both"
               else [k.strip() for k in args.kickers.split(",") if k.strip()])
    if not kickers or any(k not in KICKERS for k in kickers):
        raise CommandError(f"--kickers: expected omni, keyframe or both, got {args.kickers!r}")
    jobs = [{"kicker": k, "distance_m": d, "angle_deg": a, "seed": args.seed * 1000 + i}
            for i, (d, a) in enumerate((d, a) for d in drill.distances_m for a in drill.angles_deg)
            for k in kickers]
    results = run_many(run_job, jobs, args.workers, progress="passes")
    print("distance | angle | " + " | ".join(f"{k:^24}" for k in kickers))
    for d in drill.distances_m:
        for a in drill.angles_deg:
            cells = []
            for k in kickers:
                r = next(r for r in results if r["kicker"] == k and r["distance_m"] == d and r["angle_deg"] == a)
                t = "-" if r["time_to_kick_s"] is None else f"{r['time_to_kick_s']:.1f} s"
                cells.append(f"{'ok' if r['completed'] else 'miss':4} {r['decision'] or '-':7} {t:>7}")
            print(f"{d:8.1f} | {a:5.0f} | " + " | ".join(f"{c:24}" for c in cells))
    summary = summarise(results)
    print("  ".join(f"{k} {v}" for k, v in summary.items()))
    write_json(args.json, {"benchmark": "pass", "seed": args.seed, "drill": drill.model_dump(),
                           "summary": summary, "trials": results})
    return 0
