#!/usr/bin/env python3
"""Flight dynamics planner for the drift to the slot and its stop (docs/leop.md, "Station
acquisition"): from the near-synchronous orbit the AKM left (the state at handover to normal
mode), four tangential burns with the east or west REA pair, each centred on an apsis of that
orbit, that drift the spacecraft to the slot longitude, stop it there and take out the
eccentricity; prints the event-file lines that command them.

Theory (linear, near-circular, near-synchronous):
- drift of the mean longitude: d(lambda)/dt = -1.5 n (a - a_s) / a_s, n the Earth's rotation rate,
  a_s the synchronous (osculating) semi-major axis with J2 (42166.3 km);
- a tangential burn dv changes the semi-major axis by da = 2 dv / n;
- and the eccentricity vector by 2 dv / v toward the burn's point (prograde; away from it
  retrograde), times sinc(n t / 2) for a burn of t seconds centred on the point.

Burns: A1 prograde at apogee (lowers e, starts the westward drift), A2 prograde at the perigee
half an orbit later, B1 retrograde at a perigee one orbit after A2, B2 retrograde at the apogee
half an orbit later (ends the drift). A2 and B2 are equal, y/2 each, and so are the parts of A1
and B1 beyond c1 and c2: the pairs' eccentricity changes cancel, c1 + c2 removes the AKM's
eccentricity and c1 - c2 the AKM's semi-major axis error. y, the drift speed, is solved so that
the mean longitude after B2 is the slot's.

usage: leop-drift-plan.py --t0 S --lon DEG --sma KM --ecc E --ta DEG --mass KG
                          [--slot DEG] [--thrust N] [--isp S] [--timer S]"""
import argparse
import math

MU = 398600.4418e9  # m^3/s^2, WGS84 / EGM96
OMEGA_E = 7.2921150e-5  # rad/s, the Earth's rotation rate
J2 = 1.08263e-3
RE = 6378.137e3  # m
G0 = 9.80665
LON_TOL = 0.05  # deg, the predicted longitude at a burn (reason where it is printed)
SMA_TOL = 2000.0  # m, the semi-major axis after a burn (reason where it is printed)


def sync_sma():
    """Osculating semi-major axis of a circular equatorial orbit turning with the Earth under
    J2: radius r with mu/r^3 (1 + 1.5 J2 (R/r)^2) = omega^2, osculating a = r (1 + 1.5 J2 (R/r)^2)
    (vis-viva with the faster circular speed)."""
    r = (MU / OMEGA_E**2) ** (1.0 / 3.0)
    for _ in range(20):
        r = (MU * (1.0 + 1.5 * J2 * (RE / r) ** 2) / OMEGA_E**2) ** (1.0 / 3.0)
    return r * (1.0 + 1.5 * J2 * (RE / r) ** 2)


A_S = sync_sma()
V_S = OMEGA_E * A_S


def drift_rate(a):
    """Mean-longitude drift [rad/s] at semi-major axis a [m]."""
    return -1.5 * OMEGA_E * (a - A_S) / A_S


def burn_time(dv, mass, thrust, isp):
    """Seconds of firing for dv at constant thrust from mass (the rocket equation)."""
    mdot = thrust / (isp * G0)
    return mass * (1.0 - math.exp(-dv / (isp * G0))) / mdot


def sinc(x):
    return 1.0 if abs(x) < 1e-12 else math.sin(x) / x


def fly(st, dvs, thrust, isp):
    """Propagates the plan: st has t, lam (mean longitude, rad), m (mean anomaly from the AKM
    orbit's perigee, rad), a (m), mass (kg); dvs the four burns [m/s]. Returns the burns
    (name, sign, dv, centre, duration, mass before) and the state after the last."""
    t, lam, m, a, mass = st["t"], st["lam"], st["m"], st["a"], st["mass"]
    out = []
    # Apsis targets in mean anomaly: apogee, perigee, the next perigee, apogee.
    targets = [math.pi, 2.0 * math.pi, 4.0 * math.pi, 5.0 * math.pi]
    signs = [1, 1, -1, -1]
    for k, (dv, tgt, sgn) in enumerate(zip(dvs, targets, signs)):
        while tgt < m:
            tgt += 2.0 * math.pi
        rate = OMEGA_E + drift_rate(a)  # the spacecraft's inertial angular rate
        dt = (tgt - m) / rate
        t, lam, m = t + dt, lam + drift_rate(a) * dt, tgt
        dur = burn_time(abs(dv), mass, thrust, isp)
        out.append(("A1 A2 B1 B2".split()[k], sgn, dv, t, dur, mass, lam))
        mass -= dur * thrust / (isp * G0)
        a += sgn * 2.0 * dv / OMEGA_E
    return out, {"t": t, "lam": lam, "m": m, "a": a, "mass": mass}


def plan(t0, lon, sma_km, ecc, ta, mass, slot, thrust, isp):
    a0 = sma_km * 1e3
    nu = math.radians(ta)
    # Mean anomaly and mean longitude from the true ones (equation of the centre, first order
    # in e): the burns go on the mean motion, the slot is a mean longitude.
    m0 = (nu - 2.0 * ecc * math.sin(nu)) % (2.0 * math.pi)
    st = {"t": t0, "lam": math.radians(lon) - 2.0 * ecc * math.sin(m0), "m": m0, "a": a0,
          "mass": mass}
    y = 0.0
    for _ in range(30):
        # c1, c2 with each burn's sinc factor (the arc it spans), from the last iteration.
        burns, _ = fly(st, split(a0, ecc, y, [1.0] * 4), thrust, isp)
        f = [sinc(OMEGA_E * b[4] / 2.0) for b in burns]
        dvs = split(a0, ecc, y, f)
        burns, end = fly(st, dvs, thrust, isp)
        miss = end["lam"] - math.radians(slot)
        if abs(miss) < 1e-10:
            break
        # Linear in y: d(lambda_end)/dy by a finite difference.
        dvs2 = split(a0, ecc, y + 0.01, f)
        _, end2 = fly(st, dvs2, thrust, isp)
        slope = (end2["lam"] - end["lam"]) / 0.01
        y -= miss / slope
    return burns, end, y, f


def split(a0, ecc, y, f):
    """The four dv [m/s]: A1 = c1 + y/2, A2 = y/2, B1 = c2 + y/2, B2 = y/2 with
    c1 - c2 = n (a_s - a0) / 2 (the semi-major axis) and
    (2 / v) (f1 A1 - f2 A2 + f3 B1 - f4 B2) = e (the eccentricity, along the AKM orbit's
    apsides: A1 and B1 move e away from perigee, A2 and B2 toward it)."""
    h = 0.5 * y
    d = 0.5 * OMEGA_E * (A_S - a0)  # c1 - c2
    # f1 (c2 + d + h) - f2 h + f3 (c2 + h) - f4 h = e v / 2
    c2 = (0.5 * ecc * V_S - f[0] * (d + h) + f[1] * h - f[2] * h + f[3] * h) / (f[0] + f[2])
    return [c2 + d + h, h, c2 + h, h]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--t0", type=float, required=True, help="time of the state [s]")
    ap.add_argument("--lon", type=float, required=True, help="FDM.LON [deg E]")
    ap.add_argument("--sma", type=float, required=True, help="FDM.SMA [km]")
    ap.add_argument("--ecc", type=float, required=True, help="FDM.ECC")
    ap.add_argument("--ta", type=float, required=True, help="FDM.TA [deg]")
    ap.add_argument("--mass", type=float, required=True, help="FDM.MASS [kg]")
    ap.add_argument("--slot", type=float, default=116.0, help="slot longitude [deg E]")
    ap.add_argument("--thrust", type=float, default=20.0, help="REA pair thrust [N]")
    ap.add_argument("--isp", type=float, default=220.0, help="REA specific impulse [s]")
    ap.add_argument("--timer", type=float, default=10.0,
                    help="restart of the eleven-second timer every this many s")
    a = ap.parse_args()
    burns, end, y, _ = plan(a.t0, a.lon, a.sma, a.ecc, a.ta, a.mass, a.slot, a.thrust, a.isp)
    a_drift = a.sma * 1e3 + 2.0 * (burns[0][2] + burns[1][2]) / OMEGA_E
    print("# drift plan: synchronous a %.1f km, drift %.3f deg/day between A2 and B1 "
          "(a %.1f km), total dv %.3f m/s, hydrazine %.2f kg"
          % (A_S * 1e-3, math.degrees(drift_rate(a_drift)) * 86400.0, a_drift * 1e-3,
             sum(abs(b[2]) for b in burns), a.mass - end["mass"]))
    print("# predicted after B2: mean longitude %.4f deg, a %.2f km (t %.0f s)"
          % (math.degrees(end["lam"]), end["a"] * 1e-3, end["t"]))
    a_before, acc = {}, a.sma * 1e3
    for name, sgn, dv, _, _, _, _ in burns:
        a_before[name] = acc
        acc += sgn * 2.0 * dv / OMEGA_E
    for name, sgn, dv, tc, dur, m, lam in burns:
        pair = (5, 6) if sgn > 0 else (7, 8)
        t_on = tc - dur / 2.0
        print("# burn %s: %s, REA %d+%d, dv %.3f m/s = %.1f s at %.0f N from %.1f kg, "
              "centred on T+%.1f, mean longitude there %.4f deg"
              % (name, "prograde" if sgn > 0 else "retrograde", pair[0], pair[1], dv, dur,
                 a.thrust, m, tc, math.degrees(lam)))
        print("T+%.0f tc ACE_CAL_START" % (t_on - 600.0))
        print("wait until ACE.CAL_STATE == 1 timeout 2")
        print("wait until ACE.CAL_STATE == 2 timeout 300")
        print("+1 tc ACE_MODE 2")
        print("expect ACE.MODE == 2 within 2")
        # The longitude the theory predicts at the burn's start (true = mean longitude within
        # 2 e sin(n t / 2) there, half the burn from the apsis). Tolerance 0.05 deg: the
        # osculating semi-major axis the plan starts from carries the Moon's and the Sun's
        # short-period terms (~1 km at this radius: 0.013 deg/day), the tesseral harmonics
        # accelerate the drift by ~0.002 deg/day^2 at 116 deg E, both over up to 2 days, margin 2.
        lam_on = math.degrees(lam - drift_rate(a_before[name]) * dur / 2.0)
        print("T+%.2f expect FDM.LON > %.3f and FDM.LON < %.3f"
              % (t_on, lam_on - LON_TOL, lam_on + LON_TOL))
        print("tc REA_FIRE %d" % pair[0])
        print("tc REA_FIRE %d" % pair[1])
        for _ in range(int(math.ceil(dur / a.timer)) - 1):
            print("+%g tc REA_TIMER_START" % a.timer)
        print("T+%.2f tc REA_STOP 0" % (t_on + dur))
        print("+60 tc ACE_MODE 0")
        print("expect ACE.MODE == 0 within 2")
        # The semi-major axis after the burn, da = 2 dv / n. Tolerance 2 km: the Moon's and the
        # Sun's short-period terms in the osculating value (~1 km), the ACE's attitude pulses
        # on REAs 1-4 and the timer's 0.25 s steps (< 0.1 km), margin 2.
        a_after = a_before[name] + sgn * 2.0 * dv / OMEGA_E
        print("expect FDM.SMA > %.1f and FDM.SMA < %.1f"
              % ((a_after - SMA_TOL) * 1e-3, (a_after + SMA_TOL) * 1e-3))


if __name__ == "__main__":
    main()
