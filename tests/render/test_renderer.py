"""The renderer draws what the frame holds, where it is, in the right colours (headless)."""

from __future__ import annotations

import collections

import numpy as np
import pygame
import pytest

from mirosot_sim.config import load_league
from mirosot_sim.frame import Frame
from mirosot_sim.render import Renderer, Window, colours
from mirosot_sim.state import WorldState

LEAGUE = load_league("middle")


def state(blue=(), yellow=(), ball=(0.0, 0.0), t=12.0, score=(2, 1)) -> WorldState:
    """A hand-made snapshot: robots as (x, y, θ) rows."""

    def rows(poses):
        out = np.zeros((len(poses), 6))
        if len(poses):
            out[:, :3] = poses
        return out

    robots = {"blue": rows(blue), "yellow": rows(yellow)}
    return WorldState(
        t=t,
        frame=int(t * 60),
        ball=np.array([*ball, 0.0, 0.0]),
        robots=robots,
        wheels={k: np.zeros((len(v), 2)) for k, v in robots.items()},
        commands={k: np.zeros((len(v), 2)) for k, v in robots.items()},
        score={"blue": score[0], "yellow": score[1]},
    )


@pytest.fixture(scope="module")
def renderer():
    return Renderer.for_league(LEAGUE, width=640)


def colour_around(img: np.ndarray, r: Renderer, xy, half_px: float) -> tuple:
    """The commonest colour in the square of half side ``half_px`` round pitch point ``xy``."""
    x, y = r.to_px(np.array(xy)).round().astype(int)
    h = int(half_px)
    patch = img[y - h : y + h + 1, x - h : x + h + 1].reshape(-1, 3)
    return collections.Counter(map(tuple, patch.tolist())).most_common(1)[0][0]


def test_the_array_is_rgb_uint8_of_the_renderers_size(renderer):
    img = renderer.draw(Frame(state(blue=[(0, 0, 0)])))
    assert img.shape == (renderer.height, renderer.width, 3) == (renderer.size[1], 640, 3)
    assert img.dtype == np.uint8 and img.flags.writeable and img.flags.c_contiguous
    assert renderer.height % 2 == 0
    assert not np.shares_memory(renderer.draw(Frame(state())), img)  # each call its own array


def test_robots_have_their_team_colour_and_the_ball_is_orange(renderer):
    frame = Frame(state(blue=[(-0.5, 0.2, 0.3)], yellow=[(0.6, -0.4, 2.0)], ball=(0.1, 0.5)))
    img = renderer.draw(frame)
    half = renderer.robot_size * renderer.scale * 0.4
    assert colour_around(img, renderer, (-0.5, 0.2), half) == colours.TEAM["blue"]
    assert colour_around(img, renderer, (0.6, -0.4), half) == colours.TEAM["yellow"]
    bx, by = renderer.to_px(np.array([0.1, 0.5])).round().astype(int)
    assert tuple(img[by, bx]) == colours.BALL
    assert tuple(img[by, bx + 20]) == colours.PITCH  # and nothing else is orange nearby


def test_y_is_flipped_and_x_is_not(renderer):
    img = renderer.draw(Frame(state(blue=[(0.7, 0.6, 0.0)], yellow=[(-0.7, -0.6, 0.0)])))
    blue = np.argwhere((img == colours.TEAM["blue"]).all(-1))
    yellow = np.argwhere((img == colours.TEAM["yellow"]).all(-1))
    hud = renderer.hud_height  # the scoreboard prints both colours: look at the pitch only
    blue, yellow = blue[blue[:, 0] > hud], yellow[yellow[:, 0] > hud]
    centre_row = (renderer.height + hud) / 2
    assert blue[:, 0].max() < centre_row < yellow[:, 0].min()  # +y is drawn up the screen
    assert yellow[:, 1].max() < renderer.width / 2 < blue[:, 1].min()  # +x to the right


def test_a_team_of_none_draws(renderer):
    img = renderer.draw(Frame(state(blue=[(0.0, 0.3, 0.0), (0.2, -0.3, 1.0)], yellow=[])))
    pitch = img[renderer.hud_height :]
    assert not (pitch == colours.TEAM["yellow"]).all(-1).any()
    assert (pitch == colours.TEAM["blue"]).all(-1).sum() > 2 * 100
    empty = renderer.draw(Frame(state()))  # no robots at all
    assert not (empty[renderer.hud_height :] == colours.TEAM["blue"]).all(-1).any()


def test_the_plan_is_drawn_along_the_path_and_at_the_target(renderer):
    path = np.column_stack([np.linspace(-0.6, 0.6, 30), np.full(30, -0.5)])
    frame = Frame(
        state(blue=[(-0.6, -0.5, 0.0)]),
        roles={"blue": ("striker",)},
        targets={"blue": np.array([[0.6, -0.5, 0.0]])},
        paths={"blue": (path,)},
    )
    img = renderer.draw(frame)
    bare = renderer.draw(Frame(state(blue=[(-0.6, -0.5, 0.0)])))
    for x in (-0.2, 0.0, 0.3):  # a 1-pixel line: within a pixel of the point
        px, py = renderer.to_px(np.array([x, -0.5])).round().astype(int)
        column = [tuple(c) for c in img[py - 1 : py + 2, px]]
        assert colours.PATH["blue"] in column
        assert colours.PATH["blue"] not in [tuple(c) for c in bare[py - 1 : py + 2, px]]
    px, py = renderer.to_px(np.array([0.6, -0.5 + 0.3 * renderer.robot_size])).astype(int)
    assert (img[py - 2 : py + 3, px - 2 : px + 3] == colours.PATH["blue"]).all(-1).any()  # ring
    nan = Frame(state(blue=[(0, 0, 0)]), targets={"blue": np.full((1, 3), np.nan)})
    renderer.draw(nan)  # a robot without a target: nothing to draw, no error


def test_a_call_is_shown_large_for_two_seconds(renderer):
    s = state()
    fresh = renderer.draw(Frame(s, call="GOAL blue", call_age=0.5))
    old = renderer.draw(Frame(s, call="GOAL blue", call_age=5.0))
    quiet = renderer.draw(Frame(s, call="SEPARATION blue 2", call_age=0.5))
    pitch = slice(renderer.hud_height, None)
    assert (fresh[pitch] != old[pitch]).any()
    assert (old[pitch] == quiet[pitch]).all()  # separations get no banner
    assert (renderer.draw(Frame(s))[pitch] == old[pitch]).all()


def test_a_progress_bar_fills_with_the_progress(renderer):
    img = renderer.draw(Frame(state(), progress=0.25))
    row = img[-1]
    lit = (row == colours.TEXT).all(-1)
    assert lit[: int(0.24 * renderer.width)].all() and not lit[int(0.26 * renderer.width) :].any()


def test_widths_are_checked():
    with pytest.raises(ValueError, match="width"):
        Renderer.for_league(LEAGUE, width=10)
    assert Renderer.for_league(LEAGUE, width=641).width == 642  # encoders want even sizes


def test_a_headless_human_window_shows_frames_and_reports_keys(renderer):
    with Window(renderer, title="test") as win:
        assert win.show(Frame(state(blue=[(0, 0, 0)]))) == []
        pygame.event.post(pygame.event.Event(pygame.KEYDOWN, key=pygame.K_SPACE))
        pygame.event.post(pygame.event.Event(pygame.KEYDOWN, key=pygame.K_RIGHT))
        pygame.event.post(pygame.event.Event(pygame.QUIT))
        assert win.show(Frame(state())) == ["space", "right", "quit"]
        assert win.tick(0) >= 0.0
        assert pygame.display.get_surface().get_size() == renderer.size
    assert not win.open


def test_a_live_match_frame_carries_roles_targets_and_paths():
    from mirosot_sim.match import Match

    match = Match.from_config("small", seed=1)
    for _ in range(3):
        match.step()
    frame = Frame.from_match(match)
    s = frame.state
    assert frame.roles["blue"][0] == "goalkeeper" and "striker" in frame.roles["yellow"]
    for team in ("blue", "yellow"):
        assert frame.targets[team].shape == (3, 3)
        starts = np.array([p[0] for p in frame.paths[team]])
        # planned from the observed (noisy) poses of the frame before: within a few cm
        assert np.abs(starts - s.robots[team][:, :2]).max() < 0.05
    assert frame.call == "KICK-OFF blue" and frame.call_age == pytest.approx(3 / 60)
    img = Renderer.for_league(match.world.league, width=320).draw(frame)
    assert img.shape[1] == 320
