/* libFuzzer target: the telecommand decoder and the execution of TM/TC-local commands, against
 * the shipped databases. Input byte 0 sets the simulator state (bit 0: running) and, with the
 * next byte, how far simulation time moves before the packet (so arm windows are exercised);
 * the rest is the packet. Several packets per input share one tc_state, as on the link. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tmtc/tc.h"
#include "tmtc/tm.h"

/* libFuzzer gives no context pointer, so the databases loaded once live here. */
struct fuzz_ctx {
    struct tcdb tc;
    struct tmdb tm;
};

static struct fuzz_ctx *ctx(void)
{
    static struct fuzz_ctx *c;
    if (c == NULL) {
        char p[1024], err[512];
        c = calloc(1, sizeof(*c));
        const char *d = getenv("ARTSS_DATA_DIR");
        snprintf(p, sizeof(p), "%s/spacecraft/artss-geo/tc.yaml", d ? d : ARTSS_DATA_DIR);
        if (c == NULL || tcdb_load(p, &c->tc, err, sizeof(err)) != 0) {
            fprintf(stderr, "fuzz_tc_decode: %s\n", err);
            abort();
        }
        snprintf(p, sizeof(p), "%s/spacecraft/artss-geo/tm.yaml", d ? d : ARTSS_DATA_DIR);
        if (tmdb_load(p, &c->tm, err, sizeof(err)) != 0) {
            fprintf(stderr, "fuzz_tc_decode: %s\n", err);
            abort();
        }
    }
    return c;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    struct fuzz_ctx *c = ctx();
    struct tc_state st;
    struct tm_state tm;
    tc_state_init(&st);
    tm_state_init(&tm);
    struct tc_env env = {.t_ns = 0, .running = true};
    /* Split the input at each 0xA5 0x5A marker into several packets. */
    size_t pos = 0;
    while (pos < size) {
        env.running = (data[pos] & 1u) != 0;
        env.t_ns += (int64_t)(data[pos] >> 1) * 500000000LL;
        pos++;
        size_t end = pos;
        while (end + 1 < size && !(data[end] == 0xA5 && data[end + 1] == 0x5A))
            end++;
        if (end + 1 >= size)
            end = size;
        struct tc_cmd cmd;
        if (tc_process(&st, &c->tc, data + pos, end - pos, &env, &cmd) == TC_ACCEPTED &&
            strcmp(cmd.target, TC_TARGET_LOCAL) == 0) {
            char why[128];
            tc_execute_local(&st, &tm, &c->tm, &cmd, why, sizeof(why));
        }
        pos = end + 2;
    }
    uint32_t sum = 0;
    for (int r = 0; r < TC_REJ_COUNT; r++)
        sum += st.by_reason[r];
    if (sum != st.rejected)
        abort(); /* every rejection is counted under exactly one reason */
    return 0;
}
