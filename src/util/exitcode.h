/* The exit status of every ARTSS program, with the same meaning everywhere (docs/cli.md):
 * 0 done; 1 done, and the answer is no; 2 could not be done as asked. */
#ifndef ARTSS_EXITCODE_H
#define ARTSS_EXITCODE_H

enum {
    ARTSS_EXIT_OK = 0,
    /* It ran, and the outcome is negative: a command refused (by the simulator, or by the local
     * check of the same grammar), an expectation that did not hold, errors in a telemetry stream,
     * a configuration that `artss --check` found invalid, a user operation refused. */
    ARTSS_EXIT_FAIL = 1,
    /* It could not do what was asked: a bad command line, a file that cannot be read, written or
     * loaded, no connection or a lost one, an address that cannot be bound. */
    ARTSS_EXIT_TROUBLE = 2,
};

#endif
