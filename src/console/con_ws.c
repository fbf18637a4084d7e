/* The console's WebSocket side: one connection per browser window set. The browser sends text
 * requests of the form "VERB ARGS" (check, cmd, sub, and those of con_ext_request) and receives
 * JSON messages (hello, check, reply, sub, live, and the answers). Live updates go out every
 * CON_LIVE_US; a client that has not taken the previous ones loses the new ones (counted), never
 * our time. */
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "console/con_internal.h"
#include "ctl/ctl_exec.h"
#include "tmtc/tm_calib.h"
#include "tmtc/tms.h"

void con_ws_msg_new(struct strbuf *b)
{
    static const char pad[LWS_PRE] = {0};
    sb_init(b);
    sb_add(b, pad, LWS_PRE);
}

void con_ws_push(struct con_ws *w, struct strbuf *b, bool live)
{
    if (b->oom || w->qn >= CON_QUEUE || (live && w->qn >= CON_LIVE_SKIP)) {
        w->dropped++;
        sb_free(b);
        return;
    }
    w->q[(w->qhead + w->qn) % CON_QUEUE] = *b;
    w->qn++;
    /* Requests are answered in order and never dropped: before the queue can fill, we stop
     * reading the client's requests (TCP holds them back) until it has taken its replies. */
    if (w->qn >= CON_RX_PAUSE && !w->rx_paused) {
        w->rx_paused = true;
        lws_rx_flow_control(w->wsi, 0);
    }
    lws_callback_on_writable(w->wsi);
}

void con_ws_end_session(struct con_server *srv, const char *sid)
{
    for (int i = 0; i < CON_MAX_WS; i++) {
        struct con_ws *w = srv->ws[i];
        if (w != NULL && strcmp(w->sid, sid) == 0) {
            w->ended = true;
            lws_callback_on_writable(w->wsi);
        }
    }
}

/* A WebSocket from a page of another origin is refused: a browser sends the page's origin, and
 * only pages this server served may command the simulator. Clients that are not browsers send
 * no Origin and are judged by their session cookie alone. */
static bool origin_ok(struct lws *wsi, char *origin, size_t len)
{
    char host[256];
    origin[0] = '\0';
    if (lws_hdr_copy(wsi, origin, (int)len, WSI_TOKEN_ORIGIN) <= 0)
        return true;
    if (lws_hdr_copy(wsi, host, (int)sizeof(host), WSI_TOKEN_HOST) <= 0)
        return false;
    const char *o = strncmp(origin, "http://", 7) == 0    ? origin + 7
                    : strncmp(origin, "https://", 8) == 0 ? origin + 8
                                                          : NULL;
    return o != NULL && strcmp(o, host) == 0;
}

void con_ws_error(struct con_ws *w, const char *type, long id, const char *msg)
{
    struct strbuf b;
    con_ws_msg_new(&b);
    sb_printf(&b, "{\"t\":\"%s\",\"id\":%ld,\"ok\":false,\"error\":", type, id);
    con_json_str(&b, msg);
    sb_add(&b, "}", 1);
    con_ws_push(w, &b, false);
}

static void send_hello(struct con_ws *w)
{
    struct sim *s = w->srv->sim;
    struct strbuf b;
    con_ws_msg_new(&b);
    sb_add(&b, "{\"t\":\"hello\",\"user\":", 20);
    con_json_str(&b, w->user);
    sb_printf(&b, ",\"role\":\"%s\",\"version\":\"%s\",\"grammar\":[", con_role_name(w->role),
              ARTSS_VERSION);
    int nv;
    const struct cl_verbspec *g = cl_grammar(&nv);
    for (int i = 0; i < nv; i++) {
        sb_add(&b, i ? ",{\"word\":" : "{\"word\":", i ? 9 : 8);
        con_json_str(&b, g[i].word);
        sb_add(&b, ",\"synopsis\":", 12);
        con_json_str(&b, g[i].synopsis);
        sb_add(&b, ",\"summary\":", 11);
        con_json_str(&b, g[i].summary);
        sb_printf(&b, ",\"instructor\":%s}", g[i].instructor ? "true" : "false");
    }
    sb_add(&b, "],\"names\":[", 11);
    /* Names and units are copied under the lock and formatted after it. */
    sim_lock(s);
    int n = s->core->pool.count;
    struct name_unit {
        char name[POOL_NAME_MAX], unit[POOL_UNIT_MAX];
    } *nu = malloc((size_t)(n > 0 ? n : 1) * sizeof(*nu));
    for (int i = 0; nu != NULL && i < n; i++) {
        memcpy(nu[i].name, s->core->pool.e[i].name, POOL_NAME_MAX);
        memcpy(nu[i].unit, s->core->pool.e[i].unit, POOL_UNIT_MAX);
    }
    char sc[64];
    snprintf(sc, sizeof(sc), "%s", s->core->cfg.sc->name);
    /* The fleet: each member's name and spacecraft data, for the console's selection. */
    struct strbuf fl;
    sb_init(&fl);
    for (int k = 0; k < sim_fleet_count(s); k++) {
        const struct sim_core *c = sim_sc(s, k);
        sb_add(&fl, k ? ",{\"name\":" : "{\"name\":", k ? 9 : 8);
        con_json_str(&fl, c->cfg.sc_name);
        sb_add(&fl, ",\"spacecraft\":", 14);
        con_json_str(&fl, c->cfg.sc->name);
        /* Its station-keeping box (the scenario's `station:`, or the member's own). */
        const struct cfg_station *st = c->cfg.scen->station;
        if (st != NULL)
            sb_printf(&fl,
                      ",\"station\":{\"lon_deg\":%.10g,\"half_width_deg\":%.10g,"
                      "\"inc_max_deg\":%.10g,\"ecc_max\":%.10g}}",
                      st->lon_deg, st->half_width_deg, st->inc_max_deg, st->ecc_max);
        else
            sb_printf(&fl, ",\"station\":null}");
    }
    sim_unlock(s);
    for (int i = 0; nu != NULL && i < n; i++) {
        sb_add(&b, i ? ",[" : "[", i ? 2 : 1);
        con_json_str(&b, nu[i].name);
        sb_add(&b, ",", 1);
        con_json_str(&b, nu[i].unit);
        sb_add(&b, "]", 1);
    }
    free(nu);
    sb_add(&b, "],\"spacecraft\":", 15);
    con_json_str(&b, sc);
    sb_add(&b, ",\"fleet\":[", 10);
    if (fl.len > 0)
        sb_add(&b, fl.p, fl.len);
    if (fl.oom)
        b.oom = true;
    sb_free(&fl);
    sb_add(&b, "]}", 2);
    con_ws_push(w, &b, false);
}

/* Finds the pool ids and TM limits of the subscription (again after an init). Lock held. */
int con_sc_name(const struct sim *s, const char *name, const char **entry)
{
    const char *colon = strchr(name, ':');
    *entry = name;
    if (colon == NULL)
        return 0;
    char sc[CL_SC_MAX];
    size_t n = (size_t)(colon - name);
    if (n == 0 || n >= sizeof(sc))
        return -1;
    memcpy(sc, name, n);
    sc[n] = '\0';
    *entry = colon + 1;
    return sim_fleet_find(s, sc);
}

static void resolve(struct con_ws *w)
{
    struct sim *s = w->srv->sim;
    for (int i = 0; i < w->nsub; i++) {
        const char *entry;
        int k = con_sc_name(s, w->sub[i], &entry);
        const struct sim_core *c = k >= 0 ? sim_sc(s, k) : NULL;
        const struct tmdb *db = c != NULL && c->tms != NULL ? c->tms->tmdb : NULL;
        w->sub_sc[i] = k;
        w->sub_id[i] = c != NULL ? pool_find(&c->pool, entry) : -1;
        w->sub_tm[i] = -1;
        memset(&w->sub_lim[i], 0, sizeof(w->sub_lim[i]));
        for (int k2 = 0; db != NULL && k2 < db->nparams && w->sub_tm[i] < 0; k2++)
            if (strcmp(db->p[k2].source, entry) == 0) {
                w->sub_tm[i] = k2;
                w->sub_lim[i].lim = db->p[k2].lim;
                for (int j = 0; j < db->p[k2].lim.nwhen; j++)
                    w->sub_lim[i].ctx[j] =
                        pool_find(&c->pool, db->p[db->p[k2].lim.when[j].param].source);
                w->sub_param[i] = db->p[k2];
            }
    }
    w->sub_gen = s->generation;
}

/* Refreshes the shared snapshot when it is older than CON_SNAP_NS; one short lock. */
void con_snap_refresh(struct con_server *srv, bool may_wait)
{
    struct con_snap *sn = srv->snap;
    int64_t now = con_now_ns();
    if (sn->taken_ns != 0 && now - sn->taken_ns < CON_SNAP_NS)
        return;
    struct sim *s = srv->sim;
    /* Try the lock first: it is free whenever the simulation thread sleeps between ticks, and
     * a try does not ask that thread to hand over (sim_lock would make it wait for us while
     * this thread may itself be waiting for a CPU). Only after a few misses do we queue. */
    if (pthread_mutex_trylock(&s->mu) != 0) {
        if (!may_wait || ++srv->snap_misses < 4)
            return;
        sim_lock(s);
    }
    srv->snap_misses = 0;
    int nsc = sim_fleet_count(s);
    if (nsc != sn->nsc) { /* init built a fleet of another size */
        struct con_snap_sc *sc = calloc((size_t)nsc, sizeof(*sc));
        if (sc != NULL) {
            for (int k = 0; k < sn->nsc; k++)
                free(sn->sc[k].e);
            free(sn->sc);
            sn->sc = sc;
            sn->nsc = nsc;
        }
    }
    for (int k = 0; k < sn->nsc; k++) {
        struct con_snap_sc *d = &sn->sc[k];
        const struct pool *p = &sim_sc(s, k)->pool;
        d->count = 0;
        if (k >= CON_SNAP_ALWAYS && now - d->wanted_ns > CON_SNAP_WANT_NS)
            continue;
        if (d->cap < p->count) {
            struct con_snap_entry *e = realloc(d->e, (size_t)p->count * sizeof(*e));
            if (e == NULL)
                continue;
            d->e = e;
            d->cap = p->count;
        }
        d->count = p->count;
        for (int i = 0; i < p->count; i++) {
            const struct pool_entry *e = &p->e[i];
            d->e[i] = (struct con_snap_entry){pool_reported(p, i), e->raw, e->valid, e->raw_valid,
                                              e->forced};
        }
    }
    sn->sim_s = (double)s->core->t_ns * 1e-9;
    sn->speed = s->speed;
    sn->gen = s->generation;
    simtime_format_utc(&s->core->epoch, s->core->t_ns, sn->utc, sizeof(sn->utc));
    sn->utc_ms = con_utc_ms(&s->core->epoch, s->core->t_ns);
    snprintf(sn->state, sizeof(sn->state), "%s", sim_state_name(s->state));
    sim_unlock(s);
    sn->taken_ns = now;
}

void con_snap_free(struct con_snap *sn)
{
    if (sn == NULL)
        return;
    for (int k = 0; k < sn->nsc; k++)
        free(sn->sc[k].e);
    free(sn->sc);
    free(sn);
}

/* The limit level of V, 0 when its limits' context does not hold in the snapshot SC. */
static int lim_state(const struct con_lim *cl, const struct con_snap_sc *sc, double v)
{
    const struct tm_limits *l = &cl->lim;
    for (int k = 0; k < l->nwhen; k++) {
        pool_id id = cl->ctx[k];
        if (id < 0 || id >= sc->count || !sc->e[id].valid ||
            !tm_cmp_holds(l->when[k].op, sc->e[id].eng, l->when[k].value))
            return 0;
    }
    if (l->has_hard && (v < l->hard_lo || v > l->hard_hi))
        return 2;
    if (l->has_soft && (v < l->soft_lo || v > l->soft_hi))
        return 1;
    return 0;
}

static void send_live(struct con_ws *w)
{
    if (w->qn >= CON_LIVE_SKIP) { /* still sending the previous ones: skip without the lock */
        w->dropped++;
        return;
    }
    struct con_server *srv = w->srv;
    struct sim *s = srv->sim;
    struct ev_entry *evs = malloc(64 * sizeof(*evs));
    if (evs == NULL)
        return;
    /* The spacecraft this client reads stay in the snapshot (those beyond CON_SNAP_ALWAYS). */
    int64_t now = con_now_ns();
    for (int i = 0; i < w->nsub; i++)
        if (w->sub_sc[i] >= CON_SNAP_ALWAYS && w->sub_sc[i] < srv->snap->nsc)
            srv->snap->sc[w->sub_sc[i]].wanted_ns = now;
    con_snap_refresh(srv, true);
    const struct con_snap *sn = srv->snap;
    if (w->sub_gen != sn->gen) { /* a new core: names may have moved (rare) */
        sim_lock(s);
        resolve(w);
        sim_unlock(s);
    }
    const struct con_lim *lim = w->sub_lim;
    double sim_s = sn->sim_s, speed = sn->speed;
    const char *utc = sn->utc, *state = sn->state;
    uint64_t gen = sn->gen;
    int nev = evlog_since(&s->log, w->ev_seq, evs, 64);

    struct strbuf b;
    con_ws_msg_new(&b);
    sb_add(&b, "{\"t\":\"live\",\"sim_s\":", 20);
    con_json_num(&b, sim_s);
    sb_add(&b, ",\"utc\":", 7);
    con_json_str(&b, utc);
    sb_add(&b, ",\"utc_ms\":", 10);
    con_json_num(&b, sn->utc_ms);
    sb_printf(&b, ",\"sub\":%ld,\"state\":\"%s\",\"speed\":", w->sub_seq, state);
    con_json_num(&b, speed);
    sb_printf(&b, ",\"gen\":%llu,\"dropped\":%llu,\"v\":[", (unsigned long long)gen,
              (unsigned long long)w->dropped);
    for (int i = 0; i < w->nsub; i++) {
        if (i)
            sb_add(&b, ",", 1);
        pool_id id = w->sub_id[i];
        int k = w->sub_sc[i];
        if (k < 0 || k >= sn->nsc || id < 0 || id >= sn->sc[k].count) {
            sb_add(&b, "null", 4);
            continue;
        }
        const struct con_snap_entry *v = &sn->sc[k].e[id];
        sb_add(&b, "[", 1);
        con_json_num(&b, v->eng);
        /* The raw count is the parameter's bits as the TM formatter would put this value into
         * the frame (inverse calibration, clamped to the raw range). */
        if (w->sub_tm[i] >= 0)
            sb_printf(&b, ",%lu", (unsigned long)tm_param_raw(&w->sub_param[i], v->eng));
        else if (v->raw_valid)
            sb_printf(&b, ",%lld", (long long)v->raw);
        else
            sb_add(&b, ",null", 5);
        sb_printf(&b, ",%d,%d,%d]", v->valid ? 1 : 0, lim_state(&lim[i], &sn->sc[k], v->eng),
                  v->forced ? 1 : 0);
    }
    sb_add(&b, "],\"ev\":[", 8);
    for (int k = 0; k < nev; k++) {
        const struct ev_entry *e = &evs[k];
        sb_printf(&b, "%s{\"seq\":%llu,\"sim_s\":", k ? "," : "", (unsigned long long)e->seq);
        con_json_num(&b, (double)e->sim_ns * 1e-9);
        sb_printf(&b,
                  ",\"wall_ms\":%lld,\"sev\":\"%s\",\"src\":", (long long)(e->wall_ns / 1000000),
                  ev_severity_name(e->sev));
        con_json_str(&b, e->source);
        sb_add(&b, ",\"user\":", 8);
        con_json_str(&b, e->user);
        sb_add(&b, ",\"text\":", 8);
        con_json_str(&b, e->text);
        sb_add(&b, "}", 1);
    }
    sb_add(&b, "]}", 2);
    if (nev > 0)
        w->ev_seq = evs[nev - 1].seq;
    free(evs);
    con_ws_push(w, &b, true);
}

/* "sub [ID] NAME NAME ...": replaces the client's subscription. ID (a number: pool names never
 * start with a digit) is echoed in every live update, so that the browser reads each update
 * against the names it was made for, not against a list it has changed since. */
static void do_sub(struct con_ws *w, char *args)
{
    w->nsub = 0;
    w->sub_seq = 0;
    if (args[0] >= '0' && args[0] <= '9')
        w->sub_seq = strtol(args, &args, 10);
    for (char *save = NULL, *t = strtok_r(args, " ", &save); t != NULL && w->nsub < CON_MAX_SUB;
         t = strtok_r(NULL, " ", &save))
        if (strlen(t) < CON_SUB_NAME_MAX)
            snprintf(w->sub[w->nsub++], CON_SUB_NAME_MAX, "%s", t);
    const struct con_lim *lim = w->sub_lim; /* filled by resolve() below */
    char(*mnem)[64] = calloc((size_t)w->nsub + 1, sizeof(*mnem));
    char(*unit)[POOL_UNIT_MAX] = calloc((size_t)w->nsub + 1, sizeof(*unit));
    if (mnem == NULL || unit == NULL) {
        free(mnem), free(unit);
        w->nsub = 0;
        return;
    }
    struct sim *s = w->srv->sim;
    sim_lock(s);
    resolve(w);
    for (int i = 0; i < w->nsub; i++) {
        const struct sim_core *c = w->sub_sc[i] >= 0 ? sim_sc(s, w->sub_sc[i]) : NULL;
        if (c != NULL && w->sub_tm[i] >= 0)
            snprintf(mnem[i], sizeof(mnem[i]), "%s", c->tms->tmdb->p[w->sub_tm[i]].name);
        if (c != NULL && w->sub_id[i] >= 0)
            memcpy(unit[i], c->pool.e[w->sub_id[i]].unit, POOL_UNIT_MAX);
    }
    sim_unlock(s);
    struct strbuf b;
    con_ws_msg_new(&b);
    sb_printf(&b, "{\"t\":\"sub\",\"sub\":%ld,\"items\":[", w->sub_seq);
    for (int i = 0; i < w->nsub; i++) {
        sb_add(&b, i ? ",{\"name\":" : "{\"name\":", i ? 9 : 8);
        con_json_str(&b, w->sub[i]);
        sb_add(&b, ",\"unit\":", 8);
        con_json_str(&b, unit[i]);
        sb_add(&b, ",\"tm\":", 6);
        con_json_str(&b, mnem[i]);
        sb_printf(&b, ",\"known\":%s,\"lim\":", w->sub_id[i] >= 0 ? "true" : "false");
        const struct tm_limits *l = &lim[i].lim;
        if (!l->has_soft && !l->has_hard) {
            sb_add(&b, "null}", 5);
            continue;
        }
        sb_add(&b, "{\"soft\":", 8);
        if (l->has_soft) {
            sb_add(&b, "[", 1);
            con_json_num(&b, l->soft_lo);
            sb_add(&b, ",", 1);
            con_json_num(&b, l->soft_hi);
            sb_add(&b, "]", 1);
        } else
            sb_add(&b, "null", 4);
        sb_add(&b, ",\"hard\":", 8);
        if (l->has_hard) {
            sb_add(&b, "[", 1);
            con_json_num(&b, l->hard_lo);
            sb_add(&b, ",", 1);
            con_json_num(&b, l->hard_hi);
            sb_add(&b, "]", 1);
        } else
            sb_add(&b, "null", 4);
        sb_add(&b, "}}", 2);
    }
    sb_add(&b, "]}", 2);
    free(mnem), free(unit);
    con_ws_push(w, &b, false);
}

static void do_check(struct con_ws *w, long id, const char *line)
{
    struct cl_cmd *cmd = malloc(sizeof(*cmd));
    char err[600];
    int rc = cmd != NULL ? cl_parse(line, cmd, err, sizeof(err)) : -1;
    if (cmd == NULL)
        snprintf(err, sizeof(err), "out of memory");
    struct strbuf b;
    con_ws_msg_new(&b);
    sb_printf(&b, "{\"t\":\"check\",\"id\":%ld,\"ok\":%s", id, rc >= 0 ? "true" : "false");
    if (rc < 0) {
        sb_add(&b, ",\"error\":", 9);
        con_json_str(&b, err);
    } else if (rc == 0) {
        const struct cl_verbspec *v = cl_lookup(cl_verb_word(cmd->verb));
        sb_add(&b, ",\"verb\":", 8);
        con_json_str(&b, cl_verb_word(cmd->verb));
        sb_printf(&b, ",\"instructor\":%s", v != NULL && v->instructor ? "true" : "false");
        /* The spacecraft the line names itself (a NAME: prefix); "" = the connection's. */
        sb_add(&b, ",\"sc\":", 6);
        con_json_str(&b, cmd->sc);
    }
    sb_add(&b, "}", 1);
    free(cmd);
    con_ws_push(w, &b, false);
}

static void do_cmd(struct con_ws *w, long id, const char *line)
{
    struct sim *s = w->srv->sim;
    struct cl_cmd *cmd = malloc(sizeof(*cmd));
    char err[600];
    struct ctl_out o;
    ctl_out_init(&o);
    int rc = cmd != NULL ? cl_parse(line, cmd, err, sizeof(err)) : -1;
    if (cmd == NULL)
        snprintf(err, sizeof(err), "out of memory");
    if (rc == 0) {
        const struct cl_verbspec *v = cl_lookup(cl_verb_word(cmd->verb));
        if (v != NULL && v->instructor && w->role != CON_ROLE_INSTRUCTOR) {
            snprintf(err, sizeof(err), "%s: refused: needs the instructor role (%s is an operator)",
                     v->word, w->user);
            con_log(w->srv, EV_WARNING, w->user, "refused instructor command: %.150s", line);
            rc = -1;
        }
    }
    /* A command that names no spacecraft goes to the connection's current one (`sc NAME`), as on
     * the control port; the console also writes the spacecraft its views show into every line. */
    if (rc == 0 && cmd->sc[0] == '\0' && cmd->verb != CL_WATCH && cmd->verb != CL_UNWATCH &&
        (cmd->verb != CL_SC || cmd->nargs == 0))
        memcpy(cmd->sc, w->sc, sizeof(cmd->sc));
    if (rc == 0) {
        con_log(w->srv, EV_INFO, w->user, "command: %.170s", line);
        switch (cmd->verb) {
        case CL_INIT:
            rc = ctl_init(w->srv->sim, cmd, w->user, &o, err, sizeof(err));
            break;
        case CL_SHUTDOWN:
            atomic_store(&w->srv->shutdown_req, true);
            ctl_out_line(&o, "shutting down");
            con_log(w->srv, EV_INFO, w->user, "shutdown requested");
            break;
        case CL_WATCH:
        case CL_UNWATCH:
            snprintf(err, sizeof(err),
                     "%s: the console's telemetry and trend windows watch values; add the "
                     "parameter there",
                     cl_verb_word(cmd->verb));
            rc = -1;
            break;
        case CL_SC: /* the console's spacecraft selection sends it (web/src/select.js) */
            rc = ctl_run(s, cmd, w->user, &o, err, sizeof(err));
            if (rc == 0 && cmd->nargs > 0)
                snprintf(w->sc, sizeof(w->sc), "%.31s", cmd->args[0]);
            break;
        default:
            rc = ctl_run(s, cmd, w->user, &o, err, sizeof(err));
        }
    }
    struct strbuf b;
    con_ws_msg_new(&b);
    if (rc < 0) {
        ctl_out_free(&o);
        free(cmd);
        con_ws_error(w, "reply", id, err);
        sb_free(&b);
        return;
    }
    sb_printf(&b, "{\"t\":\"reply\",\"id\":%ld,\"ok\":true,\"lines\":[", id);
    const char *p = o.sb.len > 0 ? o.sb.p : "";
    size_t left = o.sb.len;
    for (int k = 0; left > 0; k++) {
        const char *nl = memchr(p, '\n', left);
        size_t n = nl != NULL ? (size_t)(nl - p) : left;
        char *line_copy = strndup(p, n);
        if (k)
            sb_add(&b, ",", 1);
        con_json_str(&b, line_copy != NULL ? line_copy : "");
        free(line_copy);
        p += n + (nl != NULL);
        left -= n + (nl != NULL);
    }
    sb_add(&b, "]}", 2);
    ctl_out_free(&o);
    free(cmd);
    con_ws_push(w, &b, false);
}

static void handle_msg(struct con_ws *w, char *msg, size_t len)
{
    struct con_req r;
    char err[200];
    if (con_req_parse(msg, len, &r, err, sizeof(err)) != 0) {
        con_ws_error(w, "error", 0, err);
        return;
    }
    switch (r.verb) {
    case CON_REQ_CHECK:
        do_check(w, r.id, r.arg);
        break;
    case CON_REQ_CMD:
        do_cmd(w, r.id, r.arg);
        break;
    case CON_REQ_SUB:
        do_sub(w, (char *)r.arg);
        break;
    case CON_REQ_EXT:
        if (!con_ext_request(w, r.word, r.id, (char *)r.arg))
            con_ws_error(w, "error", 0, "unknown request");
        break;
    }
}

static int ws_open(struct con_ws *w, struct lws *wsi)
{
    struct con_server *srv = lws_context_user(lws_get_context(wsi));
    memset(w, 0, sizeof(*w));
    w->srv = srv;
    w->wsi = wsi;
    struct con_session *ses = con_request_session(srv, wsi);
    if (ses == NULL)
        return -1; /* the page asks /api/whoami and shows the login */
    int slot = -1;
    for (int i = 0; i < CON_MAX_WS && slot < 0; i++)
        if (srv->ws[i] == NULL)
            slot = i;
    if (slot < 0) {
        con_log(srv, EV_WARNING, ses->user, "console refused: %d WebSockets open", CON_MAX_WS);
        return -1;
    }
    snprintf(w->user, sizeof(w->user), "%s", ses->user);
    snprintf(w->sid, sizeof(w->sid), "%s", ses->id);
    w->role = ses->role;
    lws_get_peer_simple(wsi, w->peer, sizeof(w->peer));
    w->in = malloc(CON_IN_MAX + 1);
    w->sub = calloc(CON_MAX_SUB, sizeof(*w->sub));
    w->sub_sc = calloc(CON_MAX_SUB, sizeof(*w->sub_sc));
    w->sub_id = calloc(CON_MAX_SUB, sizeof(*w->sub_id));
    w->sub_tm = calloc(CON_MAX_SUB, sizeof(*w->sub_tm));
    w->sub_lim = calloc(CON_MAX_SUB, sizeof(*w->sub_lim));
    w->sub_param = calloc(CON_MAX_SUB, sizeof(*w->sub_param));
    if (w->in == NULL || w->sub == NULL || w->sub_sc == NULL || w->sub_id == NULL ||
        w->sub_tm == NULL || w->sub_lim == NULL || w->sub_param == NULL)
        return -1;
    /* The new window starts with the recent history of the log. */
    uint64_t last = evlog_last_seq(&srv->sim->log);
    w->ev_seq = last > 200 ? last - 200 : 0;
    srv->ws[slot] = w;
    srv->nclients++;
    con_log(srv, EV_INFO, w->user, "console connected from %s (%d open)", w->peer, srv->nclients);
    send_hello(w);
    lws_set_timer_usecs(wsi, CON_LIVE_US);
    return 0;
}

static void ws_close(struct con_ws *w)
{
    if (w->srv == NULL)
        return;
    for (int i = 0; i < CON_MAX_WS; i++)
        if (w->srv->ws[i] == w)
            w->srv->ws[i] = NULL;
    if (w->in != NULL) { /* was fully opened */
        w->srv->nclients--;
        con_log(w->srv, EV_INFO, w->user, "console disconnected (%llu live updates dropped)",
                (unsigned long long)w->dropped);
    }
    for (int i = 0; i < w->qn; i++)
        sb_free(&w->q[(w->qhead + i) % CON_QUEUE]);
    free(w->in), free(w->sub), free(w->sub_id), free(w->sub_tm), free(w->sub_lim);
    free(w->sub_param);
    free(w->sub_sc);
    w->in = NULL;
    w->srv = NULL;
}

int con_ws_callback(struct lws *wsi, enum lws_callback_reasons reason, void *user, void *in,
                    size_t len)
{
    struct con_ws *w = user;
    switch (reason) {
    case LWS_CALLBACK_FILTER_PROTOCOL_CONNECTION: {
        char origin[256];
        if (origin_ok(wsi, origin, sizeof(origin)))
            return 0;
        struct con_server *srv = lws_context_user(lws_get_context(wsi));
        char peer[48] = "?";
        lws_get_peer_simple(wsi, peer, sizeof(peer));
        con_log(srv, EV_WARNING, NULL,
                "console WebSocket from %s refused: origin '%.100s' is not "
                "this server's",
                peer, origin);
        return -1;
    }
    case LWS_CALLBACK_ESTABLISHED:
        return ws_open(w, wsi);
    case LWS_CALLBACK_CLOSED:
        ws_close(w);
        return 0;
    case LWS_CALLBACK_RECEIVE:
        if (w->in == NULL)
            return -1;
        /* A request counts only while its session lives (logout, expiry, user removed). */
        if (w->ended || con_session_find(&w->srv->sessions, w->sid, con_now_ns()) == NULL) {
            w->ended = true;
            lws_close_reason(wsi, LWS_CLOSE_STATUS_POLICY_VIOLATION,
                             (unsigned char *)"session ended", 13);
            return -1;
        }
        if (w->inlen + len > CON_IN_MAX)
            w->in_overflow = true;
        else if (len > 0) { /* an empty frame may come with in == NULL */
            memcpy(w->in + w->inlen, in, len);
            w->inlen += len;
        }
        if (!lws_is_final_fragment(wsi) || lws_remaining_packet_payload(wsi) > 0)
            return 0;
        if (w->in_overflow)
            con_ws_error(w, "error", 0, "request too long");
        else {
            w->in[w->inlen] = '\0';
            handle_msg(w, w->in, w->inlen);
        }
        w->inlen = 0;
        w->in_overflow = false;
        return 0;
    case LWS_CALLBACK_TIMER:
        if (w->in == NULL)
            return 0;
        send_live(w);
        con_feed_send(w);
        lws_set_timer_usecs(wsi, CON_LIVE_US);
        return 0;
    case LWS_CALLBACK_SERVER_WRITEABLE: {
        if (w->ended) {
            lws_close_reason(wsi, LWS_CLOSE_STATUS_POLICY_VIOLATION,
                             (unsigned char *)"session ended", 13);
            return -1;
        }
        if (w->qn == 0)
            return 0;
        struct strbuf *b = &w->q[w->qhead];
        size_t n = b->len - LWS_PRE;
        int rc = lws_write(wsi, (unsigned char *)b->p + LWS_PRE, n, LWS_WRITE_TEXT);
        sb_free(b);
        w->qhead = (w->qhead + 1) % CON_QUEUE;
        w->qn--;
        if (rc < (int)n)
            return -1;
        if (w->rx_paused && w->qn <= CON_QUEUE / 4) {
            w->rx_paused = false;
            lws_rx_flow_control(wsi, 1);
        }
        if (w->qn > 0)
            lws_callback_on_writable(wsi);
        return 0;
    }
    default:
        return 0;
    }
}
