/* One campaign run in this process: the scenario built with the run's overrides, the procedure
 * and the anomaly set run headless as fast as possible (the kernel, event-file runner and anomaly
 * framework of `artss run`), the chosen pool values collected at every tick, and the result
 * written to DIR/runs/ID.result (with the event log beside it, and a snapshot of the final state
 * when the run failed). */
#ifndef ARTSS_CAMP_RUN_H
#define ARTSS_CAMP_RUN_H

#include <stdbool.h>

#include "camp/camp.h"

/* OUT_DIR NULL: nothing written, the results printed only. Returns the status (camp_result.h
 * enum camp_status) of the run. */
int camp_run_one(const struct camp *c, const struct camp_run *r, const char *data_dir,
                 const char *out_dir, bool quiet);

#endif
