/* Finding the data directory and the console page beside the executable (see paths.h). */
#include "config/paths.h"

#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/auxv.h>
#include <sys/stat.h>
#include <unistd.h>

/* ARTSS_REL_SHARE, from the build: the installed share/artss directory relative to the installed
 * programs' directory (GNUInstallDirs), e.g. "../share/artss". */
#ifndef ARTSS_REL_SHARE
#error "ARTSS_REL_SHARE must be defined by the build"
#endif

static int is_dir(const char *p)
{
    struct stat st;
    return stat(p, &st) == 0 && S_ISDIR(st.st_mode);
}

static const char *find(const char *flag, const char *flag_name, const char *env, const char *sub,
                        char *buf, size_t len, char *err, size_t errlen)
{
    const char *given = flag != NULL ? flag : getenv(env);
    if (given != NULL && given[0] != '\0') {
        if (strlen(given) >= len) {
            snprintf(err, errlen, "%s: the path is longer than %zu bytes",
                     flag != NULL ? flag_name : env, len - 1);
            return NULL;
        }
        memcpy(buf, given, strlen(given) + 1);
        return buf;
    }
    char exe[PATH_MAX];
    ssize_t n = readlink("/proc/self/exe", exe, sizeof(exe) - 1);
    if (n > 0) {
        exe[n] = '\0';
    } else {
        /* No /proc (a chroot, say): the path the program was executed by, which the kernel
         * passes to every program, resolved against the working directory it started in. */
        const char *fn = (const char *)getauxval(AT_EXECFN);
        n = fn != NULL && realpath(fn, exe) != NULL ? (ssize_t)strlen(exe) : 0;
    }
    if (n <= 0) {
        snprintf(err, errlen,
                 "cannot tell where this program is (no /proc/self/exe), so cannot find its %s "
                 "directory: give %s DIR or set $%s",
                 sub, flag_name, env);
        return NULL;
    }
    *strrchr(exe, '/') = '\0'; /* the kernel gives an absolute path: there is a '/' */
    /* Installed layout first, then the build tree, where the programs sit at the top. */
    const char *const rel[] = {ARTSS_REL_SHARE "/", ""};
    char tried[2][PATH_MAX + 64];
    for (int i = 0; i < 2; i++) {
        snprintf(tried[i], sizeof(tried[i]), "%s/%s%s", exe, rel[i], sub);
        char real[PATH_MAX];
        if (is_dir(tried[i]) && realpath(tried[i], real) != NULL) {
            if (strlen(real) >= len) {
                snprintf(err, errlen, "%.400s: the path is longer than %zu bytes", real, len - 1);
                return NULL;
            }
            memcpy(buf, real, strlen(real) + 1);
            return buf;
        }
    }
    snprintf(err, errlen,
             "no %s directory beside the program (looked in %.400s and %.400s): give %s DIR or "
             "set $%s",
             sub, tried[0], tried[1], flag_name, env);
    return NULL;
}

const char *paths_data_dir(const char *flag, char *buf, size_t len, char *err, size_t errlen)
{
    return find(flag, "--data-dir", "ARTSS_DATA_DIR", "data", buf, len, err, errlen);
}

const char *paths_web_dir(const char *flag, char *buf, size_t len, char *err, size_t errlen)
{
    return find(flag, "--web-dir", "ARTSS_WEB_DIR", "web", buf, len, err, errlen);
}
