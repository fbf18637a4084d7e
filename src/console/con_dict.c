/* The console's dictionary: what the browser needs to build its objects and forms, sent once
 * per page on request ("dict ID"): the spacecraft, every pool entry with its unit, every TM
 * parameter (mnemonic, pool source, unit, description, raw range, state names, limits, whether
 * its engineering value is a whole number) and every telecommand of the TC database (data word
 * as states or a range, criticality and ARM window, verification). "dict ID SC" gives fleet member
 * SC's (each member may fly other spacecraft data); without SC the first's. Formatted under the
 * lock (the databases belong to the core, which `init` may replace); it takes about a millisecond.
 */
#include <string.h>

#include "console/con_internal.h"
#include "tmtc/tcdb.h"
#include "tmtc/tms.h"

static void pair(struct strbuf *b, double lo, double hi)
{
    sb_add(b, "[", 1);
    con_json_num(b, lo);
    sb_add(b, ",", 1);
    con_json_num(b, hi);
    sb_add(b, "]", 1);
}

static void states(struct strbuf *b, const struct tm_state_def *st, int n)
{
    sb_add(b, "[", 1);
    for (int k = 0; k < n; k++) {
        sb_printf(b, "%s[%lld,", k ? "," : "", (long long)st[k].raw);
        con_json_str(b, st[k].name);
        sb_add(b, "]", 1);
    }
    sb_add(b, "]", 1);
}

static bool whole_numbers(const struct tm_param *p)
{
    if (p->type == TM_RAW_FLOAT32)
        return false;
    return p->cal.kind == TM_CAL_STATES ||
           (p->cal.kind == TM_CAL_POLY && p->cal.n <= 2 && p->cal.poly[0] == 0 &&
            (p->cal.n < 2 || p->cal.poly[1] == 1));
}

static void tm_param_json(struct strbuf *b, const struct tmdb *db, const struct tm_param *p)
{
    sb_add(b, "{\"name\":", 8);
    con_json_str(b, p->name);
    sb_add(b, ",\"source\":", 10);
    con_json_str(b, p->source);
    sb_add(b, ",\"unit\":", 8);
    con_json_str(b, p->unit);
    sb_add(b, ",\"desc\":", 8);
    con_json_str(b, p->desc);
    sb_printf(b, ",\"int\":%s,\"raw\":", whole_numbers(p) ? "true" : "false");
    pair(b, (double)p->raw_min, (double)p->raw_max);
    sb_add(b, ",\"states\":", 10);
    states(b, p->cal.states, p->cal.kind == TM_CAL_STATES ? p->cal.n : 0);
    sb_add(b, ",\"soft\":", 8);
    if (p->lim.has_soft)
        pair(b, p->lim.soft_lo, p->lim.soft_hi);
    else
        sb_add(b, "null", 4);
    sb_add(b, ",\"hard\":", 8);
    if (p->lim.has_hard)
        pair(b, p->lim.hard_lo, p->lim.hard_hi);
    else
        sb_add(b, "null", 4);
    /* The limits' context, as [parameter, operator, value] comparisons that must all hold. */
    static const char *const ops[] = {"==", "!=", "<", "<=", ">", ">="};
    sb_add(b, ",\"when\":[", 9);
    for (int k = 0; k < p->lim.nwhen; k++) {
        sb_add(b, k ? ",[" : "[", k ? 2 : 1);
        con_json_str(b, db->p[p->lim.when[k].param].name);
        sb_printf(b, ",\"%s\",", ops[p->lim.when[k].op]);
        con_json_num(b, p->lim.when[k].value);
        sb_add(b, "]", 1);
    }
    sb_add(b, "]}", 2);
}

static const char *verify_kind(enum tc_verify_kind k)
{
    switch (k) {
    case TC_VERIFY_VALUE:
        return "value";
    case TC_VERIFY_STATE:
        return "state";
    case TC_VERIFY_DATA:
        return "data";
    case TC_VERIFY_INCREMENT:
        return "increment";
    default:
        return "none";
    }
}

static void tc_def_json(struct strbuf *b, const struct tc_def *c)
{
    sb_add(b, "{\"name\":", 8);
    con_json_str(b, c->mnemonic);
    sb_add(b, ",\"desc\":", 8);
    con_json_str(b, c->desc);
    sb_printf(b, ",\"opcode\":%u,\"data\":\"%s\"", c->opcode,
              c->data == TC_DATA_STATES  ? "states"
              : c->data == TC_DATA_RANGE ? "range"
                                         : "none");
    if (c->data == TC_DATA_STATES) {
        sb_add(b, ",\"states\":", 10);
        states(b, c->states, c->nstates);
    } else if (c->data == TC_DATA_RANGE) {
        sb_add(b, ",\"range\":", 9);
        pair(b, c->min, c->max);
    }
    sb_add(b, ",\"unit\":", 8);
    con_json_str(b, c->unit);
    sb_add(b, ",\"target\":", 10);
    con_json_str(b, c->target);
    sb_printf(b, ",\"critical\":%s,\"arm_window_s\":", c->critical ? "true" : "false");
    con_json_num(b, c->arm_window_s);
    sb_printf(b, ",\"verify\":{\"kind\":\"%s\",\"param\":", verify_kind(c->verify));
    con_json_str(b, c->verify_param);
    sb_add(b, ",\"value\":", 9);
    con_json_num(b, c->verify_value);
    sb_add(b, ",\"state\":", 9);
    con_json_str(b, c->verify_state);
    sb_add(b, "}}", 2);
}

void con_dict_send(struct con_ws *w, long id, const char *sc)
{
    struct sim *s = w->srv->sim;
    struct strbuf b;
    sim_lock(s);
    int k = sc[0] != '\0' ? sim_fleet_find(s, sc) : 0;
    if (k < 0) {
        sim_unlock(s);
        char err[120];
        snprintf(err, sizeof(err), "dict: no spacecraft '%.40s' in the fleet", sc);
        con_ws_error(w, "dict", id, err);
        return;
    }
    con_ws_msg_new(&b);
    sb_printf(&b, "{\"t\":\"dict\",\"id\":%ld,\"ok\":true,\"spacecraft\":", id);
    const struct sim_core *c = sim_sc(s, k);
    con_json_str(&b, c->cfg.sc->name);
    sb_add(&b, ",\"sc\":", 6);
    con_json_str(&b, c->cfg.sc_name);
    sb_printf(&b, ",\"gen\":%llu,\"pool\":[", (unsigned long long)s->generation);
    for (int i = 0; i < c->pool.count; i++) {
        sb_add(&b, i ? ",[" : "[", i ? 2 : 1);
        con_json_str(&b, c->pool.e[i].name);
        sb_add(&b, ",", 1);
        con_json_str(&b, c->pool.e[i].unit);
        sb_add(&b, "]", 1);
    }
    sb_add(&b, "],\"tm\":[", 8);
    const struct tmdb *tm = c->tms != NULL ? c->tms->tmdb : NULL;
    for (int i = 0; tm != NULL && i < tm->nparams; i++) {
        if (i)
            sb_add(&b, ",", 1);
        tm_param_json(&b, tm, &tm->p[i]);
    }
    sb_add(&b, "],\"tc\":[", 8);
    const struct tcdb *tc = c->tms != NULL ? c->tms->tcdb : NULL;
    for (int i = 0; tc != NULL && i < tc->ncmds; i++) {
        if (i)
            sb_add(&b, ",", 1);
        tc_def_json(&b, &tc->c[i]);
    }
    sim_unlock(s);
    sb_add(&b, "]}", 2);
    con_ws_push(w, &b, false);
}

/* The requests added for the Open MCT console, each "VERB ID ARGS" (parsed by con_req_parse);
 * false when VERB is not one of them. */
bool con_ext_request(struct con_ws *w, const char *verb, long id, char *rest)
{
    if (strcmp(verb, "dict") == 0)
        con_dict_send(w, id, rest != NULL ? rest : "");
    else if (strcmp(verb, "hist") == 0)
        con_hist_request(w, id, rest);
    else if (strcmp(verb, "recs") == 0)
        con_hist_recordings(w, id);
    else if (strcmp(verb, "feed") == 0)
        con_feed_request(w, id);
    else
        return con_store_request(w, verb, id, rest);
    return true;
}
