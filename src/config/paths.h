/* Where the programs find the data directory and the built console page, so that one binary works
 * in its build tree, installed under any prefix, or moved with its tree: a command-line flag first,
 * then an environment variable, then a directory beside the executable (/proc/self/exe, else the
 * path it was executed by) in the installed layout (BINDIR/../share/artss/...) or in the build
 * tree (build/data and build/web, links that the build makes). No source path is compiled into a
 * program. */
#ifndef ARTSS_PATHS_H
#define ARTSS_PATHS_H

#include <stddef.h>

/* The data directory (spacecraft/, scenarios/, env/, xtce/): FLAG when not NULL, else
 * $ARTSS_DATA_DIR when set and not empty, else the first existing data/ beside the executable.
 * Writes it to BUF and returns BUF; returns NULL with ERR naming where it looked and how to say. */
const char *paths_data_dir(const char *flag, char *buf, size_t len, char *err, size_t errlen);

/* The built console page, in the same way: --web-dir, $ARTSS_WEB_DIR, web/ beside the executable.
 */
const char *paths_web_dir(const char *flag, char *buf, size_t len, char *err, size_t errlen);

#endif
