"""Rendering through the envs: rgb_array frames, a human window (headless here), video."""

from __future__ import annotations

import warnings

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env
from gymnasium.wrappers import RecordVideo

import mirosot_sim  # noqa: F401
from mirosot_sim.envs import parallel_env


@pytest.mark.parametrize("env_id", ["MiroSot/GoToBall-v0", "MiroSot/Match3v3-v0"])
def test_rgb_array_frames_are_uint8_images_of_the_match(env_id):
    env = gym.make(env_id, render_mode="rgb_array", render_width=320)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        check_env(env.unwrapped)  # the render check included
    env.reset(seed=0)
    first = env.render()
    assert first.dtype == np.uint8 and first.ndim == 3 and first.shape[1:] == (320, 3)
    for _ in range(20):
        env.step(env.action_space.sample())
    later = env.render()
    assert later.shape == first.shape and not np.array_equal(first, later)  # robots moved
    assert env.metadata["render_fps"] == 60 / env.unwrapped.config.frame_skip


def test_human_mode_draws_a_window_every_step_headless():
    env = gym.make("MiroSot/Shoot-v0", render_mode="human")
    env.reset(seed=0)
    env.step(env.action_space.sample())
    view = env.unwrapped._view
    assert view.window is not None and view.window.open
    assert env.render() is None
    env.close()
    assert view.window is None


def test_record_video_writes_an_mp4_of_an_episode(tmp_path):
    env = gym.make("MiroSot/GoToBall-v0", render_mode="rgb_array", render_width=320)
    folder = tmp_path / "videos"
    env = RecordVideo(env, str(folder), episode_trigger=lambda k: k == 0, disable_logger=True)
    env.reset(seed=0)
    done, steps = False, 0
    while not done:
        _, _, term, trunc, _ = env.step(env.action_space.sample())
        done, steps = term or trunc, steps + 1
    env.close()
    videos = sorted(folder.glob("*.mp4"))
    assert len(videos) == 1
    assert videos[0].read_bytes()[4:8] == b"ftyp"  # an MP4 container
    import imageio_ffmpeg  # comes with moviepy, which RecordVideo writes through

    frames, seconds = imageio_ffmpeg.count_frames_and_secs(str(videos[0]))
    assert steps <= frames <= steps + 1  # the reset's frame, one per step (the last may not)
    assert abs(seconds - frames / env.metadata["render_fps"]) < 0.2


def test_the_parallel_env_renders_rgb_arrays():
    env = parallel_env(league="small", render_mode="rgb_array", render_width=256)
    env.reset(seed=0)
    img = env.render()
    assert img.dtype == np.uint8 and img.shape[1:] == (256, 3)
