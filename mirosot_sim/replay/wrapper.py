"""A Gymnasium wrapper that writes each episode of a match env to a replay file.

The env must expose the match it plays as ``env.unwrapped.match`` (a new one per reset or
the same one reset). Every control frame of it is recorded, however many an env step
plays, together with the agent's actions (flattened by ``gymnasium.spaces.flatten``), the
env's id and arguments and the reset's seed and options: enough for ``mirosot verify`` to
play a seeded episode again.
"""

from __future__ import annotations

import importlib.metadata
import json
import os
from pathlib import Path
from typing import Any

import gymnasium
from gymnasium.spaces import flatten

from mirosot_sim.replay.recorder import Recorder
from mirosot_sim.replay.replay import PATH_POINTS, SUFFIX, Replay


def _json_or_none(value: Any) -> Any:
    """``value`` if it is JSON data, else None (it could not be stored)."""
    try:
        return json.loads(json.dumps(value, allow_nan=False))
    except (TypeError, ValueError):
        return None


class RecordReplay(gymnasium.Wrapper):
    """``RecordReplay(env, "replays/")`` writes ``replays/episode-000001.mrsreplay``, ... one
    per episode, when it terminates or is truncated (or at the next reset or ``close()``).

    ``directory=None`` keeps the episode in memory only (``last_replay``); ``recorder`` is
    the current (or last) episode's :class:`~mirosot_sim.replay.recorder.Recorder`.
    """

    def __init__(
        self,
        env: gymnasium.Env,
        directory: str | os.PathLike | None,
        prefix: str = "episode",
        path_points: int = PATH_POINTS,
    ):
        super().__init__(env)
        self.directory = None if directory is None else Path(directory)
        if self.directory is not None:
            self.directory.mkdir(parents=True, exist_ok=True)
        self.prefix = prefix
        self.path_points = path_points
        self.episode = 0
        self.recorder: Recorder | None = None
        self.last_replay: Replay | None = None
        self.last_path: Path | None = None
        self._open = False  # an episode is being recorded

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        self._finish()
        obs, info = self.env.reset(seed=seed, options=options)
        match = self.env.unwrapped.match
        self.recorder = Recorder(match, path_points=self.path_points)
        spec = self.env.spec
        self.recorder.meta["source"] = "env"
        self.recorder.meta["env"] = {
            "id": None if spec is None else spec.id,
            "kwargs": None if spec is None else _json_or_none(dict(spec.kwargs)),
            "module": type(self.env.unwrapped).__module__,
            "reset_seed": seed,
            "reset_options": _json_or_none(options),
            "action_space": str(self.env.action_space),
            "gymnasium": importlib.metadata.version("gymnasium"),
        }
        match.recorder = self.recorder
        self._open = True
        return obs, info

    def step(self, action):
        if not self._open:
            raise RuntimeError("RecordReplay.step() before reset()")
        self.recorder.record_action(flatten(self.env.action_space, action))
        obs, reward, terminated, truncated, info = self.env.step(action)
        if terminated or truncated:
            self._finish()
        return obs, reward, terminated, truncated, info

    def close(self) -> None:
        self._finish()
        super().close()

    def _finish(self) -> None:
        """End the episode being recorded: detach the recorder, write the file."""
        if not self._open:
            return
        self._open = False
        match = self.env.unwrapped.match
        if getattr(match, "recorder", None) is self.recorder:
            match.recorder = None
        result = {"score": dict(match.referee.score), "finished": bool(match.finished)}
        self.episode += 1
        if self.directory is None:
            self.last_replay = self.recorder.replay(result)
            return
        path = self.directory / f"{self.prefix}-{self.episode:06d}{SUFFIX}"
        self.last_replay = self.recorder.save(path, result)
        self.last_path = path
