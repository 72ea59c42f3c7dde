"""Find and read the TOML configs: leagues, robots, balls."""

from __future__ import annotations

import dataclasses
import math
import tomllib
from pathlib import Path
from typing import Any

from mirosot_sim.config.fields import ConfigError, from_table
from mirosot_sim.config.schema import BallConfig, LeagueConfig, PresetConfig, RobotConfig


def config_dir() -> Path:
    """The ``configs/`` folder: packaged beside the code, or the source checkout's."""
    here = Path(__file__).resolve().parent.parent
    for candidate in (here / "configs", here.parent / "configs"):
        if (candidate / "leagues").is_dir():
            return candidate
    raise FileNotFoundError(f"no configs/ folder beside {here}")


def available(kind: str) -> list[str]:
    """Names of the shipped configs of one kind (``leagues``, ``robots``, ``balls``,
    ``presets``)."""
    return sorted(p.stem for p in (config_dir() / kind).glob("*.toml"))


def read_toml(path: Path) -> dict[str, Any]:
    """Parse a TOML file; a syntax error names the file."""
    try:
        with open(path, "rb") as fh:
            return tomllib.load(fh)
    except FileNotFoundError:
        raise ConfigError(f"{path}: no such config file") from None
    except tomllib.TOMLDecodeError as exc:
        raise ConfigError(f"{path}: not valid TOML: {exc}") from None


def _is_path(ref: str | Path) -> bool:
    ref_s = str(ref)
    return ref_s.endswith(".toml") or "/" in ref_s or "\\" in ref_s


def _resolve(kind: str, ref: str | Path, relative_to: Path | None = None) -> Path:
    ref_s = str(ref)
    if _is_path(ref_s):
        path = Path(ref_s)
        if not path.is_absolute() and relative_to is not None and not path.exists():
            path = relative_to / path
        return path
    path = config_dir() / kind / f"{ref_s}.toml"
    if not path.exists():
        names = ", ".join(available(kind))
        raise ConfigError(f"unknown {kind[:-1]} '{ref_s}'; available: {names} (or a .toml path)")
    return path


def _part(cls: type, kind: str, raw: Any, league_path: Path, key: str):
    if isinstance(raw, dict):
        if kind == "presets" and "name" not in raw:
            raw = {**raw, "name": "custom"}  # not the defaults' name, "ideal"
        return from_table(cls, raw, league_path, key + ".")
    if not isinstance(raw, str) or not raw:
        raise ConfigError(
            f"{league_path}: key '{key}' must be a {kind[:-1]} name, a .toml path or a table, "
            f"got {raw!r}"
        )
    if kind == "presets" and not _is_path(raw) and raw not in available(kind):
        raise ConfigError(
            f"{league_path}: key '{key}' must be one of {', '.join(available(kind))} "
            f"(or a .toml path or a table), got {raw!r}"
        )
    path = _resolve(kind, raw, league_path.parent)
    obj = from_table(cls, read_toml(path), path)
    return dataclasses.replace(obj, name=path.stem)


def load_league(league: str | Path) -> LeagueConfig:
    """Load a league by shipped name (``middle``, ``small``) or TOML path."""
    path = _resolve("leagues", league)
    table = dict(read_toml(path))
    parts = {}
    for key, cls, kind in (
        ("robot", RobotConfig, "robots"),
        ("ball", BallConfig, "balls"),
        ("preset", PresetConfig, "presets"),
    ):
        if key in table:
            parts[key] = _part(cls, kind, table.pop(key), path, key)
    table["name"] = table.get("name", path.stem)
    cfg = from_table(LeagueConfig, table, path)
    cfg = dataclasses.replace(cfg, source=path, **parts)
    check_league(cfg, path)
    return cfg


def with_preset(
    cfg: LeagueConfig, preset: str | Path | dict | PresetConfig, where: str | None = None
) -> LeagueConfig:
    """``cfg`` playing under another preset: a shipped name (``ideal``, ``real``), a preset
    TOML path, a table of preset keys or a :class:`PresetConfig`. ``where``: what errors
    name as the value's source (default: the league's file)."""
    if not isinstance(preset, PresetConfig):
        if where is None:
            where = cfg.source if cfg.source is not None else Path(f"{cfg.name}.toml")
        preset = _part(PresetConfig, "presets", preset, Path(where), "preset")
    out = dataclasses.replace(cfg, preset=preset)
    check_preset(preset, cfg.source or cfg.name)
    return out


def check_preset(preset: PresetConfig, path: Path | str) -> None:
    """Exact velocities come only with an exact camera; every randomisation range runs
    from its low end to its high end."""
    v = preset.vision
    if v.velocities == "exact" and (v.latency_frames or v.robot_dropout or v.ball_dropout):
        raise ConfigError(
            f"{path}: key 'preset.vision.velocities' must be \"estimated\" where the camera "
            f"is late or misses objects (latency_frames {v.latency_frames}, robot_dropout "
            f"{v.robot_dropout:g}, ball_dropout {v.ball_dropout:g}), got 'exact'"
        )
    for f in dataclasses.fields(preset.randomisation):
        lo, hi = getattr(preset.randomisation, f.name)
        if lo > hi:
            raise ConfigError(
                f"{path}: key 'preset.randomisation.{f.name}' must be [low, high] with "
                f"low <= high, got [{lo:g}, {hi:g}]"
            )


def check_league(cfg: LeagueConfig, path: Path | str) -> None:
    """Cross-field checks that a single key's range cannot express."""
    p, r = cfg.pitch, cfg.robot
    rules = [
        (
            "pitch.goal_width_cm",
            p.goal_width_cm < p.height_cm - 2 * p.corner_cm,
            f"less than height_cm - 2 * corner_cm = {p.height_cm - 2 * p.corner_cm:g}",
        ),
        (
            "pitch.goal_area_width_cm",
            p.goal_width_cm <= p.goal_area_width_cm < p.height_cm,
            f"between goal_width_cm ({p.goal_width_cm:g}) and height_cm ({p.height_cm:g})",
        ),
        (
            "pitch.penalty_area_width_cm",
            p.goal_area_width_cm <= p.penalty_area_width_cm < p.height_cm,
            f"between goal_area_width_cm ({p.goal_area_width_cm:g}) and height_cm",
        ),
        (
            "pitch.penalty_area_depth_cm",
            p.goal_area_depth_cm <= p.penalty_area_depth_cm < p.width_cm / 2,
            f"between goal_area_depth_cm ({p.goal_area_depth_cm:g}) and width_cm / 2",
        ),
        (
            "pitch.centre_circle_radius_cm",
            p.centre_circle_radius_cm < p.height_cm / 2,
            "less than height_cm / 2",
        ),
        (
            "pitch.free_ball_from_goal_line_cm",
            p.free_ball_from_goal_line_cm < p.width_cm / 2,
            "less than width_cm / 2",
        ),
        (
            "pitch.free_ball_from_side_cm",
            p.free_ball_from_side_cm < p.height_cm / 2,
            "less than height_cm / 2",
        ),
        ("robot.axle_length_cm", r.axle_length_cm <= r.size_cm, f"at most size_cm ({r.size_cm:g})"),
        (
            "robot.wheel_radius_cm",
            r.wheel_radius_cm <= r.size_cm / 2,
            f"at most size_cm / 2 ({r.size_cm / 2:g})",
        ),
    ]
    check_preset(cfg.preset, path)
    for key, ok, allowed in rules:
        if not ok:
            section, name = key.split(".")
            value = getattr(getattr(cfg, section), name)
            raise ConfigError(f"{path}: key '{key}' must be {allowed}, got {value!r}")
    hl, hw = p.width_cm / 2, p.height_cm / 2
    keep_out = p.centre_circle_radius_cm + r.size_cm * 0.7072
    for name in ("kickoff_attack", "kickoff_defend"):
        slots = getattr(cfg.formations, name)
        key = f"formations.{name}"
        if len(slots) < cfg.team_size:
            raise ConfigError(
                f"{path}: key '{key}' has {len(slots)} slots, team_size is {cfg.team_size}"
            )
        for i, (fx, fy) in enumerate(slots):
            if fx > 0:
                raise ConfigError(
                    f"{path}: key '{key}[{i}]' must stand in its own half "
                    f"(x fraction <= 0), got {fx}"
                )
            if name == "kickoff_defend" and math.hypot(fx * hl, fy * hw) < keep_out:
                raise ConfigError(
                    f"{path}: key '{key}[{i}]' must stand outside the centre "
                    f"circle (>= {keep_out:.1f} cm from the spot), got ({fx}, {fy})"
                )


def load_planner_params(path: str | Path | None = None) -> dict[str, dict[str, Any]]:
    """Per-planner parameter tables (and ``controller``) from ``configs/planners.toml``.

    Tables are checked when a planner is built from them; this only checks the shape.
    """
    path = Path(path) if path is not None else config_dir() / "planners.toml"
    table = read_toml(path)
    for key, value in table.items():
        if not isinstance(value, dict):
            raise ConfigError(f"{path}: key '{key}' must be a table of parameters, got {value!r}")
    return table
