/* One run's result as a file (DIR/runs/ID.result): written by the run itself, or by the worker
 * that saw it crash or time out, atomically (a temporary file renamed into place), so a result
 * file that exists is complete and a restarted campaign can skip its run. Plain text lines:
 *   artss-campaign-result 1 / id ID / status pass|fail|error|crash|timeout / wall_s / sim_s /
 *   error TEXT / check PASS|FAIL<TAB>NAME<TAB>DETAIL / value NAME VALUE ("nan": not valid). */
#ifndef ARTSS_CAMP_RESULT_H
#define ARTSS_CAMP_RESULT_H

#include <stdbool.h>
#include <stddef.h>

#include "camp/camp.h"

enum camp_status { CAMP_PASS, CAMP_FAIL, CAMP_ERROR, CAMP_CRASH, CAMP_TIMEOUT };

struct camp_check {
    bool pass;
    char *name;
    char *detail;
};

struct camp_result {
    char id[CAMP_ID_MAX];
    enum camp_status status;
    double wall_s, sim_s;
    char error[512];
    int nchecks, cap;
    struct camp_check *checks;
    int nval;
    char val_name[CAMP_MAX_LIST][CAMP_NAME_MAX];
    double val[CAMP_MAX_LIST];
};

const char *camp_status_name(enum camp_status s);
/* Adds a check (copies the strings). 0 or -1 out of memory. */
int camp_result_add(struct camp_result *r, bool pass, const char *name, const char *detail);
void camp_result_free(struct camp_result *r);
/* DIR/runs/ID.result (and the folders) written atomically. 0, or -1 with err. */
int camp_result_write(const char *dir, const struct camp_result *r, char *err, size_t errlen);
/* Reads DIR/runs/ID.result. 0, 1 when there is none, -1 when it is not a result file. */
int camp_result_read(const char *dir, const char *id, struct camp_result *r);
/* "DIR/runs/ID.EXT" */
void camp_run_file(const char *dir, const char *id, const char *ext, char *out, size_t len);
/* mkdir DIR and DIR/runs. 0 or -1 with err. */
int camp_mkdirs(const char *dir, char *err, size_t errlen);

#endif
