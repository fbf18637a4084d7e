#!/usr/bin/env python3
"""Flight dynamics planner for the recovery of a sub-synchronous orbit (docs/leop.md,
"Contingencies"): a Hohmann transfer with the east REA pair (5+6, prograde in Earth pointing)
from the near-circular orbit an under-performing launcher or AKM left to the synchronous radius;
prints the event-file lines that command it in ACE E/W stationkeeping mode.

Two-body (vis-viva) with the finite burns centred on their apsides: burn 1 at the perigee of the
orbit now raises the apogee to the synchronous radius R, burn 2 at that apogee, half the transfer
orbit later, circularises there:
    dv1 = sqrt(mu (2/rp - 2/(rp + R))) - sqrt(mu (2/rp - 1/a)),
    dv2 = sqrt(mu / R) - sqrt(mu (2/R - 2/(rp + R))).
Burn times from the rocket equation at the pair's thrust and specific impulse.

usage: leop-raise-plan.py --t0 S --sma KM --ecc E --ta DEG --mass KG [--lead S]
                          [--thrust N] [--isp S] [--timer S]"""
import argparse
import math

MU = 398600.4418e9  # m^3/s^2
OMEGA_E = 7.2921150e-5  # rad/s
G0 = 9.80665
R_SYNC = (MU / OMEGA_E**2) ** (1.0 / 3.0)  # the Keplerian synchronous radius, 42164.2 km
SMA_TOL = 5000.0  # m, the semi-major axis after a burn (reason where it is printed)


def mean_anomaly(ta, e):
    """Kepler: true anomaly [rad] to mean anomaly [rad], 0..2 pi."""
    E = 2.0 * math.atan(math.sqrt((1.0 - e) / (1.0 + e)) * math.tan(ta / 2.0))
    return (E - e * math.sin(E)) % (2.0 * math.pi)


def burn_time(dv, mass, thrust, isp):
    mdot = thrust / (isp * G0)
    return mass * (1.0 - math.exp(-dv / (isp * G0))) / mdot


def plan(t0, sma_km, ecc, ta, mass, lead, thrust, isp):
    """The two burns as (name, dv, centre time, duration, mass before, a after [m])."""
    a = sma_km * 1e3
    rp = a * (1.0 - ecc)
    at = 0.5 * (rp + R_SYNC)
    dv1 = math.sqrt(MU * (2.0 / rp - 1.0 / at)) - math.sqrt(MU * (2.0 / rp - 1.0 / a))
    dv2 = math.sqrt(MU / R_SYNC) - math.sqrt(MU * (2.0 / R_SYNC - 1.0 / at))
    n = math.sqrt(MU / a**3)
    t1 = t0 + (2.0 * math.pi - mean_anomaly(math.radians(ta), ecc)) / n
    while t1 - t0 < lead:
        t1 += 2.0 * math.pi / n
    d1 = burn_time(dv1, mass, thrust, isp)
    m2 = mass - d1 * thrust / (isp * G0)
    t2 = t1 + math.pi * math.sqrt(at**3 / MU)
    d2 = burn_time(dv2, m2, thrust, isp)
    return [("1", dv1, t1, d1, mass, at), ("2", dv2, t2, d2, m2, R_SYNC)]


def plan_apogee(t0, sma_km, ecc, ta, mass, nburns, thrust, isp):
    """Circularisation at the apogee radius ra of an eccentric orbit in nburns equal burns
    centred on successive apogees, for a spinning spacecraft whose axial pair thrusts along the
    inertially fixed velocity direction of that apogee (dv = sqrt(mu / ra) - v_a in all). The
    thrust stays fixed while the velocity turns at v_a / ra through the burn, so each burn is
    lengthened by 1 / sinc(phi / 2) for the phi it spans (the radial parts cancel about the
    apsis). Returns (name, dv, centre, duration, mass before, a after [m])."""
    a = sma_km * 1e3
    ra = a * (1.0 + ecc)
    va = math.sqrt(MU * (2.0 / ra - 1.0 / a))
    total = math.sqrt(MU / ra) - va
    n = math.sqrt(MU / a**3)
    tc = t0 + ((math.pi - mean_anomaly(math.radians(ta), ecc)) % (2.0 * math.pi)) / n
    out = []
    for k in range(nburns):
        dv = total / nburns
        dur = burn_time(dv, mass, thrust, isp)
        for _ in range(5):
            phi = va / ra * dur
            dur = burn_time(dv / (math.sin(phi / 2.0) / (phi / 2.0)), mass, thrust, isp)
        va += dv
        a = 1.0 / (2.0 / ra - va**2 / MU)
        out.append((str(k + 1), dv, tc, dur, mass, a))
        mass -= dur * thrust / (isp * G0)
        tc += 2.0 * math.pi * math.sqrt(a**3 / MU)
    return out, ra


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--t0", type=float, required=True, help="time of the state [s]")
    ap.add_argument("--sma", type=float, required=True, help="FDM.SMA [km]")
    ap.add_argument("--ecc", type=float, required=True, help="FDM.ECC")
    ap.add_argument("--ta", type=float, required=True, help="FDM.TA [deg]")
    ap.add_argument("--mass", type=float, required=True, help="FDM.MASS [kg]")
    ap.add_argument("--lead", type=float, default=5400.0,
                    help="earliest first burn after t0 [s] (the gyros' warm-up)")
    ap.add_argument("--thrust", type=float, default=20.0, help="REA pair thrust [N]")
    ap.add_argument("--isp", type=float, default=220.0, help="REA specific impulse [s]")
    ap.add_argument("--timer", type=float, default=10.0,
                    help="restart of the eleven-second timer every this many s")
    ap.add_argument("--apogee-burns", type=int, default=0,
                    help="spinning: circularise at apogee in this many burns of the axial "
                         "pair 3+4 (ground firings, ACE off) instead of the Hohmann transfer")
    a = ap.parse_args()
    if a.apogee_burns > 0:
        print_apogee(a)
        return
    burns = plan(a.t0, a.sma, a.ecc, a.ta, a.mass, a.lead, a.thrust, a.isp)
    used = sum(b[3] for b in burns) * a.thrust / (a.isp * G0)
    print("# raise plan: Hohmann from %.1f km (e %.5f) to %.1f km, dv %.3f + %.3f m/s, "
          "hydrazine %.2f kg" % (a.sma, a.ecc, R_SYNC * 1e-3, burns[0][1], burns[1][1], used))
    for name, dv, tc, dur, m, a_after in burns:
        t_on = tc - dur / 2.0
        print("# burn %s: prograde, REA 5+6, dv %.3f m/s = %.1f s at %.0f N from %.1f kg, "
              "centred on T+%.1f" % (name, dv, dur, a.thrust, m, tc))
        print("T+%.0f tc ACE_CAL_START" % (t_on - 600.0))
        print("wait until ACE.CAL_STATE == 1 timeout 2")
        print("wait until ACE.CAL_STATE == 2 timeout 300")
        print("+1 tc ACE_MODE 2")
        print("expect ACE.MODE == 2 within 2")
        print("T+%.2f tc REA_FIRE 5" % t_on)
        print("tc REA_FIRE 6")
        for _ in range(int(math.ceil(dur / a.timer)) - 1):
            print("+%g tc REA_TIMER_START" % a.timer)
        print("T+%.2f tc REA_STOP 0" % (t_on + dur))
        print("+60 tc ACE_MODE 0")
        print("expect ACE.MODE == 0 within 2")
        # Two-body semi-major axis after the burn. Tolerance 5 km: J2 makes the osculating value
        # of a circular orbit 1.6 km larger than the two-body one, the Moon's and the Sun's
        # short-period terms ~1 km, a burn of 12 deg of arc loses < 0.1 % of its energy change
        # off the apsis (~1 km), margin.
        print("expect FDM.SMA > %.1f and FDM.SMA < %.1f"
              % ((a_after - SMA_TOL) * 1e-3, (a_after + SMA_TOL) * 1e-3))


def print_apogee(a):
    burns, ra = plan_apogee(a.t0, a.sma, a.ecc, a.ta, a.mass, a.apogee_burns, a.thrust, a.isp)
    used = sum(b[3] for b in burns) * a.thrust / (a.isp * G0)
    print("# raise plan: circularisation at the apogee radius %.1f km from %.1f km (e %.5f) in %d "
          "burns of REA 3+4, dv %.3f m/s, hydrazine %.2f kg"
          % (ra * 1e-3, a.sma, a.ecc, len(burns), sum(b[1] for b in burns), used))
    for name, dv, tc, dur, m, a_after in burns:
        t_on = tc - dur / 2.0
        print("# burn %s: REA 3+4 along the apogee's velocity, dv %.3f m/s = %.1f s at %.0f N "
              "from %.1f kg, centred on T+%.1f" % (name, dv, dur, a.thrust, m, tc))
        print("T+%.2f tc REA_FIRE 3" % t_on)
        print("tc REA_FIRE 4")
        for _ in range(int(math.ceil(dur / a.timer)) - 1):
            print("+%g tc REA_TIMER_START" % a.timer)
        print("T+%.2f tc REA_STOP 0" % (t_on + dur))
        # Two-body semi-major axis after the burn (tolerance: as for the Hohmann burns).
        print("+60 expect FDM.SMA > %.1f and FDM.SMA < %.1f"
              % ((a_after - SMA_TOL) * 1e-3, (a_after + SMA_TOL) * 1e-3))


if __name__ == "__main__":
    main()
