/* Replay of a recording (`artss replay FILE`): serves the recorded TM stream on a TM port, each
 * unit byte for byte as the TM link sent it, paced by the recorded simulation times at a speed
 * factor, so that a ground system receives a recorded pass again as it did the first time. */
#ifndef ARTSS_REPLAY_H
#define ARTSS_REPLAY_H

#include <stdint.h>

struct replay_opts {
    const char *db;
    const char *host;
    uint16_t port;
    double speed;           /* times real time; 0: as fast as the clients take it */
    int64_t from_ns, to_ns; /* INT64_MIN / INT64_MAX: the whole recording */
};

/* Returns the exit status: 0 when every unit was served, 2 on an error (said on stderr). */
int replay_run(const struct replay_opts *o);

#endif
