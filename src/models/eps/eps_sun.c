/* Sun-Earth distance from ERFA's Earth ephemeris. */
#include "models/eps/eps_sun.h"

#include <erfa.h>
#include <math.h>

double eps_sun_distance_au(const struct simtime_epoch *ep, int64_t t_ns)
{
    double d1, d2, pvh[2][3], pvb[2][3];
    simtime_tt(ep, t_ns, &d1, &d2);
    (void)eraEpv00(d1, d2, pvh, pvb); /* status 1 only warns of dates outside 1900-2100 */
    return sqrt(pvh[0][0] * pvh[0][0] + pvh[0][1] * pvh[0][1] + pvh[0][2] * pvh[0][2]);
}
