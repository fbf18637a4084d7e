/* The AOCS unit models (docs/models/aocs.md), in the registry's execution order: sensors (ESA,
 * RMA, SSA, HSA), the attitude control electronics (ACE, its transfer-orbit control TOC), then the
 * actuators (RYT, MWA, CPS, AKM) whose outputs the FDM reads on the next tick. */
#ifndef ARTSS_AOCS_MODELS_H
#define ARTSS_AOCS_MODELS_H

#include "kernel/model.h"

extern const struct model_def esa_model;
extern const struct model_def rma_model;
extern const struct model_def ssa_model;
extern const struct model_def hsa_model;
extern const struct model_def ace_model;
extern const struct model_def toc_model;
extern const struct model_def ryt_model;
extern const struct model_def mwa_model;
extern const struct model_def cps_model;
extern const struct model_def akm_model;

/* ACE modes (ACE.MODE; the names are the TM database's ACE_MODE states). Earth acquisition and
 * pitch capture end the LEOP: the ACE enters the second itself and hands over to normal. */
enum ace_mode {
    ACE_MODE_NORMAL = 0,
    ACE_MODE_SK_NS = 1,
    ACE_MODE_SK_EW = 2,
    ACE_MODE_EARTH_ACQ = 3,
    ACE_MODE_PITCH_CAPTURE = 4
};

#define CPS_MAX_THRUSTERS 20
#define CPS_NUM_REA       16 /* 1-12 attitude and orbit, 13-16 spin control; EHTs follow */

#endif
