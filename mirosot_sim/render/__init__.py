"""Drawing with pygame: frames (world state, plans, referee calls) to pixels or a window.

Reads snapshots only (:class:`~mirosot_sim.frame.Frame`); never pymunk. Headless where
there is no display (SDL's dummy driver), so ``Renderer.draw`` works on any server.
"""

import os
import sys

# before pygame loads (this runs before any module of the package): no banner, and where
# there is no display (a server, CI) SDL's dummy driver, so that a "human" window opens
# and draws without failing; surfaces need no display at all
os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")
if sys.platform.startswith("linux") and not (
    os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")
):
    os.environ.setdefault("SDL_VIDEODRIVER", "dummy")

from mirosot_sim.frame import Frame, call_text  # noqa: E402
from mirosot_sim.render.player import Player, advance, press  # noqa: E402
from mirosot_sim.render.renderer import Renderer  # noqa: E402
from mirosot_sim.render.viewer import follow, play  # noqa: E402
from mirosot_sim.render.window import Window  # noqa: E402

__all__ = [
    "Frame",
    "Player",
    "Renderer",
    "Window",
    "advance",
    "call_text",
    "follow",
    "play",
    "press",
]
