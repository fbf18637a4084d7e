/* Client side of the control port (docs/control-language.md, "Control-port protocol"): connect with
 * a timeout, send one command line, read lines through a bounded buffer, and read one reply
 * ("ok N" and N data lines, or "error: ...") while handing asynchronous "* ..." lines to a
 * callback. Used by artss-cli, by tests and by tools; no state outside struct ctlc. */
#ifndef ARTSS_CTL_CLIENT_H
#define ARTSS_CTL_CLIENT_H

#include <stdbool.h>
#include <stddef.h>

#define CTLC_LINE_MAX   16384   /* longest line accepted from the server, without its LF */
#define CTLC_DATA_MAX   1000000 /* most data lines one reply may announce */
#define CTLC_PORT       5100
#define CTLC_HOST       "127.0.0.1"
#define CTLC_REASON_MAX 128

struct ctlc {
    int fd;     /* -1 when not connected */
    size_t len; /* bytes waiting in buf */
    char buf[CTLC_LINE_MAX + 2];
    char bye[CTLC_REASON_MAX]; /* the reason of a "* bye" line seen, "" if none */
};

/* What to do with the lines of a reply; either function may be NULL (line ignored). */
struct ctlc_handler {
    void (*async)(void *ctx, const char *line); /* a "* ..." line, as received */
    void (*data)(void *ctx, const char *line);  /* one of the reply's N data lines */
    void *ctx;
};

void ctlc_init(struct ctlc *c);

/* Connects to HOST:PORT (a name or an address, IPv4 or IPv6) within timeout_ms. 0 or -1 with the
 * reason in err ("cannot connect to 127.0.0.1:5100: Connection refused"). */
int ctlc_connect(struct ctlc *c, const char *host, int port, int timeout_ms, char *err,
                 size_t errlen);
void ctlc_close(struct ctlc *c);

/* Connects to "HOST:PORT" within timeout_ms and returns a blocking socket, for tools that speak
 * another protocol than the control language (the TTC link); -1 with the reason in err. */
int ctlc_dial(const char *hostport, int timeout_ms, char *err, size_t errlen);

/* Sends LINE (without its newline; one is added) within timeout_ms. 0 or -1. */
int ctlc_send(struct ctlc *c, const char *line, int timeout_ms, char *err, size_t errlen);

/* Reads one line (LF or CRLF removed) into line. Returns 1 for a line, 0 when none arrived within
 * timeout_ms (0: only what is already there; negative: wait for ever), -1 when the connection
 * closed or broke or the server sent a line longer than CTLC_LINE_MAX (reason in err). A line
 * that does not fit LEN is cut. */
int ctlc_read_line(struct ctlc *c, char *line, size_t len, int timeout_ms, char *err,
                   size_t errlen);

/* Reads the reply to the command sent last, within timeout_ms in all. Returns 0 for "ok N" (the N
 * data lines went to h->data), 1 for "error: <message>" (the message, without "error: ", in err),
 * -1 when the connection failed, timed out or broke the protocol (reason in err). */
int ctlc_reply(struct ctlc *c, const struct ctlc_handler *h, int timeout_ms, char *err,
               size_t errlen);

/* Sends LINE and reads its reply: ctlc_send then ctlc_reply. */
int ctlc_command(struct ctlc *c, const char *line, const struct ctlc_handler *h, int timeout_ms,
                 char *err, size_t errlen);

/* Parses "HOST:PORT", "HOST", ":PORT" or "[V6ADDR]:PORT", keeping the given defaults for what is
 * left out. 0 or -1 with the reason in err. */
int ctlc_parse_endpoint(const char *s, char *host, size_t hostlen, int *port, char *err,
                        size_t errlen);

/* Parses a TCP port number 1..65535. 0 or -1. */
int ctlc_parse_port(const char *s, int *port);

#endif
