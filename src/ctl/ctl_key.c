/* The control port's key file (see ctl_key.h). */
#include "ctl/ctl_key.h"

#include <errno.h>
#include <fcntl.h>
#include <stdbool.h>
#include <sodium.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* A folder for secrets: ours, a real directory, no access for group or others. */
static int private_dir(const char *dir, char *err, size_t errlen)
{
    if (mkdir(dir, 0700) != 0 && errno != EEXIST) {
        snprintf(err, errlen, "cannot create %s: %s", dir, strerror(errno));
        return -1;
    }
    struct stat st;
    if (lstat(dir, &st) != 0 || !S_ISDIR(st.st_mode) || st.st_uid != geteuid() ||
        (st.st_mode & 077) != 0) {
        snprintf(err, errlen,
                 "%s is not a private directory of this user (mode 0700): the control key "
                 "cannot be kept there",
                 dir);
        return -1;
    }
    return 0;
}

int ctl_key_default_path(uint16_t port, char *out, size_t outlen, char *err, size_t errlen)
{
    char dir[900];
    const char *run = getenv("ARTSS_RUN_DIR"), *xdg = getenv("XDG_RUNTIME_DIR");
    if (run != NULL && run[0] != '\0')
        snprintf(dir, sizeof(dir), "%s", run);
    else if (xdg != NULL && xdg[0] != '\0')
        snprintf(dir, sizeof(dir), "%s/artss", xdg);
    else
        snprintf(dir, sizeof(dir), "/tmp/artss-%ld", (long)geteuid());
    if (private_dir(dir, err, errlen) != 0)
        return -1;
    snprintf(out, outlen, "%s/control-%u.key", dir, port);
    return 0;
}

int ctl_key_create(const char *path, char *hex, char *err, size_t errlen)
{
    if (sodium_init() < 0) {
        snprintf(err, errlen, "control key: libsodium cannot start");
        return -1;
    }
    unsigned char rnd[CTL_KEY_HEX / 2];
    randombytes_buf(rnd, sizeof(rnd));
    sodium_bin2hex(hex, CTL_KEY_HEX + 1, rnd, sizeof(rnd));
    sodium_memzero(rnd, sizeof(rnd));
    /* A new file each time: an old one (of a crashed run) is removed, a link is never followed. */
    unlink(path);
    int fd = open(path, O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0600);
    bool ok = fd >= 0 && fchmod(fd, 0600) == 0 && write(fd, hex, CTL_KEY_HEX) == CTL_KEY_HEX &&
              write(fd, "\n", 1) == 1;
    int e = errno;
    if (fd >= 0)
        ok = close(fd) == 0 && ok;
    if (!ok) {
        snprintf(err, errlen, "cannot write the control key to %s: %s", path, strerror(e));
        return -1;
    }
    return 0;
}

int ctl_key_read(const char *path, char *hex, char *err, size_t errlen)
{
    int fd = open(path, O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) {
        snprintf(err, errlen, "cannot read the control key %s: %s", path, strerror(errno));
        return -1;
    }
    char buf[CTL_KEY_HEX + 2];
    ssize_t n = read(fd, buf, sizeof(buf) - 1);
    close(fd);
    buf[n > 0 ? n : 0] = '\0';
    if (n < CTL_KEY_HEX || strspn(buf, "0123456789abcdef") < CTL_KEY_HEX) {
        snprintf(err, errlen, "%s does not hold a control key", path);
        return -1;
    }
    memcpy(hex, buf, CTL_KEY_HEX);
    hex[CTL_KEY_HEX] = '\0';
    return 0;
}
