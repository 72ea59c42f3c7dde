"""Fixtures for the referee tests: leagues with short halves or quick rules."""

from __future__ import annotations

import pytest

from mirosot_sim import World
from mirosot_sim.referee import Referee


@pytest.fixture
def league(tmp_path):
    """``league(team_size=5, **rules)`` → path of a middle-size league TOML with those rules
    (every other table left to the loader's defaults)."""

    def make(team_size: int = 5, **rules: float) -> str:
        lines = [f"team_size = {team_size}", "[rules]"]
        lines += [f"{k} = {v!r}" for k, v in rules.items()]
        path = tmp_path / f"league_{len(list(tmp_path.iterdir()))}.toml"
        path.write_text("\n".join(lines) + "\n")
        return str(path)

    return make


@pytest.fixture
def match(league):
    """``match(team_size=5, blue=None, yellow=None, **rules)`` → (world, started referee)."""

    def make(team_size: int = 5, blue=None, yellow=None, **rules):
        world = World.from_config(league(team_size, **rules), blue=blue, yellow=yellow)
        ref = Referee(world)
        ref.start()
        return world, ref

    return make
