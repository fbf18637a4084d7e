/* Pure helpers of the web console, kept apart from libwebsockets so that unit tests can drive
 * them: JSON string escaping, cookie and form parsing, the failed-login rate limiter and the
 * session table. None of them allocate or lock; the console thread owns the structs. */
#ifndef ARTSS_CON_UTIL_H
#define ARTSS_CON_UTIL_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "util/strbuf.h"

/* Appends S as a JSON string literal, quotes included; control bytes become \u00XX. */
void con_json_str(struct strbuf *b, const char *s);
/* Appends a number, or null when it is not finite (JSON has no NaN). */
void con_json_num(struct strbuf *b, double v);

/* Finds cookie NAME in a Cookie header value ("a=1; b=2") and copies its value into out.
 * Returns 0, or -1 when absent or longer than outlen - 1. */
int con_cookie_get(const char *header, const char *name, char *out, size_t outlen);

/* Finds field NAME in an application/x-www-form-urlencoded body of LEN bytes and decodes it
 * (%XX and '+') into out. Returns 0, or -1 when absent, malformed or too long. */
int con_form_get(const char *body, size_t len, const char *name, char *out, size_t outlen);

/* A WebSocket request (docs/console.md): "check ID LINE", "cmd ID LINE", "sub [ID] NAME...", or
 * one of the Open MCT plugin's requests "VERB ID ARGS" (dict, hist, recs, objs, obj-put,
 * publish), answered by con_ext_request. */
enum con_req_verb { CON_REQ_CHECK, CON_REQ_CMD, CON_REQ_SUB, CON_REQ_EXT };
struct con_req {
    enum con_req_verb verb;
    const char *word; /* the verb as sent; points into the message */
    long id;          /* every verb but sub, where it is optional and left in arg */
    const char *arg;  /* what follows the id (sub: the id and the names); points into the message */
};

/* Parses MSG (LEN bytes, with a NUL after them; the verb's end is overwritten). Returns 0, or -1
 * with the reason in err: a NUL byte inside, an unknown verb, a request id missing. */
int con_req_parse(char *msg, size_t len, struct con_req *r, char *err, size_t errlen);

/* Failed logins, counted per user name (every local process shares one address, so a limit per
 * address would let any of them lock the instructor out): the first CON_RL_FREE failures in a row
 * cost nothing, each further one blocks that name for twice as long as the one before, from 1 s
 * up to CON_RL_MAX_BLOCK_NS. A name that fails nothing for CON_RL_WINDOW_NS starts afresh, as does
 * one that logs in. A bounded table: the entry that failed longest ago is reused. */
#define CON_RL_SLOTS        64
#define CON_RL_FREE         3
#define CON_RL_WINDOW_NS    (600LL * 1000000000LL)
#define CON_RL_MAX_BLOCK_NS (30LL * 1000000000LL)

struct con_rl_slot {
    char addr[48]; /* the user name */
    int fails;
    int64_t first_ns, blocked_until_ns, last_ns;
};
struct con_ratelimit {
    struct con_rl_slot s[CON_RL_SLOTS];
};

/* Whether the name ADDR may try to log in at now_ns; when not, *wait_s says for how long. */
bool con_rl_allowed(const struct con_ratelimit *rl, const char *addr, int64_t now_ns, int *wait_s);
/* Records a failure; returns true when this failure started a block. */
bool con_rl_fail(struct con_ratelimit *rl, const char *addr, int64_t now_ns);
/* A successful login clears the address's count. */
void con_rl_success(struct con_ratelimit *rl, const char *addr);

/* Sessions: a random 256-bit id (64 hex digits) per login, expiring after CON_SESSION_IDLE_NS
 * without use. */
#define CON_SESSIONS        64
#define CON_SESSION_ID_HEX  64
#define CON_SESSION_IDLE_NS (12LL * 3600LL * 1000000000LL)
#define CON_USER_MAX        32

enum con_role { CON_ROLE_OPERATOR, CON_ROLE_INSTRUCTOR };

struct con_session {
    char id[CON_SESSION_ID_HEX + 1]; /* "" = free slot */
    char user[CON_USER_MAX];
    enum con_role role;
    int64_t last_ns;
};
struct con_sessions {
    struct con_session s[CON_SESSIONS];
};

/* Creates a session with id ID (the caller draws it from libsodium); the least recently used
 * slot is reused when the table is full. Returns the session. */
struct con_session *con_session_new(struct con_sessions *t, const char *id, const char *user,
                                    enum con_role role, int64_t now_ns);
/* The live session with this id (compared in constant time), touched; NULL when none. */
struct con_session *con_session_find(struct con_sessions *t, const char *id, int64_t now_ns);
void con_session_drop(struct con_sessions *t, const char *id);
/* Ends every session of USER (after `user remove` or a password change, at the next look-up). */
void con_session_drop_user(struct con_sessions *t, const char *user);

const char *con_role_name(enum con_role r);
int con_role_parse(const char *s, enum con_role *out);

#endif
