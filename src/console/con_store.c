/* Persistence of the console's user objects (Open MCT's "My Items": display layouts, plots,
 * tables, folders) on the simulator, one file per object in STATE_DIR/USER.objects/KEY.json,
 * written whole through a temporary file and a rename. The instructor can publish their objects
 * as the desk every user sees (STATE_DIR/published/). The server keeps the text as the browser
 * sent it (JSON it parses itself): the browser is the only reader. Keys are restricted to
 * [A-Za-z0-9_-], so a client cannot name a file outside its directory. */
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "console/con_internal.h"

#define STORE_MAX_OBJECTS 1000

static bool key_ok(const char *k)
{
    size_t n = strlen(k);
    if (n == 0 || n > 80)
        return false;
    for (const char *p = k; *p; p++)
        if (!((*p >= 'a' && *p <= 'z') || (*p >= 'A' && *p <= 'Z') || (*p >= '0' && *p <= '9') ||
              *p == '_' || *p == '-'))
            return false;
    return true;
}

static void user_dir(const struct con_ws *w, bool published, char *out, size_t len)
{
    if (published)
        snprintf(out, len, "%s/published", w->srv->state_dir);
    else
        snprintf(out, len, "%s/%s.objects", w->srv->state_dir, w->user);
}

/* The whole file into a string (NULL when absent or larger than CON_OBJ_MAX). */
static char *slurp(const char *path)
{
    FILE *f = fopen(path, "r");
    if (f == NULL)
        return NULL;
    char *text = malloc(CON_OBJ_MAX + 1);
    size_t n = text != NULL ? fread(text, 1, CON_OBJ_MAX + 1, f) : 0;
    fclose(f);
    if (text == NULL || n > CON_OBJ_MAX) {
        free(text);
        return NULL;
    }
    text[n] = '\0';
    return text;
}

static int write_whole(const char *path, const char *text, size_t n, char *err, size_t errlen)
{
    char tmp[CON_PATH_MAX + 400];
    snprintf(tmp, sizeof(tmp), "%s.tmp", path);
    int fd = open(tmp, O_WRONLY | O_CREAT | O_TRUNC, 0600);
    bool ok = fd >= 0 && write(fd, text, n) == (ssize_t)n;
    if (fd >= 0)
        ok = close(fd) == 0 && ok;
    ok = ok && rename(tmp, path) == 0;
    if (!ok) {
        snprintf(err, errlen, "cannot save %s: %s", path, strerror(errno));
        unlink(tmp);
    }
    return ok ? 0 : -1;
}

/* "objs ID [published]": every object of the user (or of the published desk) at once. */
static void store_all(struct con_ws *w, long id, bool published)
{
    char dir[CON_PATH_MAX + 64];
    user_dir(w, published, dir, sizeof(dir));
    struct strbuf b;
    con_ws_msg_new(&b);
    sb_printf(&b, "{\"t\":\"objs\",\"id\":%ld,\"ok\":true,\"objs\":{", id);
    DIR *d = opendir(dir);
    int n = 0;
    for (struct dirent *e; d != NULL && (e = readdir(d)) != NULL && n < STORE_MAX_OBJECTS;) {
        char key[96];
        size_t len = strlen(e->d_name);
        if (len < 6 || len - 5 >= sizeof(key) || strcmp(e->d_name + len - 5, ".json") != 0)
            continue;
        snprintf(key, sizeof(key), "%.*s", (int)(len - 5), e->d_name);
        char path[CON_PATH_MAX + 400];
        snprintf(path, sizeof(path), "%s/%s", dir, e->d_name);
        char *text = key_ok(key) ? slurp(path) : NULL;
        if (text == NULL)
            continue;
        if (n++ > 0)
            sb_add(&b, ",", 1);
        con_json_str(&b, key);
        sb_add(&b, ":", 1);
        con_json_str(&b, text);
        free(text);
    }
    if (d != NULL)
        closedir(d);
    sb_add(&b, "}}", 2);
    con_ws_push(w, &b, false);
}

static void store_put(struct con_ws *w, long id, char *args)
{
    char *sp = strchr(args, ' ');
    if (sp == NULL) {
        con_ws_error(w, "obj-put", id, "obj-put: expected ID KEY JSON");
        return;
    }
    *sp = '\0';
    const char *key = args, *text = sp + 1;
    size_t n = strlen(text);
    if (!key_ok(key) || n > CON_OBJ_MAX) {
        con_ws_error(w, "obj-put", id,
                     n > CON_OBJ_MAX ? "obj-put: object larger than 256 KiB"
                                     : "obj-put: a key is 1 to 80 of A-Z a-z 0-9 _ -");
        return;
    }
    char dir[CON_PATH_MAX + 64], path[CON_PATH_MAX + 400], err[CON_PATH_MAX + 300];
    user_dir(w, false, dir, sizeof(dir));
    if (mkdir(dir, 0700) != 0 && errno != EEXIST) {
        snprintf(err, sizeof(err), "cannot create %s: %s", dir, strerror(errno));
        con_ws_error(w, "obj-put", id, err);
        return;
    }
    snprintf(path, sizeof(path), "%s/%s.json", dir, key);
    if (write_whole(path, text, n, err, sizeof(err)) != 0) {
        con_ws_error(w, "obj-put", id, err);
        return;
    }
    struct strbuf b;
    con_ws_msg_new(&b);
    sb_printf(&b, "{\"t\":\"obj-put\",\"id\":%ld,\"ok\":true,\"bytes\":%zu}", id, n);
    con_ws_push(w, &b, false);
}

/* "publish ID": the instructor's objects become the published desk, replacing the last one. */
static void store_publish(struct con_ws *w, long id)
{
    if (w->role != CON_ROLE_INSTRUCTOR) {
        con_ws_error(w, "publish", id, "publish: refused: needs the instructor role");
        return;
    }
    char src[CON_PATH_MAX + 64], dst[CON_PATH_MAX + 64], err[CON_PATH_MAX + 300] = "";
    user_dir(w, false, src, sizeof(src));
    user_dir(w, true, dst, sizeof(dst));
    if (mkdir(dst, 0700) != 0 && errno != EEXIST) {
        snprintf(err, sizeof(err), "cannot create %s: %s", dst, strerror(errno));
        con_ws_error(w, "publish", id, err);
        return;
    }
    int n = 0;
    DIR *d = opendir(dst);
    for (struct dirent *e; d != NULL && (e = readdir(d)) != NULL;) {
        char path[CON_PATH_MAX + 400];
        snprintf(path, sizeof(path), "%s/%s", dst, e->d_name);
        if (strstr(e->d_name, ".json") != NULL)
            unlink(path);
    }
    if (d != NULL)
        closedir(d);
    d = opendir(src);
    for (struct dirent *e; d != NULL && (e = readdir(d)) != NULL && err[0] == '\0';) {
        size_t len = strlen(e->d_name);
        if (len < 6 || strcmp(e->d_name + len - 5, ".json") != 0)
            continue;
        char from[CON_PATH_MAX + 400], to[CON_PATH_MAX + 400];
        snprintf(from, sizeof(from), "%s/%s", src, e->d_name);
        snprintf(to, sizeof(to), "%s/%s", dst, e->d_name);
        char *text = slurp(from);
        if (text != NULL && write_whole(to, text, strlen(text), err, sizeof(err)) == 0)
            n++;
        free(text);
    }
    if (d != NULL)
        closedir(d);
    if (err[0] != '\0') {
        con_ws_error(w, "publish", id, err);
        return;
    }
    con_log(w->srv, EV_INFO, w->user, "published the desk (%d objects)", n);
    struct strbuf b;
    con_ws_msg_new(&b);
    sb_printf(&b, "{\"t\":\"publish\",\"id\":%ld,\"ok\":true,\"objects\":%d}", id, n);
    con_ws_push(w, &b, false);
}

bool con_store_request(struct con_ws *w, const char *verb, long id, char *rest)
{
    if (strcmp(verb, "objs") == 0)
        store_all(w, id, strcmp(rest, "published") == 0);
    else if (strcmp(verb, "obj-put") == 0)
        store_put(w, id, rest);
    else if (strcmp(verb, "publish") == 0)
        store_publish(w, id);
    else
        return false;
    return true;
}
