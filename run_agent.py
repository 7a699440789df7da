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
import pkgutil
import re
import sys


class OneLineErrorParser(argparse.ArgumentParser):
    """argparse, but a usage error is one line naming what was wrong (exit status 2), and a
    value such as ``-0.15,0`` (``--ball-velocity``, ``--ball``, ``--target``) is a value: to
    argparse only ``-2`` or ``-0.15`` looks like a negative number, and ``--ball-velocity
    -0.15,0`` failed with "expected one argument"."""

    def __init__(self, *args, **kwargs) -> None:
        super().__init__(*args, **kwargs)
        # argparse's own pattern (an attribute every version since 3.2 reads), with lists
        self._negative_number_matcher = re.compile(r"^-\d+$|^-\d*\.\d+$|^-\d*\.?\d+(,-?\d*\.?\d+)+$")

    def error(self, message: str) -> None:
        self.exit(2, f"{self.prog}: error: {message}\n")


def _subcommand_modules(package: str):
    """Every module of `package` that declares a subcommand (has add_parser and run)."""
    root = importlib.import_module(package)
    for info in sorted(pkgutil.iter_modules(root.__path__), key=lambda m: m.name):
        module = importlib.import_module(f"{package}.{info.name}")
        if hasattr(module, "add_parser") and hasattr(module, "run"):
            yield module


def build_parser() -> argparse.ArgumentParser:
    parser = OneLineErrorParser(prog="run_agent.py", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("-v", "--verbose", action="store_true", help="log debug details")
    subparsers = parser.add_subparsers(dest="command", parser_class=OneLineErrorParser)
    for module in _subcommand_modules("sim.commands"):
        module.add_parser(subparsers).set_defaults(handler=module.run)
    bench = subparsers.add_parser("bench", help="benchmarks (each prints a table, --json writes it)")
    bench_sub = bench.add_subparsers(dest="benchmark", required=True,
                                     parser_class=OneLineErrorParser)
    for module in _subcommand_modules("sim.benchmarks"):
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
