/* The memory-mapped journal of a recording (rec_journal.h). */
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <string.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include "ops/rec_journal.h"

#define HDR_BYTES 4096u

static int lock_file(int fd)
{
    struct flock fl = {.l_type = F_WRLCK, .l_whence = SEEK_SET};
    return fcntl(fd, F_SETLK, &fl);
}

static void layout(struct rec_journal *j)
{
    unsigned char *base = (unsigned char *)j->hdr;
    j->samples = (struct rec_jsample *)(base + j->hdr->s_off);
    j->packets = (struct rec_jpacket *)(base + j->hdr->p_off);
    j->events = (struct rec_jevent *)(base + j->hdr->e_off);
}

int rec_journal_create(struct rec_journal *j, const char *db_path, int32_t nparams, char *err,
                       size_t errlen)
{
    memset(j, 0, sizeof(*j));
    j->fd = -1;
    snprintf(j->path, sizeof(j->path), "%s.ring", db_path);
    size_t s_bytes = sizeof(struct rec_jsample) * REC_SAMPLES;
    size_t p_bytes = sizeof(struct rec_jpacket) * REC_PACKETS;
    size_t e_bytes = sizeof(struct rec_jevent) * REC_EVENTS_KEPT;
    j->bytes = HDR_BYTES + s_bytes + p_bytes + e_bytes;
    j->fd = open(j->path, O_RDWR | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (j->fd < 0) {
        snprintf(err, errlen, "record: cannot create %s: %s", j->path, strerror(errno));
        return -1;
    }
    void *m = MAP_FAILED;
    if (lock_file(j->fd) != 0 || ftruncate(j->fd, (off_t)j->bytes) != 0 ||
        (m = mmap(NULL, j->bytes, PROT_READ | PROT_WRITE, MAP_SHARED, j->fd, 0)) == MAP_FAILED) {
        snprintf(err, errlen, "record: cannot set up %s: %s", j->path, strerror(errno));
        unlink(j->path);
        close(j->fd);
        j->fd = -1;
        return -1;
    }
    /* Fault every page in, writable, now rather than page by page inside ticks: in one call where
     * the kernel can (Linux 5.14), which is several times faster than touching each page. The
     * file is all zeros (ftruncate) either way. */
#ifdef MADV_POPULATE_WRITE
    if (madvise(m, j->bytes, MADV_POPULATE_WRITE) != 0)
#endif
        memset(m, 0, j->bytes);
    j->hdr = m;
    memcpy(j->hdr->magic, REC_JMAGIC, 8);
    j->hdr->version = REC_JVERSION;
    j->hdr->nparams = (uint32_t)nparams;
    j->hdr->s_cap = REC_SAMPLES;
    j->hdr->p_cap = REC_PACKETS;
    j->hdr->s_off = HDR_BYTES;
    j->hdr->p_off = HDR_BYTES + s_bytes;
    j->hdr->file_bytes = j->bytes;
    j->hdr->sample_bytes = sizeof(struct rec_jsample);
    j->hdr->packet_bytes = sizeof(struct rec_jpacket);
    j->hdr->e_cap = REC_EVENTS_KEPT;
    j->hdr->e_off = HDR_BYTES + s_bytes + p_bytes;
    j->hdr->event_bytes = sizeof(struct rec_jevent);
    layout(j);
    return 0;
}

static int damaged(struct rec_journal *j, char *err, size_t errlen, const char *why)
{
    snprintf(err, errlen,
             "%s is not a usable recording journal (%s): the database is left as it "
             "is",
             j->path, why);
    rec_journal_close(j);
    return -1;
}

int rec_journal_open(struct rec_journal *j, const char *db_path, char *err, size_t errlen)
{
    memset(j, 0, sizeof(*j));
    snprintf(j->path, sizeof(j->path), "%s.ring", db_path);
    j->fd = open(j->path, O_RDWR | O_CLOEXEC | O_NOFOLLOW);
    if (j->fd < 0) {
        if (errno == ENOENT)
            return 1;
        snprintf(err, errlen, "cannot open %s: %s", j->path, strerror(errno));
        return -1;
    }
    struct stat sb;
    if (fstat(j->fd, &sb) != 0 || !S_ISREG(sb.st_mode))
        return damaged(j, err, errlen, "not a regular file");
    if (lock_file(j->fd) != 0) {
        snprintf(err, errlen, "%s is being recorded by a running artss (its journal is locked)",
                 db_path);
        close(j->fd);
        j->fd = -1;
        return -1;
    }
    if ((size_t)sb.st_size < HDR_BYTES)
        return damaged(j, err, errlen, "shorter than its header");
    j->bytes = (size_t)sb.st_size;
    void *m = mmap(NULL, j->bytes, PROT_READ | PROT_WRITE, MAP_SHARED, j->fd, 0);
    if (m == MAP_FAILED)
        return damaged(j, err, errlen, strerror(errno));
    j->hdr = m;
    const struct rec_jhdr *h = j->hdr;
    if (memcmp(h->magic, REC_JMAGIC, 8) != 0 || h->version != REC_JVERSION)
        return damaged(j, err, errlen, "wrong magic or version");
    if (h->sample_bytes != sizeof(struct rec_jsample) ||
        h->packet_bytes != sizeof(struct rec_jpacket) || h->file_bytes != j->bytes ||
        h->s_cap == 0 || h->p_cap == 0 || h->s_cap > (1u << 26) || h->p_cap > (1u << 20) ||
        h->s_off < HDR_BYTES || h->s_off + h->s_cap * h->sample_bytes > h->p_off ||
        h->p_off + h->p_cap * h->packet_bytes > h->e_off ||
        h->event_bytes != sizeof(struct rec_jevent) || h->e_cap == 0 || h->e_cap > (1u << 20) ||
        h->e_off + h->e_cap * h->event_bytes > j->bytes)
        return damaged(j, err, errlen, "another layout");
    uint64_t sh = atomic_load(&h->s_head), sd = atomic_load(&h->s_dur);
    uint64_t ph = atomic_load(&h->p_head), pd = atomic_load(&h->p_dur);
    if (sd > sh || sh - sd > h->s_cap || pd > ph || ph - pd > h->p_cap)
        return damaged(j, err, errlen, "ring positions out of range");
    layout(j);
    return 0;
}

void rec_journal_close(struct rec_journal *j)
{
    if (j->hdr != NULL)
        munmap(j->hdr, j->bytes);
    if (j->fd >= 0)
        close(j->fd);
    j->hdr = NULL;
    j->fd = -1;
}

void rec_journal_remove(struct rec_journal *j)
{
    if (j->fd >= 0)
        unlink(j->path);
    rec_journal_close(j);
}

void rec_journal_event(struct rec_journal *j, const struct ev_entry *e)
{
    struct rec_jevent *x = &j->events[e->seq % j->hdr->e_cap];
    atomic_store_explicit(&x->seq, 0, memory_order_relaxed);
    atomic_thread_fence(memory_order_release);
    x->sim_ns = e->sim_ns;
    x->wall_ns = e->wall_ns;
    x->sev = (int32_t)e->sev;
    memcpy(x->source, e->source, sizeof(x->source));
    memcpy(x->user, e->user, sizeof(x->user));
    memcpy(x->text, e->text, sizeof(x->text));
    atomic_store_explicit(&x->seq, e->seq, memory_order_release);
}
