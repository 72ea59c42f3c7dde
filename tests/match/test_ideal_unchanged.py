"""Under the ideal preset the world and a match play exactly what the code without the
presets plays (digests of every frame's state made with that code: the world's with commit
f27d6ae, the match's with main's 54a8ac4, re-made after the strike's longer run-in
(merge of branch strike onto 53b78c5), the compiled one again when the strike's contact
pose and aim were compiled (numba's libm hypot differs from Python's in the last bit now
and then; the numpy digest stayed), with the camera, estimator, radio and drive model
made to raise: none of them runs under the ideal preset; the match's re-made again when a
path near its goal may no longer pass through the ball from its far side, branch hit, and
for the keeper on its goal line, mirosot_sim.team.keeper, branch keep; and when the
Bézier paths' margin went from 4.5 cm to none, on an AMD EPYC only: the AVX-512
digests of before were dropped, as no machine here then had AVX-512 to re-make them); and
when the Bézier paths took room to spare at speed (``speed_margin``); and when the command
guard (planners.guard) was added, on an AMD EPYC with AVX-512, both kinds (below).

A change that is meant to alter play (team play, physics) changes these digests too:
re-make them with ``python tests/match/test_ideal_unchanged.py`` on the code whose play
is the reference, and say so in the commit.

The match's digest also depends on the CPU: numpy (and numba's libm) pick SIMD code paths
by the machine's features, and their sines and square roots differ in the last bit
between them (the world's digest does not: chipmunk is plain C). The same commit
(b4631a0) gave one match digest on an Intel Xeon with AVX-512 and another on an AMD
EPYC with AVX2 and no AVX-512. Each machine kind's reference is kept: a digest matching
none of them is a change of play, or a new kind of machine (then re-make the digests on
it at a commit whose play is the reference, and add them). An AVX-512 machine gives the
AVX2 digests too when numpy's and numba's AVX-512 code is turned off:
``NPY_DISABLE_CPU_FEATURES=X86_V4 NUMBA_CPU_NAME=znver3 NUMBA_CACHE_DIR=<empty dir>``
(checked: so set, da2511d gave its AVX2 digests on an AVX-512 EPYC).
"""

from __future__ import annotations

import hashlib
import os

import numpy as np

from mirosot_sim import World
from mirosot_sim.config import load_league, with_preset
from mirosot_sim.match import Match
from mirosot_sim.state import TEAMS

# (world, the match's on each kind of machine) digests: compiled kernels, MIROSOT_NUMPY=1
DIGESTS = {
    "compiled": (
        "2f5926071e3e7a475fa85992a63019f17e15b0ecd4e0f8ae8702e86e9160e25f",
        (
            "20c21db879b240bf56900569408c2dcac454ddf0b07a1cf386d3b80120a6b91b",  # AVX2
            "7ce958229da96da4274df84e0c34cf728c1a743157ba6aed3d2eb5904ab0ea83",  # AVX-512
        ),
    ),
    "numpy": (
        "4710f2d1f258db1070529b3cb76ced24fcc09ef25f1ab794b8e0a6838d019712",
        (
            "1446ae7d16fbb0738c045a7f277a60ec50c8f7ee2e1e06258fb408082d42de79",  # AVX2
            "1f78cd602c5d5a241a8375fdc28fde0d43d03894bb4fbe52a2a322ac194a503f",  # AVX-512
        ),
    ),
}


def _fold(h, s) -> None:
    for a in (
        s.ball,
        s.all_robots(),
        *(s.wheels[t] for t in TEAMS),
        *(s.commands[t] for t in TEAMS),
    ):
        h.update(np.ascontiguousarray(a, dtype=np.float64).tobytes())


def world_digest(league) -> str:
    w = World(league)
    w.reset(seed=0)
    rng, h = np.random.default_rng(11), hashlib.sha256()
    for f in range(240):
        if f % 30 == 0:
            w.set_all_wheel_speeds(rng.uniform(-80, 80, (w.n_robots, 2)))
        w.step(1)
        _fold(h, w.state())
    return h.hexdigest()


def match_digest(league) -> str:
    m, h = Match.from_config(league, seed=4), hashlib.sha256()
    for _ in range(300):
        events = m.step()
        _fold(h, m.world.state())
        h.update(repr([e.to_dict() for e in events]).encode())
    return h.hexdigest()


def _code() -> str:
    return "numpy" if os.environ.get("MIROSOT_NUMPY", "") == "1" else "compiled"


def test_the_ideal_world_steps_bit_for_bit_as_before():
    lg = with_preset(load_league("middle"), "ideal")
    assert world_digest(lg) == DIGESTS[_code()][0]


def test_an_ideal_match_plays_bit_for_bit_as_before():
    lg = with_preset(load_league("small"), "ideal")
    digest = match_digest(lg)
    assert digest in DIGESTS[_code()][1], f"match digest {digest}: play changed (see above)"


if __name__ == "__main__":
    print(
        _code(),
        world_digest(with_preset(load_league("middle"), "ideal")),
        match_digest(with_preset(load_league("small"), "ideal")),
    )
