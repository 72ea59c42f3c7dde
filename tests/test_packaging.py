"""The distribution ships every module and config (CI installs it, not the checkout)."""

from __future__ import annotations

import tomllib
from pathlib import Path

import mirosot_sim
from mirosot_sim.config import available, config_dir

ROOT = Path(__file__).resolve().parents[1]


def test_every_package_folder_is_listed_in_pyproject():
    listed = set(
        tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]["packages"]
    )
    for top in ("mirosot_sim", "planners"):
        for init in (ROOT / top).rglob("__init__.py"):
            name = ".".join(init.parent.relative_to(ROOT).parts)
            assert name in listed, f"{name} is not in pyproject's packages"
    for folder in (ROOT / "configs").iterdir():
        if folder.is_dir() and any(folder.glob("*.toml")):
            assert f"mirosot_sim.configs.{folder.name}" in listed, folder


def test_the_configs_in_use_are_the_checkouts_own():
    ours = {p.relative_to(ROOT / "configs") for p in (ROOT / "configs").rglob("*.toml")}
    shipped = {p.relative_to(config_dir()) for p in config_dir().rglob("*.toml")}
    assert ours == shipped
    assert available("leagues") == ["middle", "small"]
    assert mirosot_sim.__version__
