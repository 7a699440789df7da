"""Agents stepped in a worker process, so that a match's agents think on both cores.

The physics of a match runs in the main process and, in the exact game, cannot overlap with
the agents' cycle (an agent's Action is applied in the physics step that follows its
Perception; `Simulation.pipelined` trades that for speed). What can run at once are the agents
themselves: each is independent of the others within a cycle (they talk
only through `say`, delivered after the cycle). An :class:`AgentHost` is a worker process
holding some of the agents; every cycle the simulation sends it their Perceptions, steps the
agents it keeps at home meanwhile, and collects the Actions. The result is the same, to the
bit, as stepping every agent in the main process: each agent gets the same Perceptions in the
same order, and no agent draws random numbers (the sensor noise is drawn in `sim/`).

In the main process a hosted agent is a :class:`RemoteAgent`: it has no ``step`` of its own
here, and mirrors what the match reads of an agent (the kick records of its decision, its
stage times and decision errors).
"""
from __future__ import annotations

import logging
import multiprocessing
import signal
import traceback
from dataclasses import dataclass, field
from typing import Any, Callable

import numpy as np

from agent.agent import StageTimes
from agent.interface import Action, FootForce, Perception, SeenPlayer, Vision

log = logging.getLogger(__name__)

AgentFactory = Callable[..., Any]

STOP_TIMEOUT_S = 10.0  # how long closing waits for the worker's last answer and its exit


@dataclass
class MirroredDecision:
    """What the match's judge reads of a hosted agent's decision: its kick records."""

    kicks: list = field(default_factory=list)


@dataclass
class RemoteAgent:
    """A hosted agent as the main process sees it (see the module docstring)."""

    host: "AgentHost"
    key: int
    decision: MirroredDecision = field(default_factory=MirroredDecision)
    times: StageTimes = field(default_factory=StageTimes)
    decision_errors: int = 0


@dataclass
class Reply:
    """One hosted agent's answer to a Perception: its Action (None when it raised), the
    exception's traceback if it did, and its decision's kick records when they changed."""

    action: Action | None
    error: str | None = None
    kicks: list | None = None


class AgentHostError(RuntimeError):
    """The worker process holding agents failed (it died, or could not build them)."""


class AgentHost:
    """A worker process holding agents built there by `factory(*args)` for each key."""

    def __init__(self, builds: dict[int, tuple[AgentFactory, tuple]], name: str = "agents") -> None:
        context = multiprocessing.get_context("spawn")  # no fork of a PyBullet client
        self._conn, child = context.Pipe()
        self.process = context.Process(target=_serve, args=(child, builds, _log_level()),
                                       name=name, daemon=True)
        self.process.start()
        child.close()
        self.agents = {key: RemoteAgent(self, key) for key in builds}
        self._ready = False
        self._outstanding = False  # a step sent whose replies are not read yet

    def send(self, perceptions: dict[int, Perception]) -> None:
        """Start one cycle of the agents whose Perceptions are given (keyed as built)."""
        self._wait_ready()
        try:
            self._conn.send(("step", {key: pack(p) for key, p in perceptions.items()}))
        except OSError:  # a broken pipe: the process is gone
            raise self._exited() from None
        self._outstanding = True

    def receive(self) -> dict[int, Reply]:
        """The replies to the last :meth:`send`; kick records are mirrored on the way."""
        replies = self._recv("replies")
        self._outstanding = False
        for key, reply in replies.items():
            if reply.kicks is not None:
                _update_in_place(self.agents[key].decision.kicks, reply.kicks)
        return replies

    def close(self) -> None:
        """Fetch the agents' stage times and error counts, then stop the process (whatever
        state it is in: a failed worker is only warned about, a hung one terminated)."""
        try:
            if self.process.is_alive():
                self._wait_ready()
                if self._outstanding:  # interrupted between send and receive
                    self.receive()
                self._conn.send(("stats", None))
                if not self._conn.poll(STOP_TIMEOUT_S):
                    raise AgentHostError(f"the agent process {self.process.name} did not answer "
                                         f"within {STOP_TIMEOUT_S:g} s")
                for key, (times, errors) in self._recv("stats").items():
                    self.agents[key].times, self.agents[key].decision_errors = times, errors
                self._conn.send(("stop", None))
        except (AgentHostError, OSError) as error:
            log.warning("%s (its agents' stage times are lost)", error)
        finally:
            self._conn.close()
            self.process.join(timeout=STOP_TIMEOUT_S)
            if self.process.is_alive():
                self.process.terminate()
                self.process.join()

    def _wait_ready(self) -> None:
        if not self._ready:
            self._recv("ready")
            self._ready = True

    def _exited(self) -> AgentHostError:
        self.process.join(timeout=STOP_TIMEOUT_S)
        return AgentHostError(f"the agent process {self.process.name} exited "
                              f"(exit code {self.process.exitcode})")

    def _recv(self, expected: str):
        try:
            kind, payload = self._conn.recv()
        except (EOFError, OSError):
            raise self._exited() from None
        if kind == "failed":
            raise AgentHostError(f"the agent process {self.process.name} failed:\n{payload}")
        if kind != expected:
            raise AgentHostError(f"the agent process {self.process.name} sent {kind!r}, "
                                 f"{expected!r} expected")
        return payload


def _update_in_place(mirror: list, records: list) -> None:
    """Bring the mirrored records up to date keeping their identity (the judge holds on to
    the record of a pass it watches and reads its outcome later)."""
    for old, new in zip(mirror, records):
        old.__dict__.update(new.__dict__)
    mirror.extend(records[len(mirror):])


def _log_level() -> int:
    return logging.getLogger().getEffectiveLevel()


def _serve(conn, builds: dict[int, tuple[AgentFactory, tuple]], log_level: int) -> None:
    """The worker: build the agents, then answer step / stats / stop messages. Ctrl-C is the
    main process's to handle (it stops this one); anything that goes wrong here is sent back
    with its traceback."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    logging.basicConfig(level=log_level, format="%(levelname)s %(name)s: %(message)s")
    try:
        agents = {key: factory(*args) for key, (factory, args) in builds.items()}
        conn.send(("ready", None))
        sent_kicks: dict[int, tuple] = {}
        while True:
            try:
                kind, payload = conn.recv()
            except EOFError:  # the main process is gone
                return
            if kind == "step":
                conn.send(("replies", {key: _step(agents[key], unpack(packed), key, sent_kicks)
                                       for key, packed in payload.items()}))
            elif kind == "stats":
                conn.send(("stats", {key: (agent.times, agent.decision_errors)
                                     for key, agent in agents.items()}))
            else:
                return
    except Exception:
        try:
            conn.send(("failed", traceback.format_exc()))
        except OSError:
            pass


def _step(agent, perception: Perception, key: int, sent_kicks: dict[int, tuple]) -> Reply:
    try:
        action, error = agent.step(perception), None
    except Exception:  # as in Simulation._act: the player holds its targets, the game goes on
        action, error = None, traceback.format_exc()
    kicks = _kick_records(agent)
    state = tuple((r.finished_s, r.kicked, r.dropped) for r in kicks)
    if state == sent_kicks.get(key, ()):
        return Reply(action, error)
    sent_kicks[key] = state
    return Reply(action, error, list(kicks))


def _kick_records(agent) -> list:
    decision = getattr(agent, "decision", None)
    decision = getattr(decision, "inner", decision)
    return list(getattr(decision, "kicks", ()))


# --- the Perception on the wire -----------------------------------------------------------------
# Pickled as it is, a Perception with vision costs ~190 us to pickle (a dozen small arrays, one
# per seen line end): a millisecond a cycle on the way to and from the worker. Packed, its
# floats travel as two byte strings, restored exactly (float64 bytes).


def pack(perception: Perception | None):
    """A Perception as a tuple of plain values and float64 bytes; :func:`unpack` restores it
    exactly. Anything of another shape travels as it is."""
    p = perception
    if not isinstance(p, Perception):
        return p
    arrays = (p.joint_angles, p.joint_rates, p.gyro_radps, p.accelerometer_mps2,
              p.left_foot.force_n, p.left_foot.centre_m, p.right_foot.force_n, p.right_foot.centre_m)
    if not _plain(arrays):
        return p
    return ("perception", p.time_s, tuple(len(a) for a in arrays),
            np.concatenate(arrays).tobytes(), _pack_vision(p.vision), p.game, p.heard)


def unpack(packed):
    if not (isinstance(packed, tuple) and packed and packed[0] == "perception"):
        return packed
    _, time_s, lengths, data, vision, game, heard = packed
    values = np.frombuffer(data, dtype=np.float64).copy()
    a = np.split(values, np.cumsum(lengths)[:-1])
    return Perception(time_s, a[0], a[1], a[2], a[3], FootForce(a[4], a[5]), FootForce(a[6], a[7]),
                      _unpack_vision(vision), game, heard)


def _plain(arrays) -> bool:
    return all(isinstance(a, np.ndarray) and a.dtype == np.float64 and a.ndim == 1 for a in arrays)


def _pack_vision(v: Vision | None):
    if v is None:
        return None
    rows = (([] if v.ball is None else [v.ball]) + list(v.landmarks.values())
            + [end for line in v.lines for end in line]
            + [part for seen in v.players for part in seen.parts.values()])
    if not _plain(rows) or any(len(r) != 3 for r in rows):
        return v
    layout = (v.time_s, v.ball is not None, tuple(v.landmarks), len(v.lines),
              tuple((seen.team, seen.number, tuple(seen.parts)) for seen in v.players))
    return ("vision", layout, np.concatenate(rows).tobytes() if rows else b"")


def _unpack_vision(packed) -> Vision | None:
    if not (isinstance(packed, tuple) and packed and packed[0] == "vision"):
        return packed
    (time_s, has_ball, landmark_names, line_count, players), data = packed[1], packed[2]
    rows = iter(np.frombuffer(data, dtype=np.float64).reshape(-1, 3).copy())
    ball = next(rows) if has_ball else None
    landmarks = {name: next(rows) for name in landmark_names}
    lines = [(next(rows), next(rows)) for _ in range(line_count)]
    seen = [SeenPlayer(team, number, {part: next(rows) for part in parts})
            for team, number, parts in players]
    return Vision(time_s, ball, landmarks, lines, seen)
