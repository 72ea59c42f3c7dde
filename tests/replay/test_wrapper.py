"""The Gymnasium wrapper writes every episode of a match env, actions included, and a
seeded episode verifies by playing it again."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import gymnasium
import numpy as np
import pytest
from replay_standin_env import ENV_ID

from mirosot_sim.replay import Replay, load
from mirosot_sim.replay.verify import CannotRerun, verify
from mirosot_sim.replay.wrapper import RecordReplay


def play(env, seed, steps: int, actions_seed: int = 0) -> None:
    rng = np.random.default_rng(actions_seed)
    env.reset(seed=seed)
    for _ in range(steps):
        _, _, terminated, truncated, _ = env.step(rng.uniform(-1, 1, 2))
        if terminated or truncated:
            break


@pytest.fixture
def env(tmp_path):
    env = RecordReplay(gymnasium.make(ENV_ID, max_steps=12), tmp_path / "episodes")
    yield env
    env.close()


def test_each_episode_is_written_when_it_ends(env, tmp_path):
    play(env, seed=3, steps=12)  # truncated after 12 steps: written
    play(env, seed=4, steps=5)  # cut short by the next reset: written then
    env.reset(seed=5)
    env.close()  # the third, with no steps, at close
    files = sorted((tmp_path / "episodes").iterdir())
    assert [f.name for f in files] == [f"episode-{i:06d}.mrsreplay" for i in (1, 2, 3)]
    first, second, third = (load(f) for f in files)
    assert len(first) == 12 * 2 + 1 and len(second) == 5 * 2 + 1 and len(third) == 1
    assert first.arrays["actions"].shape == (12, 2)
    assert first.arrays["action_rows"].tolist() == list(range(0, 24, 2))
    assert first.meta["source"] == "env"
    assert first.meta["env"]["id"] == ENV_ID and first.meta["env"]["reset_seed"] == 3
    assert first.meta["env"]["kwargs"] == {"max_steps": 12}
    assert first.meta["planners"] == {"blue": "straight", "yellow": "straight"}


def test_the_actions_are_the_agents_and_shape_the_match(env):
    rng = np.random.default_rng(0)
    env.reset(seed=7)
    taken = [rng.uniform(-1, 1, 2) for _ in range(4)]
    for a in taken:
        env.step(a)
    replay = env.recorder.replay()
    assert np.array_equal(replay.arrays["actions"], np.array(taken))
    ball = replay.arrays["ball"]
    # each nudge shows in the ball's velocity the frame after (against rolling friction)
    assert np.abs(ball[1, 2:] - ball[0, 2:] - 0.5 * taken[0]).max() < 0.02


def test_a_seeded_episode_verifies_and_altered_actions_do_not(env):
    play(env, seed=11, steps=12)
    replay = env.last_replay
    assert verify(replay).identical
    arrays = {k: a.copy() for k, a in replay.arrays.items()}
    arrays["actions"][5] *= -1  # the agent did something else at step 5 (row 10)
    d = verify(Replay(replay.meta, replay.events, arrays)).difference
    # the plan made at row 10 already sees the other nudge, the states from row 11 on
    assert d is not None and d.row == 10


def test_an_unseeded_episode_cannot_be_verified_and_says_why(env):
    play(env, seed=1, steps=2)
    play(env, seed=None, steps=2)  # continues the env's random state
    env.reset(seed=2)
    with pytest.raises(CannotRerun, match="reset without a seed"):
        verify(env.last_replay)


def test_an_env_that_is_not_registered_here_cannot_be_verified(env, tmp_path):
    play(env, seed=3, steps=12)
    path = env.last_path
    # a fresh interpreter that cannot import the stand-in env's module
    run = subprocess.run(
        [str(Path(sys.executable).with_name("mirosot")), "verify", str(path)],
        capture_output=True,
        text=True,
        env=dict(os.environ, SDL_VIDEODRIVER="dummy"),
        timeout=300,
    )
    assert run.returncode == 2, run.stderr
    assert "cannot verify" in run.stderr and ENV_ID in run.stderr
    assert len(run.stderr.strip().splitlines()) == 1 and "Traceback" not in run.stderr
