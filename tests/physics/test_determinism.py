"""Same seed, same commands: bit-identical states; copies continue identically."""

from __future__ import annotations

import numpy as np
from physics.test_soak import random_commands

from mirosot_sim import World


def run(world: World, seed: int, frames: int) -> list[np.ndarray]:
    out = []
    for cmd in random_commands(world, np.random.default_rng(seed), frames):
        world.set_all_wheel_speeds(cmd)
        world.step(1)
        s = world.state()
        out.append(np.concatenate([s.ball, s.all_robots().ravel()]))
    return out


def test_same_seed_and_commands_give_bit_identical_states():
    a = World.from_config("middle")
    b = World.from_config("middle")
    a.reset(seed=11)
    b.reset(seed=11)
    a.place_ball(0.1, 0.1, 3.0, 1.0)
    b.place_ball(0.1, 0.1, 3.0, 1.0)
    ra, rb = run(a, 5, 1500), run(b, 5, 1500)
    assert all(np.array_equal(x, y) for x, y in zip(ra, rb, strict=True))
    assert not np.array_equal(ra[0], ra[-1])


def test_copy_continues_identically_and_independently():
    world = World.from_config("middle")
    world.reset(seed=1)
    world.place_ball(0.0, 0.2, 2.5, -1.0)
    run(world, 1, 400)  # contacts are live at the copy
    twin = world.copy()
    ra, rb = run(world, 2, 1500), run(twin, 2, 1500)
    assert all(np.array_equal(x, y) for x, y in zip(ra, rb, strict=True))
    ball, cmd, frame = (
        world.state().ball.copy(),
        world.state().commands["blue"][0].copy(),
        world.frame,
    )
    twin.place_ball(0.5, 0.5)
    twin.set_wheel_speeds("blue", 0, 10.0, 10.0)
    twin.step(1)
    # the twin's placement, set-points and step leave the original as it was
    assert twin.state().commands["blue"][0].tolist() == [10.0, 10.0]
    assert world.state().commands["blue"][0].tolist() == cmd.tolist() != [10.0, 10.0]
    assert np.array_equal(world.state().ball, ball)
    assert (world.frame, twin.frame) == (frame, frame + 1)


def test_a_copy_logs_contacts_of_its_own():
    """The collision callbacks survive the pickle: a copy logs its own contacts, the same
    as the original's when it plays the same, and none of the original's."""
    world = World.from_config("middle", blue=2, yellow=0)
    world.place_robot("blue", 0, -0.3, 0.0, 0.0)
    world.place_robot("blue", 1, 0.0, 0.0, np.pi)  # face to face, 30 cm apart
    world.place_ball(0.6, 0.6)
    world.step(1)
    twin = world.copy()
    begins = {}
    for w in (world, twin):
        w.set_wheel_speeds("blue", 0, 40.0, 40.0)
        w.set_wheel_speeds("blue", 1, 40.0, 40.0)
        got = []
        for _ in range(30):
            w.step(1)
            got += w.contacts.begins
        begins[id(w)] = got
    assert begins[id(world)] == begins[id(twin)] and begins[id(world)][0][:2] == (0, 1)
    assert world.contacts.impulse and world.contacts.impulse == twin.contacts.impulse
    # the twin alone drives robot 0 into the ball: only the twin logs the touch
    twin.place_ball(*(twin.state().robots["blue"][0, :2] + [-0.06, 0.0]))
    twin.set_wheel_speeds("blue", 0, -40.0, -40.0)
    world.set_wheel_speeds("blue", 0, 0.0, 0.0)
    touched = {id(world): [], id(twin): []}
    for _ in range(20):
        for w in (world, twin):
            w.step(1)
            touched[id(w)] += w.contacts.ball_touches()
    assert set(touched[id(twin)]) == {0} and touched[id(world)] == []


def test_a_run_that_copies_is_itself_reproducible():
    def scripted() -> list[np.ndarray]:
        w = World.from_config("small")
        w.reset(seed=4)
        out = run(w, 9, 300)
        w.copy()
        return out + run(w, 10, 300)

    assert all(np.array_equal(x, y) for x, y in zip(scripted(), scripted(), strict=True))


def test_reset_replays_bit_for_bit_whatever_was_played_before():
    world = World.from_config("small")
    fresh = run(world, 3, 600)  # from construction (which resets)
    world.place_ball(0.2, 0.1, 3.0, 2.0)
    run(world, 4, 900)  # contacts, warm-started joints, a grown collision tree
    space = world.space
    world.reset(seed=0)
    assert world.space is not space  # re-seated from the space as built
    again = run(world, 3, 600)
    assert all(np.array_equal(x, y) for x, y in zip(fresh, again, strict=True))
