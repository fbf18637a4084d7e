/* The console's users file: one line per user, "NAME ROLE HASH", where HASH is libsodium's
 * argon2id string (crypto_pwhash_str) and ROLE is instructor or operator. Lines starting with
 * '#' are comments. The file is rewritten whole (temporary file, then rename) with mode 0600, and
 * read again at every login, so `artss user add` takes effect on a running simulator. */
#ifndef ARTSS_CON_USERS_H
#define ARTSS_CON_USERS_H

#include <stddef.h>

#include "console/con_util.h"

#define CON_USERS_MAX     256
#define CON_PASS_MIN      8
#define CON_PASS_MAX      256
#define CON_USERS_DEFAULT "artss.users"

/* Initialises libsodium; 0, or -1 with a reason. Safe to call more than once. */
int con_users_init(char *err, size_t errlen);

/* A user name is 1 to 31 of [a-z0-9_.-], starting with a letter (it also names a layout file). */
int con_users_name_ok(const char *name, char *err, size_t errlen);

/* Checks USER's password. Returns 0 with *role set, 1 for an unknown user or a wrong password,
 * -1 when the file cannot be read (reason in err). */
int con_users_verify(const char *path, const char *user, const char *pass, enum con_role *role,
                     char *err, size_t errlen);

/* How many users the file holds; 0 when it does not exist; -1 when it cannot be read. */
int con_users_count(const char *path, char *err, size_t errlen);

/* Each returns 0, or -1 with a message (user exists, no such user, password too short ...). */
int con_users_add(const char *path, const char *user, enum con_role role, const char *pass,
                  char *err, size_t errlen);
int con_users_remove(const char *path, const char *user, char *err, size_t errlen);
int con_users_passwd(const char *path, const char *user, const char *pass, char *err,
                     size_t errlen);

#endif
