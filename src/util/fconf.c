/* Confinement of client-named files to one directory (see fconf.h). */
#include "util/fconf.h"

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

int fconf_root(const char *dir, char *out, size_t outlen, char *err, size_t errlen)
{
    char real[PATH_MAX];
    struct stat st;
    if (realpath(dir, real) == NULL || stat(real, &st) != 0 || !S_ISDIR(st.st_mode)) {
        snprintf(err, errlen, "file directory '%s': %s", dir,
                 errno != 0 ? strerror(errno) : "not a directory");
        return -1;
    }
    if (strlen(real) + 1 > outlen) {
        snprintf(err, errlen, "file directory '%s': path too long", dir);
        return -1;
    }
    snprintf(out, outlen, "%s", real);
    return 0;
}

/* Whether PATH is ROOT itself or lies below it. */
static bool inside(const char *root, const char *path)
{
    size_t n = strlen(root);
    if (strcmp(root, "/") == 0)
        return path[0] == '/';
    return strncmp(path, root, n) == 0 && (path[n] == '/' || path[n] == '\0');
}

static bool has_dotdot(const char *name)
{
    for (const char *p = name; *p != '\0';) {
        const char *e = strchr(p, '/');
        size_t n = e != NULL ? (size_t)(e - p) : strlen(p);
        if (n == 2 && p[0] == '.' && p[1] == '.')
            return true;
        p += n + (e != NULL);
    }
    return false;
}

int fconf_path(const char *root, const char *name, bool for_write, char *out, size_t outlen,
               char *err, size_t errlen)
{
    if (root[0] == '\0') {
        snprintf(err, errlen, "'%s': no file directory is configured", name);
        return -1;
    }
    if (name[0] == '\0') {
        snprintf(err, errlen, "empty file name");
        return -1;
    }
    bool open_root = strcmp(root, "/") == 0;
    if (!open_root && has_dotdot(name)) {
        snprintf(err, errlen, "'%s': file names may not contain '..'", name);
        return -1;
    }
    char joined[PATH_MAX], cwd[PATH_MAX];
    if (open_root && name[0] != '/' && getcwd(cwd, sizeof(cwd)) == NULL) {
        snprintf(err, errlen, "'%s': working directory: %s", name, strerror(errno));
        return -1;
    }
    if (name[0] == '/')
        snprintf(joined, sizeof(joined), "%s", name);
    else if (snprintf(joined, sizeof(joined), "%s/%s", open_root ? cwd : root, name) >=
             (int)sizeof(joined)) {
        snprintf(err, errlen, "'%s': file name too long", name);
        return -1;
    }
    if (!inside(root, joined)) {
        snprintf(err, errlen, "'%s' is outside the file directory %s", name, root);
        return -1;
    }
    /* The folder, with its links resolved, must still be inside the root. */
    char dir[PATH_MAX], real[PATH_MAX];
    snprintf(dir, sizeof(dir), "%s", joined);
    char *slash = strrchr(dir, '/');
    const char *base = slash + 1;
    if (*base == '\0') {
        snprintf(err, errlen, "'%s' names a directory, not a file", name);
        return -1;
    }
    *slash = '\0';
    if (realpath(dir[0] != '\0' ? dir : "/", real) == NULL) {
        snprintf(err, errlen, "'%s': folder %s: %s", name, dir, strerror(errno));
        return -1;
    }
    if (!inside(root, real)) {
        snprintf(err, errlen, "'%s': its folder leads outside the file directory %s", name, root);
        return -1;
    }
    char full[PATH_MAX];
    if (snprintf(full, sizeof(full), "%s/%s", strcmp(real, "/") == 0 ? "" : real,
                 joined + (size_t)(base - dir)) >= (int)sizeof(full)) {
        snprintf(err, errlen, "'%s': file name too long", name);
        return -1;
    }
    struct stat st;
    if (lstat(full, &st) != 0) {
        if (errno == ENOENT && for_write) {
            snprintf(out, outlen, "%s", full);
            return 0;
        }
        snprintf(err, errlen, "cannot open '%s': %s", name, strerror(errno));
        return -1;
    }
    if (S_ISLNK(st.st_mode)) { /* a link is followed only while it stays inside */
        char target[PATH_MAX];
        if (realpath(full, target) == NULL || !inside(root, target)) {
            snprintf(err, errlen, "'%s' is a symbolic link leading outside the file directory %s",
                     name, root);
            return -1;
        }
        snprintf(full, sizeof(full), "%s", target);
        if (stat(full, &st) != 0) {
            snprintf(err, errlen, "'%s': %s", name, strerror(errno));
            return -1;
        }
    }
    if (!S_ISREG(st.st_mode)) {
        snprintf(err, errlen, "'%s' is not a regular file (%s); refused", name,
                 S_ISFIFO(st.st_mode)   ? "a FIFO"
                 : S_ISDIR(st.st_mode)  ? "a directory"
                 : S_ISSOCK(st.st_mode) ? "a socket"
                                        : "a device");
        return -1;
    }
    if (strlen(full) + 1 > outlen) {
        snprintf(err, errlen, "'%s': file name too long", name);
        return -1;
    }
    snprintf(out, outlen, "%s", full);
    return 0;
}

int fconf_read(const char *root, const char *name, size_t max, char **buf, size_t *len, char *path,
               size_t pathlen, char *err, size_t errlen)
{
    char full[PATH_MAX];
    *buf = NULL;
    *len = 0;
    if (fconf_path(root, name, false, full, sizeof(full), err, errlen) != 0)
        return -1;
    if (path != NULL)
        snprintf(path, pathlen, "%s", full);
    /* O_NONBLOCK: should the file have become a FIFO since the check, open does not wait. */
    int fd = open(full, O_RDONLY | O_NONBLOCK | O_NOFOLLOW | O_NOCTTY | O_CLOEXEC);
    struct stat st;
    if (fd < 0 || fstat(fd, &st) != 0) {
        snprintf(err, errlen, "'%s': cannot open: %s", name, strerror(errno));
        if (fd >= 0)
            close(fd);
        return -1;
    }
    if (!S_ISREG(st.st_mode) || (size_t)st.st_size > max) {
        snprintf(err, errlen,
                 S_ISREG(st.st_mode) ? "'%s' is larger than %zu bytes; refused"
                                     : "'%s' is not a regular file; refused",
                 name, max);
        close(fd);
        return -1;
    }
    size_t n = (size_t)st.st_size;
    char *b = malloc(n + 1);
    size_t got = 0;
    while (b != NULL && got < n) {
        ssize_t r = read(fd, b + got, n - got);
        if (r <= 0)
            break;
        got += (size_t)r;
    }
    close(fd);
    if (b == NULL || got != n) {
        snprintf(err, errlen, "'%s': %s", name, b == NULL ? "out of memory" : "short read");
        free(b);
        return -1;
    }
    b[n] = '\0';
    *buf = b;
    *len = n;
    return 0;
}

int fconf_write(const char *root, const char *name, const void *buf, size_t len, char *path,
                size_t pathlen, char *err, size_t errlen)
{
    char full[PATH_MAX], tmp[PATH_MAX + 32];
    if (fconf_path(root, name, true, full, sizeof(full), err, errlen) != 0)
        return -1;
    if (path != NULL)
        snprintf(path, pathlen, "%s", full);
    snprintf(tmp, sizeof(tmp), "%s.tmp%ld", full, (long)getpid());
    int fd = open(tmp, O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd < 0) {
        snprintf(err, errlen, "'%s': cannot create %s: %s", name, tmp, strerror(errno));
        return -1;
    }
    const char *p = buf;
    size_t done = 0;
    bool ok = true;
    while (ok && done < len) {
        ssize_t w = write(fd, p + done, len - done);
        ok = w > 0;
        done += ok ? (size_t)w : 0;
    }
    ok = ok && fsync(fd) == 0;
    int e = errno;
    ok = close(fd) == 0 && ok;
    if (!ok || rename(tmp, full) != 0) {
        e = ok ? errno : e;
        unlink(tmp);
        snprintf(err, errlen, "'%s': cannot write: %s", name, strerror(e));
        return -1;
    }
    /* The rename itself reaches the disk with the folder. */
    char *slash = strrchr(full, '/');
    *slash = '\0';
    int dfd = open(full[0] != '\0' ? full : "/", O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dfd >= 0) {
        fsync(dfd);
        close(dfd);
    }
    return 0;
}
