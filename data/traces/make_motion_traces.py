#!/usr/bin/env python3
"""Writes the scripted motion traces of issue 17 (swing_x, swing_y, circle, toss) next to this file.

Each is a Wii Remote held level (no MotionPlus) sampled at 100 Hz for 6 s (toss: 8 s), in the format of
docs/player.md ("Trace format"). The remote reads specific force in counts: 100 counts per g
(input.wiimote.accel_counts_per_g), x to the right, y away from the visitor, z up, so a level
remote reads (0, 0, 100) and a pan accelerating by a (m/s^2) reads 100 * a / g more on x and y.
The pan's displacement p(t) is scripted, and a(t) = p''(t) in closed form:

  swing_x  p_x = A sin(2 pi f t), f = 1.5 Hz, A = 0.10 m (peak 0.9 g), from 0.3 s to the end
  swing_y  p_y = A sin(2 pi f t), f = 1.2 Hz, A = 0.15 m (peak 0.87 g), from 0.3 s to the end
  circle   p = R (cos wt, sin wt), counter-clockwise seen from above, f = 1.2 Hz, R = 0.12 m (0.7 g)
  toss     p_y = A exp(-u^2 / 2), u = (t - t_k) / s: a quick jerk forward and back, A = 0.05 m,
           s = 0.06 s (peak 1.4 g), t_k = 0.6, 2.6, 4.6, 6.6 s (every 2 s; this trace runs 8 s)
  tour     the demo's 18 s visit: rest to 2 s, swing_x to 6 s, circle to 10 s, tosses at 10.6,
           12.6 and 14.6 s, rest to the end (each motion starting at its own phase 0)

Swings and circles stay above half a g so the tilt filter's gravity gate (input.filter.gravity_band
0.12) never mistakes them for a tilt. One count of deterministic noise (a fixed cycle, as in
idle.trace) keeps the samples from being perfectly clean. Run: python3 make_motion_traces.py
"""

import math
import os

G = 9.80665
COUNTS_PER_G = 100.0
RATE_HZ = 100
DURATION_S = 6.0
START_S = 0.3
NOISE = [(-1, 1, 0), (1, 0, -1), (0, -1, 1)]


def swing(axis, f, amp):
    w = 2.0 * math.pi * f

    def accel(t):
        if t < START_S:
            return (0.0, 0.0)
        a = -amp * w * w * math.sin(w * (t - START_S))
        return (a, 0.0) if axis == 0 else (0.0, a)

    return accel


def circle(f, radius):
    w = 2.0 * math.pi * f

    def accel(t):
        if t < START_S:
            return (0.0, 0.0)
        ph = w * (t - START_S)
        return (-radius * w * w * math.cos(ph), -radius * w * w * math.sin(ph))

    return accel


def toss(amp, sigma, centres):
    def accel(t):
        a = 0.0
        for c in centres:
            u = (t - c) / sigma
            a += amp / (sigma * sigma) * (u * u - 1.0) * math.exp(-0.5 * u * u)
        return (0.0, a)

    return accel


def shifted(accel, begin, end):
    """accel(t - begin + START_S) on [begin, end), zero elsewhere: a motion placed in a tour."""

    def a(t):
        return accel(t - begin + START_S) if begin <= t < end else (0.0, 0.0)

    return a


def tour():
    parts = [shifted(swing(0, 1.5, 0.10), 2.0, 6.0), shifted(circle(1.2, 0.12), 6.0, 10.0),
             toss(0.05, 0.06, [10.6, 12.6, 14.6])]

    def a(t):
        xs = [p(t) for p in parts]
        return (sum(x[0] for x in xs), sum(x[1] for x in xs))

    return a


def write(name, comment, accel, duration_s=DURATION_S):
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), name + ".trace")
    lines = ["noodlepan-trace 1", "dt_s 0.0166666666666666664", "# " + name + ": " + comment]
    for k in range(int(duration_s * RATE_HZ) + 1):
        t = k / RATE_HZ
        ax, ay = accel(t)
        n = NOISE[k % len(NOISE)]
        cx = round(COUNTS_PER_G * ax / G) + n[0]
        cy = round(COUNTS_PER_G * ay / G) + n[1]
        lines.append("%.2f wii_accel %d %d %d" % (t, cx, cy, 100 + n[2]))
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def main():
    write("swing_x", "scripted Wii Remote swung left-right, 1.5 Hz, 0.10 m (make_motion_traces.py)",
          swing(0, 1.5, 0.10))
    write("swing_y", "scripted Wii Remote swung forward-back, 1.2 Hz, 0.15 m (make_motion_traces.py)",
          swing(1, 1.2, 0.15))
    write("circle", "scripted Wii Remote moved in a counter-clockwise circle, 1.2 Hz, 0.12 m (make_motion_traces.py)",
          circle(1.2, 0.12))
    write("toss", "scripted Wii Remote tossed forward and back every 2 s, 0.05 m (make_motion_traces.py)",
          toss(0.05, 0.06, [0.6, 2.6, 4.6, 6.6]), 8.0)
    write("tour", "scripted visit: rest, swing_x, circle, tosses, rest (make_motion_traces.py)", tour(), 18.0)


if __name__ == "__main__":
    main()
