/* The control language: one grammar and one parser, used by artss-cli (to check a line before it
 * is sent), by the control port (to check it again), and later by the web console and event files.
 * docs/control-language.md is the user's reference; the grammar table in cl_grammar.c is the
 * single source of command words, arguments, options and help texts. */
#ifndef ARTSS_CL_H
#define ARTSS_CL_H

#include <stdbool.h>
#include <stddef.h>

enum cl_verb {
    CL_STATUS,
    CL_INIT,
    CL_START,
    CL_PAUSE,
    CL_CONTINUE,
    CL_SPEED,
    CL_SHUTDOWN,
    CL_LIST,
    CL_GET,
    CL_WATCH,
    CL_UNWATCH,
    CL_SET,
    CL_RELEASE,
    CL_LOG,
    CL_HELP,
    CL_TC,
    CL_DWELL,
    CL_EVENT,
    CL_ANOMALY,
    CL_SAVE,
    CL_RESTORE,
    CL_RECORD,
    CL_SC,
    CL_NVERBS
};

#define CL_LINE_MAX  4096 /* longest accepted command line, in bytes */
#define CL_MAX_ARGS  32   /* positional arguments after the command word */
#define CL_TOKEN_MAX 256
#define CL_MAX_OPTS  8

struct cl_opt {
    char name[24];            /* without the leading "--", e.g. "every" */
    char value[CL_TOKEN_MAX]; /* as written; "" for a flag */
    double num;               /* numeric value when the option takes a number */
};

#define CL_SC_MAX 32 /* a fleet spacecraft's name, with its NUL (CFG_SCNAME_MAX) */

struct cl_cmd {
    enum cl_verb verb;
    /* The spacecraft the command addresses, from a "NAME: command" line prefix or NAME:ENTRY pool
     * names; "" = the connection's current spacecraft (`sc`). Resolved by ctl_run. */
    char sc[CL_SC_MAX];
    int nargs;
    char args[CL_MAX_ARGS][CL_TOKEN_MAX]; /* positional arguments, quotes removed */
    double num[CL_MAX_ARGS];              /* numeric value of args[i] where the grammar wants one */
    int nopts;
    struct cl_opt opts[CL_MAX_OPTS];
};

/* Argument kinds the grammar knows; the parser checks each token against its kind. */
enum cl_kind {
    CL_K_WORD,     /* any token */
    CL_K_NAME,     /* a data-pool entry name, e.g. AOCS.ESA.ROLL (syntax only) */
    CL_K_PATTERN,  /* a shell-style pattern over pool names, e.g. FDM.* */
    CL_K_NUMBER,   /* a finite decimal number */
    CL_K_COUNT,    /* a positive integer */
    CL_K_SPEED,    /* a factor from 0.1 to 100, or the word max (num = 0 then) */
    CL_K_SEVERITY, /* debug | info | warning | error */
    CL_K_VERB,     /* a command word (for help) */
    CL_K_FILE      /* a path */
};

#define CL_OPTIONAL 1u /* the argument may be left out */
#define CL_REPEAT   2u /* the last argument may be given more than once */

struct cl_argspec {
    const char *name; /* as shown in the synopsis, e.g. "NAME" */
    enum cl_kind kind;
    unsigned flags;
    double min, max; /* for CL_K_NUMBER and CL_K_COUNT when min < max */
};

struct cl_optspec {
    const char *name; /* without "--" */
    enum cl_kind kind;
    const char *arg; /* the value's name in the synopsis, NULL for a flag */
    double min, max;
};

#define CL_SPEC_ARGS 4
#define CL_SPEC_OPTS 4

struct cl_verbspec {
    const char *word;
    enum cl_verb verb;
    const char *synopsis; /* "speed FACTOR|max" */
    const char *summary;  /* one line */
    const char *help;     /* a paragraph */
    struct cl_argspec args[CL_SPEC_ARGS];
    int nargs;
    struct cl_optspec opts[CL_SPEC_OPTS];
    int nopts;
    bool instructor; /* needs the instructor role in the web console */
    /* A flag option that stands in for all positional arguments (release NAME|--all): exactly one
     * of the two must be given. NULL for most commands. */
    const char *alt_opt;
};

/* Parses one line. Returns 0 with *out filled, 1 for a blank or comment (#) line, or -1 with a
 * message like "speed: expected a number from 0.1 to 100 or 'max', got 'fast'" in err. */
int cl_parse(const char *line, struct cl_cmd *out, char *err, size_t errlen);

/* The grammar table, for help and completion. */
const struct cl_verbspec *cl_grammar(int *count);
const struct cl_verbspec *cl_lookup(const char *word);
const char *cl_verb_word(enum cl_verb v);

/* The value of option NAME, or NULL when not given. */
const struct cl_opt *cl_get_opt(const struct cl_cmd *c, const char *name);

/* Notes on what cl_parse() fills in (docs/control-language.md has the full rules):
 * - a line is at most CL_LINE_MAX bytes, not counting a final LF or CRLF, which are allowed;
 * - args[i] and opts[i].value are as written, except that CL_K_VERB and CL_K_SEVERITY values and
 *   the word 'max' of CL_K_SPEED are stored in lower case;
 * - num is the value for CL_K_NUMBER, CL_K_COUNT and CL_K_SPEED (0 for max), the enum ev_severity
 *   index for CL_K_SEVERITY, 0 otherwise. */

/* Checks TEXT against KIND (and MIN..MAX where the kind has a range): 0 with *num set and TEXT
 * possibly rewritten to its canonical form (lower-case severity, command word, max), or -1 with
 * what was wrong, without a command prefix, in why ("expected a number from 0.1 to 3600, got
 * 'x'"). TEXT must have room for CL_TOKEN_MAX bytes. */
int cl_check_value(enum cl_kind kind, double min, double max, char *text, double *num, char *why,
                   size_t whylen);

/* The command word closest to WORD (a small edit distance, or a unique prefix), or NULL when
 * nothing is close; used for "did you mean 'pause'?". */
const char *cl_suggest_verb(const char *word);

/* The word of CANDS closest to WORD by the same rule, or NULL. */
const char *cl_closest_word(const char *word, const char *const *cands, int n);

/* Writes the help text of V: synopsis, summary, help paragraph and one line per option, lines
 * separated by '\n' and no final newline. Returns the length it needed (like snprintf). */
int cl_help_text(const struct cl_verbspec *v, char *buf, size_t len);

/* One line of the command index ('help' without a command): the synopsis padded to 32 columns,
 * then the summary. Returns the length it needed (like snprintf). */
int cl_help_index_line(const struct cl_verbspec *v, char *buf, size_t len);

/* Tab completion, shared by artss-cli and the web console: what the word that ends at POINT of
 * LINE should be completed with. */
enum cl_comp_kind {
    CL_COMP_NONE,     /* nothing sensible (inside a quoted string, a number, too many words) */
    CL_COMP_VERB,     /* a command word */
    CL_COMP_OPTION,   /* an option of verb, "--every" */
    CL_COMP_NAME,     /* a data-pool name (NAME or PATTERN argument) */
    CL_COMP_SEVERITY, /* debug, info, warning, error */
    CL_COMP_SPEED     /* the word max */
};
struct cl_comp {
    enum cl_comp_kind kind;
    const struct cl_verbspec *verb; /* the command, NULL while its word is being typed */
    size_t start;                   /* where the word being completed starts in LINE */
    char word[32];                  /* room for the "--option" candidate cl_complete_next returns */
};
struct cl_comp cl_complete_context(const char *line, size_t point);

/* The candidates for C that start with PREFIX, one per call: *state starts at 0 and is advanced;
 * NULL at the end. Matching ignores case. For CL_COMP_NAME the candidates come from
 * NAMES[0..nnames-1]. The result stays valid until the next call with the same C. */
const char *cl_complete_next(struct cl_comp *c, const char *prefix, int *state,
                             const char *const *names, int nnames);

#endif
