/* The console's static files (the page, its bundle and Open MCT's assets) from the web
 * directory. A file built with a gzip copy beside it (web/build.mjs writes NAME.gz) is sent as
 * that copy with Content-Encoding: gzip to a browser that accepts it: Open MCT is 4 MiB of
 * script, 0.9 MiB compressed. Only names of safe characters with no "." component are served,
 * so nothing outside the web directory can be reached. */
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>

#include "console/con_internal.h"

struct mime {
    const char *ext, *type;
};
static const struct mime mimes[] = {
    {".html", "text/html; charset=utf-8"},
    {".js", "text/javascript; charset=utf-8"},
    {".mjs", "text/javascript; charset=utf-8"},
    {".css", "text/css; charset=utf-8"},
    {".json", "application/json"},
    {".svg", "image/svg+xml"},
    {".png", "image/png"},
    {".ico", "image/x-icon"},
    {".woff", "font/woff"},
    {".woff2", "font/woff2"},
    {".ttf", "font/ttf"},
    {".map", "application/json"},
    {".txt", "text/plain; charset=utf-8"},
};

static const char *mime_of(const char *path)
{
    size_t n = strlen(path);
    for (size_t i = 0; i < sizeof(mimes) / sizeof(mimes[0]); i++) {
        size_t k = strlen(mimes[i].ext);
        if (n > k && strcmp(path + n - k, mimes[i].ext) == 0)
            return mimes[i].type;
    }
    return NULL;
}

int con_static_path_ok(const char *rel)
{
    if (rel[0] == '\0' || strlen(rel) > 200)
        return 0;
    const char *comp = rel;
    for (const char *p = rel;; p++) {
        if (*p == '/' || *p == '\0') {
            if (p == comp || comp[0] == '.') /* empty component, ".", "..", hidden files */
                return 0;
            if (*p == '\0')
                return 1;
            comp = p + 1;
            continue;
        }
        char c = *p;
        if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
              c == '.' || c == '_' || c == '-'))
            return 0;
    }
}

static int not_found(struct lws *wsi)
{
    lws_return_http_status(wsi, HTTP_STATUS_NOT_FOUND, "no such file");
    return lws_http_transaction_completed(wsi) ? -1 : 0;
}

int con_static_callback(struct lws *wsi, enum lws_callback_reasons reason, void *user, void *in,
                        size_t len)
{
    if (reason != LWS_CALLBACK_HTTP)
        return lws_callback_http_dummy(wsi, reason, user, in, len);
    struct con_server *srv = lws_context_user(lws_get_context(wsi));
    const char *rel = in != NULL ? (const char *)in : "";
    while (*rel == '/')
        rel++;
    if (*rel == '\0')
        rel = "index.html";
    const char *type = mime_of(rel);
    if (!con_static_path_ok(rel) || type == NULL)
        return not_found(wsi);
    char path[CON_PATH_MAX + 256], gz[CON_PATH_MAX + 260];
    snprintf(path, sizeof(path), "%s/%s", srv->web_dir, rel);
    snprintf(gz, sizeof(gz), "%s.gz", path);
    char enc[256] = "";
    lws_hdr_copy(wsi, enc, (int)sizeof(enc), WSI_TOKEN_HTTP_ACCEPT_ENCODING);
    struct stat st;
    bool use_gz = strstr(enc, "gzip") != NULL && stat(gz, &st) == 0 && S_ISREG(st.st_mode);
    if (!use_gz && (stat(path, &st) != 0 || !S_ISREG(st.st_mode)))
        return not_found(wsi);
    unsigned char hdr[256], *p = hdr, *end = hdr + sizeof(hdr);
    /* The page itself is revalidated each time (it names the current bundle); assets are not
     * hashed, so they are revalidated too rather than cached for a fixed time. */
    if (lws_add_http_header_by_name(wsi, (const unsigned char *)"cache-control:",
                                    (const unsigned char *)"no-cache", 8, &p, end) ||
        lws_add_http_header_by_name(wsi, (const unsigned char *)"vary:",
                                    (const unsigned char *)"accept-encoding", 15, &p, end))
        return -1;
    if (use_gz && lws_add_http_header_by_name(wsi, (const unsigned char *)"content-encoding:",
                                              (const unsigned char *)"gzip", 4, &p, end))
        return -1;
    int rc = lws_serve_http_file(wsi, use_gz ? gz : path, type, (const char *)hdr, (int)(p - hdr));
    if (rc < 0 || (rc > 0 && lws_http_transaction_completed(wsi)))
        return -1;
    return 0;
}
