"""Configs: every shipped file validates; bad files fail with the file, the key and the reason."""
from __future__ import annotations

import pytest

from configs import CONFIG_DIR, ConfigError, load, preset_path
from configs.bench_schema import KickBenchSpec
from configs.keyframe_schema import KeyframeKickSpec
from configs.kick_schema import KickSpec
from configs.optimize_schema import OptimizeSpec
from configs.schema import (AgentSpec, FieldSpec, MatchSpec, RobotBody, RobotFigures, SimSpec,
                            StandSpec)
from configs.soccer_schema import SoccerSpec
from configs.world_model_schema import WorldModelSpec

SHIPPED = [
    (SimSpec, "sim.yaml"), (MatchSpec, "match.yaml"), (StandSpec, "stand.yaml"),
    (AgentSpec, "agent.yaml"), (RobotFigures, "robot/nao_h25_v50.yaml"),
    (RobotBody, "robot/nao_body.yaml"), (FieldSpec, "field/spl.yaml"),
    (FieldSpec, "field/sim3d.yaml"), (KickSpec, "kick.yaml"),
    (KickBenchSpec, "kick_bench.yaml"), (KickBenchSpec, "kick_bench_forward.yaml"),
    (KeyframeKickSpec, "keyframe_kick.yaml"), (SoccerSpec, "soccer.yaml"),
    (WorldModelSpec, "world_model.yaml"), (OptimizeSpec, "optimize.yaml"),
]


@pytest.mark.parametrize("model, name", SHIPPED)
def test_shipped_configs_validate(model, name):
    load(model, CONFIG_DIR / name)


def test_field_presets_have_league_dimensions():
    spl = load(FieldSpec, preset_path("field", "spl"))
    sim3d = load(FieldSpec, preset_path("field", "sim3d"))
    assert (spl.length, spl.width, spl.goal.width) == (9.0, 6.0, 1.5)
    assert (sim3d.length, sim3d.width, sim3d.goal.width, sim3d.goal.height) == (30.0, 20.0, 2.1, 0.8)


def _write(tmp_path, text):
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    return path


def test_unknown_key_is_named(tmp_path):
    text = (CONFIG_DIR / "field/spl.yaml").read_text().replace("line_width", "line_widht")
    with pytest.raises(ConfigError, match=r"bad\.yaml: key 'line_widht': unknown key"):
        load(FieldSpec, _write(tmp_path, text))


def test_nested_wrong_type_is_named(tmp_path):
    text = (CONFIG_DIR / "field/spl.yaml").read_text().replace("width: 1.5", "width: wide")
    with pytest.raises(ConfigError, match=r"key 'goal\.width': .*number.*'wide'"):
        load(FieldSpec, _write(tmp_path, text))


def test_out_of_range_value_is_named(tmp_path):
    text = (CONFIG_DIR / "sim.yaml").read_text().replace("steps_per_cycle: 4", "steps_per_cycle: 0")
    with pytest.raises(ConfigError, match=r"key 'physics\.steps_per_cycle'.*greater than or equal to 1"):
        load(SimSpec, _write(tmp_path, text))


@pytest.fixture(params=["libyaml", "python"])
def yaml_parser(request, monkeypatch):
    """The loader with libyaml's parser (where PyYAML has it) and with the pure-Python one it
    falls back to."""
    import yaml

    import configs.loader as loader

    if request.param == "python":
        monkeypatch.setattr(loader, "_SAFE_LOADER", yaml.SafeLoader)
    return loader._SAFE_LOADER


def test_both_yaml_parsers_read_every_shipped_file_alike():
    """libyaml's parser (fast) and PyYAML's own must give the same data for every file in
    configs/: a machine without libyaml loads what the others load. (libyaml also takes a
    tab after `key:`, which the Python parser refuses: no shipped file has one.)"""
    import yaml

    if not hasattr(yaml, "CSafeLoader"):
        pytest.skip("PyYAML without libyaml")
    files = sorted(CONFIG_DIR.rglob("*.yaml"))
    assert files
    for path in files:
        text = path.read_text()
        assert "\t" not in text, f"{path}: a tab (libyaml takes it, the Python parser does not)"
        assert yaml.load(text, Loader=yaml.CSafeLoader) == yaml.load(text, Loader=yaml.SafeLoader), path


def test_malformed_yaml_and_missing_file(tmp_path, yaml_parser):
    with pytest.raises(ConfigError, match="malformed YAML at line 3"):
        load(FieldSpec, _write(tmp_path, "name: spl\nlength: [9.0\n"))
    with pytest.raises(ConfigError, match="no such config file"):
        load(FieldSpec, tmp_path / "absent.yaml")
    assert load(FieldSpec, CONFIG_DIR / "field" / "spl.yaml").name == "spl"


def test_stand_posture_must_name_every_joint(tmp_path):
    text = (CONFIG_DIR / "stand.yaml").read_text().replace("HeadYaw: 0.0", "HeadYawn: 0.0")
    with pytest.raises(ConfigError, match="unknown joint names .*HeadYawn"):
        load(StandSpec, _write(tmp_path, text))


def test_unknown_preset_lists_the_known_ones():
    with pytest.raises(ConfigError, match=r"unknown field preset 'moon' \(expected one of: sim3d, spl\)"):
        preset_path("field", "moon")


def test_a_soft_ball_contact_needs_both_its_stiffness_and_damping(tmp_path):
    text = (CONFIG_DIR / "sim.yaml").read_text().replace("  contact_damping_ratio: 0.2\n", "")
    (tmp_path / "sim.yaml").write_text(text)
    with pytest.raises(ConfigError, match=r"sim\.yaml: key 'ball'.*expected both"):
        load(SimSpec, tmp_path / "sim.yaml")


@pytest.mark.parametrize("line, bad, key", [
    ("  carry_speed_mps: 0.35\n", "  carry_speed_mps: 0.0\n", r"phases\.carry_speed_mps"),
    ("  contact_prediction_tolerance_m: 0.01\n", "  contact_prediction_tolerance_m: -0.01\n",
     r"planning\.contact_prediction_tolerance_m"),
])
def test_the_carry_speed_and_the_contact_prediction_tolerance_must_be_positive(tmp_path, line,
                                                                               bad, key):
    text = (CONFIG_DIR / "kick.yaml").read_text()
    assert line in text
    with pytest.raises(ConfigError, match=r"bad\.yaml.*" + key + r".*greater than 0"):
        load(KickSpec, _write(tmp_path, text.replace(line, bad)))


def test_a_dumped_config_loads_back_to_the_same_model_after_its_header(tmp_path):
    from configs import dump

    spec = load(KickSpec, CONFIG_DIR / "kick.yaml")
    path = tmp_path / "kick.yaml"
    dump(spec, path, "# written by a test\n")
    assert path.read_text().startswith("# written by a test\ntable1:\n")
    assert load(KickSpec, path) == spec


def test_a_carried_foots_allowed_miss_must_stay_below_the_give_up_miss(tmp_path):
    text = (CONFIG_DIR / "kick.yaml").read_text()
    assert "  carry_miss_m: 0.015\n" in text
    bad = text.replace("  carry_miss_m: 0.015\n", "  carry_miss_m: 0.05\n")
    with pytest.raises(ConfigError, match=r"bad\.yaml.*planning.*carry_miss_m \(0\.05\) must be less "
                                          r"than give_up_miss_m"):
        load(KickSpec, _write(tmp_path, bad))
    late = text.replace("  raise_anchor_from: 0.6\n", "  raise_anchor_from: 1.0\n")
    with pytest.raises(ConfigError, match=r"planning\.raise_anchor_from"):
        load(KickSpec, _write(tmp_path, late))
