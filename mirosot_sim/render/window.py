"""A real pygame window (``render_mode="human"``): shows rendered frames, reports keys."""

from __future__ import annotations

import pygame

from mirosot_sim.frame import Frame
from mirosot_sim.render.renderer import Renderer

KEYS = {
    pygame.K_SPACE: "space",
    pygame.K_LEFT: "left",
    pygame.K_RIGHT: "right",
    pygame.K_UP: "up",
    pygame.K_DOWN: "down",
    pygame.K_PLUS: "+",
    pygame.K_EQUALS: "+",  # + is shift-= on most keyboards
    pygame.K_KP_PLUS: "+",
    pygame.K_MINUS: "-",
    pygame.K_KP_MINUS: "-",
    pygame.K_COMMA: ",",
    pygame.K_PERIOD: ".",
    pygame.K_HOME: "home",
    pygame.K_END: "end",
    pygame.K_q: "quit",
    pygame.K_ESCAPE: "quit",
}


class Window:
    """``with Window(renderer) as win: keys = win.show(frame); win.tick(60)``.

    Under ``SDL_VIDEODRIVER=dummy`` (set automatically where there is no display) it
    opens and draws without showing anything.
    """

    def __init__(self, renderer: Renderer, title: str = "mirosot-sim"):
        self.renderer = renderer
        pygame.display.init()
        self._screen = pygame.display.set_mode(renderer.size)
        pygame.display.set_caption(title)
        self._clock = pygame.time.Clock()
        self.open = True

    def __enter__(self) -> Window:
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def show(self, frame: Frame) -> list[str]:
        """Draw ``frame`` and return the keys pressed since the last call (see :data:`KEYS`;
        closing the window is ``"quit"``)."""
        if not self.open:
            raise RuntimeError("the window is closed")
        self._screen.blit(self.renderer.surface(frame), (0, 0))
        pygame.display.flip()
        return self.keys()

    def keys(self) -> list[str]:
        out = []
        for event in pygame.event.get():
            if event.type == pygame.QUIT:
                out.append("quit")
            elif event.type == pygame.KEYDOWN and event.key in KEYS:
                out.append(KEYS[event.key])
        return out

    def tick(self, fps: float = 60.0) -> float:
        """Wait to hold ``fps`` (0: no wait); the wall seconds since the last tick."""
        return self._clock.tick(fps) / 1000.0

    def close(self) -> None:
        if self.open:
            self.open = False
            pygame.display.quit()
