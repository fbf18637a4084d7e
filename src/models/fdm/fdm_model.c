/* The FDM as a kernel model: binds its pool entries, sets the initial orbit and attitude from the
 * scenario, and every 10 ms advances the attitude (RK4 at the tick) and the orbit (RK4 at its own
 * step while unpowered, interpolated to the tick; RK4 at the tick while thrust is on, so that
 * thruster on/off times are honoured to the tick), then writes its outputs. */
#include "models/fdm/fdm_model.h"

#include <erfa.h>
#include <erfam.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "kernel/evlog.h"
#include "kernel/model_check.h"
#include "models/fdm/fdm_elements.h"
#include "models/fdm/fdm_mass.h"
#include "models/fdm/fdm_vec.h"

#define DEG (M_PI / 180.0)
#define RPM (2.0 * M_PI / 60.0)

static const char *const axis_sfx[3] = {"_X", "_Y", "_Z"};

static int out3(struct model_setup *s, pool_id id[3], const char *base, const char *unit)
{
    char n[POOL_NAME_MAX + 8];
    for (int i = 0; i < 3; i++) {
        snprintf(n, sizeof(n), "%s%s", base, axis_sfx[i]);
        if (model_out(s, &id[i], n, unit) != 0)
            return -1;
    }
    return 0;
}

static int in3(struct model_setup *s, pool_id id[3], const char *base)
{
    char n[POOL_NAME_MAX + 8];
    for (int i = 0; i < 3; i++) {
        snprintf(n, sizeof(n), "%s%s", base, axis_sfx[i]);
        if (model_in(s, &id[i], n) != 0)
            return -1;
    }
    return 0;
}

static int setup(void *iov, const void *pv, struct model_setup *s)
{
    struct fdm_io *io = iov;
    const struct fdm_params *p = pv;
    int rc = 0;
    for (int i = 0; i < FDM_MAX_INPUTS; i++) {
        for (int k = 0; k < 3; k++)
            io->torque_in[i][k] = io->force_in[i][k] = io->dipole_in[i][k] = -1;
        io->mdot_in[i] = -1;
    }
    for (int w = 0; w < FDM_MAX_WHEELS; w++)
        io->motor_in[w] = io->pivot_in[w] = -1;
    io->akm_mdot_in = io->burnout_in = io->deploy_in = -1;

    rc |= out3(s, io->r, "FDM.R_ECI", "km");
    rc |= out3(s, io->v, "FDM.V_ECI", "km/s");
    rc |= model_out(s, &io->sma, "FDM.SMA", "km");
    rc |= model_out(s, &io->ecc, "FDM.ECC", "");
    rc |= model_out(s, &io->inc, "FDM.INC", "deg");
    rc |= model_out(s, &io->raan, "FDM.RAAN", "deg");
    rc |= model_out(s, &io->aop, "FDM.AOP", "deg");
    rc |= model_out(s, &io->ta, "FDM.TA", "deg");
    rc |= model_out(s, &io->lon, "FDM.LON", "deg");
    rc |= model_out(s, &io->lat, "FDM.LAT", "deg");
    rc |= model_out(s, &io->alt, "FDM.ALT", "km");
    rc |= model_out(s, &io->illum, "FDM.ILLUM", "");
    rc |= model_out(s, &io->eclipse, "FDM.ECLIPSE", "");
    rc |= out3(s, io->sun_b, "FDM.SUN_B", "");
    rc |= out3(s, io->sun_gcrs, "FDM.SUN_ECI", "");
    rc |= out3(s, io->sun_aspect, "FDM.SUN_ASPECT", "deg");
    rc |= out3(s, io->nadir_b, "FDM.NADIR_B", "");
    rc |= out3(s, io->mag_b, "FDM.MAG_B", "nT");
    static const char *const qn[4] = {"FDM.Q0", "FDM.Q1", "FDM.Q2", "FDM.Q3"};
    for (int i = 0; i < 4; i++)
        rc |= model_out(s, &io->q[i], qn[i], "");
    rc |= model_out(s, &io->roll, "FDM.ROLL", "deg");
    rc |= model_out(s, &io->pitch, "FDM.PITCH", "deg");
    rc |= model_out(s, &io->yaw, "FDM.YAW", "deg");
    rc |= out3(s, io->w_b, "FDM.W_B", "deg/s");
    rc |= model_out(s, &io->mwa_speed[0], "FDM.MWA1_SPEED", "rpm");
    rc |= model_out(s, &io->mwa_speed[1], "FDM.MWA2_SPEED", "rpm");
    rc |= model_out(s, &io->pivot[0], "FDM.MWA1_PIVOT", "deg");
    rc |= model_out(s, &io->pivot[1], "FDM.MWA2_PIVOT", "deg");
    rc |= model_out(s, &io->h_total, "FDM.H_TOTAL", "N m s");
    rc |= out3(s, io->h_b, "FDM.H_B", "N m s");
    rc |= model_out(s, &io->mass, "FDM.MASS", "kg");
    rc |= model_out(s, &io->propellant, "FDM.PROPELLANT", "kg");
    rc |= model_out(s, &io->akm_prop, "FDM.AKM_PROPELLANT", "kg");
    rc |= model_out(s, &io->mass_set, "FDM.MASS_SET", "");
    rc |= model_out(s, &io->nutation, "FDM.NUTATION", "deg");
    rc |= model_out(s, &io->spin_rpm, "FDM.SPIN_RATE", "rpm");
    rc |= model_out(s, &io->h_normal, "FDM.H_NORMAL", "deg");
    rc |= model_out(s, &io->wheel_normal, "FDM.WHEEL_NORMAL", "deg");
    if (p->akm_mass_flow_input[0])
        rc |= model_in(s, &io->akm_mdot_in, p->akm_mass_flow_input);
    if (p->burnout_input[0])
        rc |= model_in(s, &io->burnout_in, p->burnout_input);
    if (p->deploy_input[0])
        rc |= model_in(s, &io->deploy_in, p->deploy_input);

    for (unsigned i = 0; i < p->n_torque_inputs; i++)
        rc |= in3(s, io->torque_in[i], p->torque_inputs[i]);
    for (unsigned i = 0; i < p->n_force_inputs; i++)
        rc |= in3(s, io->force_in[i], p->force_inputs[i].name);
    for (unsigned i = 0; i < p->n_dipole_inputs; i++)
        rc |= in3(s, io->dipole_in[i], p->dipole_inputs[i]);
    for (unsigned i = 0; i < p->n_mass_flow_inputs; i++)
        rc |= model_in(s, &io->mdot_in[i], p->mass_flow_inputs[i]);
    for (unsigned w = 0; w < p->n_wheels; w++) {
        if (p->wheels[w].motor_torque_input[0])
            rc |= model_in(s, &io->motor_in[w], p->wheels[w].motor_torque_input);
        if (p->wheels[w].pivot_angle_input[0])
            rc |= model_in(s, &io->pivot_in[w], p->wheels[w].pivot_angle_input);
    }
    return rc ? -1 : 0;
}

static void force_model(const struct fdm_params *p, struct fdm_force_model *fm)
{
    fm->grav = &p->grav;
    fm->degree = p->gravity_degree;
    fm->order = p->gravity_order;
    fm->sun = fm->moon = true;
    fm->srp = p->srp.area_m2 > 0.0;
    fm->shadow = true;
    fm->surf = p->surf;
    fm->atm = p->atmos.n > 0 ? &p->atmos : NULL;
    fm->cd_area_m2 = p->drag.cd * p->drag.area_m2;
}

/* Total mass: the set's dry mass (or the fdm section's), hydrazine and AKM grain. */
static double sc_mass(const struct fdm_state *st, const struct fdm_params *p)
{
    double dry = st->mass_set >= 0 ? p->mass_sets[st->mass_set].dry_mass_kg : p->dry_mass_kg;
    return dry + st->propellant_kg + st->akm_kg;
}

/* Rebuilds the attitude model for the current set and propellant. keep_h: an internal change
 * (deployment) keeps the body-axes angular momentum; otherwise (propellant leaving, a part
 * separating) the body rate is kept, the departing mass taking its own share of momentum. */
static void mass_update(struct fdm_state *st, const struct fdm_params *p, bool keep_h)
{
    if (st->mass_set < 0)
        return;
    double h[3];
    fdm_att_momentum(&st->am, &st->geom, &st->att, h);
    struct fdm_inertia body;
    fdm_mass_body(p, st->mass_set, st->propellant_kg, st->akm_kg, &body);
    /* Checked at start-up for each set's dry inertia; propellant only adds to it. */
    (void)fdm_mass_model(p, &body, sc_mass(st, p), &st->am);
    double piv[FDM_MAX_WHEELS];
    memcpy(piv, st->geom.pivot_rad, sizeof(piv));
    (void)fdm_att_geom(&st->am, piv, &st->geom);
    if (keep_h)
        fdm_att_set_momentum(&st->am, &st->geom, &st->att, h);
}

static int find_set(const struct fdm_params *p, const char *name)
{
    for (unsigned i = 0; i < p->n_mass_sets; i++)
        if (strcmp(p->mass_sets[i].name, name) == 0)
            return (int)i;
    return -1;
}

/* A configuration event: switch to the set NAME when the spacecraft data has one. */
static void mass_event(struct fdm_state *st, const struct fdm_params *p,
                       const struct model_ctx *ctx, const char *name, bool keep_h)
{
    int k = find_set(p, name);
    if (k < 0 || k == st->mass_set)
        return;
    st->mass_set = k;
    mass_update(st, p, keep_h);
    if (ctx->log) /* the FDM test harness runs without a log */
        evlog_add_sc(ctx->log, ctx->sc, ctx->t_ns, EV_INFO, "fdm", NULL,
                     "mass properties: set %s (%.1f kg)", name, sc_mass(st, p));
}

/* Sun direction, shadow and magnetic field at the current position (slow environment). */
static void env_update(struct fdm_state *st, const struct fdm_params *p)
{
    double t = st->t_s;
    fdm_ephem_eval(&st->ephem, &st->oc.time, t, st->sun_gcrs_m, NULL);
    st->illum = fdm_shadow(st->x, st->sun_gcrs_m);
    double day = floor(t / 86400.0);
    if (day != st->igrf_day) {
        /* Secular variation is a few tens of nT per year: daily coefficients are plenty. */
        double yr = fdm_time_year(&st->oc.time, (day + 0.5) * 86400.0);
        if (fdm_igrf_at(&p->igrf, yr, p->igrf_degree, &st->igrf) != 0)
            (void)fdm_igrf_at(&p->igrf,
                              yr < p->igrf.epoch_yr[0] ? p->igrf.epoch_yr[0]
                                                       : p->igrf.epoch_yr[p->igrf.nepochs - 1],
                              p->igrf_degree, &st->igrf);
        st->igrf_day = day;
    }
    double m[3][3], ri[3], bi[3];
    fdm_earth_itrs(&st->earth, &st->oc.time, t, m, NULL);
    m3_mul_v(m, st->x, ri);
    fdm_igrf_field(&st->igrf, ri, bi);
    m3t_mul_v(m, bi, st->b_gcrs_nt);
    st->env_t_s = t;
}

/* Orbital elements, the sub-satellite point and the eclipse flag change slowly (TA by 4e-4 deg
 * per 100 ms at GEO) and cost a third of a tick's work: they are refreshed every
 * FDM_SLOW_TICKS ticks (and at reset); everything else every tick. */
#define FDM_SLOW_TICKS 10

static void write_slow(struct fdm_state *st, const struct fdm_params *p, const struct fdm_io *io,
                       struct pool *pool, int64_t t_ns)
{
    const double *r = st->x, *v = st->x + 3;
    double c2t[3][3], tod[3][3], xt[6], ri[3];
    fdm_earth_itrs(&st->earth, &st->oc.time, st->t_s, c2t, tod);
    m3_mul_v(tod, r, xt);
    m3_mul_v(tod, v, xt + 3);
    struct fdm_kepler k;
    fdm_rv2kep(p->grav.gm_m3s2, xt, &k);
    pool_put(pool, io->sma, k.sma_m * 1e-3, t_ns);
    pool_put(pool, io->ecc, k.ecc, t_ns);
    pool_put(pool, io->inc, k.inc_rad / DEG, t_ns);
    pool_put(pool, io->raan, k.raan_rad / DEG, t_ns);
    pool_put(pool, io->aop, k.aop_rad / DEG, t_ns);
    pool_put(pool, io->ta, k.ta_rad / DEG, t_ns);
    m3_mul_v(c2t, r, ri);
    double elong = 0, phi = 0, hgt = 0;
    (void)eraGc2gd(ERFA_WGS84, ri, &elong, &phi, &hgt);
    pool_put(pool, io->lon, elong / DEG, t_ns);
    pool_put(pool, io->lat, phi / DEG, t_ns);
    pool_put(pool, io->alt, hgt * 1e-3, t_ns);
    pool_put(pool, io->illum, st->illum, t_ns);
    pool_put(pool, io->eclipse, st->illum <= 0.0 ? 2.0 : (st->illum < 1.0 ? 1.0 : 0.0), t_ns);
    pool_put(pool, io->mass, sc_mass(st, p), t_ns);
    pool_put(pool, io->propellant, st->propellant_kg, t_ns);
    pool_put(pool, io->akm_prop, st->akm_kg, t_ns);
    pool_put(pool, io->mass_set, st->mass_set, t_ns);
    /* Sun aspect angles: between the Sun line and each body axis (the pitch one gives the solar
     * array incidence on station and the spin-axis Sun angle in transfer orbit). */
    double a[3][3], d[3], u[3], ub[3];
    q_to_dcm(st->att.q, a);
    v3_sub(st->sun_gcrs_m, r, d);
    v3_unit(d, u);
    m3_mul_v(a, u, ub);
    for (int i = 0; i < 3; i++) {
        double c = ub[i] > 1.0 ? 1.0 : (ub[i] < -1.0 ? -1.0 : ub[i]);
        pool_put(pool, io->sun_aspect[i], acos(c) / DEG, t_ns);
    }
}

static void write_outputs(struct fdm_state *st, const struct fdm_params *p, const struct fdm_io *io,
                          struct pool *pool, int64_t t_ns, bool slow)
{
    const double *r = st->x, *v = st->x + 3;
    double a[3][3];
    q_to_dcm(st->att.q, a);
    for (int i = 0; i < 3; i++) {
        pool_put(pool, io->r[i], r[i] * 1e-3, t_ns);
        pool_put(pool, io->v[i], v[i] * 1e-3, t_ns);
    }
    if (slow)
        write_slow(st, p, io, pool, t_ns);
    double d[3], u[3], ub[3], nb[3], bb[3];
    v3_sub(st->sun_gcrs_m, r, d);
    v3_unit(d, u);
    m3_mul_v(a, u, ub);
    v3_unit(r, d);
    v3_scale(d, -1.0, d);
    m3_mul_v(a, d, nb);
    m3_mul_v(a, st->b_gcrs_nt, bb);
    for (int i = 0; i < 3; i++) {
        pool_put(pool, io->sun_b[i], ub[i], t_ns);
        pool_put(pool, io->sun_gcrs[i], u[i], t_ns);
        pool_put(pool, io->nadir_b[i], nb[i], t_ns);
        pool_put(pool, io->mag_b[i], bb[i], t_ns);
        pool_put(pool, io->w_b[i], st->att.w_b[i] / DEG, t_ns);
    }
    for (int i = 0; i < 4; i++)
        pool_put(pool, io->q[i], st->att.q[i], t_ns);
    double lo[3][3], rpy[3];
    fdm_lo_frame(st->x, lo);
    fdm_rpy(M3C(a), M3C(lo), rpy);
    pool_put(pool, io->roll, rpy[0] / DEG, t_ns);
    pool_put(pool, io->pitch, rpy[1] / DEG, t_ns);
    pool_put(pool, io->yaw, rpy[2] / DEG, t_ns);
    for (int w = 0; w < FDM_MAX_WHEELS; w++) {
        int on = w < st->am.nwheels;
        pool_put(pool, io->mwa_speed[w], on ? st->att.ws[w] / RPM : 0.0, t_ns);
        pool_put(pool, io->pivot[w], on ? st->geom.pivot_rad[w] / DEG : 0.0, t_ns);
    }
    double h[3];
    fdm_att_momentum(&st->am, &st->geom, &st->att, h);
    for (int i = 0; i < 3; i++)
        pool_put(pool, io->h_b[i], h[i], t_ns);
    double hn = v3_norm(h);
    pool_put(pool, io->h_total, hn, t_ns);
    /* Nutation: the angle of the angular momentum from the pitch axis, the transfer-orbit spin
     * axis; spin rate: the body rate about the momentum. */
    pool_put(pool, io->nutation, hn > 0.0 ? acos(fmin(1.0, fabs(h[1]) / hn)) / DEG : 0.0, t_ns);
    pool_put(pool, io->spin_rpm, hn > 0.0 ? v3_dot(st->att.w_b, h) / hn / RPM : 0.0, t_ns);
    /* LEOP truth: the angles of the angular momentum and of MWA1's momentum direction (its spin
     * axis, positive speed) from the orbit normal, for the reorientation and the dual-spin turn. */
    double on[3], hi[3], wi[3];
    v3_cross(r, v, on);
    m3t_mul_v(a, h, hi);
    m3t_mul_v(a, st->geom.axis_b[0], wi);
    double onn = v3_norm(on);
    pool_put(pool, io->h_normal,
             hn > 0.0 ? acos(fmax(-1.0, fmin(1.0, v3_dot(hi, on) / (hn * onn)))) / DEG : 0.0, t_ns);
    pool_put(pool, io->wheel_normal,
             acos(fmax(-1.0, fmin(1.0, v3_dot(wi, on) / (v3_norm(wi) * onn)))) / DEG, t_ns);
}

/* Geostationary radius with the J2 correction (n^2 = GM/r^3 (1 + 3/2 J2 (R/r)^2)). */
static double geo_radius(const struct fdm_gravity *g)
{
    double r = cbrt(g->gm_m3s2 / (FDM_OMEGA_EARTH * FDM_OMEGA_EARTH));
    double j2 = -sqrt(5.0) * g->cbar20;
    for (int i = 0; i < 5; i++)
        r = cbrt(g->gm_m3s2 / (FDM_OMEGA_EARTH * FDM_OMEGA_EARTH) *
                 (1.0 + 1.5 * j2 * (g->r_m / r) * (g->r_m / r)));
    return r;
}

static int initial_orbit(struct fdm_state *st, const struct fdm_params *p,
                         const struct fdm_init *in, char *err, size_t errlen)
{
    int kind = in ? in->orbit : FDM_ORBIT_DEFAULT;
    double m[3][3], tod[3][3];
    fdm_earth_itrs(&st->earth, &st->oc.time, st->t_s, m, tod);
    if (kind == FDM_ORBIT_DEFAULT || kind == FDM_ORBIT_GEO) {
        /* Without `orbit`, a non-zero lon_deg still counts (0 is indistinguishable from absent:
         * `orbit: geo` asks for 0 E explicitly). */
        double lon = kind == FDM_ORBIT_GEO        ? in->lon_deg
                     : (in && in->lon_deg != 0.0) ? in->lon_deg
                                                  : FDM_DEFAULT_LON_DEG;
        if (!(lon >= -360.0 && lon <= 360.0)) {
            snprintf(err, errlen, "initial.fdm.lon_deg: %g is not a longitude", lon);
            return -1;
        }
        double rg = geo_radius(&p->grav);
        double ri[3] = {rg * cos(lon * DEG), rg * sin(lon * DEG), 0.0};
        double vi[3] = {-FDM_OMEGA_EARTH * ri[1], FDM_OMEGA_EARTH * ri[0], 0.0};
        m3t_mul_v(m, ri, st->x);
        m3t_mul_v(m, vi, st->x + 3);
    } else if (kind == FDM_ORBIT_KEPLER) {
        if (!(in->sma_km > 6400.0) || !(in->ecc >= 0.0 && in->ecc < 0.95) ||
            !(in->inc_deg >= 0.0 && in->inc_deg <= 180.0)) {
            snprintf(err, errlen,
                     "initial.fdm: Keplerian orbit needs sma_km > 6400, 0 <= ecc < 0.95, "
                     "0 <= inc_deg <= 180");
            return -1;
        }
        if (in->sma_km * (1.0 - in->ecc) < 6478.0) {
            snprintf(err, errlen, "initial.fdm: perigee below 100 km altitude");
            return -1;
        }
        struct fdm_kepler k = {in->sma_km * 1e3,   in->ecc,           in->inc_deg * DEG,
                               in->raan_deg * DEG, in->aop_deg * DEG, in->ta_deg * DEG};
        double xt[6];
        fdm_kep2rv(p->grav.gm_m3s2, &k, xt);
        m3t_mul_v(tod, xt, st->x);
        m3t_mul_v(tod, xt + 3, st->x + 3);
    } else {
        for (int i = 0; i < 3; i++) {
            st->x[i] = in->r_gcrs_km[i] * 1e3;
            st->x[3 + i] = in->v_gcrs_kms[i] * 1e3;
        }
        if (v3_norm(st->x) < 6478e3) {
            snprintf(err, errlen, "initial.fdm.r_gcrs_km: below 100 km altitude or not given");
            return -1;
        }
    }
    return 0;
}

static int initial_attitude(struct fdm_state *st, const struct fdm_params *p,
                            const struct fdm_init *in, char *err, size_t errlen)
{
    int kind = in ? in->attitude : FDM_ATT_NADIR;
    double a[3][3], lo[3][3];
    fdm_lo_frame(st->x, lo);
    if (kind == FDM_ATT_NADIR) {
        double rpy[3] = {0, 0, 0};
        if (in)
            for (int i = 0; i < 3; i++)
                rpy[i] = in->rpy_deg[i] * DEG;
        fdm_rpy_to_dcm(rpy, M3C(lo), a);
        dcm_to_q(M3C(a), st->att.q);
    } else if (kind == FDM_ATT_SPIN_RADEC) {
        /* Spin axis (body, initial spin_axis) along RA/Dec; a body axis across it in the plane
         * of the celestial pole. */
        double sb[3] = {0, 0, 1}, ra = in->spin_radec_deg[0] * DEG,
               de = in->spin_radec_deg[1] * DEG;
        if (v3_norm(in->spin_axis) > 0.0)
            v3_unit(in->spin_axis, sb);
        double si[3] = {cos(de) * cos(ra), cos(de) * sin(ra), sin(de)};
        double ax[3] = {1, 0, 0}, rb[3], tb[3], ri[3], ti[3], zi[3] = {0, 0, 1};
        if (fabs(sb[0]) > 0.9)
            ax[0] = 0, ax[1] = 1;
        v3_cross(sb, ax, rb);
        v3_unit(rb, rb);
        v3_cross(sb, rb, tb);
        v3_cross(zi, si, ri);
        if (v3_norm(ri) < 1e-9)
            ri[0] = 1, ri[1] = ri[2] = 0;
        v3_unit(ri, ri);
        v3_cross(si, ri, ti);
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++)
                a[i][j] = sb[i] * si[j] + rb[i] * ri[j] + tb[i] * ti[j];
        dcm_to_q(M3C(a), st->att.q);
        q_normalize(st->att.q);
    } else {
        double n =
            sqrt(in->q_gcrs2body[0] * in->q_gcrs2body[0] + in->q_gcrs2body[1] * in->q_gcrs2body[1] +
                 in->q_gcrs2body[2] * in->q_gcrs2body[2] + in->q_gcrs2body[3] * in->q_gcrs2body[3]);
        if (!(n > 1e-6)) {
            snprintf(err, errlen, "initial.fdm.q_gcrs2body: missing or zero quaternion");
            return -1;
        }
        for (int i = 0; i < 4; i++)
            st->att.q[i] = in->q_gcrs2body[i] / n;
        q_to_dcm(st->att.q, a);
    }
    double w[3] = {0, 0, 0};
    if (in && in->spin_rpm != 0.0) {
        double ax[3] = {0, 0, 1};
        if (v3_norm(in->spin_axis) > 0.0)
            v3_unit(in->spin_axis, ax);
        v3_scale(ax, in->spin_rpm * RPM, w);
    } else if (kind == FDM_ATT_NADIR) {
        /* Nadir pointing turns with the orbit: w = r x v / r^2, in body axes. */
        double h[3], wg[3];
        v3_cross(st->x, st->x + 3, h);
        v3_scale(h, 1.0 / v3_dot(st->x, st->x), wg);
        m3_mul_v(a, wg, w);
    }
    for (int i = 0; i < 3; i++)
        st->att.w_b[i] = w[i] + (in ? in->w_body_dps[i] * DEG : 0.0);
    for (int k = 0; k < st->am.nwheels; k++) {
        double rpm =
            (in && in->n_wheel_rpm > (unsigned)k) ? in->wheel_rpm[k] : p->wheels[k].nominal_rpm;
        st->att.ws[k] = rpm * RPM;
    }
    double zero[FDM_MAX_WHEELS] = {0};
    if (fdm_att_geom(&st->am, zero, &st->geom) != 0) {
        snprintf(err, errlen, "fdm: singular effective inertia");
        return -1;
    }
    return 0;
}

static int reset(void *sv, const void *pv, const void *iv, const void *iov,
                 const struct model_ctx *ctx, char *err, size_t errlen)
{
    struct fdm_state *st = sv;
    const struct fdm_params *p = pv;
    const struct fdm_init *in = iv;
    const struct fdm_io *io = iov;
    memset(st, 0, sizeof(*st));
    fdm_time_init(ctx->time, &st->oc.time);
    fdm_earth_cache_init(&st->oc.earth, p->ephem_interval_s);
    fdm_ephem_cache_init(&st->oc.ephem, p->ephem_interval_s);
    fdm_earth_cache_init(&st->earth, p->ephem_interval_s);
    fdm_ephem_cache_init(&st->ephem, p->ephem_interval_s);
    st->t_s = NS_TO_S(ctx->t_ns);
    st->propellant_kg = p->propellant_kg;
    st->igrf_day = -1e9;
    st->mass_set = -1;
    st->am = p->att;
    if (in && in->mass_set[0]) {
        st->mass_set = find_set(p, in->mass_set);
        if (st->mass_set < 0) {
            snprintf(err, errlen, "initial.fdm.mass_set: the fdm section has no mass set '%s'",
                     in->mass_set);
            return -1;
        }
        if (!(in->akm_propellant_kg >= 0.0 && in->akm_propellant_kg <= 5000.0)) {
            snprintf(err, errlen, "initial.fdm.akm_propellant_kg: must be 0..5000 kg");
            return -1;
        }
        st->akm_kg = in->akm_propellant_kg;
        mass_update(st, p, false);
    } else if (in && in->akm_propellant_kg != 0.0) {
        snprintf(err, errlen, "initial.fdm.akm_propellant_kg: needs a mass_set");
        return -1;
    }
    if (initial_orbit(st, p, in, err, errlen) != 0)
        return -1;
    if (initial_attitude(st, p, in, err, errlen) != 0)
        return -1;
    double yr = fdm_time_year(&st->oc.time, st->t_s);
    if (yr < p->igrf.epoch_yr[0] || yr > p->igrf.epoch_yr[p->igrf.nepochs - 1]) {
        snprintf(err, errlen, "fdm: epoch year %.1f is outside the IGRF file's %.0f-%.0f", yr,
                 p->igrf.epoch_yr[0], p->igrf.epoch_yr[p->igrf.nepochs - 1]);
        return -1;
    }
    struct fdm_force_model fm;
    force_model(p, &fm);
    struct fdm_orbit_load ld;
    memset(&ld, 0, sizeof(ld));
    ld.mass_kg = sc_mass(st, p);
    double a[3][3];
    q_to_dcm(st->att.q, a);
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            ld.body2gcrs[i][j] = a[j][i];
    st->ta_s = st->tb_s = st->t_s;
    memcpy(st->xa, st->x, sizeof(st->xa));
    fdm_orbit_accel(&fm, &st->oc, &ld, st->ta_s, st->xa, st->aa, NULL);
    env_update(st, p);
    write_outputs(st, p, io, ctx->pool, ctx->t_ns, true);
    return 0;
}

static void hermite6(const double xa[6], const double aa[3], const double xb[6], const double ab[3],
                     double h, double tau, double x[6])
{
    double t2 = tau * tau, t3 = t2 * tau;
    double h00 = 2 * t3 - 3 * t2 + 1, h10 = t3 - 2 * t2 + tau, h01 = -2 * t3 + 3 * t2,
           h11 = t3 - t2;
    for (int i = 0; i < 3; i++) {
        x[i] = h00 * xa[i] + h10 * h * xa[3 + i] + h01 * xb[i] + h11 * h * xb[3 + i];
        x[3 + i] = h00 * xa[3 + i] + h10 * h * aa[i] + h01 * xb[3 + i] + h11 * h * ab[i];
    }
}

static void orbit_advance(struct fdm_state *st, const struct fdm_params *p,
                          const struct fdm_force_model *fm, struct fdm_orbit_load *ld, double t0,
                          double t1, bool thrust)
{
    const double eps = 1e-7;
    if (thrust) {
        double a_thr[3];
        v3_copy(ld->a_thrust_gcrs, a_thr);
        if (!st->powered) {
            /* Re-integrate from node a to the start of this tick with the natural forces. */
            memset(ld->a_thrust_gcrs, 0, sizeof(ld->a_thrust_gcrs));
            double h = t0 - st->ta_s;
            if (h > eps)
                fdm_orbit_rk4(fm, &st->oc, ld, st->ta_s, h, st->xa, st->aa, st->aa);
            st->ta_s = t0;
            st->powered = 1;
            v3_copy(a_thr, ld->a_thrust_gcrs);
        }
        fdm_orbit_accel(fm, &st->oc, ld, st->ta_s, st->xa, st->aa, NULL);
        fdm_orbit_rk4(fm, &st->oc, ld, st->ta_s, t1 - t0, st->xa, st->aa, st->aa);
        st->ta_s = st->tb_s = t1;
        memcpy(st->x, st->xa, sizeof(st->x));
        return;
    }
    if (st->powered) {
        st->powered = 0;
        fdm_orbit_accel(fm, &st->oc, ld, st->ta_s, st->xa, st->aa, NULL);
        st->tb_s = st->ta_s;
    }
    while (st->tb_s < t1 - eps) {
        if (st->tb_s > st->ta_s + eps) {
            st->ta_s = st->tb_s;
            memcpy(st->xa, st->xb, sizeof(st->xa));
            v3_copy(st->ab, st->aa);
        }
        double h = fdm_orbit_step_for(st->xa, p->orbit_step_s);
        memcpy(st->xb, st->xa, sizeof(st->xb));
        fdm_orbit_rk4(fm, &st->oc, ld, st->ta_s, h, st->xb, st->aa, st->ab);
        st->tb_s = st->ta_s + h;
    }
    double h = st->tb_s - st->ta_s;
    if (h <= eps)
        memcpy(st->x, st->xa, sizeof(st->x));
    else
        hermite6(st->xa, st->aa, st->xb, st->ab, h, (t1 - st->ta_s) / h, st->x);
}

static double get(const struct pool *pool, pool_id id)
{
    return id >= 0 ? pool_get(pool, id) : 0.0;
}

static void step(void *sv, const void *pv, const void *iov, const struct model_ctx *ctx)
{
    struct fdm_state *st = sv;
    const struct fdm_params *p = pv;
    const struct fdm_io *io = iov;
    const struct pool *pool = ctx->pool;
    double dt = NS_TO_S(ctx->dt_ns), t1 = NS_TO_S(ctx->t_ns), t0 = t1 - dt;

    /* Inputs, held over this tick. */
    double tq[3] = {0, 0, 0}, fb[3] = {0, 0, 0}, mdip[3] = {0, 0, 0}, mdot = 0.0;
    for (unsigned i = 0; i < p->n_torque_inputs; i++)
        for (int k = 0; k < 3; k++)
            tq[k] += get(pool, io->torque_in[i][k]);
    for (unsigned i = 0; i < p->n_force_inputs; i++) {
        double f[3], lt[3];
        for (int k = 0; k < 3; k++)
            f[k] = get(pool, io->force_in[i][k]);
        v3_cross(p->force_inputs[i].lever_m, f, lt);
        v3_axpy(tq, 1.0, lt, tq);
        v3_axpy(fb, 1.0, f, fb);
    }
    for (unsigned i = 0; i < p->n_dipole_inputs; i++)
        for (int k = 0; k < 3; k++)
            mdip[k] += get(pool, io->dipole_in[i][k]);
    for (unsigned i = 0; i < p->n_mass_flow_inputs; i++)
        mdot += get(pool, io->mdot_in[i]);
    double akm_mdot = get(pool, io->akm_mdot_in);
    int set_before = st->mass_set;
    double tm[FDM_MAX_WHEELS] = {0}, piv[FDM_MAX_WHEELS] = {0};
    int piv_changed = 0;
    for (int w = 0; w < st->am.nwheels; w++) {
        tm[w] = get(pool, io->motor_in[w]);
        piv[w] = get(pool, io->pivot_in[w]) * DEG;
        if (piv[w] != st->geom.pivot_rad[w])
            piv_changed = 1;
    }
    if (piv_changed)
        (void)fdm_att_set_pivot(&st->am, &st->geom, &st->att, piv); /* checked at start-up */

    if (st->t_s - st->env_t_s >= p->field_interval_s - 1e-9)
        env_update(st, p);

    /* Environmental torques at the start of the tick. */
    double a[3][3];
    q_to_dcm(st->att.q, a);
    double bb[3], tmag[3];
    m3_mul_v(a, st->b_gcrs_nt, bb);
    v3_scale(bb, 1e-9, bb);
    v3_cross(mdip, bb, tmag);
    v3_axpy(tq, 1.0, tmag, tq);
    if (p->srp.area_m2 > 0.0 && st->illum > 0.0) {
        double d[3], ub[3], f[3], ts[3];
        v3_sub(st->sun_gcrs_m, st->x, d);
        double dn = v3_norm(d);
        v3_scale(d, 1.0 / dn, d);
        m3_mul_v(a, d, ub);
        fdm_srp_force(&p->surf, ub, dn, p->surf.normal_b, f);
        v3_scale(f, st->illum, f);
        v3_cross(p->srp.cop_offset_m, f, ts);
        v3_axpy(tq, 1.0, ts, tq);
    }

    /* Orbit (uses the attitude at the start of the tick for thrust and a flat plate). */
    struct fdm_force_model fm;
    force_model(p, &fm);
    struct fdm_orbit_load ld;
    ld.mass_kg = sc_mass(st, p);
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            ld.body2gcrs[i][j] = a[j][i];
    bool thrust = fb[0] != 0.0 || fb[1] != 0.0 || fb[2] != 0.0;
    m3t_mul_v(a, fb, ld.a_thrust_gcrs);
    v3_scale(ld.a_thrust_gcrs, 1.0 / ld.mass_kg, ld.a_thrust_gcrs);
    orbit_advance(st, p, &fm, &ld, t0, t1, thrust);
    if (mdot > 0.0) {
        st->propellant_kg -= mdot * dt;
        if (st->propellant_kg < 0.0)
            st->propellant_kg = 0.0;
    }
    if (akm_mdot > 0.0)
        st->akm_kg = fmax(0.0, st->akm_kg - akm_mdot * dt);
    if (mdot > 0.0 || akm_mdot > 0.0)
        mass_update(st, p, false);
    /* Configuration events after this tick's thrust (the last AKM tick still pushes the case). */
    if (st->mass_set >= 0) {
        if (!st->burnout_seen && get(pool, io->burnout_in) > 0.5) {
            st->burnout_seen = 1;
            mass_event(st, p, ctx, "burnout", false);
        }
        if (!st->deployed_seen && get(pool, io->deploy_in) > 0.5) {
            st->deployed_seen = 1;
            mass_event(st, p, ctx, "deployed", true);
        }
    }

    fdm_att_step(&st->am, &st->geom, &st->att, tq, tm, dt);
    if (st->mass_set >= 0 && p->mass_sets[st->mass_set].damper_tau_s > 0.0)
        fdm_damper_step(&st->am, &st->geom, &st->att, p->mass_sets[st->mass_set].damper_tau_s, dt);
    st->t_s = t1;
    write_outputs(st, p, io, ctx->pool, ctx->t_ns,
                  (ctx->t_ns / MODEL_TICK_NS) % FDM_SLOW_TICKS == 0 || mdot > 0.0 ||
                      akm_mdot > 0.0 || st->mass_set != set_before);
}

/* A snapshot's FDM state: every number the integrators and the field evaluation read must be
 * finite, the attitude a unit quaternion (within 1e-6: the integrator renormalises each step, so a
 * saved one is within 1e-12), the orbit outside the Earth, the field's degree within its table. */
static int state_ok(const void *state, const void *params, char *why, size_t whylen)
{
    const struct fdm_state *st = state;
    const struct fdm_att_state *a = &st->att;
    if (!mc_finite(st->x, 6) || !mc_finite(st->xa, 6) || !mc_finite(st->xb, 6) ||
        !mc_finite(st->aa, 3) || !mc_finite(st->ab, 3) || !isfinite(st->t_s) ||
        !isfinite(st->ta_s) || !isfinite(st->tb_s) || !isfinite(st->env_t_s)) {
        snprintf(why, whylen, "orbit state not finite");
        return -1;
    }
    if (!mc_finite(a->q, 4) || !mc_finite(a->w_b, 3) || !mc_finite(a->ws, FDM_MAX_WHEELS) ||
        fabs(a->q[0] * a->q[0] + a->q[1] * a->q[1] + a->q[2] * a->q[2] + a->q[3] * a->q[3] - 1.0) >
            1e-6) {
        snprintf(why, whylen, "attitude not finite or not a unit quaternion");
        return -1;
    }
    /* The orbit's integration nodes bracket the last step's time, one integration step apart
     * at most (orbit_advance): so that a step never has more than one to take. */
    const double step_s = ((const struct fdm_params *)params)->orbit_step_s;
    if (!(st->ta_s <= st->t_s + 1e-6 && st->t_s <= st->tb_s + 1e-6 &&
          st->tb_s - st->ta_s <= step_s + 1e-6)) {
        snprintf(why, whylen, "orbit integration nodes %.9g and %.9g s do not bracket t=%.9g s",
                 st->ta_s, st->tb_s, st->t_s);
        return -1;
    }
    if (v3_norm(st->x) < 6.3e6 || !isfinite(st->propellant_kg) || st->propellant_kg < 0.0 ||
        (st->powered != 0 && st->powered != 1)) {
        snprintf(why, whylen, "position inside the Earth, propellant or thrust flag out of range");
        return -1;
    }
    if (st->mass_set < -1 ||
        st->mass_set >= (int)((const struct fdm_params *)params)->n_mass_sets ||
        !isfinite(st->akm_kg) || st->akm_kg < 0.0 || !MC_IN(st->burnout_seen, 0, 1) ||
        !MC_IN(st->deployed_seen, 0, 1) || st->am.nwheels < 0 || st->am.nwheels > FDM_MAX_WHEELS ||
        !mc_finite(&st->am.i_sys[0][0], 9)) {
        snprintf(why, whylen, "mass properties out of range");
        return -1;
    }
    if (st->igrf.nmax < 1 || st->igrf.nmax > FDM_IGRF_NMAX || !isfinite(st->igrf.year) ||
        !isfinite(st->igrf_day) || !isfinite(st->illum) || !mc_finite(st->sun_gcrs_m, 3) ||
        !mc_finite(st->b_gcrs_nt, 3)) {
        snprintf(why, whylen, "environment state out of range");
        return -1;
    }
    return 0;
}

static double state_time_s(const void *state)
{
    return ((const struct fdm_state *)state)->t_s;
}

const struct model_def fdm_model = {
    .name = "fdm",
    .title = "Flight dynamics: orbit, attitude with momentum wheels, environment",
    .period_ns = MODEL_TICK_NS,
    .params_size = sizeof(struct fdm_params),
    .params_fields = fdm_params_fields,
    .check_params = fdm_params_check,
    .prepare = fdm_params_prepare,
    .release = fdm_params_release,
    .init_size = sizeof(struct fdm_init),
    .init_fields = fdm_init_fields,
    .state_size = sizeof(struct fdm_state),
    .state_ok = state_ok,
    .state_time_s = state_time_s,
    .io_size = sizeof(struct fdm_io),
    .setup = setup,
    .reset = reset,
    .step = step,
};
