/* The web console server: HTTP for the page, its assets and the login API, WebSocket for live
 * data and commands, served by libwebsockets on its own thread so that it can never disturb the
 * control port's loop or the simulation. It reaches the simulator only through the control
 * language (cl_parse + ctl_exec under the sim lock) and by copying pool values and log entries
 * out under the lock. docs/console.md describes it for users. */
#ifndef ARTSS_CON_SERVER_H
#define ARTSS_CON_SERVER_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "kernel/sim.h"

struct con_server;

struct con_config {
    const char *addr;       /* HOST:PORT; port 0 picks a free one */
    const char *users_path; /* the users file (con_users.h) */
    const char *web_dir;    /* the built page: web/dist */
    const char *state_dir;  /* per-user layouts are kept here */
};

/* Starts the server thread. Returns NULL with the reason in err. */
struct con_server *con_server_start(struct sim *s, const struct con_config *cfg, char *err,
                                    size_t errlen);
const char *con_server_host(const struct con_server *c);
uint16_t con_server_port(const struct con_server *c);
/* The web directory did not exist at start-up (the page was not built). */
bool con_server_page_missing(const struct con_server *c);
/* An instructor asked for `shutdown` from the console. */
bool con_server_shutdown_requested(const struct con_server *c);
/* Stops the thread, closes every connection, frees c. */
void con_server_stop(struct con_server *c);

#endif
