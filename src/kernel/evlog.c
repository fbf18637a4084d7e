/* The event log ring, its file writer and its line format. */
#include "kernel/evlog.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

#include "kernel/simtime.h"

static const char *const sev_names[] = {"debug", "info", "warning", "error"};

const char *ev_severity_name(enum ev_severity s)
{
    return sev_names[s];
}

int ev_severity_parse(const char *s, enum ev_severity *out)
{
    for (int i = 0; i <= EV_ERROR; i++) {
        if (strcmp(s, sev_names[i]) == 0) {
            *out = (enum ev_severity)i;
            return 0;
        }
    }
    return -1;
}

int evlog_init(struct evlog *l, const char *path, char *err, size_t errlen)
{
    memset(l, 0, sizeof(*l));
    pthread_mutex_init(&l->mu, NULL);
    l->next_seq = 1;
    l->file_max = EVLOG_FILE_MAX;
    if (path != NULL && path[0] != '\0') {
        snprintf(l->path, sizeof(l->path), "%s", path);
        l->file = fopen(path, "a");
        if (l->file == NULL) {
            snprintf(err, errlen, "log file '%s': cannot open for appending", path);
            return -1;
        }
    }
    return 0;
}

void evlog_close(struct evlog *l)
{
    evlog_flush_file(l);
    if (l->file != NULL)
        fclose(l->file);
    l->file = NULL;
    pthread_mutex_destroy(&l->mu);
}

static void add_entry(struct evlog *l, const struct timespec *ts, int64_t sim_ns,
                      enum ev_severity sev, const char *source, const char *user, const char *text,
                      size_t len, const char *pre, const char *post)
{
    struct ev_entry *e = &l->ring[l->next_seq % EVLOG_RING];
    e->seq = l->next_seq++;
    e->sim_ns = sim_ns;
    e->wall_ns = (int64_t)ts->tv_sec * 1000000000LL + ts->tv_nsec;
    e->sev = sev;
    snprintf(e->source, sizeof(e->source), "%s", source);
    snprintf(e->user, sizeof(e->user), "%s", user != NULL ? user : "");
    snprintf(e->text, sizeof(e->text), "%s%.*s%s", pre, (int)len, text, post);
    if (l->tap != NULL)
        l->tap(l->tap_ctx, e);
}

/* A text longer than one entry holds is not cut: it continues in the entries that follow, each
 * but the last ending in " ...", each but the first starting with "... " (split between UTF-8
 * characters). Beyond EVLOG_ADD_MAX bytes the rest is replaced by a note of its length. */
static void add_v(struct evlog *l, const char *sc, int64_t sim_ns, enum ev_severity sev,
                  const char *source, const char *user, const char *fmt, va_list ap)
    __attribute__((format(printf, 7, 0)));
static void add_v(struct evlog *l, const char *sc, int64_t sim_ns, enum ev_severity sev,
                  const char *source, const char *user, const char *fmt, va_list ap)
{
    struct timespec ts;
    clock_gettime(CLOCK_REALTIME, &ts);
    char text[EVLOG_ADD_MAX];
    /* A fleet member's line starts with its name, as a command addressed to it is written. */
    int pre = sc != NULL && sc[0] != '\0' ? snprintf(text, sizeof(text), "%.40s: ", sc) : 0;
    int full = vsnprintf(text + pre, sizeof(text) - (size_t)pre, fmt, ap);
    if (full >= 0)
        full += pre;
    size_t len = strlen(text);
    if (full > 0 && (size_t)full >= sizeof(text)) {
        char note[64];
        int nl = snprintf(note, sizeof(note), " [%d more bytes not logged]",
                          full - (int)sizeof(text) + 64);
        len = sizeof(text) - 64;
        memcpy(text + len, note, (size_t)nl + 1);
        len += (size_t)nl;
    }
    pthread_mutex_lock(&l->mu);
    const size_t room = EVLOG_TEXT_MAX - 1, chunk = room - 8; /* "... " and " ..." */
    if (len <= room) {
        add_entry(l, &ts, sim_ns, sev, source, user, text, len, "", "");
    } else {
        for (size_t off = 0; off < len;) {
            size_t n = len - off;
            if (n > chunk) {
                n = chunk;
                while (n > 1 && ((unsigned char)text[off + n] & 0xC0) == 0x80)
                    n--;
            }
            add_entry(l, &ts, sim_ns, sev, source, user, text + off, n, off > 0 ? "... " : "",
                      off + n < len ? " ..." : "");
            off += n;
        }
    }
    pthread_mutex_unlock(&l->mu);
}

void evlog_add(struct evlog *l, int64_t sim_ns, enum ev_severity sev, const char *source,
               const char *user, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    add_v(l, NULL, sim_ns, sev, source, user, fmt, ap);
    va_end(ap);
}

void evlog_add_sc(struct evlog *l, const char *sc, int64_t sim_ns, enum ev_severity sev,
                  const char *source, const char *user, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    add_v(l, sc, sim_ns, sev, source, user, fmt, ap);
    va_end(ap);
}

uint64_t evlog_last_seq(struct evlog *l)
{
    pthread_mutex_lock(&l->mu);
    uint64_t s = l->next_seq - 1;
    pthread_mutex_unlock(&l->mu);
    return s;
}

uint64_t evlog_set_tap(struct evlog *l, void (*fn)(void *ctx, const struct ev_entry *e), void *ctx)
{
    pthread_mutex_lock(&l->mu);
    l->tap = fn;
    l->tap_ctx = ctx;
    uint64_t s = l->next_seq - 1;
    pthread_mutex_unlock(&l->mu);
    return s;
}

int evlog_since(struct evlog *l, uint64_t after, struct ev_entry *out, int max)
{
    pthread_mutex_lock(&l->mu);
    uint64_t last = l->next_seq - 1;
    uint64_t oldest = last >= EVLOG_RING ? last - EVLOG_RING + 2 : 1;
    uint64_t from = after + 1 > oldest ? after + 1 : oldest;
    int n = 0;
    for (uint64_t s = from; s <= last && n < max; s++)
        out[n++] = l->ring[s % EVLOG_RING];
    pthread_mutex_unlock(&l->mu);
    return n;
}

void ev_format(const struct ev_entry *e, const struct simtime_epoch *ep, char *buf, size_t len)
{
    char utc[40] = "-";
    if (ep != NULL)
        simtime_format_utc(ep, e->sim_ns, utc, sizeof(utc));
    if (e->user[0] != '\0')
        snprintf(buf, len, "%s %.3f %s %s [%s] %s", utc, (double)e->sim_ns * 1e-9,
                 sev_names[e->sev], e->source, e->user, e->text);
    else
        snprintf(buf, len, "%s %.3f %s %s %s", utc, (double)e->sim_ns * 1e-9, sev_names[e->sev],
                 e->source, e->text);
}

/* The full file becomes PATH.1 (replacing the one before) and a new one starts. */
static void rotate(struct evlog *l)
{
    char old[sizeof(l->path) + 4];
    snprintf(old, sizeof(old), "%s.1", l->path);
    fclose(l->file);
    rename(l->path, old);
    l->file = fopen(l->path, "a");
    l->rotations++;
    if (l->file != NULL)
        fprintf(l->file, "# log continued (%llu rotations); the previous part is %s\n",
                (unsigned long long)l->rotations, old);
}

void evlog_flush_file(struct evlog *l)
{
    if (l->file == NULL)
        return;
    struct ev_entry batch[64];
    for (;;) {
        int n = evlog_since(l, l->file_seq, batch, 64);
        if (n == 0)
            break;
        if (batch[0].seq > l->file_seq + 1)
            l->file_lost += batch[0].seq - l->file_seq - 1;
        for (int i = 0; i < n; i++) {
            char line[EVLOG_TEXT_MAX + 128];
            char wall[32];
            time_t secs = (time_t)(batch[i].wall_ns / 1000000000LL);
            struct tm tm;
            gmtime_r(&secs, &tm);
            strftime(wall, sizeof(wall), "%Y-%m-%dT%H:%M:%SZ", &tm);
            ev_format(&batch[i], l->epoch, line, sizeof(line));
            fprintf(l->file, "wall=%s sim=%s\n", wall, line);
        }
        l->file_seq = batch[n - 1].seq;
        /* Checked per batch of 64 lines, so a file ends at most some 20 KB past its cap. */
        if (ftell(l->file) > l->file_max) {
            rotate(l);
            if (l->file == NULL)
                return;
        }
    }
    fflush(l->file);
}
