/* libFuzzer target: what the web console parses of a client's bytes (console/con_util.c): the
 * WebSocket request line, the control line inside it (cl_parse), the names of a subscription,
 * and on the HTTP side the login form's fields and the session cookie. libwebsockets parses the
 * HTTP framing itself; tests/hostile drives that over a real socket. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "console/con_util.h"
#include "ctl/cl.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size > 70000)
        return 0;
    char *msg = malloc(size + 1), out[512], err[600];
    memcpy(msg, data, size);
    msg[size] = '\0';
    /* HTTP: a form body and a Cookie header of the same bytes. */
    if (con_form_get(msg, size, "user", out, sizeof(out)) == 0 && strlen(out) >= sizeof(out))
        abort();
    con_form_get(msg, size, "password", out, sizeof(out));
    if (con_cookie_get(msg, "artss_session", out, 65) == 0 && strlen(out) > 64)
        abort();
    /* WebSocket: one request. */
    struct con_req r;
    if (con_req_parse(msg, size, &r, err, sizeof(err)) == 0) {
        if (r.arg < msg || r.arg > msg + size)
            abort();
        if (r.verb == CON_REQ_CHECK || r.verb == CON_REQ_CMD) {
            struct cl_cmd *c = malloc(sizeof(*c));
            if (cl_parse(r.arg, c, err, sizeof(err)) < 0 && err[0] == '\0')
                abort();
            free(c);
        }
    } else if (err[0] == '\0') {
        abort();
    }
    free(msg);
    return 0;
}
