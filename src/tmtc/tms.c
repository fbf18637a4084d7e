/* The TM/TC service: database loading and binding, frame and dwell generation, limit events,
 * telecommand acceptance and routing. */
#include "tmtc/tms.h"

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "kernel/evlog.h"
#include "kernel/sim.h"
#include "kernel/sim_bind.h"
#include "link/lk_cltu.h"

#define TICKS_PER_FRAME     (TM_PERIOD_NS / MODEL_TICK_NS)
#define TICKS_PER_DWELL     (TM_DWELL_NS / MODEL_TICK_NS)
#define TICKS_PER_SUBSYSTEM (TMS_EXEC_NS / MODEL_TICK_NS)

static bool exists(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0;
}

int tms_load(const char *dir, const char *variant, struct tms **out, char *err, size_t errlen)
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
    struct lk_profile prof;
    if (tmdb_load(tm_path, t->tmdb, err, errlen) != 0 ||
        tcdb_load(tc_path, t->tcdb, err, errlen) != 0 ||
        tcdb_check_tm(t->tcdb, t->tmdb, err, errlen) != 0 ||
        lk_profile_load(dir, variant, &prof, err, errlen) != 0) {
        tms_free(t);
        return -1;
    }
    lk_link_init(&t->link, &prof);
    lk_pus_init(&t->pus, t->tcdb->apid);
    if (prof.kind == LK_PROFILE_CCSDS &&
        (t->fring = calloc(TMS_FRING, sizeof(*t->fring))) == NULL) {
        snprintf(err, errlen, "out of memory for the TM frame ring");
        tms_free(t);
        return -1;
    }
    tm_state_init(&t->tm);
    tc_state_init(&t->tc);
    *out = t;
    return 0;
}

int tms_identity(struct tms *t, bool has_scid, uint16_t scid, uint16_t apid_offset, char *err,
                 size_t errlen)
{
    unsigned top = t->tcdb->apid > TM_APID_DWELL ? t->tcdb->apid : TM_APID_DWELL;
    if (top + apid_offset >= 0x7FF) {
        snprintf(err, errlen,
                 "apid_offset %u moves APID %u to %u: an APID is 0 to 2046 (2047 is the idle "
                 "packet)",
                 apid_offset, top, top + apid_offset);
        return -1;
    }
    if (has_scid)
        t->link.prof.scid = scid;
    t->apid_offset = apid_offset;
    t->tcdb->apid = (uint16_t)(t->tcdb->apid + apid_offset);
    lk_pus_init(&t->pus, t->tcdb->apid);
    return 0;
}

int tms_apids(const struct tms *t, uint16_t out[3])
{
    out[0] = (uint16_t)(TM_APID_FRAME + t->apid_offset);
    out[1] = (uint16_t)(TM_APID_DWELL + t->apid_offset);
    out[2] = t->tcdb->apid; /* telecommands, and PUS reports */
    return out[2] == out[0] || out[2] == out[1] ? 2 : 3;
}

void tms_free(struct tms *t)
{
    if (t == NULL)
        return;
    free(t->tmdb);
    free(t->tcdb);
    free(t->fring);
    free(t);
}

int tms_define(struct tms *t, struct model_setup *s)
{
    char why[300];
    struct tms_link_ids *l = &t->lki;
    const char *names[] = {"LINK.CLTU_OK",   "LINK.CLTU_REJ",    "LINK.FRAME_OK",
                           "LINK.FRAME_REJ", "LINK.LAST_REJECT", "LINK.FARM_STATE",
                           "LINK.FARM_VR",   "LINK.TC_SKIPPED"};
    pool_id *ids[] = {&l->cltu_ok,     &l->cltu_rej,   &l->frame_ok, &l->frame_rej,
                      &l->last_reject, &l->farm_state, &l->farm_vr,  &l->skipped};
    int bad = 0;
    for (int i = 0; i < 8 && bad == 0; i++)
        bad = (*ids[i] = pool_define(s->pool, names[i], "", "tmtc", why, sizeof(why))) < 0;
    if (bad || tm_pool_define(s->pool, &t->tmi, why, sizeof(why)) != 0 ||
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

/* Julian date of 1958-01-01T00:00:00 TAI, the CUC level-1 epoch. */
#define JD_1958 2436204.5

int tms_bind(struct tms *t, const struct sim_core *c, char *err, size_t errlen)
{
    /* The epoch once, to the nanosecond; from there on the time code is integer arithmetic on
     * the simulation clock, so no frame is stamped a rounding error early. */
    double whole = c->epoch.tai1 - JD_1958, frac = c->epoch.tai2;
    double fw = floor(frac);
    t->tai_1958_ns =
        ((int64_t)whole + (int64_t)fw) * 86400000000000LL + (int64_t)llround((frac - fw) * 86400e9);
    if (tmdb_check_pool(t->tmdb, &c->pool, err, errlen) != 0 ||
        tcdb_check_handlers(t->tcdb, have_handler, (void *)c, err, errlen) != 0 ||
        tm_fmt_init(&t->fmt, t->tmdb, &c->pool, err, errlen) != 0)
        return -1;
    t->fmt.apid_frame = (uint16_t)(TM_APID_FRAME + t->apid_offset);
    t->fmt.apid_dwell = (uint16_t)(TM_APID_DWELL + t->apid_offset);
    const char *anom[4] = {"LINK.ANOM_TM_LOSS", "LINK.ANOM_TM_CORRUPT", "LINK.ANOM_TC_LOSS",
                           "LINK.ANOM_LOCKOUT"};
    for (int i = 0; i < 4; i++)
        t->anom[i] = pool_find(&c->pool, anom[i]);
    return 0;
}

/* A finished TM frame into the frame ring, unless an anomaly loses or damages it. */
static void frame_out(void *ctx, const uint8_t *f, size_t n)
{
    struct tms *t = ctx;
    if (t->link.drop_tm > 0) {
        t->link.drop_tm--;
        return;
    }
    struct tms_frame *slot = &t->fring[t->next_fseq % TMS_FRING];
    slot->seq = ++t->next_fseq;
    slot->len = (uint16_t)n;
    memcpy(slot->data, f, n);
    if (t->link.corrupt_tm > 0) {
        t->link.corrupt_tm--;
        slot->data[LK_TMF_HDR + 3] ^= 0x10; /* one bit of the data field: the FECF shows it */
    }
}

static void emit(struct tms *t, const uint8_t *p, size_t n)
{
    struct tms_packet *slot = &t->ring[t->next_seq % TMS_RING];
    slot->seq = ++t->next_seq;
    slot->len = (uint16_t)n;
    memcpy(slot->data, p, n);
    if (t->fring != NULL && n > 0) {
        unsigned apid = ccsds_get16(p) % 2048u;
        const struct lk_profile *pr = &t->link.prof;
        unsigned vc = apid == t->fmt.apid_dwell ? pr->vc_dwell
                      : apid == t->pus.apid     ? pr->vc_pus
                                                : pr->vc_hk;
        lk_tm_put(&t->link.tm, &t->link.prof, vc, p, n, lk_link_clcw(&t->link), frame_out, t);
        t->put_this_tick[vc] = true;
    }
}

struct ccsds_cuc tms_cuc(const struct tms *t, int64_t t_ns)
{
    int64_t tai = t->tai_1958_ns + t_ns;
    struct ccsds_cuc c = {0, 0};
    if (tai <= 0)
        return c;
    c.coarse = (uint32_t)(tai / 1000000000LL);
    c.fine = (uint16_t)(((tai % 1000000000LL) << 16) / 1000000000LL); /* rounded down */
    return c;
}

static struct ccsds_cuc now_cuc(const struct tms *t, const struct sim_core *c)
{
    return tms_cuc(t, c->t_ns);
}

/* A PUS report now, into the packet ring (and the frames) like any telemetry packet. */
static void pus_emit(struct tms *t, const struct sim_core *c, enum lk_pus_kind k,
                     const uint8_t *data, size_t n)
{
    uint8_t pkt[LK_PUS_TM_MAX];
    size_t len = lk_pus_report(&t->pus, k, now_cuc(t, c), data, n, pkt, sizeof(pkt));
    if (len > 0 && len <= TMS_PKT_MAX)
        emit(t, pkt, len);
}

/* Service 1: success reports as the request's flags ask, failure reports always. */
static void pus_verify(struct tms *t, const struct sim_core *c, const struct tc_cmd *cmd,
                       enum lk_pus_kind k, uint16_t code)
{
    static const uint8_t flag[] = {LK_PUS_ACK_ACCEPT,   0, LK_PUS_ACK_START,    0,
                                   LK_PUS_ACK_PROGRESS, 0, LK_PUS_ACK_COMPLETE, 0};
    bool failure = k == LK_PUS_1_2 || k == LK_PUS_1_4 || k == LK_PUS_1_6 || k == LK_PUS_1_8;
    if (!t->link.prof.pus || (!failure && (cmd->ack & flag[k]) == 0))
        return;
    uint8_t d[16];
    bool progress = k == LK_PUS_1_5 || k == LK_PUS_1_6;
    pus_emit(t, c, k, d, lk_pus_verification(d, cmd->req_id, failure, code, progress, 1));
}

/* Service 3: housekeeping structure 1, every prime parameter's raw field in database order,
 * packed without padding (the XTCE export places each). */
static void pus_housekeeping(struct tms *t, const struct sim_core *c)
{
    uint8_t d[2 + TM_FRAME_WORDS * 2] = {0, 1};
    size_t bit = 16;
    for (int i = 0; i < t->tmdb->nparams; i++) {
        const struct tm_param *p = &t->tmdb->p[i];
        if (!p->prime)
            continue;
        uint32_t v = t->tm.s[i].bits;
        for (int b = p->bits - 1; b >= 0; b--, bit++)
            if ((v >> b) & 1u)
                d[bit / 8] |= (uint8_t)(0x80u >> (bit % 8));
    }
    pus_emit(t, c, LK_PUS_3_25, d, (bit + 7) / 8);
}

static void link_publish(struct tms *t, struct pool *pool, int64_t t_ns)
{
    const struct lk_counters *n = &t->link.n;
    const struct tms_link_ids *l = &t->lki;
    /* 16-bit counters in telemetry: the pool holds them as the frame shows them. */
    pool_put(pool, l->cltu_ok, n->cltu_ok % 65536u, t_ns);
    pool_put(pool, l->cltu_rej, n->cltu_rej % 65536u, t_ns);
    pool_put(pool, l->frame_ok, n->frame_ok % 65536u, t_ns);
    pool_put(pool, l->frame_rej, n->frame_rej % 65536u, t_ns);
    pool_put(pool, l->last_reject, n->last_reject, t_ns);
    pool_put(pool, l->farm_state, t->link.farm.state, t_ns);
    pool_put(pool, l->farm_vr, t->link.farm.vr, t_ns);
    pool_put(pool, l->skipped, (double)(n->skipped % 65536u), t_ns);
}

/* ccsds profile, end of a tick: no packet waits in a half-filled frame, and at least one frame
 * goes out every idle_frame_ms (default 1 s), so that the ground always has a fresh CLCW. */
/* New faults the link model asks for (its totals grow; what was taken is remembered). */
static void take_anomalies(struct tms *t, const struct sim_core *c)
{
    uint32_t *counts[3] = {&t->link.drop_tm, &t->link.corrupt_tm, &t->link.drop_tc};
    for (int i = 0; i < 4; i++) {
        if (t->anom[i] < 0)
            continue;
        double v = pool_get(&c->pool, t->anom[i]);
        if (v < t->anom_taken[i]) {
            /* A restore took the model's totals back (what was taken is link state, not
             * saved): count from the restored total, or injections after the restore would be
             * ignored until the total passed the old one. */
            t->anom_taken[i] = v;
            continue;
        }
        if (!(v > t->anom_taken[i]))
            continue;
        double more = v - t->anom_taken[i];
        t->anom_taken[i] = v;
        if (i < 3) {
            /* At most what the counter can still take (a total is a whole number, validated). */
            double room = (double)(UINT32_MAX - *counts[i]);
            *counts[i] += (uint32_t)(more < room ? more : room);
        } else {
            t->link.farm.lockout = true;
            t->link.farm.state = LK_FARM_LOCKOUT;
        }
    }
}

static void link_tick(struct tms *t, const struct sim_core *c)
{
    if (t->fring == NULL)
        return;
    take_anomalies(t, c);
    if (t->tmdb != NULL && t->nqueue < TMS_QUEUE)
        lk_farm_buffer_free(&t->link.farm);
    for (int vc = 0; vc < LK_VC_N; vc++)
        if (t->put_this_tick[vc]) {
            lk_tm_flush(&t->link.tm, &t->link.prof, (unsigned)vc, lk_link_clcw(&t->link), frame_out,
                        t);
            t->put_this_tick[vc] = false;
        }
    int64_t idle_ticks = (int64_t)t->link.prof.idle_ms * 1000000LL / MODEL_TICK_NS;
    if (sim_core_due(c, idle_ticks)) {
        if (t->link.tm.frames + t->link.tm.idle_frames == t->fseq_at_subtick)
            lk_tm_idle(&t->link.tm, &t->link.prof, lk_link_clcw(&t->link), frame_out, t);
        t->fseq_at_subtick = t->link.tm.frames + t->link.tm.idle_frames;
    }
}

/* Runs one accepted command: the TM/TC handling's own, or the target model's handler. */
static void execute(struct tms *t, struct sim_core *c, const struct tc_cmd *cmd, const char *user,
                    uint32_t tag, struct evlog *log)
{
    char why[200] = "";
    int rc;
    pus_verify(t, c, cmd, LK_PUS_1_3, 0);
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
                                .sc = sim_core_log_name(c),
                                .seed = m->seed};
        rc = m->def->command(m->state, m->params, m->io, &mc, &ctx, why, sizeof(why));
    }
    if (rc == 0 && strcmp(cmd->handler, "are_you_alive") == 0)
        pus_emit(t, c, LK_PUS_17_2, NULL, 0);
    if (rc == 0) {
        pus_verify(t, c, cmd, LK_PUS_1_5, 0); /* one step: the handler's execution */
        pus_verify(t, c, cmd, LK_PUS_1_7, 0);
    } else {
        pus_verify(t, c, cmd, LK_PUS_1_8, LK_PUS_FAIL_EXECUTION);
    }
    if (rc == 0)
        evlog_add_sc(log, sim_core_log_name(c), c->t_ns, EV_INFO, "tc", user,
                     "executed %s (opcode 0x%04X, data %u) by %s", cmd->mnemonic, cmd->opcode,
                     (unsigned)cmd->raw, cmd->target);
    else
        evlog_add_sc(log, sim_core_log_name(c), c->t_ns, EV_WARNING, "tc", user,
                     "%s accepted but not executed: %s", cmd->mnemonic, why);
    if (rc != 0 && tag != 0 && t->nrefused < TMS_QUEUE) { /* taken every tick: never full */
        t->refused[t->nrefused].tag = tag;
        snprintf(t->refused[t->nrefused++].why, sizeof(t->refused[0].why), "%s", why);
    }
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
        evlog_add_sc(log, sim_core_log_name(c), c->t_ns, sev, "limits", NULL,
                     "%s %.6g %s: %s -> %s%s", p->name, ev[i].eng, p->unit,
                     tm_level_name(ev[i].from), tm_level_name(ev[i].to),
                     ev[i].unchecked ? " (out of its limits' context: not checked)" : "");
        if (t->link.prof.pus) {
            /* Service 5: event ID = parameter number; from and to levels, the raw sample. */
            uint8_t d[8];
            ccsds_put16(d, (uint16_t)ev[i].param);
            d[2] = (uint8_t)ev[i].from;
            d[3] = (uint8_t)ev[i].to;
            ccsds_put32(d + 4, t->tm.s[ev[i].param].bits);
            pus_emit(t, c,
                     sev == EV_INFO      ? LK_PUS_5_1
                     : sev == EV_WARNING ? LK_PUS_5_2
                                         : LK_PUS_5_3,
                     d, sizeof(d));
        }
    }
    if (n > 16)
        evlog_add_sc(log, sim_core_log_name(c), c->t_ns, EV_WARNING, "limits", NULL,
                     "%d more limit transitions in the same frame", n - 16);
}

/* The model that wrote an event-log entry (its source is the model's name), or -1: the kernel,
 * the ground interfaces and the operators write entries too. */
static int event_model(const struct sim_core *c, const struct ev_entry *e)
{
    for (int i = 0; i < c->nmodels; i++)
        if (strcmp(c->models[i].def->name, e->source) == 0)
            return i;
    return -1;
}

/* Service 5 for the spacecraft's own events: every entry its models wrote since the last minor
 * frame, with the text. An instructor's anomaly injection is logged by the model it reaches, but
 * the spacecraft itself would not know of it, so it is not reported. */
static void pus_model_events(struct tms *t, struct sim_core *c, struct evlog *log)
{
    struct ev_entry ev[32];
    int n;
    do {
        n = evlog_since(log, t->ev_seen, ev, 32);
        for (int i = 0; i < n; i++) {
            t->ev_seen = ev[i].seq;
            int m = event_model(c, &ev[i]);
            if (m < 0 || ev[i].sev == EV_DEBUG || strncmp(ev[i].text, "anomaly ", 8) == 0)
                continue;
            _Static_assert(EVLOG_TEXT_MAX - 1 <= LK_PUS_EVENT_TEXT_MAX, "an entry's text fits");
            uint8_t d[3 + LK_PUS_EVENT_TEXT_MAX];
            size_t len = strnlen(ev[i].text, EVLOG_TEXT_MAX - 1);
            ccsds_put16(d, (uint16_t)(LK_PUS_EVENT_MODEL + (unsigned)m));
            d[2] = (uint8_t)len;
            memcpy(d + 3, ev[i].text, len);
            pus_emit(t, c,
                     ev[i].sev == EV_INFO      ? LK_PUS_5_1
                     : ev[i].sev == EV_WARNING ? LK_PUS_5_2
                                               : LK_PUS_5_3,
                     d, 3 + len);
        }
    } while (n == 32);
}

void tms_tick(struct tms *t, struct sim_core *c, struct evlog *log)
{
    if (sim_core_due(c, TICKS_PER_SUBSYSTEM) && t->nqueue > 0) {
        for (int i = 0; i < t->nqueue; i++)
            execute(t, c, &t->queue[i], t->queue_user[i], t->queue_tag[i], log);
        memset(t->queue_tag, 0, sizeof(t->queue_tag));
        t->nqueue = 0;
    }
    uint8_t pkt[TMS_PKT_MAX];
    if (sim_core_due(c, TICKS_PER_FRAME)) {
        tc_publish(&t->tc, &c->pool, &t->tci, c->t_ns);
        tm_publish(&t->tm, &c->pool, &t->tmi, c->t_ns);
        link_publish(t, &c->pool, c->t_ns);
        emit(t, pkt, tm_build_frame_packet(&t->fmt, &t->tm, &c->pool, now_cuc(t, c), pkt));
        if (t->link.prof.pus) {
            pus_housekeeping(t, c);
            if (t->tm.frames_sent % t->link.prof.pus_time_every == 1 ||
                t->link.prof.pus_time_every == 1) {
                uint8_t d[1 + CCSDS_CUC_LEN] = {CCSDS_CUC_PFIELD};
                ccsds_cuc_put(now_cuc(t, c), d + 1); /* the P-field, then the time it explains */
                pus_emit(t, c, LK_PUS_9_2, d, sizeof(d));
            }
        }
        check_limits(t, c, log);
        if (t->link.prof.pus)
            pus_model_events(t, c, log);
    }
    if (sim_core_due(c, TICKS_PER_DWELL)) {
        size_t n = tm_build_dwell(&t->fmt, &t->tm, &c->pool, now_cuc(t, c), pkt);
        if (n > 0)
            emit(t, pkt, n);
    }
    link_tick(t, c);
}

enum tc_reject tms_submit(struct tms *t, struct sim_core *c, bool running, const uint8_t *pkt,
                          size_t len, const char *user, struct evlog *log, struct tc_cmd *cmd)
{
    struct tc_env env = {.t_ns = c->t_ns,
                         .running = running,
                         .queue_full = t->nqueue >= TMS_QUEUE,
                         .pus = t->link.prof.pus};
    enum tc_reject r = tc_process(&t->tc, t->tcdb, pkt, len, &env, cmd);
    if (r != TC_ACCEPTED && len >= CCSDS_PRIMARY_LEN)
        pus_verify(t, c, cmd, LK_PUS_1_2, (uint16_t)r);
    else if (r == TC_ACCEPTED)
        pus_verify(t, c, cmd, LK_PUS_1_1, 0);
    if (r != TC_ACCEPTED) {
        evlog_add_sc(log, sim_core_log_name(c), c->t_ns, EV_WARNING, "tc", user,
                     "telecommand rejected: %s%s%s", tc_reject_name(r), cmd->mnemonic[0] ? " " : "",
                     cmd->mnemonic);
        tc_publish(&t->tc, &c->pool, &t->tci, c->t_ns);
        return r;
    }
    t->queue[t->nqueue] = *cmd;
    snprintf(t->queue_user[t->nqueue], sizeof(t->queue_user[0]), "%s", user ? user : "");
    t->nqueue++;
    evlog_add_sc(log, sim_core_log_name(c), c->t_ns, EV_INFO, "tc", user,
                 "telecommand accepted: %s (opcode 0x%04X, data %u)", cmd->mnemonic, cmd->opcode,
                 (unsigned)cmd->raw);
    tc_publish(&t->tc, &c->pool, &t->tci, c->t_ns);
    return TC_ACCEPTED;
}

void tms_tag_last(struct tms *t, uint32_t tag)
{
    if (t->nqueue > 0)
        t->queue_tag[t->nqueue - 1] = tag;
}

int tms_take_refusals(struct tms *t, struct tms_refusal *out)
{
    int n = t->nrefused;
    memcpy(out, t->refused, sizeof(*out) * (size_t)n);
    t->nrefused = 0;
    return n;
}

void tms_forget_tags(struct tms *t)
{
    memset(t->queue_tag, 0, sizeof(t->queue_tag));
    t->nrefused = 0;
}

/* Hands units with seq > after to fn, oldest first; both rings keep seq, len and data alike. */
static uint64_t ring_read(const unsigned char *ring, size_t stride, size_t cap, size_t len_off,
                          size_t data_off, uint64_t last, uint64_t after, uint64_t *lost,
                          void (*fn)(void *ctx, const uint8_t *p, size_t n), void *ctx)
{
    uint64_t oldest = last > cap ? last - cap + 1 : 1;
    uint64_t from = after + 1;
    if (from < oldest) {
        *lost += oldest - from;
        from = oldest;
    }
    for (uint64_t s = from; s <= last; s++) {
        const unsigned char *u = ring + ((s - 1) % cap) * stride;
        uint16_t n;
        memcpy(&n, u + len_off, sizeof(n));
        fn(ctx, u + data_off, n);
    }
    return last > after ? last : after;
}

/* A reader's position on a restarted spacecraft's ring: never before its floor, and a reader
 * ahead of it (it read the spacecraft it replaced) starts at the floor. */
static uint64_t past_floor(uint64_t after, uint64_t floor, uint64_t last)
{
    return floor != 0 && (after < floor || after > last) ? floor : after;
}

void tms_restart_floor(struct tms *t)
{
    t->floor_seq = t->next_seq; /* the last unit made (sequence numbers start at 1) */
    t->floor_fseq = t->next_fseq;
}

uint64_t tms_read(const struct tms *t, uint64_t after, uint64_t *lost,
                  void (*fn)(void *ctx, const uint8_t *p, size_t n), void *ctx)
{
    after = past_floor(after, t->floor_seq, t->next_seq);
    return ring_read((const unsigned char *)t->ring, sizeof(t->ring[0]), TMS_RING,
                     offsetof(struct tms_packet, len), offsetof(struct tms_packet, data),
                     t->next_seq, after, lost, fn, ctx);
}

uint64_t tms_read_frames(const struct tms *t, uint64_t after, uint64_t *lost,
                         void (*fn)(void *ctx, const uint8_t *p, size_t n), void *ctx)
{
    if (t->fring == NULL)
        return after;
    after = past_floor(after, t->floor_fseq, t->next_fseq);
    return ring_read((const unsigned char *)t->fring, sizeof(t->fring[0]), TMS_FRING,
                     offsetof(struct tms_frame, len), offsetof(struct tms_frame, data),
                     t->next_fseq, after, lost, fn, ctx);
}

int tms_queue_room(const struct tms *t)
{
    return TMS_QUEUE - t->nqueue;
}

int tms_alarms(const struct tms *t)
{
    int n = 0;
    for (int i = 0; i < t->tmdb->nparams; i++)
        n += t->tm.level[i] != TM_LIM_NOMINAL;
    return n;
}

static void link_refuse(struct tms *t, struct sim_core *c, uint32_t code, bool cltu,
                        const char *user, struct evlog *log, const char *detail)
{
    if (cltu)
        t->link.n.cltu_rej++;
    else
        t->link.n.frame_rej++;
    t->link.n.last_reject = code;
    evlog_add_sc(log, sim_core_log_name(c), c->t_ns, EV_WARNING, "link", user, "%s refused: %s%s",
                 cltu ? "CLTU" : "TC frame", lk_reject_name(code), detail);
    link_publish(t, &c->pool, c->t_ns);
}

/* How many whole TC packets the data field holds, or -1 when it is not whole packets. */
static int count_packets(const uint8_t *d, size_t n)
{
    int k = 0;
    for (size_t off = 0; off < n; k++) {
        if (n - off < CCSDS_PRIMARY_LEN)
            return -1;
        size_t len = (size_t)ccsds_get16(d + off + 4) + 7u;
        if (len > n - off)
            return -1;
        off += len;
    }
    return k;
}

static bool only_fill(const uint8_t *b, size_t n)
{
    for (size_t i = 0; i < n; i++)
        if (b[i] != LK_CLTU_FILL)
            return false;
    return true;
}

/* One frame at the head of b: checks, FARM, packets. Returns the octets it took (0: give up on
 * the rest of the CLTU, its framing is lost). */
static size_t take_frame(struct tms *t, struct sim_core *c, bool running, const uint8_t *b,
                         size_t n, const char *user, struct evlog *log)
{
    struct lk_tcf_hdr h;
    const uint8_t *d = NULL;
    size_t dl = 0;
    char detail[96];
    enum lk_tcf_err e = lk_tcf_parse(&t->link.prof, b, n, &h, &d, &dl);
    snprintf(detail, sizeof(detail), " (spacecraft %u, VC %u, N(S) %u, %u octets)", h.scid, h.vcid,
             h.seq, h.len);
    if (e != LK_TCF_OK) {
        link_refuse(t, c, e, false, user, log, detail);
        return e == LK_TCF_SHORT || e == LK_TCF_LENGTH ? 0 : h.len;
    }
    if (t->link.drop_tc > 0) {
        t->link.drop_tc--;
        evlog_add_sc(log, sim_core_log_name(c), c->t_ns, EV_WARNING, "link", user,
                     "anomaly: TC frame N(S) %u lost on the uplink", h.seq);
        return h.len;
    }
    int npk = h.ctrl ? 0 : count_packets(d, dl);
    enum lk_farm_result r = lk_farm_frame(&t->link.farm, &h, d, dl, tms_queue_room(t) >= npk);
    if (!lk_farm_passes(r) && r != LK_FARM_UNLOCK && r != LK_FARM_SET_VR) {
        link_refuse(t, c, lk_farm_reject(r), false, user, log, detail);
        return h.len;
    }
    t->link.n.frame_ok++;
    if (r == LK_FARM_UNLOCK || r == LK_FARM_SET_VR)
        evlog_add_sc(log, sim_core_log_name(c), c->t_ns, EV_INFO, "link", user, "COP-1 %s: V(R) %u",
                     lk_farm_result_name(r), t->link.farm.vr);
    if (npk < 0) {
        link_refuse(t, c, LK_REJ_NOT_PACKETS, false, user, log, detail);
        return h.len;
    }
    for (size_t off = 0; off < dl && !h.ctrl;) {
        size_t len = (size_t)ccsds_get16(d + off + 4) + 7u;
        struct tc_cmd cmd;
        tms_submit(t, c, running, d + off, len, user, log, &cmd);
        off += len;
    }
    link_publish(t, &c->pool, c->t_ns);
    return h.len;
}

void tms_submit_cltu(struct tms *t, struct sim_core *c, bool running, const uint8_t *info, size_t n,
                     const char *user, struct evlog *log)
{
    t->link.n.cltu_ok++;
    size_t off = 0;
    while (off < n && !only_fill(info + off, n - off)) {
        size_t k = take_frame(t, c, running, info + off, n - off, user, log);
        if (k == 0)
            break;
        off += k;
    }
    link_publish(t, &c->pool, c->t_ns);
}

void tms_link_cltu_lost(struct tms *t, struct sim_core *c, int ev, const char *user,
                        struct evlog *log)
{
    link_refuse(t, c, ev == LK_CLTU_TOO_LONG ? LK_REJ_CLTU_LONG : LK_REJ_CLTU_BCH, true, user, log,
                "");
}

void tms_link_skipped(struct tms *t, struct sim_core *c, uint64_t n)
{
    t->link.n.skipped += n;
    link_publish(t, &c->pool, c->t_ns);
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
