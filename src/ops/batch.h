/* Batch procedure validation (`artss run`): runs a scenario headless with an event file at a
 * given speed (as fast as possible by default), with the same kernel, event-file runner and
 * recorder as the interactive simulator, then reports every expectation and writes an optional
 * JUnit XML report. The exit status is 0 only when every check held. */
#ifndef ARTSS_BATCH_H
#define ARTSS_BATCH_H

#include <stdint.h>

struct batch_opts {
    const char *data_dir;
    const char *scenario;
    const char *events;  /* may be NULL when until_ns >= 0 */
    const char *record;  /* NULL: no recording */
    const char *profile; /* recording profile, NULL: default */
    const char *junit;   /* NULL: no report file */
    const char *log_path;
    int64_t until_ns; /* < 0: until the event file is done */
    double speed;     /* 0: as fast as possible */
};

/* Returns the process exit status: 0 all checks held, 1 a check failed or a command was
 * rejected, 2 the run could not start (bad scenario, malformed event file, ...). */
int batch_run(const struct batch_opts *o);

#endif
