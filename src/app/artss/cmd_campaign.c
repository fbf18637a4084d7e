/* `artss campaign FILE.yaml`: expands a campaign (src/camp) into runs and runs those without a
 * result yet on local worker processes, or over MPI ranks when started by mpirun or srun; then
 * writes the reports. `--only ID` runs (or with --print shows) one run by its id. */
#include <errno.h>
#include <getopt.h>
#include <limits.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/signalfd.h>
#include <unistd.h>

#include "camp/camp.h"
#include "camp/camp_pool.h"
#include "camp/camp_report.h"
#include "camp/camp_result.h"
#include "camp/camp_run.h"
#include "config/paths.h"
#include "kernel/model.h"
#include "subcmd.h"
#ifdef ARTSS_HAVE_MPI
#include "camp_mpi.h"
#endif

static void usage(FILE *f)
{
    fputs("usage: artss campaign FILE.yaml [-j N] [-o DIR] [--data-dir DIR]\n"
          "       artss campaign FILE.yaml --only ID [--print] [-o DIR] [--quiet]\n"
          "       artss campaign FILE.yaml --only ID --interactive [-- ARTSS-OPTIONS]\n"
          "       artss campaign FILE.yaml --list\n"
          "       mpirun -np N artss campaign FILE.yaml [-o DIR]   (or srun)\n"
          "Runs every run of campaign FILE (docs/campaigns.md) that has no result in DIR yet,\n"
          "each in its own process, N at a time; a run that crashes or exceeds the campaign's\n"
          "timeout is recorded as such. Then writes DIR/junit.xml, results.csv, summary.txt and\n"
          "report.html. Exit status 0 when every run passed, 1 when one did not, 2 when the\n"
          "campaign could not start, 130/143 when SIGINT/SIGTERM interrupted it (run it again to\n"
          "finish: runs already done are skipped).\n"
          "  -j, --jobs N        local worker processes (default: the number of cores)\n"
          "  -o, --out DIR       results directory (default: NAME-results, NAME the campaign's)\n"
          "  --only ID           run only the run ID (SCENARIO.PROCEDURE.ANOMALIES.SEED), showing\n"
          "                      its checks and values; with -o its result goes into DIR\n"
          "  --print             with --only: print the run (scenario, procedure, anomalies,\n"
          "                      overrides) and do not run it\n"
          "  --list              list the ids of every run and exit\n"
          "  --interactive       with --only: start the simulator (artss) paused on the run's\n"
          "                      scenario and overrides, and say what to load and inject;\n"
          "                      options after -- go to artss (--control, --speed ...)\n"
          "  --quiet             with --only: print nothing (the result file says it all)\n"
          "  --data-dir DIR      data directory (default: $ARTSS_DATA_DIR, else the data/\n"
          "                      beside the program)\n"
          "  -h, --help          print this help and exit\n",
          f);
}

static void print_run(const struct camp *c, const struct camp_run *r)
{
    printf("run %s (index %ld of %ld)\n", r->id, r->index, camp_nruns(c));
    printf("  scenario   %s\n  procedure  %s\n  anomalies  %s\n", c->scen[r->scen],
           c->proc[r->proc].path, c->anom[r->anom].name);
    const struct camp_anomset *a = &c->anom[r->anom];
    for (int k = 0; k < a->n; k++) {
        printf("    at t=%.3f s: anomaly inject %s", NS_TO_S(a->inj[k].at_ns), a->inj[k].name);
        for (int j = 0; j < a->inj[k].nkv; j++)
            printf(" %s", a->inj[k].kv[j]);
        printf("\n");
    }
    for (int i = 0; i < r->ov.n; i++)
        printf("  override   %s:%s = %s\n",
               r->ov.o[i].file == CFG_SCENARIO ? "scenario" : "spacecraft", r->ov.o[i].path,
               r->ov.o[i].value);
    if (c->until_ns >= 0)
        printf("  until      t=%.3f s\n", NS_TO_S(c->until_ns));
    printf("  timeout    %.0f s of wall-clock time\n", c->timeout_s);
}

struct opts {
    const char *file, *out, *only, *data_dir;
    int jobs;
    bool print, list, quiet, interactive, out_given;
    char **sim_args; /* after --: options for the interactive simulator */
    int nsim_args;
};

/* The run in the interactive simulator: artss with the run's scenario and overrides (--set),
 * paused, with the procedure and the anomalies to give it from a client (artss-cli). */
static int interactive(const struct camp *c, const struct camp_run *r, const struct opts *o)
{
    enum { MAXARGS = 8 + 2 * CFG_MAX_OVERRIDES + 64 };
    if (o->nsim_args > 64) {
        fprintf(stderr, "artss campaign: too many options after --\n");
        return 2;
    }
    char set[CFG_MAX_OVERRIDES][300];
    char *argv[MAXARGS], self[CFG_PATH_MAX];
    int n = 0;
    ssize_t sl = readlink("/proc/self/exe", self, sizeof(self) - 1);
    if (sl <= 0) {
        fprintf(stderr, "artss campaign: cannot find this program (/proc/self/exe)\n");
        return 2;
    }
    self[sl] = '\0';
    argv[n++] = "artss";
    argv[n++] = "--scenario";
    argv[n++] = (char *)c->scen[r->scen];
    argv[n++] = "--data-dir";
    argv[n++] = (char *)o->data_dir;
    argv[n++] = "--paused";
    for (int i = 0; i < r->ov.n; i++) {
        snprintf(set[i], sizeof(set[i]), "%s:%s=%s",
                 r->ov.o[i].file == CFG_SCENARIO ? "scenario" : "spacecraft", r->ov.o[i].path,
                 r->ov.o[i].value);
        argv[n++] = "--set";
        argv[n++] = set[i];
    }
    for (int i = 0; i < o->nsim_args; i++)
        argv[n++] = o->sim_args[i];
    argv[n] = NULL;
    print_run(c, r);
    printf("starting the simulator paused; from artss-cli, run the procedure with\n"
           "  event load %s\n"
           "  start\n",
           c->proc[r->proc].path);
    const struct camp_anomset *a = &c->anom[r->anom];
    if (a->n > 0)
        printf("and inject the anomalies at their times (simulation time from start):\n");
    for (int k = 0; k < a->n; k++) {
        printf("  t=%.3f s: anomaly inject %s", NS_TO_S(a->inj[k].at_ns), a->inj[k].name);
        for (int j = 0; j < a->inj[k].nkv; j++)
            printf(" %s", a->inj[k].kv[j]);
        printf("\n");
    }
    fflush(stdout);
    execv(self, argv);
    fprintf(stderr, "artss campaign: cannot start %s: %s\n", self, strerror(errno));
    return 2;
}

/* The runs without a result in DIR (a result left by an interrupted write is a temporary file,
 * never a result). */
static long pending(const struct camp *c, const char *dir, long *todo)
{
    long n = 0, total = camp_nruns(c);
    for (long i = 0; i < total; i++) {
        struct camp_run r;
        camp_run_at(c, i, &r);
        struct camp_result res;
        if (camp_result_read(dir, r.id, &res) == 0)
            camp_result_free(&res);
        else
            todo[n++] = i;
    }
    return n;
}

static int signals_fd(void)
{
    sigset_t mask;
    sigemptyset(&mask);
    sigaddset(&mask, SIGINT);
    sigaddset(&mask, SIGTERM);
    sigprocmask(SIG_BLOCK, &mask, NULL);
    return signalfd(-1, &mask, SFD_NONBLOCK | SFD_CLOEXEC);
}

static int parse(int argc, char **argv, struct opts *o)
{
    static const struct option longs[] = {
        {"jobs", required_argument, NULL, 'j'},  {"out", required_argument, NULL, 'o'},
        {"only", required_argument, NULL, 'n'},  {"print", no_argument, NULL, 'p'},
        {"list", no_argument, NULL, 'l'},        {"quiet", no_argument, NULL, 'q'},
        {"interactive", no_argument, NULL, 'i'}, {"data-dir", required_argument, NULL, 'd'},
        {"help", no_argument, NULL, 'h'},        {NULL, 0, NULL, 0},
    };
    long cores = sysconf(_SC_NPROCESSORS_ONLN);
    o->jobs = cores > 0 ? (int)(cores < 256 ? cores : 256) : 1;
    int ch;
    optind = 1;
    while ((ch = getopt_long(argc, argv, "hj:o:", longs, NULL)) != -1) {
        switch (ch) {
        case 'j': {
            char *end;
            long j = strtol(optarg, &end, 10);
            if (*end != '\0' || j < 1 || j > 1024) {
                fprintf(stderr, "artss campaign: --jobs: expected 1 to 1024, got '%s'\n", optarg);
                return 2;
            }
            o->jobs = (int)j;
            break;
        }
        case 'o':
            o->out = optarg;
            o->out_given = true;
            break;
        case 'i':
            o->interactive = true;
            break;
        case 'n':
            o->only = optarg;
            break;
        case 'p':
            o->print = true;
            break;
        case 'l':
            o->list = true;
            break;
        case 'q':
            o->quiet = true;
            break;
        case 'd':
            o->data_dir = optarg;
            break;
        case 'h':
            usage(stdout);
            return 0;
        default:
            fprintf(stderr, "artss campaign: see artss campaign --help\n");
            return 2;
        }
    }
    /* getopt stops at "--" and leaves the file first among the rest: what follows it is for
     * the interactive simulator. */
    if (optind >= argc) {
        fprintf(stderr, "artss campaign: give one campaign file (see artss campaign --help)\n");
        return 2;
    }
    o->file = argv[optind];
    o->sim_args = argv + optind + 1;
    o->nsim_args = argc - optind - 1;
    if ((o->print || o->interactive) && o->only == NULL) {
        fprintf(stderr, "artss campaign: --print and --interactive go with --only ID\n");
        return 2;
    }
    if (o->nsim_args > 0 && !o->interactive) {
        fprintf(stderr, "artss campaign: one campaign file; options after -- are for "
                        "--interactive (see artss campaign --help)\n");
        return 2;
    }
    return -1;
}

static int run_campaign(const struct camp *c, const struct opts *o, const char *data_dir,
                        const char *out)
{
    char err[1200];
    if (camp_check(c, data_dir, err, sizeof(err)) != 0) {
        fprintf(stderr, "artss campaign: %s\n", err);
        return 2;
    }
    if (camp_mkdirs(out, err, sizeof(err)) != 0) {
        fprintf(stderr, "artss campaign: %s\n", err);
        return 2;
    }
    long total = camp_nruns(c);
    long *todo = malloc((size_t)total * sizeof(long));
    if (todo == NULL) {
        fprintf(stderr, "artss campaign: out of memory\n");
        return 2;
    }
    long n = pending(c, out, todo);
    int interrupted = 0;
    struct camp_exec e = {.c = c,
                          .file = o->file,
                          .data_dir = data_dir,
                          .out_dir = out,
                          .sigfd = signals_fd(),
                          .interrupted = &interrupted};
    ssize_t sl = readlink("/proc/self/exe", e.self, sizeof(e.self) - 1);
    if (sl <= 0) {
        fprintf(stderr, "artss campaign: cannot find this program (/proc/self/exe)\n");
        free(todo);
        return 2;
    }
    e.self[sl] = '\0';
    struct camp_progress pg = {.total = total,
                               .done = total - n,
                               .skipped = total - n,
                               .t0 = camp_now_s(),
                               .tty = isatty(2) != 0};
    int rc;
    bool root = true;
#ifdef ARTSS_HAVE_MPI
    if (camp_mpi_launched())
        rc = camp_mpi_run(&e, todo, n, &pg, &root);
    else
#endif
    {
        e.fork_only = true;
        if (total - n > 0)
            fprintf(stderr, "artss campaign: %ld of %ld runs already done in %s: skipped\n",
                    total - n, total, out);
        rc = camp_pool_run(&e, todo, n, o->jobs, &pg);
    }
    free(todo);
    if (e.sigfd >= 0)
        close(e.sigfd);
    if (!root)
        return rc;
    double wall = camp_now_s() - pg.t0;
    if (rc != 0) {
        if (rc > 128)
            fprintf(stderr,
                    "artss campaign: interrupted by %s: %ld of %ld runs done; run the "
                    "same command again to finish\n",
                    rc == 128 + SIGINT ? "SIGINT" : "SIGTERM", pg.done, total);
        return rc;
    }
    struct camp_all a;
    if (camp_all_read(c, out, &a) != 0) {
        fprintf(stderr, "artss campaign: out of memory\n");
        return 2;
    }
    rc = camp_report_write(c, &a, out, stdout, err, sizeof(err)) != 0 ? 2
         : a.count[CAMP_PASS] == a.n                                  ? 0
                                                                      : 1;
    if (rc == 2)
        fprintf(stderr, "artss campaign: %s\n", err);
    printf("%ld runs this time in %.2f s (%.2f runs/s); reports in %s/ (report.html, junit.xml, "
           "results.csv, summary.txt)\n",
           n, wall, wall > 0 ? (double)n / wall : 0.0, out);
    camp_all_free(&a);
    return rc;
}

int cmd_campaign(int argc, char **argv)
{
    struct opts o = {0};
    int rc = parse(argc, argv, &o);
    if (rc >= 0)
        return rc;
    struct camp *c = malloc(sizeof(*c));
    char err[1200], data_dir[CFG_PATH_MAX], out[CFG_PATH_MAX];
    if (c == NULL) {
        fprintf(stderr, "artss campaign: out of memory\n");
        return 2;
    }
    rc = 2;
    if (camp_load(c, o.file, err, sizeof(err)) != 0) {
        fprintf(stderr, "artss campaign: %s\n", err);
        goto out;
    }
    if (o.list) {
        for (long i = 0; i < camp_nruns(c); i++) {
            struct camp_run r;
            camp_run_at(c, i, &r);
            printf("%s\n", r.id);
        }
        rc = 0;
        goto out;
    }
    if ((o.data_dir = paths_data_dir(o.data_dir, data_dir, sizeof(data_dir), err, sizeof(err))) ==
        NULL) {
        fprintf(stderr, "artss campaign: %s\n", err);
        goto out;
    }
    if (o.out == NULL) {
        snprintf(out, sizeof(out), "%s-results", c->name);
        o.out = out;
    }
    if (o.only != NULL) {
        long idx = camp_find(c, o.only);
        if (idx < 0) {
            fprintf(stderr, "artss campaign: no run '%s' in %s (see --list)\n", o.only, o.file);
            goto out;
        }
        struct camp_run r;
        camp_run_at(c, idx, &r);
        if (o.print) {
            print_run(c, &r);
            rc = 0;
            goto out;
        }
        if (o.interactive) {
            rc = interactive(c, &r, &o);
            goto out;
        }
        /* Without -o the run is shown, not recorded; with it, its result replaces the old. */
        bool keep = o.out_given;
        if (keep && camp_mkdirs(o.out, err, sizeof(err)) != 0) {
            fprintf(stderr, "artss campaign: %s\n", err);
            goto out;
        }
        int st = camp_run_one(c, &r, o.data_dir, keep ? o.out : NULL, o.quiet);
        rc = st == 0 ? 0 : st == 1 ? 1 : 2;
        goto out;
    }
    rc = run_campaign(c, &o, o.data_dir, o.out);
out:
    free(c);
    return rc;
}
