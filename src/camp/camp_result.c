/* Result files of campaign runs (camp_result.h). */
#include "camp/camp_result.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static const char *const status_names[] = {"pass", "fail", "error", "crash", "timeout"};

const char *camp_status_name(enum camp_status s)
{
    return status_names[s];
}

void camp_run_file(const char *dir, const char *id, const char *ext, char *out, size_t len)
{
    snprintf(out, len, "%s/runs/%s.%s", dir, id, ext);
}

int camp_mkdirs(const char *dir, char *err, size_t errlen)
{
    char runs[CFG_PATH_MAX + 8];
    snprintf(runs, sizeof(runs), "%s/runs", dir);
    if ((mkdir(dir, 0777) != 0 && errno != EEXIST) || (mkdir(runs, 0777) != 0 && errno != EEXIST)) {
        snprintf(err, errlen, "cannot create the results directory %s: %s", runs, strerror(errno));
        return -1;
    }
    return 0;
}

static char *dup_clean(const char *s)
{
    /* One line each: tabs and newlines would break the format. */
    char *d = strdup(s != NULL ? s : "");
    for (char *p = d; p != NULL && *p != '\0'; p++)
        if (*p == '\t' || *p == '\n' || *p == '\r')
            *p = ' ';
    return d;
}

int camp_result_add(struct camp_result *r, bool pass, const char *name, const char *detail)
{
    if (r->nchecks == r->cap) {
        int cap = r->cap > 0 ? 2 * r->cap : 16;
        struct camp_check *n = realloc(r->checks, (size_t)cap * sizeof(*n));
        if (n == NULL)
            return -1;
        r->checks = n;
        r->cap = cap;
    }
    struct camp_check *c = &r->checks[r->nchecks];
    c->pass = pass;
    c->name = dup_clean(name);
    c->detail = dup_clean(detail);
    if (c->name == NULL || c->detail == NULL) {
        free(c->name);
        free(c->detail);
        return -1;
    }
    r->nchecks++;
    return 0;
}

void camp_result_free(struct camp_result *r)
{
    for (int i = 0; i < r->nchecks; i++) {
        free(r->checks[i].name);
        free(r->checks[i].detail);
    }
    free(r->checks);
    r->checks = NULL;
    r->nchecks = r->cap = 0;
}

int camp_result_write(const char *dir, const struct camp_result *r, char *err, size_t errlen)
{
    char path[CFG_PATH_MAX + CAMP_ID_MAX + 16], tmp[sizeof(path) + 24];
    camp_run_file(dir, r->id, "result", path, sizeof(path));
    snprintf(tmp, sizeof(tmp), "%s.tmp%ld", path, (long)getpid());
    FILE *f = fopen(tmp, "w");
    if (f == NULL) {
        snprintf(err, errlen, "cannot write %s: %s", tmp, strerror(errno));
        return -1;
    }
    fprintf(f, "artss-campaign-result 1\nid %s\nstatus %s\nwall_s %.6f\nsim_s %.17g\n", r->id,
            camp_status_name(r->status), r->wall_s, r->sim_s);
    if (r->error[0] != '\0') {
        char *e = dup_clean(r->error);
        fprintf(f, "error %s\n", e != NULL ? e : "");
        free(e);
    }
    for (int i = 0; i < r->nchecks; i++)
        fprintf(f, "check %s\t%s\t%s\n", r->checks[i].pass ? "PASS" : "FAIL", r->checks[i].name,
                r->checks[i].detail);
    /* %.17g: the value read back is the same double, bit for bit. */
    for (int i = 0; i < r->nval; i++)
        fprintf(f, "value %s %.17g\n", r->val_name[i], r->val[i]);
    fflush(f);
    bool ok = !ferror(f) && fsync(fileno(f)) == 0;
    if (fclose(f) != 0 || !ok || rename(tmp, path) != 0) {
        snprintf(err, errlen, "cannot write %s: %s", path, strerror(errno));
        unlink(tmp);
        return -1;
    }
    return 0;
}

int camp_result_read(const char *dir, const char *id, struct camp_result *r)
{
    char path[CFG_PATH_MAX + CAMP_ID_MAX + 16];
    camp_run_file(dir, id, "result", path, sizeof(path));
    memset(r, 0, sizeof(*r));
    FILE *f = fopen(path, "r");
    if (f == NULL)
        return 1;
    char *line = NULL;
    size_t cap = 0;
    int rc = -1;
    bool have_status = false;
    if (getline(&line, &cap, f) < 0 || strcmp(line, "artss-campaign-result 1\n") != 0)
        goto out;
    ssize_t n;
    while ((n = getline(&line, &cap, f)) > 0) {
        if (line[n - 1] == '\n')
            line[n - 1] = '\0';
        if (strncmp(line, "id ", 3) == 0) {
            snprintf(r->id, sizeof(r->id), "%s", line + 3);
        } else if (strncmp(line, "status ", 7) == 0) {
            for (int i = 0; i < 5; i++)
                if (strcmp(line + 7, status_names[i]) == 0) {
                    r->status = (enum camp_status)i;
                    have_status = true;
                }
        } else if (strncmp(line, "wall_s ", 7) == 0) {
            r->wall_s = strtod(line + 7, NULL);
        } else if (strncmp(line, "sim_s ", 6) == 0) {
            r->sim_s = strtod(line + 6, NULL);
        } else if (strncmp(line, "error ", 6) == 0) {
            snprintf(r->error, sizeof(r->error), "%s", line + 6);
        } else if (strncmp(line, "check ", 6) == 0) {
            char *name = strchr(line + 6, '\t');
            char *detail = name != NULL ? strchr(name + 1, '\t') : NULL;
            if (detail == NULL)
                goto out;
            *name++ = '\0';
            *detail++ = '\0';
            if (camp_result_add(r, strcmp(line + 6, "PASS") == 0, name, detail) != 0)
                goto out;
        } else if (strncmp(line, "value ", 6) == 0 && r->nval < CAMP_MAX_LIST) {
            char *sp = strchr(line + 6, ' ');
            if (sp == NULL)
                goto out;
            *sp = '\0';
            snprintf(r->val_name[r->nval], CAMP_NAME_MAX, "%s", line + 6);
            r->val[r->nval++] = strtod(sp + 1, NULL);
        }
    }
    rc = have_status && strcmp(r->id, id) == 0 ? 0 : -1;
out:
    free(line);
    fclose(f);
    if (rc != 0)
        camp_result_free(r);
    return rc;
}
