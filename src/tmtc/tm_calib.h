/* Calibration of telemetry values: raw count to engineering value and back. The inverse is what
 * the formatter uses (models write engineering values; the frame carries raw counts). */
#ifndef ARTSS_TM_CALIB_H
#define ARTSS_TM_CALIB_H

#include <stdint.h>

#include "tmtc/tmdb.h"

/* Engineering value of an integer raw count (unsigned/signed parameters). */
double tm_calib_eng(const struct tm_calib *c, int64_t raw);

/* Raw count nearest to eng, clamped to [raw_min, raw_max]. For STATES the nearest defined state
 * value is not searched: eng is rounded and clamped like a count. */
int64_t tm_calib_raw(const struct tm_calib *c, double eng, int64_t raw_min, int64_t raw_max);

/* For float32 parameters: raw is the IEEE value itself, calibrated by a first-degree polynomial. */
double tm_calib_eng_f(const struct tm_calib *c, double raw);
double tm_calib_raw_f(const struct tm_calib *c, double eng);

/* Name of the state raw is in, or NULL when the calibration has none for it. */
const char *tm_calib_state(const struct tm_calib *c, int64_t raw);

/* Engineering value of a parameter from its raw bits as they sit in the frame (sign extension and
 * IEEE reinterpretation included). */
double tm_param_eng(const struct tm_param *p, uint32_t bits);
/* Raw bits for an engineering value (inverse calibration, clamped to the raw range; NaN gives 0
 * for integer types). */
uint32_t tm_param_raw(const struct tm_param *p, double eng);

#endif
