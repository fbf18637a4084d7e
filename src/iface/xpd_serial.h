/* Opening a serial device (or a pseudo-terminal) in raw mode with the scenario's settings. */
#ifndef ARTSS_XPD_SERIAL_H
#define ARTSS_XPD_SERIAL_H

#include <stdbool.h>
#include <stddef.h>

/* Opens DEVICE non-blocking, raw 8 data bits, BAUD (1200 to 230400), PARITY 0 none / 1 even /
 * 2 odd, STOP_BITS 1 or 2. Returns the fd, or -1 with a reason. */
int xpd_serial_open(const char *device, unsigned baud, int parity, unsigned stop_bits, char *err,
                    size_t errlen);

/* Sets raw mode with the given settings on an open terminal fd. Returns 0 or -1 with a reason. */
int xpd_serial_setup(int fd, unsigned baud, int parity, unsigned stop_bits, char *err,
                     size_t errlen);

#endif
