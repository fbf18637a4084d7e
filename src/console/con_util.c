/* Pure helpers of the web console: JSON output, cookie and form parsing, rate limiting of failed
 * logins, the session table. */
#include "console/con_util.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void con_json_str(struct strbuf *b, const char *s)
{
    sb_add(b, "\"", 1);
    for (const unsigned char *p = (const unsigned char *)s; *p != '\0'; p++) {
        if (*p == '"' || *p == '\\') {
            char e[2] = {'\\', (char)*p};
            sb_add(b, e, 2);
        } else if (*p == '\n') {
            sb_add(b, "\\n", 2);
        } else if (*p < 0x20 || *p == 0x7f) {
            sb_printf(b, "\\u%04x", *p);
        } else {
            sb_add(b, (const char *)p, 1);
        }
    }
    sb_add(b, "\"", 1);
}

void con_json_num(struct strbuf *b, double v)
{
    if (isfinite(v))
        sb_printf(b, "%.10g", v);
    else
        sb_add(b, "null", 4);
}

int con_cookie_get(const char *header, const char *name, char *out, size_t outlen)
{
    size_t nl = strlen(name);
    const char *p = header;
    while (*p != '\0') {
        while (*p == ' ' || *p == ';')
            p++;
        const char *end = strchr(p, ';');
        size_t len = end != NULL ? (size_t)(end - p) : strlen(p);
        if (len > nl && strncmp(p, name, nl) == 0 && p[nl] == '=') {
            size_t vl = len - nl - 1;
            while (vl > 0 && p[nl + 1 + vl - 1] == ' ')
                vl--;
            if (vl + 1 > outlen)
                return -1;
            memcpy(out, p + nl + 1, vl);
            out[vl] = '\0';
            return 0;
        }
        p += len;
    }
    return -1;
}

static int hexval(char c)
{
    if (c >= '0' && c <= '9')
        return c - '0';
    if (c >= 'a' && c <= 'f')
        return c - 'a' + 10;
    if (c >= 'A' && c <= 'F')
        return c - 'A' + 10;
    return -1;
}

int con_form_get(const char *body, size_t len, const char *name, char *out, size_t outlen)
{
    size_t nl = strlen(name), i = 0;
    while (i < len) {
        size_t j = i;
        while (j < len && body[j] != '&')
            j++;
        if (j - i > nl && strncmp(body + i, name, nl) == 0 && body[i + nl] == '=') {
            size_t o = 0;
            for (size_t k = i + nl + 1; k < j; k++) {
                char c = body[k];
                if (c == '+') {
                    c = ' ';
                } else if (c == '%') {
                    if (k + 2 >= j)
                        return -1;
                    int hi = hexval(body[k + 1]), lo = hexval(body[k + 2]);
                    if (hi < 0 || lo < 0)
                        return -1;
                    c = (char)(hi * 16 + lo);
                    k += 2;
                }
                if (c == '\0' || o + 1 >= outlen)
                    return -1;
                out[o++] = c;
            }
            out[o] = '\0';
            return 0;
        }
        i = j + 1;
    }
    return -1;
}

int con_req_parse(char *msg, size_t len, struct con_req *r, char *err, size_t errlen)
{
    static const char *const verbs[] = {"check", "cmd",  "sub",     "dict",    "hist",
                                        "recs",  "objs", "obj-put", "publish", "feed"};
    memset(r, 0, sizeof(*r));
    if (memchr(msg, '\0', len) != NULL) {
        snprintf(err, errlen, "the request holds a NUL byte; ignored");
        return -1;
    }
    char *sp = strchr(msg, ' ');
    r->arg = sp != NULL ? sp + 1 : msg + len;
    if (sp != NULL)
        *sp = '\0';
    size_t k = 0;
    while (k < sizeof(verbs) / sizeof(verbs[0]) && strcmp(msg, verbs[k]) != 0)
        k++;
    if (k == sizeof(verbs) / sizeof(verbs[0])) {
        snprintf(err, errlen, "unknown request");
        return -1;
    }
    r->word = msg;
    r->verb = k < CON_REQ_EXT ? (enum con_req_verb)k : CON_REQ_EXT;
    if (r->verb == CON_REQ_SUB)
        return 0;
    char *end = NULL;
    errno = 0;
    r->id = strtol(r->arg, &end, 10);
    if (end == r->arg || errno != 0 || r->id < 0 || (*end != ' ' && *end != '\0')) {
        snprintf(err, errlen, "%s: expected a request id (a number) first", msg);
        return -1;
    }
    r->arg = *end == ' ' ? end + 1 : end;
    return 0;
}

static const struct con_rl_slot *rl_find(const struct con_ratelimit *rl, const char *addr)
{
    for (int i = 0; i < CON_RL_SLOTS; i++)
        if (rl->s[i].addr[0] != '\0' && strcmp(rl->s[i].addr, addr) == 0)
            return &rl->s[i];
    return NULL;
}

bool con_rl_allowed(const struct con_ratelimit *rl, const char *addr, int64_t now_ns, int *wait_s)
{
    const struct con_rl_slot *s = rl_find(rl, addr);
    if (s == NULL || now_ns >= s->blocked_until_ns)
        return true;
    if (wait_s != NULL)
        *wait_s = (int)((s->blocked_until_ns - now_ns + 999999999LL) / 1000000000LL);
    return false;
}

bool con_rl_fail(struct con_ratelimit *rl, const char *addr, int64_t now_ns)
{
    struct con_rl_slot *s = (struct con_rl_slot *)rl_find(rl, addr);
    if (s == NULL) {
        /* A free slot, else the one that failed longest ago. */
        s = &rl->s[0];
        for (int i = 0; i < CON_RL_SLOTS && s->addr[0] != '\0'; i++)
            if (rl->s[i].addr[0] == '\0' || rl->s[i].last_ns < s->last_ns)
                s = &rl->s[i];
        memset(s, 0, sizeof(*s));
        snprintf(s->addr, sizeof(s->addr), "%s", addr);
    }
    if (s->fails == 0 || now_ns - s->last_ns > CON_RL_WINDOW_NS) {
        s->fails = 0;
        s->first_ns = now_ns;
    }
    s->last_ns = now_ns;
    s->fails++;
    if (s->fails <= CON_RL_FREE)
        return false;
    int64_t block = 1000000000LL;
    for (int i = CON_RL_FREE + 1; i < s->fails && block < CON_RL_MAX_BLOCK_NS; i++)
        block *= 2;
    s->blocked_until_ns = now_ns + (block < CON_RL_MAX_BLOCK_NS ? block : CON_RL_MAX_BLOCK_NS);
    return true;
}

void con_rl_success(struct con_ratelimit *rl, const char *addr)
{
    struct con_rl_slot *s = (struct con_rl_slot *)rl_find(rl, addr);
    if (s != NULL)
        memset(s, 0, sizeof(*s));
}

struct con_session *con_session_new(struct con_sessions *t, const char *id, const char *user,
                                    enum con_role role, int64_t now_ns)
{
    struct con_session *s = &t->s[0];
    for (int i = 0; i < CON_SESSIONS; i++) {
        if (t->s[i].id[0] == '\0') {
            s = &t->s[i];
            break;
        }
        if (t->s[i].last_ns < s->last_ns)
            s = &t->s[i];
    }
    snprintf(s->id, sizeof(s->id), "%s", id);
    snprintf(s->user, sizeof(s->user), "%s", user);
    s->role = role;
    s->last_ns = now_ns;
    return s;
}

/* Compares without an early exit, so the time taken says nothing about how much matched. */
static bool same_id(const char *a, const char *b)
{
    if (strlen(a) != CON_SESSION_ID_HEX || strlen(b) != CON_SESSION_ID_HEX)
        return false;
    unsigned diff = 0;
    for (int i = 0; i < CON_SESSION_ID_HEX; i++)
        diff |= (unsigned)(a[i] ^ b[i]);
    return diff == 0;
}

struct con_session *con_session_find(struct con_sessions *t, const char *id, int64_t now_ns)
{
    for (int i = 0; i < CON_SESSIONS; i++) {
        struct con_session *s = &t->s[i];
        if (s->id[0] == '\0' || !same_id(s->id, id))
            continue;
        if (now_ns - s->last_ns > CON_SESSION_IDLE_NS) {
            memset(s, 0, sizeof(*s));
            return NULL;
        }
        s->last_ns = now_ns;
        return s;
    }
    return NULL;
}

void con_session_drop(struct con_sessions *t, const char *id)
{
    for (int i = 0; i < CON_SESSIONS; i++)
        if (t->s[i].id[0] != '\0' && same_id(t->s[i].id, id))
            memset(&t->s[i], 0, sizeof(t->s[i]));
}

void con_session_drop_user(struct con_sessions *t, const char *user)
{
    for (int i = 0; i < CON_SESSIONS; i++)
        if (t->s[i].id[0] != '\0' && strcmp(t->s[i].user, user) == 0)
            memset(&t->s[i], 0, sizeof(t->s[i]));
}

const char *con_role_name(enum con_role r)
{
    return r == CON_ROLE_INSTRUCTOR ? "instructor" : "operator";
}

int con_role_parse(const char *s, enum con_role *out)
{
    if (strcmp(s, "instructor") == 0)
        *out = CON_ROLE_INSTRUCTOR;
    else if (strcmp(s, "operator") == 0)
        *out = CON_ROLE_OPERATOR;
    else
        return -1;
    return 0;
}
