/* Orbital elements and local frames: osculating Keplerian elements from a state and back, the
 * local orbital (nadir-pointing) frame, and roll/pitch/yaw of the body relative to it. */
#ifndef ARTSS_FDM_ELEMENTS_H
#define ARTSS_FDM_ELEMENTS_H

struct fdm_kepler {
    double sma_m, ecc, inc_rad, raan_rad, aop_rad, ta_rad;
};

/* Osculating elements of (r [m], v [m/s]) for gravitational parameter gm. Angles in [0, 2pi);
 * for circular or equatorial orbits the undefined angles are set to 0 and the others absorb them
 * (AOP 0 when e = 0; RAAN 0 when i = 0, then AOP/TA are measured from the x axis). */
void fdm_rv2kep(double gm, const double x[6], struct fdm_kepler *k);
void fdm_kep2rv(double gm, const struct fdm_kepler *k, double x[6]);

/* The local orbital frame as the rows of a matrix (GCRS -> LO): z to nadir (-r), y along the
 * negative orbit normal (-(r x v)), x = y cross z (along the velocity for a circular orbit). */
void fdm_lo_frame(const double x[6], double gcrs2lo[3][3]);

/* Roll, pitch, yaw [rad] of the body relative to the local orbital frame, from the GCRS->body and
 * GCRS->LO direction cosine matrices; sequence: yaw (z), then pitch (y), then roll (x), i.e. the
 * LO->body matrix is R1(roll) R2(pitch) R3(yaw). */
void fdm_rpy(const double gcrs2body[3][3], const double gcrs2lo[3][3], double rpy[3]);
/* The inverse: the GCRS->body matrix for given roll, pitch, yaw about the LO frame. */
void fdm_rpy_to_dcm(const double rpy[3], const double gcrs2lo[3][3], double gcrs2body[3][3]);

#endif
