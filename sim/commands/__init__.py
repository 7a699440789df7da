"""Subcommands of `run_agent.py`.

Each module here (and each in `sim.benchmarks` for `bench ...`) exposes

* ``add_parser(subparsers) -> argparse.ArgumentParser``: declare its name, help and options;
* ``run(args) -> int``: do the work and return the exit status.

Bad input is reported by raising :class:`CommandError`; `run_agent.py` prints its message on one
line to stderr and exits with its code (2 for bad input, by the convention of argparse).
"""
from __future__ import annotations


class CommandError(Exception):
    """A user-facing error: printed as one line, the process exits with `code`."""

    def __init__(self, message: str, code: int = 2) -> None:
        super().__init__(message)
        self.code = code


def parse_floats(text: str, name: str, count: tuple[int, ...]) -> list[float]:
    """Parse 'a,b,c' into finite floats; `count` lists the accepted lengths."""
    import math

    parts = [p.strip() for p in str(text).split(",")]
    try:
        values = [float(p) for p in parts]
    except ValueError:
        raise CommandError(f"{name}: expected {' or '.join(map(str, count))} comma-separated "
                           f"numbers, got {text!r}") from None
    if len(values) not in count:
        raise CommandError(f"{name}: expected {' or '.join(map(str, count))} numbers, "
                           f"got {len(values)} in {text!r}")
    if not all(math.isfinite(v) for v in values):
        raise CommandError(f"{name}: numbers must be finite, got {text!r}")
    return values
