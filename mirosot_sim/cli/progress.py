"""A one-line progress bar on stderr (only on a terminal; silent when piped)."""

from __future__ import annotations

import contextlib
import sys
import threading
import time
from typing import TextIO

COMPILING = "mirosot: compiling the planner and physics kernels (once after an install; cached)..."


class Progress:
    """``with Progress(total, "match") as bar: bar.update(done, "clock 1:23  41x")``."""

    def __init__(self, total: float, label: str, stream: TextIO | None = None, width: int = 28):
        self.total, self.label, self.width = max(total, 1e-12), label, width
        self.stream = stream or sys.stderr
        self.enabled = self.stream.isatty()
        self._last = 0.0

    def __enter__(self) -> Progress:
        return self

    def update(self, done: float, note: str = "", force: bool = False) -> None:
        now = time.monotonic()
        if not self.enabled or (not force and now - self._last < 0.1):
            return
        self._last = now
        frac = min(max(done / self.total, 0.0), 1.0)
        filled = int(round(frac * self.width))
        bar = "█" * filled + "·" * (self.width - filled)
        self.stream.write(f"\r{self.label} {bar} {frac * 100:5.1f}%  {note}\x1b[K")
        self.stream.flush()

    def __exit__(self, *exc) -> None:
        if self.enabled:
            self.stream.write("\n")
            self.stream.flush()


@contextlib.contextmanager
def note_if_slow(message: str, after: float = 1.0, stream: TextIO | None = None):
    """Print ``message`` on stderr if the block is still running after ``after`` seconds
    (e.g. numba compiling the kernels on the first run after an install)."""
    out = stream or sys.stderr
    timer = threading.Timer(after, lambda: print(message, file=out, flush=True))
    timer.daemon = True
    timer.start()
    try:
        yield
    finally:
        timer.cancel()
