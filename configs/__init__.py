"""Validated YAML configuration: presets live beside this file, schemas in `configs.schema`."""
from configs.loader import CONFIG_DIR, ConfigError, dump, load, load_yaml, preset_path, validate

__all__ = ["CONFIG_DIR", "ConfigError", "dump", "load", "load_yaml", "preset_path", "validate"]
