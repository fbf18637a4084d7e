/* The fuzz harnesses' simulator (see fuzz_sim.h). */
#include "fuzz_sim.h"

#include <stdio.h>
#include <stdlib.h>

#include "ops/ops.h"

struct sim *fuzz_sim(void)
{
    static struct sim *s;
    if (s != NULL)
        return s;
    char err[1200], dir[] = "/tmp/artss-fuzz-XXXXXX";
    const char *data = getenv("ARTSS_DATA_DIR");
    s = calloc(1, sizeof(*s));
    if (s == NULL || mkdtemp(dir) == NULL ||
        sim_init(s, data != NULL ? data : ARTSS_DATA_DIR, "default", NULL, err, sizeof(err)) != 0 ||
        ops_attach(s, false, err, sizeof(err)) != 0) {
        fprintf(stderr, "fuzz_sim: %s\n", err);
        abort();
    }
    snprintf(s->files_dir, sizeof(s->files_dir), "%s", dir);
    s->state = SIM_RUNNING; /* telecommands are executed, not refused for the state */
    return s;
}

void fuzz_put(struct sim *s, const char *name, const void *data, size_t len)
{
    char path[1400];
    snprintf(path, sizeof(path), "%s/%s", s->files_dir, name);
    FILE *f = fopen(path, "wb");
    if (f == NULL || (len > 0 && fwrite(data, 1, len, f) != len))
        abort();
    fclose(f);
}
