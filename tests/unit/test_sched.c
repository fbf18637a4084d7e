/* Unit tests of the multi-rate scheduler and the run control: periods and order of models over
 * many ticks, binding errors, pause, continue and speed changes on the real sim thread. */
#include "testutil.h"

#include <pthread.h>
#include <string.h>
#include <time.h>

#include "kernel/sim.h"
#include "kernel/sim_bind.h"

/* A test model: counts its runs, checks its step length, and records when it ran relative to the
 * other models through a shared counter entry in the pool. */
struct probe_state {
    int64_t runs;
    int64_t last_t_ns;
    int64_t bad_dt;
    int64_t bad_phase;
    double last_seq;
};
struct probe_io {
    pool_id counter, seq;
};

static int probe_setup_first(void *io, const void *params, struct model_setup *s)
{
    (void)params;
    struct probe_io *p = io;
    return model_out(s, &p->counter, "T.COUNTER", "") | model_out(s, &p->seq, "T.FAST.SEQ", "");
}
static int probe_setup_mid(void *io, const void *params, struct model_setup *s)
{
    (void)params;
    struct probe_io *p = io;
    return model_in(s, &p->counter, "T.COUNTER") | model_out(s, &p->seq, "T.MID.SEQ", "");
}
static int probe_setup_slow(void *io, const void *params, struct model_setup *s)
{
    (void)params;
    struct probe_io *p = io;
    return model_in(s, &p->counter, "T.COUNTER") | model_out(s, &p->seq, "T.SLOW.SEQ", "");
}
static int probe_setup_typo(void *io, const void *params, struct model_setup *s)
{
    (void)params;
    struct probe_io *p = io;
    return model_in(s, &p->counter, "T.COUNTR");
}

static void probe_step(void *state, const void *params, const void *io, const struct model_ctx *ctx)
{
    (void)params;
    struct probe_state *st = state;
    const struct probe_io *p = io;
    st->runs++;
    /* Each step covers exactly the time since the previous one. */
    st->bad_dt += ctx->t_ns - st->last_t_ns != ctx->dt_ns;
    st->bad_phase += ctx->t_ns % ctx->dt_ns != 0;
    st->last_t_ns = ctx->t_ns;
    double c = pool_get(ctx->pool, p->counter) + 1;
    pool_put(ctx->pool, p->counter, c, ctx->t_ns);
    pool_put(ctx->pool, p->seq, c, ctx->t_ns);
    st->last_seq = c;
}

#define PROBE(nm, period, setupfn)                                                                 \
    {                                                                                              \
        .name = nm, .title = "test probe", .period_ns = period,                                    \
        .state_size = sizeof(struct probe_state), .io_size = sizeof(struct probe_io),              \
        .setup = setupfn, .step = probe_step,                                                      \
    }

static const struct model_def fast = PROBE("fast", MS_TO_NS(10), probe_setup_first);
static const struct model_def mid = PROBE("mid", MS_TO_NS(250), probe_setup_mid);
static const struct model_def slow = PROBE("slow", MS_TO_NS(2000), probe_setup_slow);
static const struct model_def typo = PROBE("typo", MS_TO_NS(10), probe_setup_typo);
static const struct model_def odd = PROBE("odd", MS_TO_NS(15), probe_setup_first);

static struct sim_core *make_core(const struct model_def *const *defs, int n, char *err,
                                  size_t errlen)
{
    return sim_core_from_defs(defs, n, "2027-03-15T00:00:00Z", 7, NULL, err, errlen);
}

static void test_periods_and_order(void **st)
{
    (void)st;
    /* Listed slow first: execution order is the list's, which the registry fixes. */
    const struct model_def *defs[] = {&fast, &mid, &slow};
    char err[400];
    struct sim_core *c = make_core(defs, 3, err, sizeof(err));
    assert_non_null(c);
    for (int i = 0; i < 100000; i++) /* 1000 s */
        sim_core_tick(c, NULL);
    struct probe_state *f = c->models[0].state, *m = c->models[1].state, *s = c->models[2].state;
    assert_int_equal(c->t_ns, 1000LL * 1000000000LL);
    assert_int_equal(f->runs, 100000);
    assert_int_equal(m->runs, 4000);
    assert_int_equal(s->runs, 500);
    assert_int_equal(f->bad_phase + m->bad_phase + s->bad_phase, 0);
    assert_int_equal(f->bad_dt + m->bad_dt + s->bad_dt, 0);
    assert_int_equal(s->last_t_ns, c->t_ns);
    /* In the last tick all three ran, fast then mid then slow. */
    assert_true(f->last_seq < m->last_seq);
    assert_true(m->last_seq < s->last_seq);
    assert_near(s->last_seq, 100000 + 4000 + 500, 0);
    sim_core_free(c);
}

static void test_binding_errors(void **st)
{
    (void)st;
    char err[400];
    const struct model_def *defs[] = {&fast, &typo};
    assert_null(make_core(defs, 2, err, sizeof(err)));
    assert_non_null(strstr(err, "model 'typo'"));
    assert_non_null(strstr(err, "T.COUNTR"));
    const struct model_def *alone[] = {&mid};
    assert_null(make_core(alone, 1, err, sizeof(err)));
    assert_non_null(strstr(err, "T.COUNTER"));
    const struct model_def *dup[] = {&fast, &fast};
    assert_null(make_core(dup, 2, err, sizeof(err)));
    assert_non_null(strstr(err, "defined twice"));
    const struct model_def *bad[] = {&odd};
    assert_null(make_core(bad, 1, err, sizeof(err)));
    assert_non_null(strstr(err, "multiple of the 10 ms tick"));
}

static void sleep_ms(int ms)
{
    struct timespec ts = {.tv_sec = ms / 1000, .tv_nsec = (long)(ms % 1000) * 1000000L};
    nanosleep(&ts, NULL);
}

static int64_t sim_time(struct sim *s)
{
    sim_lock(s);
    int64_t t = s->core->t_ns;
    sim_unlock(s);
    return t;
}

/* A sim around a test core, with the real thread. */
/* Waits up to 2 s of wall time for simulation time to pass T: a busy machine may take a while to
 * give the thread its turn, but a running simulation must advance. */
static bool advances_past(struct sim *s, int64_t t)
{
    for (int i = 0; i < 2000; i++, sleep_ms(1))
        if (sim_time(s) > t)
            return true;
    return false;
}

static struct sim *start_sim(pthread_t *th)
{
    struct sim *s = calloc(1, sizeof(*s));
    char err[400];
    assert_int_equal(evlog_init(&s->log, NULL, err, sizeof(err)), 0);
    const struct model_def *defs[] = {&fast, &mid, &slow};
    s->core = make_core(defs, 3, err, sizeof(err));
    assert_non_null(s->core);
    sim_sync_init(s);
    s->speed = 0; /* max */
    /* As artss runs it: real-time priority while paced (normal scheduling where refused), so a
     * busy machine cannot make the paced checks below miss their marks. */
    s->rt_priority = 20;
    assert_int_equal(pthread_create(th, NULL, sim_thread_main, s), 0);
    /* Wait for the thread to be in its loop (it reads its CPU clock there first): a new thread
     * on a busy machine may not run for a while, and the checks below time the pacing only. */
    for (bool up = false; !up; sleep_ms(1)) {
        sim_lock(s);
        up = s->health.win_cpu0_ns != 0;
        sim_unlock(s);
    }
    return s;
}

static void stop_sim(struct sim *s, pthread_t th)
{
    sim_lock(s);
    atomic_store(&s->stop, true);
    pthread_cond_signal(&s->wake);
    sim_unlock(s);
    pthread_join(th, NULL);
    sim_destroy(s);
    free(s);
}

static void test_pause_continue(void **st)
{
    (void)st;
    pthread_t th;
    struct sim *s = start_sim(&th);
    char err[200];
    /* Ready: time does not move until start. */
    sleep_ms(30);
    assert_int_equal(sim_time(s), 0);
    sim_lock(s);
    assert_int_equal(sim_continue(s, "t", err, sizeof(err)), -1);
    assert_non_null(strstr(err, "not paused"));
    assert_int_equal(sim_start(s, "t", err, sizeof(err)), 0);
    sim_unlock(s);
    assert_true(advances_past(s, 0));
    sim_lock(s);
    assert_int_equal(sim_pause(s, "t", err, sizeof(err)), 0);
    int64_t tp = s->core->t_ns;
    assert_int_equal(sim_pause(s, "t", err, sizeof(err)), -1);
    assert_int_equal(sim_start(s, "t", err, sizeof(err)), -1);
    sim_unlock(s);
    sleep_ms(50);
    assert_int_equal(sim_time(s), tp); /* paused: simulation time stands still */
    sim_lock(s);
    assert_int_equal(sim_continue(s, "t", err, sizeof(err)), 0);
    sim_unlock(s);
    sleep_ms(50);
    assert_true(advances_past(s, tp));
    /* The multi-rate invariants held through pause and continue. */
    sim_lock(s);
    sim_pause(s, "t", err, sizeof(err));
    struct probe_state *f = s->core->models[0].state, *m = s->core->models[1].state;
    assert_int_equal(f->runs, s->core->tick);
    assert_int_equal(m->runs, s->core->tick / 25);
    sim_unlock(s);
    stop_sim(s, th);
}

static void test_speed_change(void **st)
{
    (void)st;
    pthread_t th;
    struct sim *s = start_sim(&th);
    char err[200];
    sim_lock(s);
    sim_set_speed(s, 1.0, "t");
    sim_start(s, "t", err, sizeof(err));
    int64_t w0 = rth_now_ns();
    sim_unlock(s);
    sleep_ms(200);
    int64_t t1 = sim_time(s);
    int64_t wall = rth_now_ns() - w0;
    /* Real time: the paced clock cannot run ahead of wall time (a tick is due at its deadline,
     * not before), and it keeps up: at least half of the wall time even on a loaded machine. */
    if (t1 > wall + MODEL_TICK_NS || t1 < wall / 2)
        fail_msg("paced at 1x for %lld ns of wall time, simulation time is %lld ns",
                 (long long)wall, (long long)t1);
    sim_lock(s);
    sim_set_speed(s, 0.1, "t");
    int64_t t2 = s->core->t_ns;
    w0 = rth_now_ns();
    sim_unlock(s);
    sleep_ms(200);
    int64_t dt = sim_time(s) - t2;
    wall = rth_now_ns() - w0;
    /* 0.1x: a tenth of the wall time, plus the one tick that may fall due at the start. */
    if (dt > wall / 10 + MODEL_TICK_NS)
        fail_msg("at 0.1x for %lld ns of wall time, simulation advanced %lld ns", (long long)wall,
                 (long long)dt);
    sim_lock(s);
    sim_set_speed(s, 0, "t");
    int64_t t3 = s->core->t_ns;
    sim_unlock(s);
    sleep_ms(100);
    assert_true(sim_time(s) - t3 > MS_TO_NS(1000)); /* max: far faster than real time */
    stop_sim(s, th);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_periods_and_order),
        cmocka_unit_test(test_binding_errors),
        cmocka_unit_test(test_pause_continue),
        cmocka_unit_test(test_speed_change),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
