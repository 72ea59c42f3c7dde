"""Write rendered frames to a video file through ffmpeg (the binary imageio-ffmpeg ships).

``.mp4``: H.264 (libx264, yuv420p, plays everywhere); ``.gif``: one palette for the whole
clip (ffmpeg's palettegen, far smaller and cleaner than per-frame palettes), for docs.
Frames stream to ffmpeg through a pipe, so it encodes in its own process while the next
frames are drawn, into a temporary file renamed into place once the video is complete.
"""

from __future__ import annotations

import contextlib
import os
import secrets
import subprocess
import sys
import tempfile
from fractions import Fraction
from pathlib import Path

import numpy as np

FORMATS = (".mp4", ".gif")
# x264's speed against size: ultrafast takes ~70 % of superfast's CPU for ~1.35x the bytes
# at crf 26 (the same error against the drawn frames); a long render is the case to serve
PRESET = "ultrafast"
CRF = 26
PIPE_BYTES = 1 << 20  # a 1 MB pipe (Linux): half the copying cost of the default 64 kB
_F_SETPIPE_SZ = 1031


class VideoError(OSError):
    """ffmpeg could not make the video; the message is its last words."""


def _codec_args(suffix: str, preset: str) -> list[str]:
    if suffix == ".mp4":
        return [
            "-c:v", "libx264", "-preset", preset, "-crf", str(CRF), "-pix_fmt", "yuv420p",
            "-movflags", "+faststart", "-f", "mp4",
        ]  # fmt: skip
    graph = (
        "split[a][b];[a]palettegen=max_colors=96:stats_mode=diff[p];"
        "[b][p]paletteuse=dither=bayer:bayer_scale=4:diff_mode=rectangle"
    )
    return ["-filter_complex", graph, "-loop", "0", "-f", "gif"]


class VideoWriter:
    """``with VideoWriter("match.mp4", (w, h), fps=30) as out: out.write(rgb)`` for (h, w, 3)
    uint8 frames. ``w`` and ``h`` must be even (H.264's 4:2:0 chroma halves them)."""

    def __init__(
        self,
        path: str | os.PathLike,
        size: tuple[int, int],
        fps: float = 30.0,
        preset: str = PRESET,
    ):
        import imageio_ffmpeg

        self.path = Path(path)
        suffix = self.path.suffix.lower()
        if suffix not in FORMATS:
            raise ValueError(f"{self.path}: a video must end in {' or '.join(FORMATS)}")
        if not self.path.parent.is_dir():
            raise FileNotFoundError(f"{self.path.parent}: no such directory")
        w, h = size
        if w % 2 or h % 2:
            raise ValueError(f"video size must be even, got {w} x {h}")
        if not 0 < fps <= 240:
            raise ValueError(f"fps must be in (0, 240], got {fps}")
        self.size, self.frames = (int(w), int(h)), 0
        self._tmp = self.path.parent / f".{self.path.name}.{secrets.token_hex(4)}.part"
        rate = str(Fraction(fps).limit_denominator(1001))
        cmd = [
            imageio_ffmpeg.get_ffmpeg_exe(), "-hide_banner", "-nostdin", "-v", "error", "-y",
            # the RGB -> YUV conversion on two threads: alone it is a third of the work
            "-filter_threads", "2",
            "-f", "rawvideo", "-pix_fmt", "rgb24", "-s", f"{w}x{h}", "-r", rate, "-i", "-",
            "-an", *_codec_args(suffix, preset), str(self._tmp),
        ]  # fmt: skip
        # ffmpeg's complaints, read if it fails; closed by close(), abort paths and _error
        self._log = tempfile.TemporaryFile()  # noqa: SIM115
        self._proc = subprocess.Popen(cmd, stdin=subprocess.PIPE, stderr=self._log)
        if sys.platform.startswith("linux"):
            with contextlib.suppress(OSError):  # fewer, larger hand-overs to ffmpeg
                import fcntl

                fcntl.fcntl(self._proc.stdin.fileno(), _F_SETPIPE_SZ, PIPE_BYTES)

    def write(self, rgb: np.ndarray) -> None:
        """One (h, w, 3) uint8 frame."""
        if rgb.shape != (self.size[1], self.size[0], 3) or rgb.dtype != np.uint8:
            raise ValueError(
                f"frame must be ({self.size[1]}, {self.size[0]}, 3) uint8, got {rgb.dtype} "
                f"{rgb.shape}"
            )
        try:
            self._proc.stdin.write(memoryview(np.ascontiguousarray(rgb)))
        except BrokenPipeError:
            self.abort()
            raise self._error() from None
        self.frames += 1

    def close(self) -> Path:
        """Finish encoding and put the file in place."""
        with contextlib.suppress(BrokenPipeError):
            self._proc.stdin.close()
        if self._proc.wait() != 0:
            self.abort()
            raise self._error()
        self._log.close()
        os.replace(self._tmp, self.path)
        return self.path

    def abort(self) -> None:
        """Stop ffmpeg and leave no file behind."""
        if self._proc.poll() is None:
            self._proc.kill()
        with contextlib.suppress(BrokenPipeError, OSError):
            self._proc.stdin.close()
        self._proc.wait()
        with contextlib.suppress(FileNotFoundError):
            os.unlink(self._tmp)

    def _error(self) -> VideoError:
        self._log.seek(0)
        words = self._log.read().decode(errors="replace").strip().splitlines()
        self._log.close()
        last = words[-1] if words else f"exit status {self._proc.returncode}"
        return VideoError(f"ffmpeg could not write {self.path}: {last}")

    def __enter__(self) -> VideoWriter:
        return self

    def __exit__(self, exc_type, exc, tb) -> None:
        if exc_type is None:
            self.close()
        else:
            self.abort()
            self._log.close()
