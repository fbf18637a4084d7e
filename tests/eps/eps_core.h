/* Test helpers for the EPS, thermal, TC&R and payload models: a core built from the real data
 * files (sim_core_build on a scenario), run for a span of simulation time, with pool reads,
 * telecommand handlers and anomaly hooks called the way the kernel calls them. */
#ifndef ARTSS_TEST_EPS_CORE_H
#define ARTSS_TEST_EPS_CORE_H

#include <stdbool.h>

#include "kernel/sim.h"

struct tcore {
    struct evlog *log;
    struct sim_core *c;
};

void tc_build(struct tcore *t, const char *scenario);
void tc_free(struct tcore *t);
void tc_run(struct tcore *t, double seconds);
double tc_get(const struct tcore *t, const char *name);
void tc_put(struct tcore *t, const char *name, double v);
struct sim_model *tc_model(const struct tcore *t, const char *name);
/* Calls model NAME's handler HANDLER with VALUE; returns its status. */
int tc_command(struct tcore *t, const char *model, const char *handler, double value);
/* Calls model NAME's anomaly hook; returns its status. */
int tc_anomaly(struct tcore *t, const char *model, const char *anomaly, bool inject, double arg);
/* The draw the AOCS units publish [W]: ESA, RMA, SSA, HSA, ACE, RYT, both wheels, REA valves
 * (EPS loads since the units declare their power, docs/models/eps.md). */
double tc_aocs_power(const struct tcore *t);
/* True when an event log entry from SOURCE contains TEXT. */
bool tc_logged(struct tcore *t, const char *source, const char *text);

#endif
