"""Replays to video: the right frames at the right times, decodable MP4 and GIF files."""

from __future__ import annotations

import imageio_ffmpeg
import numpy as np
import pytest

from mirosot_sim.cli import main
from mirosot_sim.render import Renderer
from mirosot_sim.render.video import VideoWriter
from mirosot_sim.replay.video import render_video, video_rows


def decoded(path) -> tuple[tuple[int, int], list[np.ndarray]]:
    reader = imageio_ffmpeg.read_frames(str(path))
    meta = reader.__next__()
    w, h = meta["size"]
    frames = [np.frombuffer(f, np.uint8).reshape(h, w, 3) for f in reader]
    return (w, h), frames


def test_video_frames_sample_the_match_clock(recorded):
    _, replay = recorded  # 3 s at 60 Hz: rows 0..180
    assert video_rows(replay, fps=30) == list(range(0, 181, 2))
    assert video_rows(replay, fps=10, speed=2.0, start=1.0, end=2.0) == [60, 72, 84, 96, 108, 120]
    assert video_rows(replay, fps=30, end=99.0)[-1] == 180  # clamped to the recording
    for kw, needle in (
        ({"start": 5.0}, "outside the replay"),
        ({"start": 2.0, "end": 1.0}, "must come after"),
        ({"fps": 0.0}, "fps"),
        ({"speed": -1.0}, "speed"),
    ):
        with pytest.raises(ValueError, match=needle):
            video_rows(replay, **kw)


def test_an_mp4_holds_the_rendered_frames(recorded, tmp_path):
    _, replay = recorded
    stats = render_video(replay, tmp_path / "m.mp4", fps=15, start=1.0, end=2.0, width=320)
    assert stats.frames == 16 and stats.match_seconds == pytest.approx(1.0)
    size, frames = decoded(tmp_path / "m.mp4")
    r = Renderer.for_league(replay.league, width=320)
    assert size == r.size and len(frames) == 16
    want = r.draw(replay.frame(60, progress=False)).astype(int)
    diff = np.abs(frames[0].astype(int) - want)
    assert diff.mean() < 4  # lossy, but the same picture
    assert (diff.max(axis=-1) > 60).mean() < 0.02


def test_a_gif_for_the_docs(recorded, tmp_path):
    _, replay = recorded
    render_video(replay, tmp_path / "clip.gif", fps=10, end=1.0, width=240)
    raw = (tmp_path / "clip.gif").read_bytes()
    assert raw[:6] == b"GIF89a" and len(raw) < 200_000
    size, frames = decoded(tmp_path / "clip.gif")
    assert size == Renderer.for_league(replay.league, width=240).size and len(frames) == 11


def test_a_video_that_fails_half_way_leaves_nothing(tmp_path):
    with pytest.raises(ValueError, match=r"\.mp4 or \.gif"):
        VideoWriter(tmp_path / "x.avi", (64, 48))
    out = tmp_path / "x.mp4"
    with pytest.raises(RuntimeError), VideoWriter(out, (64, 48), fps=10) as video:
        video.write(np.zeros((48, 64, 3), np.uint8))
        raise RuntimeError("stopped")
    assert list(tmp_path.iterdir()) == []
    with VideoWriter(out, (64, 48), fps=10) as video, pytest.raises(ValueError, match="frame"):
        video.write(np.zeros((10, 10, 3), np.uint8))


def test_the_render_command(replay_file, tmp_path, capsys):
    _, path = replay_file
    out = tmp_path / "clip.mp4"
    argv = ["render", str(path), "-o", str(out), "--fps", "10", "--start", "0.5"]
    assert main([*argv, "--end", "1.5", "--width", "200", "--speed", "2"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert lines[-1].startswith(f"wrote {out}: 6 frames, 0:01 of play at 2x, 10 fps")
    assert len(decoded(out)[1]) == 6
    for extra, needle in (
        (["--fps", "0"], "--fps must be a finite number > 0"),
        (["--start", "99"], "outside the replay"),
        (["--width", "10"], "width"),
    ):
        assert main([*argv[:4], *extra]) == 2
        err = capsys.readouterr().err
        assert needle in err and len(err.strip().splitlines()) == 1
    assert main(["render", str(path), "-o", str(tmp_path / "x.avi")]) == 2
    assert ".mp4 or .gif" in capsys.readouterr().err
