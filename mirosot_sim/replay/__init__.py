"""Replays: a match's states, plans and calls, recorded per control frame into one file.

Reading needs numpy alone (no pymunk, no pygame): a replay plays back identically
anywhere. Recording (:mod:`.recorder`), verifying (:mod:`.verify`), the Gymnasium wrapper
(:mod:`.wrapper`) and video (:mod:`.video`) live in their own modules.
"""

from mirosot_sim.replay.io import load, save
from mirosot_sim.replay.replay import (
    ACTION_FIELDS,
    FIELDS,
    FORMAT,
    SUFFIX,
    VERSION,
    Replay,
    ReplayError,
)

__all__ = [
    "ACTION_FIELDS",
    "FIELDS",
    "FORMAT",
    "SUFFIX",
    "VERSION",
    "Replay",
    "ReplayError",
    "load",
    "save",
]
