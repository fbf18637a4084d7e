/* Helpers shared by the cmocka unit tests. cmocka 1.1 (Debian 12) has no floating-point assertion,
 * so assert_near() reports both values and the tolerance when they differ by more than it. */
#ifndef ARTSS_TESTUTIL_H
#define ARTSS_TESTUTIL_H

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <math.h>
#include <cmocka.h>

#define assert_near(a, b, tol)                                                                     \
    do {                                                                                           \
        double a_ = (double)(a), b_ = (double)(b), t_ = (double)(tol);                             \
        if (!(fabs(a_ - b_) <= t_))                                                                \
            fail_msg("%s = %.17g, %s = %.17g: differ by %.3g, more than %.3g", #a, a_, #b, b_,     \
                     fabs(a_ - b_), t_);                                                           \
    } while (0)

#endif
