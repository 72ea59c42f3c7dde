"""Long runs of random wheel commands: nothing breaks, leaves the pitch or sinks into a wall."""

from __future__ import annotations

import numpy as np

from mirosot_sim import World
from mirosot_sim.state import robot_corners

SINK_LIMIT = 0.005  # m a robot's corner may press into a wall


def random_commands(world: World, rng: np.random.Generator, frames: int):
    """Yield (n, 2) wheel commands, each robot's held for 0.1–1 s."""
    n, m = world.n_robots, world.robot.max_wheel_speed
    cmd, hold = np.zeros((n, 2)), np.zeros(n, dtype=int)
    for _ in range(frames):
        hold -= 1
        due = hold <= 0
        cmd[due] = rng.uniform(-m, m, (int(due.sum()), 2))
        hold[due] = rng.integers(6, 60, int(due.sum()))
        yield cmd


def test_soak_100k_frames_ten_robots_random_commands():
    world = World.from_config("middle")
    world.reset(seed=3)
    p, size, rad = world.pitch, world.robot.size, world.ball_radius
    rng = np.random.default_rng(3)
    worst_sink, ball_worst = 0.0, np.inf
    for cmd in random_commands(world, rng, 100_000):
        world.set_all_wheel_speeds(cmd)
        world.step(1)
        s = world.state()
        robots = s.all_robots()
        assert np.isfinite(robots).all() and np.isfinite(s.ball).all(), s.frame
        centre = p.wall_distance(robots[:, :2])
        assert (centre > 0).all(), s.frame  # every robot on the pitch
        sink = -float(p.wall_distance(robot_corners(robots, size)).min())
        worst_sink = max(worst_sink, sink)
        assert sink < SINK_LIMIT, (s.frame, sink)
        ball_worst = min(ball_worst, float(p.wall_distance(s.ball[:2])))
        assert ball_worst > rad - 6.0 * world.dt, s.frame  # a 6 m/s ball's step, at most
    assert world.frame == 100_000
    assert worst_sink > 0.0  # the robots did hit walls
