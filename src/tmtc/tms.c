/* The TM/TC service: database loading and binding, frame and dwell generation, limit events,
 * telecommand acceptance and routing. */
#include "tmtc/tms.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "kernel/evlog.h"
#include "kernel/sim.h"
#include "kernel/sim_bind.h"

#define TICKS_PER_FRAME     (TM_PERIOD_NS / MODEL_TICK_NS)
#define TICKS_PER_DWELL     (TM_DWELL_NS / MODEL_TICK_NS)
#define TICKS_PER_SUBSYSTEM 25 /* 250 ms: when queued commands execute */

static bool exists(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0;
}

int tms_load(const char *dir, struct tms **out, char *err, size_t errlen)
{
    char tm_path[700], tc_path[700];
    snprintf(tm_path, sizeof(tm_path), "%s/tm.yaml", dir);
    snprintf(tc_path, sizeof(tc_path), "%s/tc.yaml", dir);
    *out = NULL;
    bool have_tm = exists(tm_path), have_tc = exists(tc_path);
    if (!have_tm && !have_tc)
        return 0;
    if (have_tm != have_tc) {
        snprintf(err, errlen, "%s: missing (a spacecraft with %s needs both databases)",
                 have_tm ? tc_path : tm_path, have_tm ? "tm.yaml" : "tc.yaml");
        return -1;
    }
    struct tms *t = calloc(1, sizeof(*t));
    if (t == NULL || (t->tmdb = calloc(1, sizeof(*t->tmdb))) == NULL ||
        (t->tcdb = calloc(1, sizeof(*t->tcdb))) == NULL) {
        snprintf(err, errlen, "out of memory loading the TM/TC databases");
        tms_free(t);
        return -1;
    }
    if (tmdb_load(tm_path, t->tmdb, err, errlen) != 0 ||
        tcdb_load(tc_path, t->tcdb, err, errlen) != 0 ||
        tcdb_check_tm(t->tcdb, t->tmdb, err, errlen) != 0) {
        tms_free(t);
        return -1;
    }
    tm_state_init(&t->tm);
    tc_state_init(&t->tc);
    *out = t;
    return 0;
}

void tms_free(struct tms *t)
{
    if (t == NULL)
        return;
    free(t->tmdb);
    free(t->tcdb);
    free(t);
}

int tms_define(struct tms *t, struct model_setup *s)
{
    char why[300];
    if (tm_pool_define(s->pool, &t->tmi, why, sizeof(why)) != 0 ||
        tc_pool_define(s->pool, &t->tci, why, sizeof(why)) != 0) {
        snprintf(s->err, sizeof(s->err), "TM/TC: %s", why);
        s->failed = 1;
        return -1;
    }
    return 0;
}

static const struct sim_model *find_model(const struct sim_core *c, const char *name)
{
    for (int i = 0; i < c->nmodels; i++)
        if (strcmp(c->models[i].def->name, name) == 0)
            return &c->models[i];
    return NULL;
}

static int handler_index(const struct model_def *d, const char *handler)
{
    for (int i = 0; i < d->ncommands; i++)
        if (strcmp(d->commands[i], handler) == 0)
            return i;
    return -1;
}

static bool have_handler(void *ctx, const char *target, const char *handler)
{
    const struct sim_model *m = find_model(ctx, target);
    return m != NULL && m->def->command != NULL && handler_index(m->def, handler) >= 0;
}

int tms_bind(struct tms *t, const struct sim_core *c, char *err, size_t errlen)
{
    if (tmdb_check_pool(t->tmdb, &c->pool, err, errlen) != 0 ||
        tcdb_check_handlers(t->tcdb, have_handler, (void *)c, err, errlen) != 0 ||
        tm_fmt_init(&t->fmt, t->tmdb, &c->pool, err, errlen) != 0)
        return -1;
    return 0;
}

static void emit(struct tms *t, const uint8_t *p, size_t n)
{
    struct tms_packet *slot = &t->ring[t->next_seq % TMS_RING];
    slot->seq = ++t->next_seq;
    slot->len = (uint16_t)n;
    memcpy(slot->data, p, n);
}

static struct ccsds_cuc now_cuc(const struct sim_core *c)
{
    double a, b;
    simtime_tai(&c->epoch, c->t_ns, &a, &b);
    return ccsds_cuc_from_tai(a, b);
}

/* Runs one accepted command: the TM/TC handling's own, or the target model's handler. */
static void execute(struct tms *t, struct sim_core *c, const struct tc_cmd *cmd, const char *user,
                    struct evlog *log)
{
    char why[200] = "";
    int rc;
    if (strcmp(cmd->target, TC_TARGET_LOCAL) == 0) {
        rc = tc_execute_local(&t->tc, &t->tm, t->tmdb, cmd, why, sizeof(why));
    } else {
        struct sim_model *m = (struct sim_model *)find_model(c, cmd->target);
        struct model_cmd mc = {
            .handler = handler_index(m->def, cmd->handler),
            .value = cmd->value,
            .raw = cmd->raw,
            .mnemonic = cmd->mnemonic,
        };
        struct model_ctx ctx = {.t_ns = c->t_ns,
                                .dt_ns = m->def->period_ns,
                                .pool = &c->pool,
                                .time = &c->epoch,
                                .log = log,
                                .seed = m->seed};
        rc = m->def->command(m->state, m->params, m->io, &mc, &ctx, why, sizeof(why));
    }
    if (rc == 0)
        evlog_add(log, c->t_ns, EV_INFO, "tc", user, "executed %s (opcode 0x%04X, data %u) by %s",
                  cmd->mnemonic, cmd->opcode, (unsigned)cmd->raw, cmd->target);
    else
        evlog_add(log, c->t_ns, EV_WARNING, "tc", user, "%s accepted but not executed: %s",
                  cmd->mnemonic, why);
}

static void check_limits(struct tms *t, struct sim_core *c, struct evlog *log)
{
    struct tm_limit_event ev[16];
    int n = tm_limits_check(t->tmdb, &t->tm, ev, 16);
    for (int i = 0; i < n && i < 16; i++) {
        const struct tm_param *p = &t->tmdb->p[ev[i].param];
        enum ev_severity sev = ev[i].to == TM_LIM_NOMINAL ? EV_INFO
                               : ev[i].to == TM_LIM_HARD_LOW || ev[i].to == TM_LIM_HARD_HIGH
                                   ? EV_ERROR
                                   : EV_WARNING;
        evlog_add(log, c->t_ns, sev, "limits", NULL, "%s %.6g %s: %s -> %s", p->name, ev[i].eng,
                  p->unit, tm_level_name(ev[i].from), tm_level_name(ev[i].to));
    }
    if (n > 16)
        evlog_add(log, c->t_ns, EV_WARNING, "limits", NULL,
                  "%d more limit transitions in the same frame", n - 16);
}

void tms_tick(struct tms *t, struct sim_core *c, struct evlog *log)
{
    if (c->tick % TICKS_PER_SUBSYSTEM == 0 && t->nqueue > 0) {
        for (int i = 0; i < t->nqueue; i++)
            execute(t, c, &t->queue[i], t->queue_user[i], log);
        t->nqueue = 0;
    }
    uint8_t pkt[TMS_PKT_MAX];
    if (c->tick % TICKS_PER_FRAME == 0) {
        tc_publish(&t->tc, &c->pool, &t->tci, c->t_ns);
        tm_publish(&t->tm, &c->pool, &t->tmi, c->t_ns);
        emit(t, pkt, tm_build_frame_packet(&t->fmt, &t->tm, &c->pool, now_cuc(c), pkt));
        check_limits(t, c, log);
    }
    if (c->tick % TICKS_PER_DWELL == 0) {
        size_t n = tm_build_dwell(&t->fmt, &t->tm, &c->pool, now_cuc(c), pkt);
        if (n > 0)
            emit(t, pkt, n);
    }
}

enum tc_reject tms_submit(struct tms *t, struct sim_core *c, bool running, const uint8_t *pkt,
                          size_t len, const char *user, struct evlog *log, struct tc_cmd *cmd)
{
    struct tc_env env = {.t_ns = c->t_ns, .running = running};
    memset(cmd, 0, sizeof(*cmd));
    enum tc_reject r = tc_process(&t->tc, t->tcdb, pkt, len, &env, cmd);
    if (r == TC_ACCEPTED && t->nqueue >= TMS_QUEUE)
        r = TC_REJ_SIM_STATE; /* more than a subsystem tick can take: refuse, never drop */
    if (r != TC_ACCEPTED) {
        evlog_add(log, c->t_ns, EV_WARNING, "tc", user, "telecommand rejected: %s%s%s",
                  tc_reject_name(r), cmd->mnemonic[0] ? " " : "", cmd->mnemonic);
        tc_publish(&t->tc, &c->pool, &t->tci, c->t_ns);
        return r;
    }
    t->queue[t->nqueue] = *cmd;
    snprintf(t->queue_user[t->nqueue], sizeof(t->queue_user[0]), "%s", user ? user : "");
    t->nqueue++;
    evlog_add(log, c->t_ns, EV_INFO, "tc", user,
              "telecommand accepted: %s (opcode 0x%04X, data %u)", cmd->mnemonic, cmd->opcode,
              (unsigned)cmd->raw);
    tc_publish(&t->tc, &c->pool, &t->tci, c->t_ns);
    return TC_ACCEPTED;
}

uint64_t tms_read(const struct tms *t, uint64_t after, uint64_t *lost,
                  void (*fn)(void *ctx, const uint8_t *p, size_t n), void *ctx)
{
    uint64_t last = t->next_seq;
    uint64_t oldest = last > TMS_RING ? last - TMS_RING + 1 : 1;
    uint64_t from = after + 1;
    if (from < oldest) {
        *lost += oldest - from;
        from = oldest;
    }
    for (uint64_t s = from; s <= last; s++) {
        const struct tms_packet *p = &t->ring[(s - 1) % TMS_RING];
        fn(ctx, p->data, p->len);
    }
    return last > after ? last : after;
}

int tms_tc_by_name(struct tms *t, struct sim_core *c, bool running, const char *mnemonic,
                   const char *value, const char *user, struct evlog *log, struct tc_cmd *cmd,
                   char *err, size_t errlen)
{
    uint8_t pkt[TC_PKT_LEN];
    /* The control language's packets count on their own sequence, like a second ground station. */
    size_t n =
        tc_build_packet(t->tcdb, mnemonic, value, (uint16_t)(t->tc.accepted + t->tc.rejected), pkt,
                        sizeof(pkt), err, errlen);
    if (n == 0)
        return -1;
    enum tc_reject r = tms_submit(t, c, running, pkt, n, user, log, cmd);
    if (r != TC_ACCEPTED)
        snprintf(err, errlen, "telecommand %s rejected: %s", mnemonic, tc_reject_name(r));
    return r == TC_ACCEPTED ? 0 : -1;
}

int tms_dwell_select(struct tms *t, const char *const *names, int n, char *err, size_t errlen)
{
    if (n == 1 && strcmp(names[0], "off") == 0) {
        tm_dwell_clear(&t->tm);
        t->tm.mode = TM_MODE_NORMAL;
        return 0;
    }
    /* Check every name before changing anything. */
    int idx[TM_DWELL_MAX];
    if (n > TM_DWELL_MAX) {
        snprintf(err, errlen, "at most %d parameters can dwell, got %d", TM_DWELL_MAX, n);
        return -1;
    }
    for (int i = 0; i < n; i++) {
        idx[i] = tmdb_find(t->tmdb, names[i]);
        if (idx[i] < 0) {
            snprintf(err, errlen, "no telemetry parameter '%s' (see artss-tmdump --list)",
                     names[i]);
            return -1;
        }
    }
    tm_dwell_clear(&t->tm);
    for (int i = 0; i < n; i++)
        if (tm_dwell_add(&t->tm, t->tmdb, idx[i], err, errlen) != 0)
            return -1;
    t->tm.mode = TM_MODE_DWELL;
    return 0;
}
