/* Recording profiles: which pool entries a recording keeps and at what rate, as data (a YAML file
 * of the spacecraft, docs/operations.md "Recording profiles"). A profile is an ordered list of
 * rules, each a shell pattern over pool names and one of: every write of the entry (its model's
 * rate), the value at every multiple of a period, the value when it changed beyond a deadband, or
 * nothing. The first rule that matches an entry decides; an entry no rule matches is not
 * recorded. rec_profile_resolve() turns the rules into one rule per pool entry. */
#ifndef ARTSS_REC_PROFILE_H
#define ARTSS_REC_PROFILE_H

#include <stddef.h>
#include <stdint.h>

#include "kernel/pool.h"

struct sim_core;

enum rec_kind { REC_OFF, REC_MODEL, REC_EVERY, REC_CHANGE };

struct rec_rule {
    char match[POOL_NAME_MAX + 16];
    enum rec_kind kind;
    int64_t period_ns; /* REC_EVERY; REC_CHANGE when > 0 (else checked at every write) */
    double deadband;   /* REC_CHANGE: recorded when |value - last recorded| > deadband */
};

#define REC_PROFILE_RULES 128

struct rec_profile {
    char name[64];
    char path[1100]; /* where it was loaded from ("" for one built from patterns) */
    int nrules;
    struct rec_rule rule[REC_PROFILE_RULES];
};

/* Loads profile NAME (a path when it contains '/' or ends in .yaml, else
 * <spacecraft_dir>/recording/NAME.yaml). Returns 0, or -1 with "file:line: field: reason". */
int rec_profile_load(const char *spacecraft_dir, const char *name, struct rec_profile *p, char *err,
                     size_t errlen);
/* A profile of the PATTERNS (`record start PATTERN...`), each entry at its model's rate. */
int rec_profile_patterns(const char (*patterns)[256], int n, struct rec_profile *p, char *err,
                         size_t errlen);

/* One pool entry's rule after resolution. */
struct rec_entry_rule {
    pool_id id;
    enum rec_kind kind;
    int64_t check_ticks; /* checked on ticks that are multiples of this */
    double deadband;
    char rule_text[48]; /* as stored in the recording: "model", "every 1 s", "change 0.01" */
};

/* Resolves P against the core's pool: fills out[] (capacity POOL_CAPACITY) with the recorded
 * entries in pool order and returns their number, or -1 with err (a rule that matches nothing
 * names itself: a typo in a profile must not pass silently). The check period of "model" and of
 * "change" without a period is the period of the model that owns the entry (every tick for
 * entries the kernel or the TM/TC service writes). */
int rec_profile_resolve(const struct rec_profile *p, const struct sim_core *c,
                        struct rec_entry_rule *out, char *err, size_t errlen);

#endif
