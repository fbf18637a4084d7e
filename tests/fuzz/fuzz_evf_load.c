/* libFuzzer target: loading an event file (ops/evf_parse.c, evf_cond.c) against the default
 * simulation's pool. The input is the file; it may include itself or "b.evt", a second file made
 * of its second half, so includes and their cycles are exercised. A file either loads, and then
 * runs a few hundred ticks, or is refused with a reason that names the file and a line. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz_sim.h"
#include "ops/evf.h"
#include "ops/ops.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    struct sim *s = fuzz_sim();
    fuzz_put(s, "a.evt", data, size);
    fuzz_put(s, "b.evt", data + size / 2, size - size / 2);
    char err[1200] = "";
    struct evf_prog *p =
        evf_load(s->files_dir, "a.evt", &s->core->pool, &s->core->epoch, err, sizeof(err));
    if (p == NULL) {
        if (strstr(err, ".evt") == NULL)
            abort(); /* a refusal names the file */
        return 0;
    }
    evf_start(&s->ops->evf, p, s);
    for (int i = 0; i < 300 && !s->ops->evf.done; i++) {
        sim_core_tick(s->core, &s->log);
        ops_tick(s);
    }
    if (!s->ops->evf.done)
        evf_abort(&s->ops->evf, s, "fuzz");
    return 0;
}
