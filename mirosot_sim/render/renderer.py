"""Draw frames with pygame: a pitch drawn once, then plans, robots, ball and scoreboard.

Pitch coordinates are metres with +y up; the screen's y grows downwards, so y is flipped.
Only snapshots are read (:class:`~mirosot_sim.frame.Frame`): nothing here knows pymunk.
"""

from __future__ import annotations

import math
import sys

import numpy as np
import pygame

from mirosot_sim.frame import Frame
from mirosot_sim.pitch import Pitch
from mirosot_sim.render import colours as C
from mirosot_sim.state import TEAMS

ROLE_LABEL = {"goalkeeper": "GK", "striker": "ST", "defender": "DF", "supporter": "SP"}
MARGIN = 0.03  # m of surround drawn beyond the walls
BANNER_SECONDS = 2.0  # a call is shown large over the pitch this long after it is made
# 24-bit pixels stored R, G, B in memory: reading a frame out is then one plain copy
# (a 32-bit surface costs a per-pixel conversion, ~20x slower than the copy)
_RGB_MASKS = (
    (0xFF, 0xFF00, 0xFF0000, 0) if sys.byteorder == "little" else (0xFF0000, 0xFF00, 0xFF, 0)
)


def rgb_surface(size: tuple[int, int]) -> pygame.Surface:
    """A surface whose pixel buffer is rows of R, G, B bytes (see :func:`rgb_array`)."""
    return pygame.Surface(size, 0, 24, _RGB_MASKS)


def rgb_array(surface: pygame.Surface) -> np.ndarray:
    """A copy of an :func:`rgb_surface`'s pixels, (H, W, 3) uint8."""
    w, h = surface.get_size()
    buf = surface.get_buffer()  # locks the surface while it lives
    try:
        rows = np.frombuffer(buf, dtype=np.uint8).reshape(h, surface.get_pitch())
        return rows[:, : 3 * w].reshape(h, w, 3).copy()
    finally:
        del buf  # the copy keeps no reference: unlock now, not when collected


class Renderer:
    """Draws :class:`Frame` s of one pitch at ``width`` pixels (rounded up to even, as video
    encoders need), ``robot_size`` and ``ball_radius`` in metres.

    ``draw(frame)`` gives an (H, W, 3) uint8 RGB array; ``surface(frame)`` the pygame
    Surface it was read from (reused by the next call). No display is needed.
    """

    def __init__(
        self,
        pitch: Pitch,
        width: int = 640,
        robot_size: float = 0.075,
        ball_radius: float = 0.02135,
    ):
        if isinstance(width, bool) or not isinstance(width, int) or not 64 <= width <= 8192:
            raise ValueError(
                f"renderer width must be a whole number of pixels in 64..8192, got {width!r}"
            )
        self.pitch = pitch
        self.robot_size, self.ball_radius = float(robot_size), float(ball_radius)
        ext_x = pitch.half_length + pitch.goal_depth + pitch.wall_thickness + MARGIN
        ext_y = pitch.half_width + pitch.wall_thickness + MARGIN
        self.width = width + width % 2
        self.scale = self.width / (2 * ext_x)  # px per m
        self.hud_height = max(14, round(self.width * 0.04))
        height = self.hud_height + math.ceil(2 * ext_y * self.scale)
        self.height = height + height % 2
        self._ox = ext_x * self.scale
        self._oy = self.hud_height + ext_y * self.scale
        self._line = max(1, round(self.scale * 0.004))
        px = self.robot_size * self.scale
        self._robot_px = px
        h = self.robot_size / 2
        self._body = np.array([[h, h], [-h, h], [-h, -h], [h, -h]])
        self._front = np.array([[h, h], [0.45 * h, h], [0.45 * h, -h], [h, -h]])
        self._label_at = np.array([-0.28 * h, 0.0])  # the id is printed on the back half
        pygame.font.init()
        self._fonts = {
            "hud": pygame.font.Font(None, max(12, round(self.hud_height * 0.85))),
            "id": pygame.font.Font(None, max(9, round(px * 0.75))),
            "role": pygame.font.Font(None, max(9, round(px * 0.6))),
            "banner": pygame.font.Font(None, max(16, round(self.width * 0.055))),
        }
        self._texts: dict[tuple[str, tuple, str], pygame.Surface] = {}
        self._background = self._draw_background()
        self._canvas = self._background.copy()

    @classmethod
    def for_league(cls, league, width: int = 640) -> Renderer:
        """A renderer for a :class:`~mirosot_sim.config.LeagueConfig` (its pitch, robot, ball)."""
        return cls(
            Pitch.from_config(league.pitch),
            width=width,
            robot_size=league.robot.size_cm / 100.0,
            ball_radius=league.ball.diameter_mm / 2000.0,
        )

    @property
    def background(self) -> pygame.Surface:
        """The pitch drawn once, that every frame starts from (do not draw on it)."""
        return self._background

    @property
    def size(self) -> tuple[int, int]:
        """(width, height) in pixels."""
        return self.width, self.height

    # --- coordinates --------------------------------------------------------------------

    def to_px(self, xy: np.ndarray) -> np.ndarray:
        """(…, 2) pitch points (m, +y up) -> screen pixels (+y down)."""
        xy = np.asarray(xy, dtype=float)
        out = np.empty(xy.shape)
        out[..., 0] = self._ox + xy[..., 0] * self.scale
        out[..., 1] = self._oy - xy[..., 1] * self.scale
        return out

    def _placed(self, poses: np.ndarray, local: np.ndarray) -> np.ndarray:
        """(n, k, 2) pixels of the (k, 2) robot-frame points ``local`` (m) on each of the
        (n, ≥3) poses [x, y, θ]."""
        c, s = np.cos(poses[:, 2])[:, None], np.sin(poses[:, 2])[:, None]
        lx, ly = local[:, 0], local[:, 1]
        x = poses[:, :1] + c * lx - s * ly
        y = poses[:, 1:2] + s * lx + c * ly
        return self.to_px(np.stack([x, y], axis=-1))

    # --- the pitch, drawn once ------------------------------------------------------------

    def _draw_background(self) -> pygame.Surface:
        p = self.pitch
        surf = rgb_surface((self.width, self.height))
        surf.fill(C.SURROUND)
        for _, block in p.wall_blocks():
            pygame.draw.polygon(surf, C.WALL, self.to_px(block).tolist())
        pygame.draw.polygon(surf, C.PITCH, self.to_px(p.outline).tolist())
        for side in (-1, 1):
            box = p.goal_box(side)
            pygame.draw.polygon(surf, C.GOAL, self.to_px(box.corners).tolist())
        for tri in p.corner_triangles():
            pygame.draw.polygon(surf, C.WALL, self.to_px(tri).tolist())
        lw = max(1, round(self.scale * 0.005))
        hl, hw = p.half_length, p.half_width

        def line(points) -> None:
            pygame.draw.lines(surf, C.LINES, False, self.to_px(np.array(points)).tolist(), lw)

        line([[0.0, -hw], [0.0, hw]])
        for side in (-1, 1):
            line(p.goal_mouth(side))
            for area in (p.goal_area(side), p.penalty_area(side)):
                front = side * (hl - (area.x1 - area.x0))
                line(
                    [
                        [side * hl, area.y0],
                        [front, area.y0],
                        [front, area.y1],
                        [side * hl, area.y1],
                    ]
                )
            if p.penalty_arc_depth > 0 and p.penalty_arc_half_width > 0:
                a = np.linspace(-np.pi / 2, np.pi / 2, 25)
                front = side * (hl - p.penalty_area_depth)
                arc = np.column_stack(
                    [
                        front - side * p.penalty_arc_depth * np.cos(a),
                        p.penalty_arc_half_width * np.sin(a),
                    ]
                )
                line(arc)
        centre = self.to_px(np.zeros(2)).tolist()
        pygame.draw.circle(surf, C.LINES, centre, p.centre_circle_radius * self.scale, lw)
        spot = max(1.5, 0.006 * self.scale)
        pygame.draw.circle(surf, C.LINES, centre, spot)
        for side in (-1, 1):
            pygame.draw.circle(surf, C.LINES, self.to_px(p.penalty_spot(side)).tolist(), spot)
        arm = 0.02 * self.scale
        for x, y in self.to_px(p.free_ball_spots).tolist():
            pygame.draw.line(surf, C.LINES, (x - arm, y), (x + arm, y), lw)
            pygame.draw.line(surf, C.LINES, (x, y - arm), (x, y + arm), lw)
        return surf

    # --- text ---------------------------------------------------------------------------

    def _text(self, text: str, colour: tuple, font: str) -> pygame.Surface:
        """Rendered text, cached: the clock changes once a second, names never."""
        key = (text, colour, font)
        surf = self._texts.get(key)
        if surf is None:
            if len(self._texts) > 512:
                self._texts.clear()
            surf = self._fonts[font].render(text, True, colour)
            self._texts[key] = surf
        return surf

    # --- a frame ------------------------------------------------------------------------

    def surface(self, frame: Frame) -> pygame.Surface:
        """Draw ``frame`` on the renderer's canvas and return it (valid until the next call)."""
        c = self._canvas
        c.blit(self._background, (0, 0))
        s = frame.state
        for team in TEAMS:
            self._draw_plan(c, frame, team)
        for team in TEAMS:
            if s.team_size(team):
                self._draw_robots(c, team, s.robots[team], frame.roles.get(team))
        bx, by = self.to_px(s.ball[:2]).tolist()
        r = max(2.0, self.ball_radius * self.scale)
        pygame.draw.circle(c, C.BALL, (bx, by), r)
        pygame.draw.circle(c, C.OUTLINE, (bx, by), r, 1)
        self._draw_hud(c, frame)
        return c

    def draw(self, frame: Frame) -> np.ndarray:
        """``frame`` as an (H, W, 3) uint8 RGB array of its own."""
        return rgb_array(self.surface(frame))

    def _draw_plan(self, c: pygame.Surface, frame: Frame, team: str) -> None:
        colour = C.PATH[team]
        for path in frame.paths.get(team, ()):
            if len(path) >= 2:
                pygame.draw.lines(c, colour, False, self.to_px(path).tolist(), self._line)
        targets = frame.targets.get(team)
        if targets is None or not len(targets):
            return
        ok = np.isfinite(targets).all(axis=1)
        if not ok.any():
            return
        t = targets[ok]
        centre = self.to_px(t[:, :2])
        tick = self._robot_px * 0.6
        tip = centre + tick * np.column_stack([np.cos(t[:, 2]), -np.sin(t[:, 2])])
        r = self._robot_px * 0.3
        for (x, y), end in zip(centre.tolist(), tip.tolist(), strict=True):
            pygame.draw.circle(c, colour, (x, y), r, self._line)
            pygame.draw.line(c, colour, (x, y), end, self._line)

    def _draw_robots(self, c: pygame.Surface, team: str, rob: np.ndarray, roles) -> None:
        body = self._placed(rob, self._body).tolist()
        front = self._placed(rob, self._front).tolist()
        label = self._placed(rob, self._label_at[None]).reshape(-1, 2).tolist()
        fill = C.TEAM[team]
        ink = C.OUTLINE if team == "yellow" else C.FRONT
        tag = self._robot_px * 0.55
        for i in range(len(rob)):
            pygame.draw.polygon(c, fill, body[i])
            pygame.draw.polygon(c, C.FRONT, front[i])
            pygame.draw.polygon(c, C.OUTLINE, body[i], 1)
            text = self._text(str(i), ink, "id")
            c.blit(text, text.get_rect(center=label[i]))
            if roles is not None and i < len(roles):
                name = ROLE_LABEL.get(roles[i], roles[i][:2].upper())
                role = self._text(name, C.PATH[team], "role")
                x, y = label[i]
                c.blit(role, role.get_rect(midleft=(x + tag + 2, y - tag)))

    def _draw_hud(self, c: pygame.Surface, frame: Frame) -> None:
        s = frame.state
        w, h = self.width, self.hud_height
        c.fill(C.HUD, (0, 0, w, h))
        pad = max(4, h // 3)
        x = pad
        for text, colour in (
            (f"blue {s.score['blue']}", C.TEAM["blue"]),
            (" - ", C.TEXT),
            (f"{s.score['yellow']} yellow", C.TEAM["yellow"]),
        ):
            surf = self._text(text, colour, "hud")
            c.blit(surf, surf.get_rect(midleft=(x, h / 2)))
            x += surf.get_width()
        minutes, seconds = divmod(int(s.t), 60)
        clock = f"{minutes}:{seconds:02d}  half {frame.half}"
        if frame.note:
            clock += f"  ({frame.note})"
        surf = self._text(clock, C.TEXT, "hud")
        c.blit(surf, surf.get_rect(center=(w / 2, h / 2)))
        if frame.call:
            surf = self._text(frame.call, C.DIM, "hud")
            c.blit(surf, surf.get_rect(midright=(w - pad, h / 2)))
            first = frame.call.split(" · ")[0]
            if frame.call_age < BANNER_SECONDS and not first.startswith("SEPARATION"):
                self._draw_banner(c, first)
        if frame.progress is not None:
            bar = max(2, round(w * 0.004))
            done = round(w * min(max(frame.progress, 0.0), 1.0))
            c.fill(C.TRACK, (0, self.height - bar, w, bar))
            c.fill(C.TEXT, (0, self.height - bar, done, bar))

    def _draw_banner(self, c: pygame.Surface, text: str) -> None:
        surf = self._text(text, C.TEXT, "banner")
        y = self._oy - 0.5 * self.pitch.half_width * self.scale  # above the centre circle
        pad = surf.get_height()
        box = surf.get_rect(center=(self.width / 2, y)).inflate(pad, pad // 2)
        shade = pygame.Surface(box.size)
        shade.set_alpha(C.BANNER[3])
        shade.fill(C.BANNER[:3])
        c.blit(shade, box.topleft)
        c.blit(surf, surf.get_rect(center=box.center))
