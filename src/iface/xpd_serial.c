/* termios set-up for the transponder's serial M&C port. */
#include "iface/xpd_serial.h"

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <string.h>
#include <termios.h>
#include <unistd.h>

static const struct {
    unsigned baud;
    speed_t code;
} bauds[] = {{1200, B1200},   {2400, B2400},   {4800, B4800},     {9600, B9600},    {19200, B19200},
             {38400, B38400}, {57600, B57600}, {115200, B115200}, {230400, B230400}};

int xpd_serial_setup(int fd, unsigned baud, int parity, unsigned stop_bits, char *err,
                     size_t errlen)
{
    speed_t sp = 0;
    bool found = false;
    for (size_t i = 0; i < sizeof(bauds) / sizeof(bauds[0]); i++)
        if (bauds[i].baud == baud) {
            sp = bauds[i].code;
            found = true;
        }
    if (!found) {
        snprintf(err, errlen,
                 "baud %u not supported (1200 2400 4800 9600 19200 38400 57600 "
                 "115200 230400)",
                 baud);
        return -1;
    }
    if (parity < 0 || parity > 2 || stop_bits < 1 || stop_bits > 2) {
        snprintf(err, errlen, "parity must be none/even/odd and stop bits 1 or 2");
        return -1;
    }
    struct termios t;
    if (tcgetattr(fd, &t) != 0) {
        snprintf(err, errlen, "not a terminal: %s", strerror(errno));
        return -1;
    }
    cfmakeraw(&t);
    t.c_cflag &= (tcflag_t) ~(CSIZE | PARENB | PARODD | CSTOPB | CRTSCTS);
    t.c_cflag |= CS8 | CLOCAL | CREAD;
    if (parity != 0)
        t.c_cflag |= PARENB | (parity == 2 ? PARODD : 0);
    if (stop_bits == 2)
        t.c_cflag |= CSTOPB;
    t.c_cc[VMIN] = 0;
    t.c_cc[VTIME] = 0;
    if (cfsetispeed(&t, sp) != 0 || cfsetospeed(&t, sp) != 0 || tcsetattr(fd, TCSANOW, &t) != 0) {
        snprintf(err, errlen, "cannot set the line settings: %s", strerror(errno));
        return -1;
    }
    return 0;
}

int xpd_serial_open(const char *device, unsigned baud, int parity, unsigned stop_bits, char *err,
                    size_t errlen)
{
    int fd = open(device, O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) {
        snprintf(err, errlen, "cannot open %s: %s", device, strerror(errno));
        return -1;
    }
    char why[160];
    if (xpd_serial_setup(fd, baud, parity, stop_bits, why, sizeof(why)) != 0) {
        snprintf(err, errlen, "%s: %s", device, why);
        close(fd);
        return -1;
    }
    tcflush(fd, TCIOFLUSH);
    return fd;
}
