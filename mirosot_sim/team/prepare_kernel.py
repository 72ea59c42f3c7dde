"""``Team.prepare`` up to its planning requests, compiled with numba in one call a team.

The reference is the plain-float Python of ``team``, ``roles``, ``tactics``, ``keeper``
and ``restarts``, which explains each rule; this repeats it line for line (roles, every
role's target, the restart holds, the unjamming and heading axes, the starts, the
obstacles and the contest for the ball). At five robots a team the Python costs ~55 µs a
frame, most of it interpreter overhead; this costs a few. Imported only when
:func:`planners.accel.enabled`. The numbers travel as one float vector packed by
:func:`team_params` (numba's dispatch costs per argument); a test holds this to the
reference over recorded matches.
"""

from __future__ import annotations

import math

import numba
import numpy as np

from mirosot_sim.team import aim_kernel, keeper, restarts, roles, tactics
from mirosot_sim.team.aim_kernel import clamp_xy, strike_aim
from planners import accel, strike, strike_kernel
from planners.strike_kernel import strike_goal

# the kernels and reference functions called here and the role codes are frozen into this
# module's cached machine code
DEPENDS = tuple(
    m.__file__ for m in (aim_kernel, strike_kernel, strike, roles, tactics, restarts, keeper)
)
accel.guard_cache(__file__, *DEPENDS)

# game phases as codes (GameState.phase)
PLAY, KICKOFF, FREE_BALL, PENALTY_KICK, GOAL_KICK = range(5)
PHASE_CODES = {"play": PLAY, "kickoff": KICKOFF, "free_ball": FREE_BALL}
PHASE_CODES.update(penalty_kick=PENALTY_KICK, goal_kick=GOAL_KICK)

# role codes: Role's values
KEEPER, STRIKER, SUPPORTER, DEFENDER = (int(r) for r in roles.Role)

# rows of the int state (4, n)
S_ROLE, S_STALLED, S_BACKING, S_FLIPPED = range(4)

# Indices into the vector built by ``team_params`` (its first T_LEN entries; the aim's
# and the strike's vectors follow).
(
    T_HL,
    T_HW,
    T_GA_DEPTH,
    T_GA_HW,
    T_PA_DEPTH,
    T_PA_HW,
    T_GOAL_HW,
    T_CIRCLE,
    T_MARGIN,
    T_CM_X,
    T_CM_Y,
    T_CM_CUT,
    T_CF_X,
    T_CF_Y,
    T_CF_CUT,
    T_KEEPER_LINE,
    T_CONTACT,
    T_RUN_IN,
    T_PUSH_LIMIT,
    T_DEFENCE_X,
    T_SPREAD,
    T_SUPPORT_GAP,
    T_TOP_SPEED,
    T_TURN_RATE,
    T_STRIKER_MARGIN,
    T_SWAP_MARGIN,
    T_FIXED,
    T_RADIUS,
    T_FREE_BALL,
    T_STALL,
    T_BACK_FRAMES,
    T_BACK_DISTANCE,
    T_AXIS_COS,
    T_AXIS_NEAR,
    T_CONTEST,
    T_BESIDE,
    T_STEP_OUT,
    T_PENALTY_Y,
    T_PA_ARC_D,
    T_PA_ARC_HW,
    T_CROWD,
    T_CROWD_GROW,
    T_AIM_AT,
    T_STRIKE_AT,
    T_LEN,
) = range(45)

HALF_PI = math.pi / 2
TWO_PI = 2.0 * math.pi

_jit = numba.njit(cache=True, nogil=True, error_model="numpy")


def team_params(team) -> np.ndarray:
    """The read-only float vector of a :class:`~mirosot_sim.team.team.Team`'s numbers
    (pitch, tactics, roles, robot, restart and unjamming constants), then the aim's and
    the strike's vectors."""
    tac, p, rk = team.tactics, team._pitch, team.roles
    ap = tactics._aim_params(p, tac.strike)
    cp = strike_kernel.strike_params(tac.strike)
    head = np.zeros(T_LEN)
    head[T_HL], head[T_HW] = p.half_length, p.half_width
    head[T_GA_DEPTH], head[T_GA_HW] = p.goal_area_depth, p.goal_area_half_width
    head[T_PA_DEPTH], head[T_PA_HW] = p.penalty_area_depth, p.penalty_area_half_width
    head[T_GOAL_HW], head[T_CIRCLE] = p.goal_half_width, p.centre_circle_radius
    head[T_MARGIN] = tac.margin
    head[T_CM_X : T_CM_CUT + 1] = tac._clamp_m
    head[T_CF_X : T_CF_CUT + 1] = tac._clamp_field
    head[T_KEEPER_LINE], head[T_CONTACT] = tac.keeper_line, tac.strike.contact_distance
    head[T_RUN_IN], head[T_PUSH_LIMIT] = tac.strike.run_in, tac.keeper_push_limit
    head[T_DEFENCE_X], head[T_SPREAD] = tac.defence_x, tac.DEFENCE_SPREAD
    head[T_SUPPORT_GAP] = tac.SUPPORT_GAP
    head[T_TOP_SPEED], head[T_TURN_RATE] = team.robot.max_speed, team.turn_rate
    head[T_STRIKER_MARGIN], head[T_SWAP_MARGIN] = rk.striker_margin_s, rk.swap_margin_m
    head[T_FIXED] = 0.0 if rk.fixed is None else 1.0
    head[T_RADIUS], head[T_FREE_BALL] = team.robot.radius, team.free_ball_distance
    head[T_STALL], head[T_BACK_FRAMES] = team.STALL_FRAMES, team.BACK_FRAMES
    head[T_BACK_DISTANCE] = team.BACK_DISTANCE
    head[T_AXIS_COS], head[T_AXIS_NEAR] = team.AXIS_COS, team.AXIS_NEAR
    head[T_CONTEST] = team.CONTEST
    head[T_BESIDE], head[T_STEP_OUT] = keeper.BESIDE, keeper.STEP_OUT
    head[T_PENALTY_Y] = p.goal_half_width - restarts.PENALTY_POST_GAP
    head[T_PA_ARC_D], head[T_PA_ARC_HW] = p.penalty_arc_depth, p.penalty_arc_half_width
    head[T_CROWD], head[T_CROWD_GROW] = tac.crowd_limit, tac.CROWD_COUNT_GROW
    head[T_AIM_AT], head[T_STRIKE_AT] = T_LEN, T_LEN + len(ap)
    out = np.concatenate([head, ap, cp])
    out.flags.writeable = False
    return out


def game_vector(game, team: str) -> np.ndarray:
    """[phase code, 1.0 if ``team`` takes the restart else 0.0, spot x, spot y (m)] of a
    GameState (None: play, :data:`PLAY_VECTOR`)."""
    if game is None:
        return PLAY_VECTOR
    sx, sy = game.spot if game.spot is not None else (0.0, 0.0)
    out = np.array([float(PHASE_CODES[game.phase]), float(game.takes(team)), sx, sy])
    out.flags.writeable = False  # as PLAY_VECTOR: one compiled signature for both
    return out


PLAY_VECTOR = np.array([float(PLAY), 0.0, 0.0, 0.0])
PLAY_VECTOR.flags.writeable = False


@_jit
def _strike(x, y, th, bx, by, bvx, bvy, ax, ay, tp):
    """Tactics._strike: (x, y, φ, run-in, speed)."""
    cp = tp[int(tp[T_STRIKE_AT]) :]
    gx, gy, phi, speed = strike_goal(x, y, th, bx, by, bvx, bvy, ax, ay, cp)
    cx, cy = clamp_xy(gx, gy, tp[T_CF_X], tp[T_CF_Y], tp[T_CF_CUT])
    return cx, cy, phi, tp[T_RUN_IN], speed


@_jit
def _guard_y(bx, by, vx, vy, keeper_y, side, line, contact, g, tp):
    """keeper.guard_y."""
    if bx * side > line - contact:
        y = by - math.copysign(tp[T_BESIDE], by - keeper_y)
        if g < abs(y) < abs(by) < g + tp[T_STEP_OUT]:
            return y
    elif vx * side > 0.05:
        y = by + vy * (side * line - bx) / vx
    else:
        y = by * 0.6
    return min(max(y, -g), g)


# the reference's own leaves, compiled (their caches follow their modules)
_out_of_disc = _jit(restarts._out_of_disc)
_push_along_line = _jit(keeper.push_along_line)


@_jit
def _assign(cost, depth, codes, striker, n, tp):
    """RoleKeeper.assign, in place on ``codes``; returns the striker."""
    if n <= 1 or tp[T_FIXED] != 0.0:
        return striker
    best = 1
    for i in range(2, n):
        if cost[i] < cost[best]:
            best = i
    cur = striker
    if cur < 0 or cost[best] < cost[cur] - tp[T_STRIKER_MARGIN]:
        cur = best
    # the others by depth, current defenders favoured; sorted stably (insertion)
    order = np.empty(n - 2, dtype=np.intp)
    key = np.empty(n - 2)
    k = 0
    for i in range(1, n):
        if i == cur:
            continue
        v = depth[i] - (tp[T_SWAP_MARGIN] if codes[i] == DEFENDER else 0.0)
        j = k
        while j > 0 and key[j - 1] > v:
            key[j], order[j] = key[j - 1], order[j - 1]
            j -= 1
        key[j], order[j] = v, i
        k += 1
    codes[0] = KEEPER
    for i in range(1, n):
        codes[i] = SUPPORTER
    codes[cur] = STRIKER
    for k in range((n - 1) // 2):
        codes[order[k]] = DEFENDER
    return cur


@_jit
def _in_penalty_area(u, y, tp, grow):
    """Pitch.in_penalty_area_grown of a centre ``u`` m towards its own goal, ``y`` m
    across, on the team's vector."""
    front = tp[T_HL] - tp[T_PA_DEPTH]
    if u >= front - grow:
        return abs(y) <= tp[T_PA_HW] + grow
    arc_d, arc_w = tp[T_PA_ARC_D], tp[T_PA_ARC_HW]
    if arc_d <= 0.0 or arc_w <= 0.0:
        return False
    a, b = (front - u) / (arc_d + grow), y / (arc_w + grow)
    return a * a + b * b <= 1.0


@_jit
def free_robots(own, keep, side, tp, front, half, out):
    """tactics.must_leave into ``out`` (n,) bool."""
    n = own.shape[0]
    total = 0
    for i in range(n):
        inside = _in_penalty_area(side * own[i, 0], own[i, 1], tp, tp[T_CROWD_GROW])
        out[i] = inside
        total += 1 if inside else 0
    crowded = total > tp[T_CROWD]
    for i in range(n):
        k = keep[i]
        field = k != 0
        in_box = field and k * own[i, 0] > front and abs(own[i, 1]) < half
        out[i] = in_box or (field and crowded and out[i])


@_jit
def prepare(own, others, ball, side, tp, game, state, back_to, striker, idx, poses):
    """Team.prepare's arrays for (n, 6) own and (m, 6) other robots, the ball (4,) and the
    defended ``side`` (±1.0): (goals (n, 3), arrival speeds, run-ins, starts (n, 4),
    obstacles (n, n + m, 2), touch (n,), keep (n,), the striker). Updates ``state`` (4, n)
    [roles, stalled, backing, flipped] and ``back_to`` (n, 3) in place; ``idx``/``poses``
    (k,)/(k, 4): an agent's target poses for those robots."""
    n, m = own.shape[0], others.shape[0]
    bx, by, bvx, bvy = ball[0], ball[1], ball[2], ball[3]
    attack = -side
    hl = tp[T_HL]
    codes = state[S_ROLE]
    # roles: time_to_ball, then the assignment
    cost = np.empty(n)
    depth = np.empty(n)
    top, turn_rate = tp[T_TOP_SPEED], tp[T_TURN_RATE]
    for i in range(n):
        x, y, th = own[i, 0], own[i, 1], own[i, 2]
        dx, dy = bx - x, by - y
        turn = abs(math.asin(abs(math.sin(math.atan2(dy, dx) - th)))) / turn_rate
        wrong_side = max(0.0, (x - bx) * attack)
        cost[i] = (math.hypot(dx, dy) + 1.5 * wrong_side) / top + turn
        depth[i] = hl - side * x
    striker = _assign(cost, depth, codes, striker, n, tp)

    # targets (Tactics.target_rows)
    goals = np.empty((n, 3))
    arrive = np.zeros(n)
    run_in = np.zeros(n)
    margin = tp[T_MARGIN]
    front = hl - tp[T_GA_DEPTH] - margin
    ga_hw = tp[T_GA_HW]
    n_def = 0
    for i in range(n):
        if codes[i] == DEFENDER:
            n_def += 1
    ap = tp[int(tp[T_AIM_AT]) : int(tp[T_STRIKE_AT])]
    for i in range(n):
        role = codes[i]
        x0, y0, th0 = own[i, 0], own[i, 1], own[i, 2]
        if role == KEEPER:
            line, contact = tp[T_KEEPER_LINE], tp[T_CONTACT]
            g = tp[T_GOAL_HW] - 0.03
            gy = _guard_y(bx, by, bvx, bvy, y0, side, line, contact, g, tp)
            px, py, pth, speed, length = side * line, gy, HALF_PI, 0.0, 0.0
            in_box = bx * side > hl - tp[T_PA_DEPTH] and abs(by) < tp[T_PA_HW]
            if in_box and abs(bx) < hl and math.hypot(bvx, bvy) < 0.3:
                if bx * side > line - contact:  # beside it (keeper.beside): pushed along
                    pose, speed, length = _push_along_line(
                        bx, by, y0, side, line, contact, tp[T_PUSH_LIMIT]
                    )
                    px, py, pth = pose
                else:  # clear it, from within the penalty area
                    a = math.atan2(-0.5 * by, -side)
                    ax, ay = bx + math.cos(a), by + math.sin(a)
                    sx, sy, sth, sk, sv = _strike(x0, y0, th0, bx, by, bvx, bvy, ax, ay, tp)
                    if hl > sx * side > hl - tp[T_PA_DEPTH] and abs(sy) < tp[T_PA_HW]:
                        px, py, pth, length, speed = sx, sy, sth, sk, sv
            goals[i, 0], goals[i, 1], goals[i, 2] = px, py, pth
            arrive[i], run_in[i] = speed, length
            continue
        speed = 0.0
        if role == STRIKER:
            if game[0] == PENALTY_KICK and game[1] == 1.0 and m > 0:  # restarts.penalty_aim
                near, best = 0, np.inf
                for j in range(m):
                    d = math.hypot(others[j, 0] - attack * hl, others[j, 1])
                    if d < best:
                        near, best = j, d
                ax, ay = attack * hl, tp[T_PENALTY_Y]
                if others[near, 1] > 0.0:
                    ay = -ay
            else:
                ax, ay = strike_aim(bx, by, attack, ap)
            x, y, th, length, speed = _strike(x0, y0, th0, bx, by, bvx, bvy, ax, ay, tp)
            if not (x * side > front and abs(y) < ga_hw + margin):
                goals[i, 0], goals[i, 1], goals[i, 2] = x, y, th
                arrive[i], run_in[i] = speed, length
                continue
            speed = 0.0
        elif role == DEFENDER:  # Tactics.defence_spot; k: its place by y, highest first
            k = 0
            for j in range(n):
                above = own[j, 1] > y0 or (own[j, 1] == y0 and j < i)
                if codes[j] == DEFENDER and j != i and above:
                    k += 1
            line, reach = tp[T_DEFENCE_X], tp[T_PA_HW]
            if side * bx < line - 1e-9:
                y = (hl - line) / (hl - side * bx) * by
            else:
                y = math.copysign(reach, by)
            if n_def > 1:
                spread = tp[T_SPREAD]
                y = min(max(y, -reach + spread / 2), reach - spread / 2)
                y += spread / 2 if k % 2 == 0 else -spread / 2
            y = min(max(y, -reach), reach)
            x = side * hl - side * (hl - line)
            th = HALF_PI
        else:  # supporter
            wing = -math.copysign(1.0, by) if abs(by) > 0.05 else 1.0
            x, y = bx - attack * 0.35, 0.45 * by + wing * 0.25
            th = 0.0 if attack > 0 else math.pi
            x = side * min(side * x, tp[T_DEFENCE_X] - tp[T_SUPPORT_GAP])
        x, y = clamp_xy(x, y, tp[T_CM_X], tp[T_CM_Y], tp[T_CM_CUT])
        if x * side > front and abs(y) < ga_hw + margin:
            x = side * front
        goals[i, 0], goals[i, 1], goals[i, 2] = x, y, th
        arrive[i], run_in[i] = speed, 0.0

    # restarts.hold
    phase = int(game[0])
    if phase != PLAY:
        ours = game[1] != 0.0
        sx, sy, r = game[2], game[3], tp[T_RADIUS]
        for i in range(n):
            role = codes[i]
            if role == KEEPER and phase != KICKOFF:
                continue
            if role == STRIKER and (ours or phase == FREE_BALL):
                continue
            x, y, th = goals[i, 0], goals[i, 1], goals[i, 2]
            if phase == KICKOFF:
                x = side * max(side * x, r)
                if not ours:
                    x, y = _out_of_disc(x, y, 0.0, 0.0, tp[T_CIRCLE] + r, side)
            elif phase == PENALTY_KICK:
                goal = 1.0 if sx > 0 else -1.0
                x = goal * min(goal * x, -r - restarts.PENALTY_WAIT_GAP)
                if x != goals[i, 0]:
                    y, th = own[i, 1], own[i, 2]
            elif phase == GOAL_KICK:
                if not ours:
                    goal = 1.0 if sx > 0 else -1.0
                    pfront = hl - tp[T_PA_DEPTH] - r
                    if goal * x > pfront and abs(y) < tp[T_PA_HW] + r:
                        x = goal * pfront
            else:
                x, y = _out_of_disc(x, y, sx, sy, tp[T_FREE_BALL] + r, side)
            if x != goals[i, 0] or y != goals[i, 1] or th != goals[i, 2]:
                goals[i, 0], goals[i, 1], goals[i, 2] = x, y, th
                arrive[i], run_in[i] = 0.0, 0.0

    # Team._unjam
    stalled, backing = state[S_STALLED], state[S_BACKING]
    limit, back_m = int(tp[T_STALL]), tp[T_RADIUS] + 0.01
    for i in range(n):
        if backing[i] == 0:
            x, y, th = own[i, 0], own[i, 1], own[i, 2]
            gx, gy = goals[i, 0], goals[i, 1]
            far = math.hypot(gx - x, gy - y) > 0.05
            slow = math.hypot(own[i, 3], own[i, 4]) < 0.05
            stalled[i] = stalled[i] + 1 if (far and slow) else 0
            if stalled[i] < limit:
                continue
            stalled[i] = 0
            backing[i] = int(tp[T_BACK_FRAMES])
            ux, uy = math.cos(th), math.sin(th)
            if ux * (gx - x) + uy * (gy - y) > 0:
                ux, uy = -ux, -uy
            qx, qy = x + ux * tp[T_BACK_DISTANCE], y + uy * tp[T_BACK_DISTANCE]
            qx = min(max(qx, -hl + back_m), hl - back_m)
            qy = min(max(qy, -tp[T_HW] + back_m), tp[T_HW] - back_m)
            back_to[i, 0], back_to[i, 1], back_to[i, 2] = qx, qy, th
        backing[i] -= 1
        goals[i, 0], goals[i, 1], goals[i, 2] = back_to[i, 0], back_to[i, 1], back_to[i, 2]
        arrive[i], run_in[i] = 0.0, 0.0

    # Team._axes
    flipped = state[S_FLIPPED]
    for i in range(n):
        if arrive[i] > 0.0 or run_in[i] > 0.0:
            flipped[i] = 0
            continue
        gx, gy, th = goals[i, 0], goals[i, 1], goals[i, 2]
        dx, dy = gx - own[i, 0], gy - own[i, 1]
        d = math.hypot(dx, dy)
        if d > tp[T_AXIS_NEAR]:
            c = (math.cos(th) * dx + math.sin(th) * dy) / d
            if c < -tp[T_AXIS_COS]:
                flipped[i] = 1
            elif c > tp[T_AXIS_COS]:
                flipped[i] = 0
        if flipped[i] != 0:
            a = th + math.pi  # math.remainder(a, 2π), which numba lacks: exact for |a| < 4π
            goals[i, 2] = a - np.rint(a / TWO_PI) * TWO_PI

    for k in range(idx.shape[0]):  # an agent's orders
        i = idx[k]
        goals[i, 0], goals[i, 1], goals[i, 2] = poses[k, 0], poses[k, 1], poses[k, 2]
        arrive[i], run_in[i] = poses[k, 3], 0.0

    starts = np.empty((n, 4))
    for i in range(n):
        th = own[i, 2]
        starts[i, 0], starts[i, 1], starts[i, 2] = own[i, 0], own[i, 1], th
        starts[i, 3] = own[i, 3] * math.cos(th) + own[i, 4] * math.sin(th)

    # obstacles: every other robot (team mates, then opponents), then the ball; for a
    # robot striking, the opponents contesting the ball just before it (Team._contest)
    cols = n + m
    near = np.zeros(m, dtype=np.bool_)
    n_near = 0
    any_strike = False
    for i in range(n):
        if run_in[i] > 0.0:
            any_strike = True
    if any_strike:
        r, line = tp[T_CONTEST], hl - tp[T_GA_DEPTH]
        for j in range(m):
            x, y = others[j, 0], others[j, 1]
            if abs(x - bx) >= r or abs(y - by) >= r or not math.hypot(x - bx, y - by) < r:
                continue
            if not (-side * x >= line and abs(y) <= ga_hw):
                near[j] = True
                n_near += 1
    obstacles = np.empty((n, cols, 2))
    touch = np.ones(n, dtype=np.intp)
    keep = np.empty(n, dtype=np.intp)
    for i in range(n):
        c = 0
        for j in range(n):
            if j != i:
                obstacles[i, c, 0], obstacles[i, c, 1] = own[j, 0], own[j, 1]
                c += 1
        contest = n_near > 0 and run_in[i] > 0.0
        for j in range(m):
            if not (contest and near[j]):
                obstacles[i, c, 0], obstacles[i, c, 1] = others[j, 0], others[j, 1]
                c += 1
        if contest:
            for j in range(m):
                if near[j]:
                    obstacles[i, c, 0], obstacles[i, c, 1] = others[j, 0], others[j, 1]
                    c += 1
            touch[i] = 1 + n_near
        obstacles[i, c, 0], obstacles[i, c, 1] = bx, by
        keep[i] = 0 if (codes[i] == KEEPER or n == 1) else int(side)
    return goals, arrive, run_in, starts, obstacles, touch, keep, striker
