/* The console's users file: argon2id password hashes (libsodium) and roles. */
#include "console/con_users.h"

#include <errno.h>
#include <fcntl.h>
#include <sodium.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

struct urec {
    char name[CON_USER_MAX];
    enum con_role role;
    char hash[crypto_pwhash_STRBYTES];
};

struct utable {
    int n;
    struct urec u[CON_USERS_MAX];
};

int con_users_init(char *err, size_t errlen)
{
    if (sodium_init() < 0) {
        snprintf(err, errlen, "libsodium failed to initialise");
        return -1;
    }
    return 0;
}

int con_users_name_ok(const char *name, char *err, size_t errlen)
{
    size_t n = strlen(name);
    bool ok = n >= 1 && n < CON_USER_MAX && name[0] >= 'a' && name[0] <= 'z';
    for (size_t i = 0; ok && i < n; i++) {
        char c = name[i];
        ok = (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '.' || c == '-';
    }
    if (!ok)
        snprintf(err, errlen,
                 "user name '%s': expected 1 to %d of a-z 0-9 _ . - starting with a letter", name,
                 CON_USER_MAX - 1);
    return ok ? 0 : -1;
}

/* Reads PATH into t; a missing file is an empty table. */
static int load(const char *path, struct utable *t, char *err, size_t errlen)
{
    t->n = 0;
    FILE *f = fopen(path, "r");
    if (f == NULL) {
        if (errno == ENOENT)
            return 0;
        snprintf(err, errlen, "users file %s: %s", path, strerror(errno));
        return -1;
    }
    char line[512];
    int lineno = 0;
    while (fgets(line, sizeof(line), f) != NULL) {
        lineno++;
        line[strcspn(line, "\r\n")] = '\0';
        if (line[0] == '#' || line[0] == '\0')
            continue;
        char name[64], role[32], hash[sizeof(t->u[0].hash)];
        struct urec *u = &t->u[t->n];
        if (t->n >= CON_USERS_MAX || sscanf(line, "%63s %31s %127s", name, role, hash) != 3 ||
            strlen(name) >= sizeof(u->name) || con_role_parse(role, &u->role) != 0) {
            snprintf(err, errlen, "users file %s:%d: expected 'NAME instructor|operator HASH'",
                     path, lineno);
            fclose(f);
            return -1;
        }
        memcpy(u->name, name, strlen(name) + 1); /* its length was checked above */
        snprintf(u->hash, sizeof(u->hash), "%s", hash);
        t->n++;
    }
    fclose(f);
    return 0;
}

static int save(const char *path, const struct utable *t, char *err, size_t errlen)
{
    char tmp[4200];
    snprintf(tmp, sizeof(tmp), "%s.tmp", path);
    int fd = open(tmp, O_WRONLY | O_CREAT | O_TRUNC, 0600);
    FILE *f = fd >= 0 ? fdopen(fd, "w") : NULL;
    if (f == NULL) {
        snprintf(err, errlen, "users file %s: %s", tmp, strerror(errno));
        if (fd >= 0)
            close(fd);
        return -1;
    }
    fprintf(f, "# ARTSS console users: NAME ROLE ARGON2ID-HASH. Manage with `artss user`.\n");
    for (int i = 0; i < t->n; i++)
        fprintf(f, "%s %s %s\n", t->u[i].name, con_role_name(t->u[i].role), t->u[i].hash);
    if (fclose(f) != 0 || rename(tmp, path) != 0) {
        snprintf(err, errlen, "users file %s: %s", path, strerror(errno));
        unlink(tmp);
        return -1;
    }
    return 0;
}

static int find(const struct utable *t, const char *user)
{
    for (int i = 0; i < t->n; i++)
        if (strcmp(t->u[i].name, user) == 0)
            return i;
    return -1;
}

static int hash_pass(const char *pass, char *out, char *err, size_t errlen)
{
    size_t n = strlen(pass);
    if (n < CON_PASS_MIN || n > CON_PASS_MAX) {
        snprintf(err, errlen, "password: expected %d to %d characters, got %zu", CON_PASS_MIN,
                 CON_PASS_MAX, n);
        return -1;
    }
    if (crypto_pwhash_str(out, pass, n, crypto_pwhash_OPSLIMIT_INTERACTIVE,
                          crypto_pwhash_MEMLIMIT_INTERACTIVE) != 0) {
        snprintf(err, errlen, "password hashing ran out of memory");
        return -1;
    }
    return 0;
}

int con_users_verify(const char *path, const char *user, const char *pass, enum con_role *role,
                     char *err, size_t errlen)
{
    struct utable *t = malloc(sizeof(*t));
    if (t == NULL) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    int rc = load(path, t, err, errlen);
    if (rc == 0) {
        int i = find(t, user);
        rc = 1;
        if (i >= 0 && crypto_pwhash_str_verify(t->u[i].hash, pass, strlen(pass)) == 0) {
            *role = t->u[i].role;
            rc = 0;
        }
    }
    sodium_memzero(t, sizeof(*t));
    free(t);
    return rc;
}

int con_users_count(const char *path, char *err, size_t errlen)
{
    struct utable *t = malloc(sizeof(*t));
    if (t == NULL) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    int rc = load(path, t, err, errlen);
    int n = rc == 0 ? t->n : -1;
    free(t);
    return n;
}

/* Loads, applies one change, saves. OP: 'a' add, 'r' remove, 'p' password. */
static int modify(const char *path, char op, const char *user, enum con_role role, const char *pass,
                  char *err, size_t errlen)
{
    if (con_users_name_ok(user, err, errlen) != 0)
        return -1;
    struct utable *t = malloc(sizeof(*t));
    if (t == NULL) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    int rc = load(path, t, err, errlen);
    int i = rc == 0 ? find(t, user) : -1;
    if (rc == 0 && op == 'a' && i >= 0) {
        snprintf(err, errlen, "user '%s' already exists (use `artss user passwd %s`)", user, user);
        rc = -1;
    } else if (rc == 0 && op != 'a' && i < 0) {
        snprintf(err, errlen, "no user '%s' in %s", user, path);
        rc = -1;
    } else if (rc == 0 && op == 'a' && t->n >= CON_USERS_MAX) {
        snprintf(err, errlen, "users file %s is full (%d users)", path, CON_USERS_MAX);
        rc = -1;
    }
    if (rc == 0 && op == 'a') {
        struct urec *u = &t->u[t->n];
        snprintf(u->name, sizeof(u->name), "%s", user);
        u->role = role;
        rc = hash_pass(pass, u->hash, err, errlen);
        if (rc == 0)
            t->n++;
    } else if (rc == 0 && op == 'p') {
        rc = hash_pass(pass, t->u[i].hash, err, errlen);
    } else if (rc == 0 && op == 'r') {
        memmove(&t->u[i], &t->u[i + 1], (size_t)(t->n - i - 1) * sizeof(t->u[0]));
        t->n--;
    }
    if (rc == 0)
        rc = save(path, t, err, errlen);
    free(t);
    return rc;
}

int con_users_add(const char *path, const char *user, enum con_role role, const char *pass,
                  char *err, size_t errlen)
{
    return modify(path, 'a', user, role, pass, err, errlen);
}

int con_users_remove(const char *path, const char *user, char *err, size_t errlen)
{
    return modify(path, 'r', user, CON_ROLE_OPERATOR, NULL, err, errlen);
}

int con_users_passwd(const char *path, const char *user, const char *pass, char *err, size_t errlen)
{
    return modify(path, 'p', user, CON_ROLE_OPERATOR, pass, err, errlen);
}
