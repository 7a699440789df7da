"""Load YAML files from `configs/` into validated pydantic models.

Every problem with a configuration file is raised as a :class:`ConfigError` whose message names
the file, the key (dotted path) and what was expected, so that the command line can print it on
one line and exit with status 2.
"""
from __future__ import annotations

from pathlib import Path
from typing import TypeVar

import yaml
from pydantic import BaseModel, ValidationError

CONFIG_DIR = Path(__file__).resolve().parent

Model = TypeVar("Model", bound=BaseModel)

# libyaml's parser when PyYAML was built with it (the PyPI wheels are): the same data, about ten
# times faster than the pure-Python one, which took most of a match's start-up (68 files read).
# It also takes a tab after `key:`, which the Python parser refuses: tests/test_configs.py keeps
# the shipped files alike under both.
_SAFE_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


class ConfigError(ValueError):
    """A configuration file is missing, malformed, or does not match its schema."""


def _describe(error: dict) -> str:
    key = ".".join(str(part) for part in error["loc"]) or "(top level)"
    if error["type"] == "extra_forbidden":
        return f"key '{key}': unknown key"
    if error["type"] == "missing":
        return f"key '{key}': missing (required)"
    if not error["loc"]:  # a check across keys: its message names them; the input is the file
        return error["msg"].removeprefix("Value error, ")
    return f"key '{key}': {error['msg'].lower()} (got {error.get('input')!r})"


def load_yaml(path: Path) -> dict:
    """Read a YAML mapping from `path`, raising ConfigError for a missing or malformed file."""
    path = Path(path)
    if not path.is_file():
        raise ConfigError(f"{path}: no such config file")
    try:
        data = yaml.load(path.read_text(), Loader=_SAFE_LOADER)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" at line {mark.line + 1}" if mark else ""
        raise ConfigError(f"{path}: malformed YAML{where}") from None
    if not isinstance(data, dict):
        raise ConfigError(f"{path}: expected a mapping of keys at the top level")
    return data


def validate(model: type[Model], data: dict, source: str | Path) -> Model:
    """Validate `data` against `model`; the error names `source`, the key and the expectation."""
    try:
        return model.model_validate(data)
    except ValidationError as exc:
        # A mistyped key shows up as one unknown and one missing key: name the unknown first.
        errors = sorted(exc.errors(), key=lambda e: e["type"] != "extra_forbidden")
        first = errors[0]
        more = len(errors) - 1
        suffix = f" (and {more} more problem{'s' if more > 1 else ''})" if more else ""
        raise ConfigError(f"{source}: {_describe(first)}{suffix}") from None


def load(model: type[Model], path: str | Path) -> Model:
    """Load and validate one YAML file."""
    path = Path(path)
    return validate(model, load_yaml(path), _display(path))


def dump(config: BaseModel, path: str | Path, header: str = "") -> None:
    """Write a validated config to a YAML file that :func:`load` reads back to the same model,
    keys in the schema's order, after `header` (comment lines, each ending in a newline)."""
    Path(path).write_text(header + yaml.safe_dump(config.model_dump(mode="json"), sort_keys=False))


def preset_path(folder: str, name: str) -> Path:
    """Path of preset `name` in `configs/<folder>/`, or of `name` itself if it is a YAML file."""
    candidate = Path(name)
    if candidate.suffix in (".yaml", ".yml"):
        return candidate
    path = CONFIG_DIR / folder / f"{name}.yaml"
    if not path.is_file():
        known = ", ".join(sorted(p.stem for p in (CONFIG_DIR / folder).glob("*.yaml")))
        raise ConfigError(f"unknown {folder} preset '{name}' (expected one of: {known})")
    return path


def _display(path: Path) -> str:
    try:
        return str(path.resolve().relative_to(CONFIG_DIR.parent))
    except ValueError:
        return str(path)
