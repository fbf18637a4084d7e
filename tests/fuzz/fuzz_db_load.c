/* libFuzzer target: the TM and TC database loaders (libcyaml schema, conversion, checks and the
 * yamlpos line lookup) on arbitrary text. Byte 0 chooses the loader; a database that loads is
 * also exported as XTCE and, for TM, formatted into a frame, so loaded data is exercised too. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "tmtc/tc.h"
#include "tmtc/tm.h"
#include "tmtc/xtce.h"

/* libFuzzer gives no context pointer: the scratch file name and buffers live here. */
struct fuzz_ctx {
    char path[64];
    struct tmdb tm;
    struct tcdb tc;
    struct pool pool;
    struct tm_fmt fmt;
    struct tm_state st;
};

static struct fuzz_ctx *ctx(void)
{
    static struct fuzz_ctx *c;
    if (c == NULL) {
        c = calloc(1, sizeof(*c));
        if (c == NULL)
            abort();
        snprintf(c->path, sizeof(c->path), "/tmp/artss-fuzz-db-%d.yaml", (int)getpid());
    }
    return c;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 1)
        return 0;
    struct fuzz_ctx *c = ctx();
    FILE *f = fopen(c->path, "wb");
    if (f == NULL)
        abort();
    fwrite(data + 1, 1, size - 1, f);
    fclose(f);
    char err[1024];
    FILE *null = fopen("/dev/null", "w");
    if (null == NULL)
        abort();
    if ((data[0] & 1u) == 0) {
        if (tmdb_load(c->path, &c->tm, err, sizeof(err)) == 0) {
            pool_clear(&c->pool);
            for (int i = 0; i < c->tm.nparams; i++)
                if (pool_find(&c->pool, c->tm.p[i].source) < 0)
                    pool_put(&c->pool,
                             pool_define(&c->pool, c->tm.p[i].source, "", "fuzz", err, sizeof(err)),
                             1.5 * i - 20.0, 0);
            if (tm_fmt_init(&c->fmt, &c->tm, &c->pool, err, sizeof(err)) != 0)
                abort(); /* every source was just defined */
            tm_state_init(&c->st);
            uint8_t frame[TM_FRAME_WORDS];
            struct tm_limit_event ev[8];
            for (int k = 0; k < TM_MINOR_FRAMES; k++) {
                tm_build_minor(&c->fmt, &c->st, &c->pool, frame);
                tm_limits_check(&c->tm, &c->st, ev, 8);
            }
            xtce_export(&c->tm, NULL, NULL, NULL, null, err, sizeof(err));
        } else if (strchr(err, ':') == NULL) {
            abort(); /* a refusal always names the file and a line */
        }
    } else {
        if (tcdb_load(c->path, &c->tc, err, sizeof(err)) == 0) {
            uint8_t pkt[64];
            for (int i = 0; i < c->tc.ncmds; i++)
                tc_build_packet(&c->tc, c->tc.c[i].mnemonic, "1", 0, pkt, sizeof(pkt), err,
                                sizeof(err));
        } else if (strchr(err, ':') == NULL) {
            abort();
        }
    }
    fclose(null);
    return 0;
}
