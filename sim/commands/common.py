"""Options and output shared by the subcommands: --seed, --gui, --json, and the JSON writer."""
from __future__ import annotations

import argparse
import json
import math
from pathlib import Path

import numpy as np


def add_common(parser: argparse.ArgumentParser, gui: bool = True, plot: bool = False) -> None:
    parser.add_argument("--seed", type=int, default=0, help="random seed (default 0)")
    parser.add_argument("--json", type=Path, metavar="FILE", help="write results as JSON")
    if gui:
        parser.add_argument("--gui", action="store_true", help="open the PyBullet viewer")
    if plot:
        parser.add_argument("--plot", type=Path, metavar="FILE", help="write a PNG plot")


def _plain(value):
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, (np.floating, np.integer)):
        return value.item()
    raise TypeError(f"not JSON serialisable: {type(value).__name__}")


def write_json(path: Path | None, data: dict) -> None:
    if path is None:
        return
    path = Path(path)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(json.dumps(data, indent=2, default=_plain) + "\n")
    except OSError as exc:
        from sim.commands import CommandError

        raise CommandError(f"--json: cannot write {path}: {exc.strerror or exc}") from None
    print(f"wrote {path}")


VIDEO_SUFFIXES = (".mp4", ".gif")


def check_record(path: Path | None) -> None:
    """A --record file must be a video type the recorder writes."""
    if path is not None and Path(path).suffix.lower() not in VIDEO_SUFFIXES:
        from sim.commands import CommandError

        raise CommandError(f"--record: expected a .mp4 or .gif file, got {path}")


def int_at_least(minimum: int):
    """An argparse type: a whole number of at least `minimum`."""

    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected a whole number, got {text!r}") from None
        if value < minimum:
            raise argparse.ArgumentTypeError(f"expected a number of at least {minimum}, got {value}")
        return value

    return parse


positive_int = int_at_least(1)
non_negative_int = int_at_least(0)


def finite_float(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"expected a finite number, got {text!r}")
    return value


def positive_float(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
    if not value > 0 or value == float("inf"):
        raise argparse.ArgumentTypeError(f"expected a positive finite number, got {text!r}")
    return value
