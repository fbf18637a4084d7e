#!/usr/bin/env python3
"""Flight dynamics planner for a large spin-axis reorientation by sun-synchronous precession
(docs/leop.md, "Reorientation to the orbit normal"): splits the turn from the spin axis (the
angular momentum direction the ground determined) to a target direction into segments of at most
--seg-deg, each flown at one pulse phase after the sun pulse, and prints the event-file lines that
command them (ACE_PREC_PHASE, ACE_PREC_COUNT, TC_ARM 373, ACE_PREC_START).

A pulse at phase phi moves the momentum toward the direction phi of spin after the Sun's
projection across the spin axis (the direction the SSA slit faces at the sun pulse), by
T w sinc(omega w / 2) / |H|. Within a segment the phase is fixed while the Sun's projection turns
with the spin axis, so the path curves: the planner follows it pulse by pulse, and each segment
starts from where the last one is predicted to end, aimed along the great circle to the target.

Directions are right ascension and declination in degrees (the simulator's inertial frame).

usage: leop-reorient-plan.py --spin RA DEC --target RA DEC --sun RA DEC --h NMS --period S
                             [--torque NM] [--width-ms MS] [--seg-deg DEG]"""
import argparse
import math


def unit(v):
    n = math.sqrt(sum(x * x for x in v))
    return [x / n for x in v]


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def radec(ra, dec):
    ra, dec = math.radians(ra), math.radians(dec)
    return [math.cos(dec) * math.cos(ra), math.cos(dec) * math.sin(ra), math.sin(dec)]


def perp(v, h):
    """The part of v across h, normalised."""
    return unit([x - dot(v, h) * y for x, y in zip(v, h)])


def direction(h, sun, phase):
    """Where a pulse at this phase moves the momentum: phase of spin after the Sun's projection."""
    u = perp(sun, h)
    w = cross(h, u)
    c, s = math.cos(phase), math.sin(phase)
    return [c * a + s * b for a, b in zip(u, w)]


def phase_to(h, sun, target):
    d = perp(target, h)
    u = perp(sun, h)
    return math.atan2(dot(d, cross(h, u)), dot(d, u)) % (2 * math.pi)


def turn(h, d, ang):
    return unit([math.cos(ang) * a + math.sin(ang) * b for a, b in zip(h, d)])


def angle(a, b):
    return math.acos(max(-1.0, min(1.0, dot(a, b))))


def plan(h, target, sun, step, seg):
    out = []
    while True:
        left = angle(h, target)
        n = int(round(min(left, seg) / step))
        if n == 0:
            return out, h
        phi = phase_to(h, sun, target)
        for _ in range(n):
            h = turn(h, direction(h, sun, phi), step)
        out.append((phi, n, h))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--spin", nargs=2, type=float, required=True, metavar=("RA", "DEC"))
    ap.add_argument("--target", nargs=2, type=float, required=True, metavar=("RA", "DEC"))
    ap.add_argument("--sun", nargs=2, type=float, required=True, metavar=("RA", "DEC"))
    ap.add_argument("--h", type=float, required=True, help="angular momentum [N m s]")
    ap.add_argument("--period", type=float, required=True, help="spin period [s]")
    ap.add_argument("--torque", type=float, default=3.0, help="REA torque [N m] (REA 1: 3)")
    ap.add_argument("--width-ms", type=float, default=500.0, help="pulse width [ms]")
    ap.add_argument("--seg-deg", type=float, default=10.0, help="longest segment [deg]")
    a = ap.parse_args()
    w, width = 2 * math.pi / a.period, a.width_ms * 1e-3
    x = 0.5 * w * width
    step = a.torque * width * math.sin(x) / x / a.h
    h, target, sun = radec(*a.spin), radec(*a.target), radec(*a.sun)
    segs, end = plan(h, target, sun, step, math.radians(a.seg_deg))
    print("# reorientation: %.3f deg in %d segments, %.5f deg a pulse, %d pulses, ~%.0f s;"
          % (math.degrees(angle(h, target)), len(segs), math.degrees(step),
             sum(n for _, n, _ in segs), sum(n for _, n, _ in segs) * a.period))
    print("# predicted end %.4f deg from the target" % math.degrees(angle(end, target)))
    for k, (phi, n, hk) in enumerate(segs):
        print("# segment %d: %d pulses at %.2f deg, predicted %.3f deg from the target"
              % (k + 1, n, math.degrees(phi), math.degrees(angle(hk, target))))
        print("+5 tc ACE_PREC_PHASE %.2f" % math.degrees(phi))
        print("+1 tc ACE_PREC_COUNT %d" % n)
        print("+1 tc TC_ARM 373")
        print("tc ACE_PREC_START START")
        print("wait until TOC.MODE == 1 timeout 2")
        print("wait until TOC.MODE == 0 timeout %d" % int(math.ceil(n * a.period * 1.2 + 60)))
        print("expect TOC.PULSES_DONE == %d" % n)


if __name__ == "__main__":
    main()
