"""Malformed configs: each is refused with a message naming the file, the key and the rule."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from mirosot_sim import World
from mirosot_sim.config import ConfigError, available, config_dir, load_league, with_preset

GOOD = (config_dir() / "leagues" / "middle.toml").read_text()


def edit(text: str, old: str, new: str) -> str:
    assert old in text, old
    return text.replace(old, new, 1)


CASES = [
    # (name, transform of the good middle.toml, substrings the message must hold)
    ("unknown top-level key", lambda t: "colour = 'red'\n" + t, ["'colour'", "allowed keys"]),
    (
        "unknown pitch key",
        lambda t: edit(t, "[pitch]\n", "[pitch]\nwidht_cm = 3\n"),
        ["'pitch.widht_cm'", "width_cm"],
    ),
    (
        "string for a number",
        lambda t: edit(t, "width_cm = 220.0", 'width_cm = "wide"'),
        ["'pitch.width_cm'", "a number in [50, 1000]", "'wide'"],
    ),
    (
        "bool for a number",
        lambda t: edit(t, "height_cm = 180.0", "height_cm = true"),
        ["'pitch.height_cm'", "True"],
    ),
    (
        "out of range",
        lambda t: edit(t, "control_hz = 60.0", "control_hz = 0.0"),
        ["'physics.control_hz'", "[1, 1000]", "0.0"],
    ),
    (
        "float for an integer",
        lambda t: edit(t, "substeps = 8", "substeps = 4.5"),
        ["'physics.substeps'", "an integer", "4.5"],
    ),
    (
        "negative team size",
        lambda t: edit(t, "team_size = 5", "team_size = -1"),
        ["'team_size'", "[0, 11]"],
    ),
    (
        "table expected",
        lambda t: t.split("[pitch]")[0] + "pitch = 3\n",
        ["key 'pitch' must be a table"],
    ),
    (
        "unknown robot",
        lambda t: edit(t, 'robot = "mirosot"', 'robot = "tank"'),
        ["unknown robot 'tank'", "mirosot"],
    ),
    (
        "robot table with a bad key",
        lambda t: edit(t, 'robot = "mirosot"', "robot = { wheels = 3 }"),
        ["'robot.wheels'", "mass_kg"],
    ),
    (
        "robot wheel base wider than the robot",
        lambda t: edit(t, 'robot = "mirosot"', "robot = { axle_length_cm = 7.5, size_cm = 6.0 }"),
        ["'robot.axle_length_cm'", "at most size_cm (6)"],
    ),
    (
        "goal wider than the pitch",
        lambda t: edit(t, "goal_width_cm = 40.0", "goal_width_cm = 190.0"),
        ["'pitch.goal_width_cm'", "less than height_cm"],
    ),
    (
        "penalty area shallower than the goal area",
        lambda t: edit(t, "penalty_area_depth_cm = 35.0", "penalty_area_depth_cm = 10.0"),
        ["'pitch.penalty_area_depth_cm'", "goal_area_depth_cm"],
    ),
    ("not TOML", lambda t: t + "\n[[[\n", ["not valid TOML"]),
    (
        "unknown preset",
        lambda t: edit(t, 'preset = "ideal"', 'preset = "realistic"'),
        ["key 'preset'", "ideal, real", "'realistic'"],
    ),
    (
        "negative latency",
        lambda t: edit(t, 'preset = "ideal"', "preset = { vision = { latency_frames = -1 } }"),
        ["'preset.vision.latency_frames'", "an integer in [0, 30]", "-1"],
    ),
    (
        "latency not a whole number of frames",
        lambda t: edit(
            t,
            'preset = "ideal"',
            'preset = { vision = { latency_frames = 1.5, velocities = "estimated" } }',
        ),
        ["'preset.vision.latency_frames'", "an integer in [0, 30]", "1.5"],
    ),
    (
        "radio delay not a whole number of frames",
        lambda t: edit(t, 'preset = "ideal"', "preset = { radio = { delay_frames = 0.5 } }"),
        ["'preset.radio.delay_frames'", "an integer in [0, 30]", "0.5"],
    ),
    (
        "dropout rate above 1",
        lambda t: edit(t, 'preset = "ideal"', "preset = { vision = { ball_dropout = 1.2 } }"),
        ["'preset.vision.ball_dropout'", "[0, 1]", "1.2"],
    ),
    (
        "exact velocities from a late camera",
        lambda t: edit(t, 'preset = "ideal"', "preset = { vision = { latency_frames = 2 } }"),
        ["'preset.vision.velocities'", "estimated", "latency_frames 2"],
    ),
    (
        "unknown drive model",
        lambda t: edit(t, 'preset = "ideal"', 'preset = { drive = { model = "magic" } }'),
        ["'preset.drive.model'", "grip, torque", "'magic'"],
    ),
    (
        "randomisation range upside down",
        lambda t: edit(
            t, 'preset = "ideal"', "preset = { randomisation = { wheel_friction = [1.0, 0.5] } }"
        ),
        ["'preset.randomisation.wheel_friction'", "low <= high"],
    ),
    (
        "fractional robot count in a law",
        lambda t: edit(t, "penalty_area_max_defenders = 3", "penalty_area_max_defenders = 3.5"),
        ["'rules.penalty_area_max_defenders'", "an integer in [0, 11]", "3.5"],
    ),
    (
        "negative attackers allowed",
        lambda t: edit(t, "goal_area_max_attackers = 1", "goal_area_max_attackers = -1"),
        ["'rules.goal_area_max_attackers'", "[0, 11]", "-1"],
    ),
    (
        "law time out of range",
        lambda t: edit(t, "attacker_crowding_seconds = 1.0", "attacker_crowding_seconds = 99.0"),
        ["'rules.attacker_crowding_seconds'", "[0, 30]", "99.0"],
    ),
    (
        "negative scrum radius",
        lambda t: edit(t, "scrum_radius_cm = 15.0", "scrum_radius_cm = -2.0"),
        ["'rules.scrum_radius_cm'", "[0, 100]", "-2.0"],
    ),
    (
        "restart time of zero",
        lambda t: edit(t, "restart_seconds = 5.0", "restart_seconds = 0"),
        ["'rules.restart_seconds'", "[0.1, 120]", "0"],
    ),
    (
        "restart distance as text",
        lambda t: edit(t, "restart_distance_cm = 5.0", 'restart_distance_cm = "far"'),
        ["'rules.restart_distance_cm'", "'far'"],
    ),
    (
        "a misspelt rule",
        lambda t: edit(t, "[rules]\n", "[rules]\npenalty_area_seconds = 1.0\n"),
        ["'rules.penalty_area_seconds'", "penalty_area_crowding_seconds"],
    ),
]


@pytest.mark.parametrize("name,transform,needles", CASES, ids=[c[0] for c in CASES])
def test_malformed_league_gives_a_clear_error(tmp_path: Path, name, transform, needles):
    path = tmp_path / "league.toml"
    path.write_text(transform(GOOD))
    with pytest.raises(ConfigError) as err:
        load_league(path)
    msg = str(err.value)
    if name not in ("unknown robot",):
        assert str(path) in msg, msg
    for needle in needles:
        assert needle in msg, (needle, msg)


def test_the_good_league_loads_and_an_unknown_name_lists_the_known_ones(tmp_path):
    (tmp_path / "ok.toml").write_text(GOOD)
    assert load_league(tmp_path / "ok.toml").pitch.width_cm == 220.0
    with pytest.raises(ConfigError, match=r"unknown league 'huge'; available: middle, small"):
        load_league("huge")
    with pytest.raises(ConfigError, match=re.escape(str(tmp_path / "missing.toml"))):
        load_league(tmp_path / "missing.toml")


def test_a_bad_robot_file_is_named(tmp_path):
    (tmp_path / "bot.toml").write_text("mass_kg = 0\n")
    (tmp_path / "lg.toml").write_text(edit(GOOD, 'robot = "mirosot"', 'robot = "bot.toml"'))
    with pytest.raises(ConfigError) as err:
        load_league(tmp_path / "lg.toml")
    assert str(tmp_path / "bot.toml") in str(err.value)
    assert "'mass_kg'" in str(err.value)


def test_a_bad_preset_file_is_named(tmp_path):
    (tmp_path / "mine.toml").write_text("[vision]\nrobot_dropout = -0.1\n")
    (tmp_path / "lg.toml").write_text(edit(GOOD, 'preset = "ideal"', 'preset = "mine.toml"'))
    with pytest.raises(ConfigError) as err:
        load_league(tmp_path / "lg.toml")
    assert str(tmp_path / "mine.toml") in str(err.value)
    assert "'vision.robot_dropout'" in str(err.value) and "[0, 1]" in str(err.value)


def test_the_shipped_presets_hold_the_documented_numbers():
    assert available("presets") == ["ideal", "real"]
    assert load_league("middle").preset.name == "ideal" and load_league("middle").preset.ideal
    real = with_preset(load_league("middle"), "real").preset
    assert (real.vision.latency_frames, real.radio.delay_frames) == (2, 1)
    assert real.vision.velocities == "estimated" and real.drive.model == "torque"
    assert not real.ideal
    with pytest.raises(ConfigError, match=r"key 'preset' must be one of ideal, real"):
        with_preset(load_league("middle"), "nope")


def test_shipped_configs_load_with_their_documented_numbers():
    assert available("leagues") == ["middle", "small"]
    middle, small = load_league("middle"), load_league("small")
    assert (middle.team_size, middle.pitch.width_cm, middle.pitch.height_cm) == (5, 220.0, 180.0)
    assert (small.team_size, small.pitch.width_cm, small.pitch.height_cm) == (3, 150.0, 130.0)
    assert middle.ball.diameter_mm == 42.7 and middle.ball.mass_kg == 0.046
    assert middle.physics.control_hz == 60.0
    w = World.from_config("small")
    assert w.team_sizes == {"blue": 3, "yellow": 3}
    assert w.pitch.half_length == pytest.approx(0.75) and w.pitch.half_width == pytest.approx(0.65)


def test_configs_are_frozen():
    cfg = load_league("middle")
    with pytest.raises(AttributeError):
        cfg.team_size = 3  # type: ignore[misc]


ATTACK = "kickoff_attack = [[-0.90, 0.0]"
DEFEND = "kickoff_defend = [[-0.90, 0.0]"


@pytest.mark.parametrize(
    "old,new,needles",
    [
        (
            ATTACK + ", [-0.10, 0.0], [-0.45, 0.40], [-0.45, -0.40], [-0.70, 0.0]]",
            ATTACK + "]",
            ["'formations.kickoff_attack' has 1 slots", "team_size is 5"],
        ),
        (
            "[-0.35, 0.10]",
            "[-0.05, 0.10]",
            ["'formations.kickoff_defend[1]'", "outside the centre circle"],
        ),
        (
            ATTACK + ", [-0.10, 0.0], [-0.45",
            ATTACK + ", [-0.10, 0.0], [0.45",
            ["'formations.kickoff_attack[2]'", "own half"],
        ),
        (DEFEND, "kickoff_defend = [[-0.90]", ["'formations.kickoff_defend[0]'", "2 values"]),
        (
            DEFEND,
            "kickoff_defend = [[-0.90, 2.0]",
            ["'formations.kickoff_defend[0][1]'", "[-1, 1]"],
        ),
    ],
)
def test_bad_formations_are_refused(tmp_path, old, new, needles):
    path = tmp_path / "league.toml"
    path.write_text(edit(GOOD, old, new))
    with pytest.raises(ConfigError) as err:
        load_league(path)
    for needle in needles:
        assert needle in str(err.value), (needle, str(err.value))
