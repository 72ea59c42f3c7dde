"""``perception.Perception`` compiled with numba: one call per frame for every track.

At ten robots, two views and a ball the numpy reference is some forty small array calls a
frame (~100 µs); this is the same arithmetic in one loop (a few µs). Tests hold the two
to each other; ``MIROSOT_NUMPY=1`` runs the reference (``planners.accel``).
"""

from __future__ import annotations

import math

import numba

_jit = numba.njit(cache=True, nogil=True, error_model="numpy")
TWO_PI = 2 * math.pi


@_jit
def _wrap(a):
    return a - round(a / TWO_PI) * TWO_PI


@_jit
def update(pose, speed, ball, live, poses, seen, hist, own, gains, flags, out_rob, out_ball):
    """One frame of every track (see ``Perception.update``): predict to the picture's time
    (``flags[0]``: a new picture), correct by the detections, predict over the frames after
    the picture's (``flags[5]`` of them, from ``flags[4]``) into ``out_rob`` / ``out_ball``.
    ``gains``: [α xy, α θ, β v / dt, β ω / dt, α ball, β ball / dt, gate, dt]; ``flags``:
    [new picture, ring index before the picture's, the picture's, own commands fed, the
    first frame after the picture's, how many] (packed: numba's dispatch costs per
    argument)."""
    a_xy, a_th, bv, bw, ab, bb, gate, dt = (
        gains[0], gains[1], gains[2], gains[3], gains[4], gains[5], gains[6], gains[7]
    )  # fmt: skip
    new_pic, h_prev, h_pic, use_model = flags[0] != 0, flags[1], flags[2], flags[3] != 0
    first, steps, h = flags[4], flags[5], hist.shape[0]
    views, n = pose.shape[0], pose.shape[1]
    for v in range(views):
        for i in range(n):
            x, y, th = pose[v, i, 0], pose[v, i, 1], pose[v, i, 2]
            sv, sw = speed[v, i, 0], speed[v, i, 1]
            fed = use_model and own[v, i]
            if new_pic:
                nv, nw = sv, sw
                if fed:
                    nv += hist[h_pic, i, 0] - hist[h_prev, i, 0]
                    nw += hist[h_pic, i, 1] - hist[h_prev, i, 1]
                mv, mw = 0.5 * (sv + nv), 0.5 * (sw + nw)
                mid = th + 0.5 * mw * dt
                x += mv * math.cos(mid) * dt
                y += mv * math.sin(mid) * dt
                th += mw * dt
                sv, sw = nv, nw
            if seen[v, i]:
                rx, ry = poses[v, i, 0] - x, poses[v, i, 1] - y
                rt = _wrap(poses[v, i, 2] - th)
                if not live[v, i] or math.hypot(rx, ry) > gate:
                    x, y, th = poses[v, i, 0], poses[v, i, 1], poses[v, i, 2]
                    sv, sw = 0.0, 0.0
                    live[v, i] = True
                else:
                    along = rx * math.cos(th) + ry * math.sin(th)
                    x += a_xy * rx
                    y += a_xy * ry
                    th += a_th * rt
                    sv += bv * along
                    sw += bw * rt
            th = _wrap(th)
            pose[v, i, 0], pose[v, i, 1], pose[v, i, 2] = x, y, th
            speed[v, i, 0], speed[v, i, 1] = sv, sw
            pv, pw = sv, sw
            for k in range(steps):
                j = (first + k) % h
                nv, nw = sv, sw
                if fed:
                    nv += hist[j, i, 0] - hist[h_pic, i, 0]
                    nw += hist[j, i, 1] - hist[h_pic, i, 1]
                mv, mw = 0.5 * (pv + nv), 0.5 * (pw + nw)
                mid = th + 0.5 * mw * dt
                x += mv * math.cos(mid) * dt
                y += mv * math.sin(mid) * dt
                th += mw * dt
                pv, pw = nv, nw
            th = _wrap(th)
            out_rob[v, i, 0], out_rob[v, i, 1], out_rob[v, i, 2] = x, y, th
            out_rob[v, i, 3] = pv * math.cos(th)
            out_rob[v, i, 4] = pv * math.sin(th)
            out_rob[v, i, 5] = pw
        bx, by, bvx, bvy = ball[v, 0], ball[v, 1], ball[v, 2], ball[v, 3]
        if new_pic:
            bx += bvx * dt
            by += bvy * dt
        if seen[v, n]:
            rx, ry = poses[v, n, 0] - bx, poses[v, n, 1] - by
            if not live[v, n] or math.hypot(rx, ry) > gate:
                bx, by, bvx, bvy = poses[v, n, 0], poses[v, n, 1], 0.0, 0.0
                live[v, n] = True
            else:
                bx += ab * rx
                by += ab * ry
                bvx += bb * rx
                bvy += bb * ry
        ball[v, 0], ball[v, 1], ball[v, 2], ball[v, 3] = bx, by, bvx, bvy
        t = steps * dt
        out_ball[v, 0], out_ball[v, 1] = bx + bvx * t, by + bvy * t
        out_ball[v, 2], out_ball[v, 3] = bvx, bvy


@_jit
def sent(setpoints, wheels, gain, limit, radius, axle, hist, at):
    """``Perception.sent``: advance the model's wheels one frame on ``setpoints`` and record
    the modelled [v, ω] at ``hist[at]``."""
    n = wheels.shape[0]
    for i in range(n):
        for w in range(2):
            step = (setpoints[i, w] - wheels[i, w]) * gain
            wheels[i, w] += min(max(step, -limit), limit)
        hist[at, i, 0] = radius * (wheels[i, 0] + wheels[i, 1]) / 2
        hist[at, i, 1] = radius * (wheels[i, 1] - wheels[i, 0]) / axle
