/* The console server: the libwebsockets context and its thread, the static page, and the HTTP
 * login API (POST /api/login, POST /api/logout, GET /api/whoami). */
#include <errno.h>
#include <stdarg.h>
#include <sodium.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

#include "config/cfg.h"
#include "console/con_internal.h"
#include "console/con_users.h"

/* One HTTP request to /api. */
struct con_http {
    char path[32];
    char body[1024];
    size_t blen;
    bool too_big;
    char resp[512];
    size_t rlen;
};

int64_t con_now_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (int64_t)ts.tv_sec * 1000000000LL + ts.tv_nsec;
}

void con_log(struct con_server *srv, enum ev_severity sev, const char *user, const char *fmt, ...)
{
    char text[EVLOG_TEXT_MAX];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(text, sizeof(text), fmt, ap);
    va_end(ap);
    sim_lock(srv->sim);
    int64_t t = srv->sim->core->t_ns;
    sim_unlock(srv->sim);
    evlog_add(&srv->sim->log, t, sev, "console", user, "%s", text);
}

struct con_session *con_request_session(struct con_server *srv, struct lws *wsi)
{
    char hdr[2048], id[CON_SESSION_ID_HEX + 2];
    if (lws_hdr_copy(wsi, hdr, (int)sizeof(hdr), WSI_TOKEN_HTTP_COOKIE) <= 0 ||
        con_cookie_get(hdr, CON_COOKIE, id, sizeof(id)) != 0)
        return NULL;
    return con_session_find(&srv->sessions, id, con_now_ns());
}

/* Sends the status line and headers now and the JSON body from the writeable callback. */
static int respond(struct lws *wsi, struct con_http *h, unsigned status, const char *cookie,
                   const char *json)
{
    unsigned char buf[LWS_PRE + 1024], *start = buf + LWS_PRE, *p = start,
                                       *end = buf + sizeof(buf) - 1;
    snprintf(h->resp, sizeof(h->resp), "%s", json);
    h->rlen = strlen(h->resp);
    if (lws_add_http_common_headers(wsi, status, "application/json", h->rlen, &p, end) ||
        lws_add_http_header_by_name(wsi, (const unsigned char *)"cache-control:",
                                    (const unsigned char *)"no-store", 8, &p, end))
        return 1;
    if (cookie != NULL &&
        lws_add_http_header_by_name(wsi, (const unsigned char *)"set-cookie:",
                                    (const unsigned char *)cookie, (int)strlen(cookie), &p, end))
        return 1;
    if (lws_finalize_write_http_header(wsi, start, &p, end))
        return 1;
    lws_callback_on_writable(wsi);
    return 0;
}

static void who_json(const struct con_session *s, char *out, size_t len)
{
    struct strbuf b;
    sb_init(&b);
    sb_add(&b, "{\"user\":", 8);
    con_json_str(&b, s->user);
    sb_printf(&b, ",\"role\":\"%s\"}", con_role_name(s->role));
    snprintf(out, len, "%s", b.oom ? "{}" : b.p);
    sb_free(&b);
}

static int do_login(struct con_server *srv, struct lws *wsi, struct con_http *h)
{
    char peer[48] = "?";
    lws_get_peer_simple(wsi, peer, sizeof(peer));
    int64_t now = con_now_ns();
    int wait_s = 0;
    char user[CON_USER_MAX * 2], pass[CON_PASS_MAX + 2], msg[200], err[300];
    if (h->too_big || con_form_get(h->body, h->blen, "user", user, sizeof(user)) != 0 ||
        con_form_get(h->body, h->blen, "password", pass, sizeof(pass)) != 0)
        return respond(wsi, h, 400, NULL, "{\"error\":\"expected the fields user and password\"}");
    bool name_ok = con_users_name_ok(user, err, sizeof(err)) == 0;
    /* Limited per user name, so that no local process can lock another user out for long. */
    if (name_ok && !con_rl_allowed(&srv->rl, user, now, &wait_s)) {
        sodium_memzero(pass, sizeof(pass));
        snprintf(msg, sizeof(msg),
                 "{\"error\":\"too many failed logins for this user; try again in %d s\"}", wait_s);
        return respond(wsi, h, 429, NULL, msg);
    }
    enum con_role role = CON_ROLE_OPERATOR;
    int rc = name_ok ? con_users_verify(srv->users_path, user, pass, &role, err, sizeof(err)) : 1;
    sodium_memzero(pass, sizeof(pass));
    if (rc < 0) {
        con_log(srv, EV_ERROR, NULL, "login impossible: %s", err);
        return respond(wsi, h, 500, NULL, "{\"error\":\"the users file cannot be read\"}");
    }
    if (rc != 0) {
        bool blocked = name_ok && con_rl_fail(&srv->rl, user, now);
        int block_s = 0;
        if (blocked)
            con_rl_allowed(&srv->rl, user, now, &block_s);
        /* The name is logged only when it is a valid one, so no garbage reaches the log. */
        char safe[CON_USER_MAX] = "?";
        if (name_ok)
            snprintf(safe, sizeof(safe), "%.31s", user);
        char note[64] = "";
        if (blocked)
            snprintf(note, sizeof(note), "; next try for this name in %d s", block_s);
        con_log(srv, EV_WARNING, NULL, "failed login for '%s' from %s%s", safe, peer, note);
        return respond(wsi, h, 401, NULL, "{\"error\":\"wrong user name or password\"}");
    }
    con_rl_success(&srv->rl, user);
    unsigned char rnd[32];
    char id[CON_SESSION_ID_HEX + 1];
    randombytes_buf(rnd, sizeof(rnd));
    sodium_bin2hex(id, sizeof(id), rnd, sizeof(rnd));
    struct con_session *ses = con_session_new(&srv->sessions, id, user, role, now);
    con_log(srv, EV_INFO, user, "logged in as %s from %s", con_role_name(role), peer);
    char cookie[200], json[200];
    snprintf(cookie, sizeof(cookie), "%s=%s; Path=/; HttpOnly; SameSite=Strict; Max-Age=%lld",
             CON_COOKIE, id, (long long)(CON_SESSION_IDLE_NS / 1000000000LL));
    who_json(ses, json, sizeof(json));
    return respond(wsi, h, 200, cookie, json);
}

static int api_request(struct con_server *srv, struct lws *wsi, struct con_http *h, bool post)
{
    if (strcmp(h->path, "/login") == 0 && post)
        return do_login(srv, wsi, h);
    struct con_session *ses = con_request_session(srv, wsi);
    if (strcmp(h->path, "/logout") == 0 && post) {
        if (ses != NULL) {
            con_log(srv, EV_INFO, ses->user, "logged out");
            con_ws_end_session(srv, ses->id);
            con_session_drop(&srv->sessions, ses->id);
        }
        char cookie[100];
        snprintf(cookie, sizeof(cookie), "%s=; Path=/; HttpOnly; SameSite=Strict; Max-Age=0",
                 CON_COOKIE);
        return respond(wsi, h, 200, cookie, "{}");
    }
    if (strcmp(h->path, "/whoami") == 0 && !post) {
        if (ses == NULL)
            return respond(wsi, h, 401, NULL, "{\"error\":\"not logged in\"}");
        char json[200];
        who_json(ses, json, sizeof(json));
        return respond(wsi, h, 200, NULL, json);
    }
    return respond(wsi, h, 404, NULL, "{\"error\":\"no such API\"}");
}

int con_api_callback(struct lws *wsi, enum lws_callback_reasons reason, void *user, void *in,
                     size_t len)
{
    struct con_http *h = user;
    struct con_server *srv = lws_context_user(lws_get_context(wsi));
    switch (reason) {
    case LWS_CALLBACK_HTTP:
        memset(h, 0, sizeof(*h));
        {
            /* Depending on the request, lws passes the path with or without the mount point
             * and its slash: keep only the last component, "/login". */
            const char *p = in != NULL ? (const char *)in : "";
            const char *slash = strrchr(p, '/');
            snprintf(h->path, sizeof(h->path), "/%s", slash != NULL ? slash + 1 : p);
        }
        if (lws_hdr_total_length(wsi, WSI_TOKEN_POST_URI) > 0)
            return 0; /* wait for the body */
        return api_request(srv, wsi, h, false);
    case LWS_CALLBACK_HTTP_BODY:
        /* An empty body (Content-Length: 0, as a logout sends) comes as in == NULL, len == 0:
         * memcpy from NULL is undefined even for no bytes (the sanitizer build aborted here). */
        if (len == 0)
            return 0;
        if (h->blen + len >= sizeof(h->body))
            h->too_big = true;
        else if (len > 0) { /* an empty body comes as (NULL, 0): no memcpy from NULL (UBSan) */
            memcpy(h->body + h->blen, in, len);
            h->blen += len;
        }
        return 0;
    case LWS_CALLBACK_HTTP_BODY_COMPLETION:
        return api_request(srv, wsi, h, true);
    case LWS_CALLBACK_HTTP_WRITEABLE: {
        unsigned char buf[LWS_PRE + sizeof(h->resp)];
        memcpy(buf + LWS_PRE, h->resp, h->rlen);
        if (lws_write(wsi, buf + LWS_PRE, h->rlen, LWS_WRITE_HTTP_FINAL) != (int)h->rlen)
            return 1;
        if (lws_http_transaction_completed(wsi))
            return -1;
        return 0;
    }
    default:
        return lws_callback_http_dummy(wsi, reason, user, in, len);
    }
}

static void *con_thread(void *arg)
{
    struct con_server *c = arg;
    while (!atomic_load(&c->stop))
        if (lws_service(c->ctx, 0) < 0)
            break;
    return NULL;
}

/* Routes libwebsockets' own messages into our log, warnings and errors only. */
static void lws_log(int level, const char *line)
{
    (void)level;
    fprintf(stderr, "artss console (libwebsockets): %s", line);
}

/* The security headers of every response: libwebsockets' best-practice set, relaxed only where
 * Open MCT needs it. Its Vue components insert style rules at run time (style-src
 * 'unsafe-inline') and it compiles Vue templates at run time (script-src 'unsafe-eval'). Scripts
 * still come only from this server, and no inline script runs. */
static const struct lws_protocol_vhost_options *con_security_headers(void)
{
    static const struct lws_protocol_vhost_options h[] = {
        {&h[1], NULL, "content-security-policy:",
         "default-src 'none'; script-src 'self' 'unsafe-eval'; style-src 'self' 'unsafe-inline'; "
         "img-src 'self' data: blob:; font-src 'self' data:; connect-src 'self'; "
         "worker-src 'self'; frame-ancestors 'none'; base-uri 'none'; form-action 'self'"},
        {&h[2], NULL, "x-content-type-options:", "nosniff"},
        {&h[3], NULL, "x-frame-options:", "deny"},
        {NULL, NULL, "referrer-policy:", "no-referrer"},
    };
    return h;
}

struct con_server *con_server_start(struct sim *s, const struct con_config *cfg, char *err,
                                    size_t errlen)
{
    if (con_users_init(err, errlen) != 0)
        return NULL;
    struct con_server *c = calloc(1, sizeof(*c));
    if (c == NULL) {
        snprintf(err, errlen, "console: out of memory");
        return NULL;
    }
    c->sim = s;
    c->snap = calloc(1, sizeof(*c->snap));
    if (c->snap == NULL) {
        snprintf(err, errlen, "console: out of memory");
        free(c);
        return NULL;
    }
    if (cfg_parse_addr(cfg->addr, c->host, sizeof(c->host), &c->port) != 0) {
        snprintf(err, errlen, "console address '%s': expected HOST:PORT", cfg->addr);
        con_snap_free(c->snap);
        free(c);
        return NULL;
    }
    snprintf(c->users_path, sizeof(c->users_path), "%s", cfg->users_path);
    snprintf(c->web_dir, sizeof(c->web_dir), "%s", cfg->web_dir);
    snprintf(c->state_dir, sizeof(c->state_dir), "%s", cfg->state_dir);
    struct stat st;
    /* Without the built page the login API and WebSocket still serve (and the banner says the
     * page is missing), so that a build without npm can run the simulator. */
    c->page_missing = stat(c->web_dir, &st) != 0 || !S_ISDIR(st.st_mode);
    if (mkdir(c->state_dir, 0700) != 0 && errno != EEXIST) {
        snprintf(err, errlen, "console: cannot create %s: %s", c->state_dir, strerror(errno));
        con_snap_free(c->snap);
        free(c);
        return NULL;
    }

    c->protocols[0] = (struct lws_protocols){"http", lws_callback_http_dummy, 0, 0, 0, NULL, 0};
    c->protocols[1] = (struct lws_protocols){
        "artss-api", con_api_callback, sizeof(struct con_http), 0, 0, NULL, 0};
    c->protocols[2] =
        (struct lws_protocols){"artss", con_ws_callback, sizeof(struct con_ws), 16384, 0, NULL, 0};
    c->protocols[3] = (struct lws_protocols){"artss-files", con_static_callback, 0, 0, 0, NULL, 0};
    c->mount_files.mountpoint = "/";
    c->mount_files.mountpoint_len = 1;
    c->mount_files.origin = "artss-files";
    c->mount_files.origin_protocol = LWSMPRO_CALLBACK;
    /* lws takes the last matching callback mount (not the longest): "/" first, "/api" after. */
    c->mount_files.mount_next = &c->mount_api;
    c->mount_api.mountpoint = "/api";
    c->mount_api.mountpoint_len = 4;
    c->mount_api.origin = "artss-api";
    c->mount_api.origin_protocol = LWSMPRO_CALLBACK;

    lws_set_log_level(LLL_ERR, lws_log);
    struct lws_context_creation_info info;
    memset(&info, 0, sizeof(info));
    info.port = c->port;
    info.iface = c->host;
    info.protocols = c->protocols;
    info.mounts = &c->mount_files;
    info.user = c;
    info.headers = con_security_headers();
    /* Files go out in 64 KiB pieces, not 4 KiB: Open MCT's script arrives in 17 writes. */
    info.pt_serv_buf_size = 65536;
    /* libwebsockets drops a request whose headers overflow this space without any status; its
     * default (4 KB) is below what browsers send with a few cookies. Requests up to this size
     * get a proper answer; a larger header block is cut off (docs/security.md). */
    info.max_http_header_data2 = CON_HEADER_MAX;
    /* With IPv6 enabled, libwebsockets binds an IPv4 interface address as the IPv6 wildcard:
     * every interface. An IPv4 address is bound as IPv4 only, so that it means what it says. */
    if (strchr(c->host, ':') == NULL)
        info.options |= LWS_SERVER_OPTION_DISABLE_IPV6;
    c->ctx = lws_create_context(&info);
    if (c->ctx == NULL) {
        snprintf(err, errlen, "console: cannot listen on %s:%u (in use, or a bad address)", c->host,
                 c->port);
        con_snap_free(c->snap);
        free(c);
        return NULL;
    }
    struct lws_vhost *vh = lws_get_vhost_by_name(c->ctx, "default");
    int port = vh != NULL ? lws_get_vhost_listen_port(vh) : -1;
    if (port > 0)
        c->port = (uint16_t)port;
    c->hist = con_hist_start(c);
    if (c->hist == NULL || pthread_create(&c->th, NULL, con_thread, c) != 0) {
        lws_context_destroy(c->ctx);
        con_hist_free(c->hist);
        snprintf(err, errlen, "console: cannot start its thread");
        con_snap_free(c->snap);
        free(c);
        return NULL;
    }
    return c;
}

const char *con_server_host(const struct con_server *c)
{
    return c->host;
}

uint16_t con_server_port(const struct con_server *c)
{
    return c->port;
}

bool con_server_page_missing(const struct con_server *c)
{
    return c->page_missing;
}

bool con_server_shutdown_requested(const struct con_server *c)
{
    return atomic_load(&c->shutdown_req);
}

void con_server_stop(struct con_server *c)
{
    if (c == NULL)
        return;
    atomic_store(&c->stop, true);
    lws_cancel_service(c->ctx);
    pthread_join(c->th, NULL);
    lws_context_destroy(c->ctx);
    con_hist_free(c->hist);
    con_snap_free(c->snap);
    con_feed_free(c->feed);
    free(c);
}
