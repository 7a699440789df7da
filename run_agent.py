#!/usr/bin/env python3
"""NAO soccer agent with an omnidirectional kick: the one entry point.

    python run_agent.py                  play the default match, headless
    python run_agent.py match --help     the match options
    python run_agent.py ik --help        the leg inverse kinematics
    python run_agent.py bench --help     the benchmarks
"""
from __future__ import annotations

import argparse
import importlib
import logging
import sys

COMMANDS = ("match", "ik")
BENCHMARKS = ("speed", "ik")


class OneLineErrorParser(argparse.ArgumentParser):
    """argparse, but a usage error is one line naming what was wrong (exit status 2)."""

    def error(self, message: str) -> None:
        self.exit(2, f"{self.prog}: error: {message}\n")


def _load(package: str, name: str):
    try:
        return importlib.import_module(f"{package}.{name}")
    except ModuleNotFoundError as exc:
        if exc.name == f"{package}.{name}":
            return None
        raise


def build_parser() -> argparse.ArgumentParser:
    parser = OneLineErrorParser(prog="run_agent.py", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("-v", "--verbose", action="store_true", help="log debug details")
    subparsers = parser.add_subparsers(dest="command", parser_class=OneLineErrorParser)
    for name in COMMANDS:
        module = _load("sim.commands", name)
        if module is not None:
            module.add_parser(subparsers).set_defaults(handler=module.run)
    bench = subparsers.add_parser("bench", help="benchmarks (each prints a table, --json writes it)")
    bench_sub = bench.add_subparsers(dest="benchmark", required=True,
                                     parser_class=OneLineErrorParser)
    for name in BENCHMARKS:
        module = _load("sim.benchmarks", name)
        if module is not None:
            module.add_parser(bench_sub).set_defaults(handler=module.run)
    return parser


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    parser = build_parser()
    if not argv or argv[0].startswith("-") and argv[0] not in ("-h", "--help", "-v", "--verbose"):
        argv = ["match", *argv]
    args = parser.parse_args(argv)
    if args.command is None:
        args = parser.parse_args([*argv, "match"])
    logging.basicConfig(level=logging.DEBUG if args.verbose else logging.WARNING,
                        format="%(levelname)s %(name)s: %(message)s")
    from configs import ConfigError
    from sim.commands import CommandError

    try:
        return args.handler(args)
    except (CommandError, ConfigError) as exc:
        print(f"run_agent.py: error: {exc}", file=sys.stderr)
        return getattr(exc, "code", 2)
    except KeyboardInterrupt:
        print("run_agent.py: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
