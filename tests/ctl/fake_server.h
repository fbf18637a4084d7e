/* A scripted control-port server for unit tests of the client side: a thread that listens on
 * 127.0.0.1 (port chosen by the system), accepts one connection, sends a greeting and then, step
 * by step, reads the line the client must send and answers with raw protocol text. A test double
 * for client tests only; the real server is tested by the system tests. */
#ifndef ARTSS_FAKE_SERVER_H
#define ARTSS_FAKE_SERVER_H

#include <pthread.h>
#include <stdbool.h>

struct fake_step {
    const char *expect; /* the line the client must send (without LF); NULL: send at once */
    const char *send;   /* raw bytes to answer with, "" for none */
    int delay_ms;       /* pause before sending, to split a reply across reads */
    bool close_after;   /* close the connection after sending */
};

#define FAKE_MAX_GOT 16

struct fake_server {
    int listen_fd;
    int port;
    const char *greeting; /* raw, e.g. "* hello artss 0.1.0\n"; NULL for none */
    const struct fake_step *steps;
    int nsteps;
    pthread_t thread;
    char got[FAKE_MAX_GOT][512]; /* the lines the client sent */
    int ngot;
    int mismatches; /* lines that were not what the step expected */
};

/* Listens and starts the thread; 0 or -1. */
int fake_start(struct fake_server *f, const char *greeting, const struct fake_step *steps, int n);
/* Waits for the thread (it ends when the script is done and the client closed, or after
 * close_after). */
void fake_join(struct fake_server *f);

/* A TCP port on 127.0.0.1 where nothing listens (bound, then closed). */
int fake_closed_port(void);

#endif
