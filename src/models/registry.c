/* The registry table. Order here is the documented order in which models run within one tick:
 * dynamics first (so sensors see this tick's state), then sensors, control electronics, actuators
 * (whose torques the dynamics use on the next tick), then the slower subsystems. */
#include "models/registry.h"

#include <string.h>

#include "models/aocs/aocs_models.h"
#include "models/eps/eps_model.h"
#include "models/fdm/fdm_model.h"
#include "models/link/lnk_model.h"
#include "models/payload/pld_model.h"
#include "models/tcrs/tcrs_model.h"
#include "models/thermal/thm_model.h"

static const struct model_def *const models[] = {
    &fdm_model,
    /* AOCS: sensors, control electronics, actuators */
    &esa_model, &rma_model, &ssa_model, &hsa_model, &ace_model, &toc_model, &ryt_model, &mwa_model,
    &cps_model, &akm_model,
    /* EPS, thermal, TC&R, payload */
    &eps_model, &thermal_model, &tcrs_model, &payload_model,
    /* the space link's training faults */
    &link_model, NULL, /* keeps the table non-empty; models are added above this line */
};

const struct model_def *const *registry_models(int *count)
{
    *count = (int)(sizeof(models) / sizeof(models[0])) - 1;
    return models;
}

const struct model_def *registry_find(const char *name)
{
    int n;
    const struct model_def *const *m = registry_models(&n);
    for (int i = 0; i < n; i++)
        if (strcmp(m[i]->name, name) == 0)
            return m[i];
    return NULL;
}
