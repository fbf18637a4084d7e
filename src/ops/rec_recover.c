/* Crash recovery of a recording: what the journal (FILE.ring) holds beyond the database goes
 * into the database, in one transaction, then the journal is removed. A sample is beyond the
 * database when it is later than the last one the database has of its entry, a packet or an
 * event when its sequence number is above the last one recorded: so recovering twice, or after a
 * clean stop, adds nothing. */
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "ops/rec.h"
#include "ops/rec_journal.h"
#include "ops/rec_store.h"

static int64_t query_int(sqlite3 *db, const char *sql, int64_t dflt)
{
    sqlite3_stmt *q;
    int64_t v = dflt;
    if (sqlite3_prepare_v2(db, sql, -1, &q, NULL) == SQLITE_OK && sqlite3_step(q) == SQLITE_ROW &&
        sqlite3_column_type(q, 0) != SQLITE_NULL)
        v = sqlite3_column_int64(q, 0);
    sqlite3_finalize(q);
    return v;
}

static int fold(struct rec_store *st, const struct rec_journal *j, uint64_t *ns, uint64_t *np,
                uint64_t *nev, char *err, size_t errlen)
{
    const struct rec_jhdr *h = j->hdr;
    int64_t *last = malloc(sizeof(*last) * (size_t)(st->nparams + 1));
    if (last == NULL) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    for (int32_t i = 0; i < st->nparams; i++)
        last[i] = INT64_MIN;
    sqlite3_stmt *q;
    if (sqlite3_prepare_v2(st->db, "SELECT param, max(t1) FROM block GROUP BY param", -1, &q,
                           NULL) == SQLITE_OK)
        while (sqlite3_step(q) == SQLITE_ROW) {
            int p = sqlite3_column_int(q, 0);
            if (p >= 0 && p < st->nparams)
                last[p] = sqlite3_column_int64(q, 1);
        }
    sqlite3_finalize(q);
    int64_t last_seq = query_int(st->db, "SELECT max(seq) FROM tm", 0);
    int rc = rec_store_begin(st);
    for (uint64_t i = atomic_load(&h->s_dur); rc == 0 && i != atomic_load(&h->s_head); i++) {
        const struct rec_jsample *s = &j->samples[i % h->s_cap];
        if (s->param < 0 || s->param >= st->nparams) {
            snprintf(err, errlen, "journal sample %llu names entry %d of %d", (unsigned long long)i,
                     s->param, st->nparams);
            rc = -2;
            break;
        }
        if (s->t_ns <= last[s->param])
            continue;
        last[s->param] = s->t_ns;
        rc = rec_store_sample(st, s->param, s->t_ns, s->valid != 0, s->eng);
        (*ns)++;
    }
    for (uint64_t i = atomic_load(&h->p_dur); rc == 0 && i != atomic_load(&h->p_head); i++) {
        const struct rec_jpacket *p = &j->packets[i % h->p_cap];
        if (p->len > REC_UNIT_MAX) {
            snprintf(err, errlen, "journal packet %llu is %u bytes long", (unsigned long long)i,
                     p->len);
            rc = -2;
            break;
        }
        if ((int64_t)p->seq <= last_seq)
            continue;
        last_seq = (int64_t)p->seq;
        rc = rec_store_packet(st, p->seq, p->t_ns, p->data, p->len);
        (*np)++;
    }
    free(last);
    /* The events above the database's last, oldest first: the ring is indexed by seq. */
    int64_t last_ev = query_int(st->db, "SELECT max(seq) FROM event", 0);
    uint64_t top = 0;
    for (uint64_t i = 0; i < h->e_cap; i++) {
        uint64_t sq = atomic_load(&j->events[i].seq);
        top = sq > top ? sq : top;
    }
    uint64_t q0 = (uint64_t)last_ev + 1;
    if (top >= h->e_cap && q0 < top - h->e_cap + 1)
        q0 = top - h->e_cap + 1; /* what the ring can still hold */
    for (uint64_t sq = q0; rc == 0 && sq <= top; sq++) {
        const struct rec_jevent *e = &j->events[sq % h->e_cap];
        if (atomic_load(&e->seq) != sq)
            continue; /* overwritten, or being written at the kill */
        char src[EVLOG_SRC_MAX + 1], user[EVLOG_SRC_MAX + 1], text[EVLOG_TEXT_MAX + 1];
        snprintf(src, sizeof(src), "%.*s", (int)sizeof(e->source), e->source);
        snprintf(user, sizeof(user), "%.*s", (int)sizeof(e->user), e->user);
        snprintf(text, sizeof(text), "%.*s", (int)sizeof(e->text), e->text);
        rc = rec_store_event(st, sq, e->sim_ns, e->wall_ns,
                             ev_severity_name((enum ev_severity)e->sev), src, user, text);
        (*nev)++;
    }
    if (rc == 0)
        rc = rec_store_flush(st);
    if (rc == 0) {
        char note[200];
        time_t now = time(NULL);
        struct tm tm;
        gmtime_r(&now, &tm);
        char when[40];
        strftime(when, sizeof(when), "%Y-%m-%dT%H:%M:%SZ", &tm);
        snprintf(note, sizeof(note),
                 "%s: %llu samples, %llu TM packets and %llu events from the journal", when,
                 (unsigned long long)*ns, (unsigned long long)*np, (unsigned long long)*nev);
        sqlite3_stmt *m;
        if (sqlite3_prepare_v2(st->db, "INSERT OR REPLACE INTO meta VALUES('recovered', ?)", -1, &m,
                               NULL) == SQLITE_OK) {
            sqlite3_bind_text(m, 1, note, -1, SQLITE_TRANSIENT);
            rc = sqlite3_step(m) == SQLITE_DONE ? 0 : -1;
        }
        sqlite3_finalize(m);
    }
    if (rc == 0)
        rc = rec_store_commit(st);
    if (rc == -1)
        snprintf(err, errlen, "%s", rec_store_error(st));
    if (rc != 0)
        sqlite3_exec(st->db, "ROLLBACK", NULL, NULL, NULL);
    return rc == 0 ? 0 : -1;
}

int rec_recover(const char *path, char *msg, size_t msglen)
{
    struct rec_journal j;
    int jr = rec_journal_open(&j, path, msg, msglen);
    if (jr != 0)
        return jr > 0 ? 0 : -1;
    struct rec_store st;
    char err[400];
    if (rec_store_open(&st, path, err, sizeof(err)) != 0) {
        snprintf(msg, msglen, "recover %s: %s", path, err);
        rec_store_close(&st);
        rec_journal_close(&j);
        return -1;
    }
    if ((int64_t)j.hdr->nparams != st.nparams) {
        snprintf(msg, msglen,
                 "recover %s: the journal is of a recording of %u entries, the "
                 "database has %d: the database is left as it is",
                 path, j.hdr->nparams, st.nparams);
        rec_store_close(&st);
        rec_journal_close(&j);
        return -1;
    }
    uint64_t ns = 0, np = 0, nev = 0;
    int rc = fold(&st, &j, &ns, &np, &nev, err, sizeof(err));
    rec_store_close(&st);
    if (rc != 0) {
        snprintf(msg, msglen, "recover %s: %s: the database is left as it was", path, err);
        rec_journal_close(&j);
        return -1;
    }
    rec_journal_remove(&j);
    snprintf(msg, msglen,
             "recovered %s: %llu samples, %llu TM packets and %llu events from %s.ring", path,
             (unsigned long long)ns, (unsigned long long)np, (unsigned long long)nev, path);
    return 1;
}
