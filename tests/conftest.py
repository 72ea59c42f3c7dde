"""Shared fixtures and helpers for the test suite."""

from __future__ import annotations

import os

import pytest

os.environ.setdefault("SDL_VIDEODRIVER", "dummy")
os.environ.setdefault("SDL_AUDIODRIVER", "dummy")


@pytest.fixture
def solo():
    """A middle-league world with a single blue robot and no opponents."""
    from mirosot_sim import World

    return World.from_config("middle", blue=1, yellow=0)
