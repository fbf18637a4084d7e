/* artss: the simulator. Loads a scenario and its spacecraft, starts the real-time loop on its own
 * thread and serves the control port on this (the I/O) thread until `shutdown` or a signal. */
#include <getopt.h>
#include <pthread.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/signalfd.h>
#include <unistd.h>

#include "config/cfg.h"
#include "config/paths.h"
#include "console/con_server.h"
#include "console/con_users.h"
#include "ctl/ctl_server.h"
#include "iface/ttc.h"
#include "tmtc/tms.h"
#include "iface/xpd.h"
#include "kernel/sim.h"
#include "models/registry.h"
#include "ops/ops.h"
#include "subcmd.h"
#include "util/fconf.h"
#include "util/exitcode.h"
#include "util/ioloop.h"

struct opts {
    const char *scenario;
    const char *data_dir; /* --data-dir, --web-dir: NULL until given, then found (paths.h) */
    const char *addr[4];  /* control, tm, tc, console: NULL = from the scenario */
    const char *speed;
    const char *log_path;
    const char *users_path;
    const char *web_dir;
    const char *web_why; /* why no page directory was found, when none was */
    const char *xpd_device;
    const char *files_dir; /* NULL: the working directory */
    const char *key_path;  /* NULL: ctl_key_default_path */
    long log_max_mb;
    int paused;
    int check;
    int rt_priority;
    struct cfg_overrides ov; /* --set */
    int workers;             /* --workers: -1 = one per further processor */
};

static const char *const addr_names[4] = {"control", "tm", "tc", "console"};
static const char *const addr_defaults[4] = {"127.0.0.1:5100", "127.0.0.1:5101", "127.0.0.1:5102",
                                             "127.0.0.1:8080"};

static void usage(FILE *f)
{
    char data[CFG_PATH_MAX], web[CFG_PATH_MAX], err[1024];
    const char *data_dir = paths_data_dir(NULL, data, sizeof(data), err, sizeof(err));
    const char *web_dir = paths_web_dir(NULL, web, sizeof(web), err, sizeof(err));
    fprintf(f,
            "usage: artss [OPTION]...\n"
            "Runs the ARTSS satellite simulator on a scenario, in real time, and serves its\n"
            "control port (use artss-cli to talk to it).\n\n"
            "  --scenario NAME|FILE  scenario to load: a name under DATA/scenarios or a .yaml\n"
            "                        path (default: default)\n"
            "  --data-dir DIR        where spacecraft/ and scenarios/ are (default:\n"
            "                        $ARTSS_DATA_DIR, else the data/ beside the program;\n"
            "                        now %s)\n"
            "  --control HOST:PORT   control port (default: the scenario's, else %s;\n"
            "                        port 0 picks a free port, printed at start)\n"
            "  --tm HOST:PORT        telemetry out (default: the scenario's, else %s)\n"
            "  --tc HOST:PORT        telecommands in (default: the scenario's, else %s)\n"
            "  --console HOST:PORT   web console (default: the scenario's, else %s)\n"
            "  --speed FACTOR|max    0.1 to 100 times real time, or max (default: the "
            "scenario's, else 1)\n"
            "  --paused              load but do not start; wait for `start` (default: the\n"
            "                        scenario's autostart)\n"
            "  --log FILE            append the event log to FILE (default: artss.log)\n"
            "  --log-max-mb N        past N MB the log becomes FILE.1 and starts anew, so it\n"
            "                        takes at most 2N MB (default: 16)\n"
            "  --users FILE          the web console's users (default: $ARTSS_USERS, else\n"
            "                        %s; manage with `artss user`)\n"
            "  --web-dir DIR         the built console page (default: $ARTSS_WEB_DIR, else\n"
            "                        the web/ beside the program; now %s)\n"
            "  --files DIR           the only directory whose files clients may name in save,\n"
            "                        restore, event load and record (default: the working\n"
            "                        directory)\n"
            "  --control-key FILE    where to write the control port's key (default:\n"
            "                        $ARTSS_RUN_DIR, $XDG_RUNTIME_DIR/artss or /tmp/artss-UID,\n"
            "                        then control-PORT.key)\n"
            "  --xpd-device PATH     enable the transponder serial link on PATH (a tty, or the\n"
            "                        pty artss-xpdsim prints); line settings from the scenario\n"
            "  --rt-priority N       SCHED_FIFO priority of the simulation thread while paced,\n"
            "                        1 to 99, or 0 for normal scheduling (default: 20; falls\n"
            "                        back to normal scheduling when the system refuses)\n"
            "  --set FILE:KEY=VALUE  replace a value of the scenario or spacecraft file before it\n"
            "                        is validated: scenario:seed=3,\n"
            "                        spacecraft:esa.bias_roll_deg=0.02 (repeatable)\n"
            "  --workers N           threads that step a fleet's spacecraft besides the\n"
            "                        simulation thread, 0 to 64 (default: one per further\n"
            "                        processor; a single spacecraft needs none)\n"
            "  --check               load and validate the configuration, print it, and exit\n"
            "  --list-models         list the models this build can run, and exit\n"
            "  --version             print the version and exit\n"
            "  -h, --help            print this help and exit\n\n"
            "Subcommands:\n",
            data_dir != NULL ? data_dir : "none found", addr_defaults[0], addr_defaults[1],
            addr_defaults[2], addr_defaults[3], CON_USERS_DEFAULT,
            web_dir != NULL ? web_dir : "none found");
    for (const struct subcmd *c = artss_subcmds; c->name != NULL; c++)
        fprintf(f, "  %s\n", c->synopsis);
}

static int parse_opts(int argc, char **argv, struct opts *o)
{
    enum {
        O_SCEN = 256,
        O_DATA,
        O_CONTROL,
        O_TM,
        O_TC,
        O_CONSOLE,
        O_SPEED,
        O_LOG,
        O_MODELS,
        O_VERSION,
        O_RT,
        O_USERS,
        O_WEB,
        O_XPD,
        O_FILES,
        O_KEY,
        O_LOGMAX,
        O_SET,
        O_WORKERS
    };
    static const struct option longs[] = {
        {"scenario", required_argument, NULL, O_SCEN},
        {"data-dir", required_argument, NULL, O_DATA},
        {"control", required_argument, NULL, O_CONTROL},
        {"tm", required_argument, NULL, O_TM},
        {"tc", required_argument, NULL, O_TC},
        {"console", required_argument, NULL, O_CONSOLE},
        {"speed", required_argument, NULL, O_SPEED},
        {"log", required_argument, NULL, O_LOG},
        {"rt-priority", required_argument, NULL, O_RT},
        {"users", required_argument, NULL, O_USERS},
        {"web-dir", required_argument, NULL, O_WEB},
        {"xpd-device", required_argument, NULL, O_XPD},
        {"files", required_argument, NULL, O_FILES},
        {"control-key", required_argument, NULL, O_KEY},
        {"log-max-mb", required_argument, NULL, O_LOGMAX},
        {"set", required_argument, NULL, O_SET},
        {"workers", required_argument, NULL, O_WORKERS},
        {"paused", no_argument, NULL, 'p'},
        {"check", no_argument, NULL, 'c'},
        {"list-models", no_argument, NULL, O_MODELS},
        {"version", no_argument, NULL, O_VERSION},
        {"help", no_argument, NULL, 'h'},
        {NULL, 0, NULL, 0},
    };
    memset(o, 0, sizeof(*o));
    o->scenario = "default";
    o->log_path = "artss.log";
    o->rt_priority = 20;
    o->workers = -1;
    o->users_path = getenv("ARTSS_USERS") != NULL ? getenv("ARTSS_USERS") : CON_USERS_DEFAULT;
    int ch;
    while ((ch = getopt_long(argc, argv, "h", longs, NULL)) != -1) {
        switch (ch) {
        case O_SET: {
            char why[300];
            if (o->ov.n == CFG_MAX_OVERRIDES) {
                fprintf(stderr, "artss: --set: at most %d\n", CFG_MAX_OVERRIDES);
                return -1;
            }
            if (cfg_parse_override(optarg, &o->ov.o[o->ov.n], why, sizeof(why)) != 0) {
                fprintf(stderr, "artss: --set: %s\n", why);
                return -1;
            }
            o->ov.n++;
            break;
        }
        case O_SCEN:
            o->scenario = optarg;
            break;
        case O_DATA:
            o->data_dir = optarg;
            break;
        case O_CONTROL:
            o->addr[0] = optarg;
            break;
        case O_TM:
            o->addr[1] = optarg;
            break;
        case O_TC:
            o->addr[2] = optarg;
            break;
        case O_CONSOLE:
            o->addr[3] = optarg;
            break;
        case O_SPEED:
            o->speed = optarg;
            break;
        case O_LOG:
            o->log_path = optarg;
            break;
        case O_USERS:
            o->users_path = optarg;
            break;
        case O_WEB:
            o->web_dir = optarg;
            break;
        case O_XPD:
            o->xpd_device = optarg;
            break;
        case O_FILES:
            o->files_dir = optarg;
            break;
        case O_KEY:
            o->key_path = optarg;
            break;
        case O_LOGMAX: {
            char *end;
            o->log_max_mb = strtol(optarg, &end, 10);
            if (*end != '\0' || o->log_max_mb < 1 || o->log_max_mb > 100000) {
                fprintf(stderr, "artss: --log-max-mb: expected 1 to 100000, got '%s'\n", optarg);
                return -1;
            }
            break;
        }
        case O_WORKERS: {
            char *end;
            long v = strtol(optarg, &end, 10);
            if (end == optarg || *end != '\0' || v < 0 || v > 64) {
                fprintf(stderr, "artss: --workers: expected 0 to 64, got '%s'\n", optarg);
                return -1;
            }
            o->workers = (int)v;
            break;
        }
        case O_RT: {
            char *end;
            long v = strtol(optarg, &end, 10);
            if (end == optarg || *end != '\0' || v < 0 || v > 99) {
                fprintf(stderr, "artss: --rt-priority: expected 0 to 99, got '%s'\n", optarg);
                return -1;
            }
            o->rt_priority = (int)v;
            break;
        }
        case 'p':
            o->paused = 1;
            break;
        case 'c':
            o->check = 1;
            break;
        case O_MODELS: {
            int n;
            const struct model_def *const *m = registry_models(&n);
            for (int i = 0; i < n; i++)
                printf("%-10s %5lld ms  %s\n", m[i]->name, (long long)(m[i]->period_ns / 1000000),
                       m[i]->title);
            exit(0);
        }
        case O_VERSION:
            printf("artss %s\n", ARTSS_VERSION);
            exit(0);
        case 'h':
            usage(stdout);
            exit(0);
        default: /* getopt has said what was wrong */
            fprintf(stderr, "artss: see artss --help\n");
            return -1;
        }
    }
    if (optind < argc) {
        fprintf(stderr, "artss: unexpected argument '%s' (see artss --help)\n", argv[optind]);
        return -1;
    }
    return 0;
}

/* The address of endpoint i: flag, else scenario, else default. */
static const char *endpoint(const struct opts *o, const struct sim_core *c, int i)
{
    if (o->addr[i] != NULL)
        return o->addr[i];
    if (i == 1 && c->cfg.tm != NULL) /* a fleet member's own ports */
        return c->cfg.tm;
    if (i == 2 && c->cfg.tc != NULL)
        return c->cfg.tc;
    const struct cfg_network *n = c->cfg.scen->network;
    const char *v = n == NULL ? NULL
                    : i == 0  ? n->control
                    : i == 1  ? n->tm
                    : i == 2  ? n->tc
                              : n->console;
    return v != NULL ? v : addr_defaults[i];
}

/* One line per further spacecraft of a fleet, with its TTC ports. */
static void banner_fleet(const struct sim *s, struct ttc_server *const *links)
{
    if (s->nfleet <= 1)
        return;
    printf("  fleet          %d spacecraft, %d worker threads besides the simulation thread\n",
           s->nfleet, sim_workers_count(s));
    for (int i = 0; i < s->nfleet; i++) {
        const struct ttc_server *t = links[i];
        for (int j = 0; t != NULL && j < t->nsc; j++) {
            const struct sim_core *c = s->fleet[t->scs[j]];
            if (t->scs[j] == 0) /* the first spacecraft's ports are the banner's TM and TC */
                continue;
            printf("  sc %-12s tm %s:%u tc %s:%u", c->cfg.sc_name, t->tm.host, t->tm.port,
                   t->tc.host, t->tc.port);
            if (c->cfg.shared_port != NULL)
                printf("   shared port %s, %s %u", c->cfg.shared_port,
                       t->framed ? "spacecraft id" : "TC APID",
                       t->framed ? c->tms->link.prof.scid : c->tms->tcdb->apid);
            printf("\n");
        }
    }
}

/* The fleet indices of the spacecraft of shared port NAME, into a new array of *n. */
static int *port_members(const struct sim *s, const char *name, int *n)
{
    int *scs = calloc((size_t)s->nfleet, sizeof(*scs));
    *n = 0;
    for (int k = 0; scs != NULL && k < s->nfleet; k++)
        if (s->fleet[k]->cfg.shared_port != NULL && strcmp(s->fleet[k]->cfg.shared_port, name) == 0)
            scs[(*n)++] = k;
    return scs;
}

static void banner(const struct sim *s, const struct opts *o, const struct ctl_server *srv,
                   const struct ttc_server *ttc, const struct con_server *con)
{
    const struct sim_core *c = s->core;
    char utc[40];
    simtime_format_utc(&c->epoch, 0, utc, sizeof(utc));
    printf("ARTSS %s: spacecraft %s, scenario %s (%s)\n", ARTSS_VERSION, c->cfg.sc->name,
           c->cfg.scen->name, c->cfg.scenario_path);
    printf("  epoch %s, %d models, %d pool entries\n", utc, c->nmodels, c->pool.count);
    printf("  control port   %s:%u   (artss-cli --port %u)\n", srv->host, srv->port, srv->port);
    printf("  control key    %s   (clients send 'auth KEY' first; artss-cli reads it)\n",
           srv->key_path);
    printf("  file directory %s   (save, restore, event load, record)\n", s->files_dir);
    if (ttc != NULL) {
        const char *prof = lk_kind_name(c->tms->link.prof.kind);
        if (ttc->tm.udp)
            printf("  telemetry      udp -> %s:%u   (profile %s: one %s per datagram)\n",
                   ttc->tm.host, ttc->tm.port, prof,
                   ttc->framed ? "TM transfer frame" : "TM packet");
        else
            printf("  telemetry      %s:%u   (profile %s: artss-tmdump --connect %s:%u)\n",
                   ttc->tm.host, ttc->tm.port, prof, ttc->tm.host, ttc->tm.port);
        printf("  telecommands   %s%s:%u   (profile %s: artss-tcsend --to %s%s:%u)\n",
               ttc->tc.udp ? "udp " : "", ttc->tc.host, ttc->tc.port, prof,
               ttc->tc.udp ? "udp:" : "", ttc->tc.host, ttc->tc.port);
    } else {
        printf("  telemetry      none (spacecraft %s has no tm.yaml and tc.yaml)\n",
               c->cfg.sc->name);
    }
    printf("  console        http://%s:%u/   (web console; users in %s)\n", con_server_host(con),
           con_server_port(con), o->users_path);
    if (o->web_why != NULL)
        printf("                 page not found: %s\n", o->web_why);
    else if (con_server_page_missing(con))
        printf("                 page not built: no %s (run `make build`, or give --web-dir)\n",
               o->web_dir);
    printf("  event log      %s\n", o->log_path);
    fflush(stdout);
}

static int check_only(const struct sim *s)
{
    const struct sim_core *c = s->core;
    printf("configuration ok: scenario %s, spacecraft %s, %d models, %d pool entries\n",
           c->cfg.scen->name, c->cfg.sc->name, c->nmodels, c->pool.count);
    for (int i = 0; i < c->nmodels; i++)
        printf("  model %-10s every %lld ms\n", c->models[i].def->name,
               (long long)(c->models[i].def->period_ns / 1000000));
    if (s->nfleet > 1) {
        printf("  fleet of %d:\n", s->nfleet);
        for (int i = 0; i < s->nfleet; i++) {
            const struct sim_core *m = s->fleet[i];
            printf("    sc %-12s spacecraft %s, seed %llu", m->cfg.sc_name, m->cfg.sc->name,
                   (unsigned long long)m->cfg.scen->seed);
            if (m->cfg.shared_port != NULL && m->tms != NULL) { /* checked: sim_share_check */
                bool framed = m->tms->link.prof.kind == LK_PROFILE_CCSDS;
                printf(", shared port %s, %s %u", m->cfg.shared_port,
                       framed ? "spacecraft id" : "TC APID",
                       framed ? m->tms->link.prof.scid : m->tms->tcdb->apid);
            }
            printf("\n");
        }
    }
    return 0;
}

int main(int argc, char **argv)
{
    if (argc > 1 && argv[1][0] != '-') {
        for (const struct subcmd *c = artss_subcmds; c->name != NULL; c++)
            if (strcmp(argv[1], c->name) == 0)
                return c->run(argc - 1, argv + 1);
        fprintf(stderr, "artss: unknown subcommand '%s' (see artss --help)\n", argv[1]);
        return ARTSS_EXIT_TROUBLE;
    }
    struct opts o;
    if (parse_opts(argc, argv, &o) != 0)
        return ARTSS_EXIT_TROUBLE;
    char err[1024], data_dir[CFG_PATH_MAX], web_dir[CFG_PATH_MAX], web_why[1024];
    o.data_dir = paths_data_dir(o.data_dir, data_dir, sizeof(data_dir), err, sizeof(err));
    if (o.data_dir == NULL) {
        fprintf(stderr, "artss: %s\n", err);
        return ARTSS_EXIT_TROUBLE;
    }
    o.web_dir = paths_web_dir(o.web_dir, web_dir, sizeof(web_dir), web_why, sizeof(web_why));
    if (o.web_dir == NULL) {
        o.web_dir = "";
        o.web_why = web_why;
    }
    struct sim *s = calloc(1, sizeof(*s));
    if (s == NULL || sim_init_over(s, o.data_dir, o.scenario, &o.ov, o.check ? NULL : o.log_path,
                                   err, sizeof(err)) != 0) {
        fprintf(stderr, "artss: %s\n", s != NULL ? err : "out of memory");
        free(s);
        /* For --check an invalid configuration is the answer; otherwise nothing could start. */
        return o.check ? ARTSS_EXIT_FAIL : ARTSS_EXIT_TROUBLE;
    }
    if (o.speed != NULL && cfg_parse_speed(o.speed, &s->speed) != 0) {
        fprintf(stderr, "artss: --speed: expected a factor from 0.1 to 100 or 'max', got '%s'\n",
                o.speed);
        sim_destroy(s);
        free(s);
        return ARTSS_EXIT_TROUBLE;
    }
    s->rt_priority = o.rt_priority;
    if (o.log_max_mb > 0)
        s->log.file_max = o.log_max_mb << 20;
    if (o.files_dir != NULL &&
        fconf_root(o.files_dir, s->files_dir, sizeof(s->files_dir), err, sizeof(err)) != 0) {
        fprintf(stderr, "artss: --files: %s\n", err);
        sim_destroy(s);
        free(s);
        return 2;
    }
    if (o.check) {
        int rc = check_only(s);
        sim_destroy(s);
        free(s);
        return rc;
    }

    char host[64];
    uint16_t port;
    const char *ctl_addr = endpoint(&o, s->core, 0);
    if (cfg_parse_addr(ctl_addr, host, sizeof(host), &port) != 0) {
        fprintf(stderr, "artss: control address '%s': expected HOST:PORT\n", ctl_addr);
        return ARTSS_EXIT_TROUBLE;
    }
    for (int i = 1; i < 4; i++) {
        char h2[64];
        uint16_t p2;
        bool udp;
        if ((i == 3
                 ? cfg_parse_addr(endpoint(&o, s->core, i), h2, sizeof(h2), &p2)
                 : cfg_parse_link_addr(endpoint(&o, s->core, i), &udp, h2, sizeof(h2), &p2)) != 0) {
            fprintf(stderr, "artss: --%s '%s': expected %sHOST:PORT\n", addr_names[i],
                    endpoint(&o, s->core, i), i == 3 ? "" : "[tcp:|udp:]");
            return ARTSS_EXIT_TROUBLE;
        }
    }
    struct ioloop loop;
    struct ctl_server *srv = calloc(1, sizeof(*srv));
    if (srv == NULL || io_open(&loop) != 0 ||
        ctl_server_open(srv, s, &loop, host, port, o.key_path, err, sizeof(err)) != 0) {
        fprintf(stderr, "artss: %s\n", srv != NULL ? err : "out of memory");
        return ARTSS_EXIT_TROUBLE;
    }

    /* A TTC link for the first spacecraft (as for one alone), and for each further spacecraft
     * of a fleet that names its own ports. */
    struct ttc_server **links = calloc((size_t)s->nfleet, sizeof(*links));
    if (links == NULL) {
        fprintf(stderr, "artss: out of memory\n");
        return ARTSS_EXIT_TROUBLE;
    }
    for (int i = 0; i < s->nfleet; i++) {
        const struct sim_core *c = s->fleet[i];
        const char *sp = c->cfg.shared_port;
        if (c->tms == NULL || (i > 0 && sp == NULL && (c->cfg.tm == NULL || c->cfg.tc == NULL)))
            continue;
        /* A shared port opens once, with its first spacecraft, for all of them. */
        int n = 1, *scs = &i;
        if (sp != NULL && (scs = port_members(s, sp, &n)) != NULL && scs[0] != i) {
            free(scs);
            continue;
        }
        links[i] = calloc(1, sizeof(*links[i]));
        if (scs == NULL || links[i] == NULL ||
            ttc_open_shared(links[i], s, scs, n, &loop, i == 0 ? endpoint(&o, c, 1) : c->cfg.tm,
                            i == 0 ? endpoint(&o, c, 2) : c->cfg.tc, err, sizeof(err)) != 0) {
            fprintf(stderr, "artss: %s%s%s\n", i > 0 ? c->cfg.sc_name : "", i > 0 ? ": " : "",
                    links[i] != NULL && scs != NULL ? err : "out of memory");
            return ARTSS_EXIT_TROUBLE;
        }
        if (s->fleet_min < scs[n - 1] + 1)
            s->fleet_min = scs[n - 1] + 1;
        if (scs != &i)
            free(scs);
    }
    struct ttc_server *ttc = links[0];
    s->nworkers_asked = o.workers;
    if (sim_workers_setup(s, err, sizeof(err)) != 0) {
        fprintf(stderr, "artss: %s\n", err);
        return ARTSS_EXIT_TROUBLE;
    }
    struct xpd_link *xpd = calloc(1, sizeof(*xpd));
    if (xpd == NULL || xpd_open(xpd, s, o.xpd_device, err, sizeof(err)) != 0) {
        fprintf(stderr, "artss: %s\n", xpd != NULL ? err : "out of memory");
        return ARTSS_EXIT_TROUBLE;
    }
    /* Signals arrive as a readable fd in the I/O loop, never in the middle of a tick. */
    sigset_t mask;
    sigemptyset(&mask);
    sigaddset(&mask, SIGINT);
    sigaddset(&mask, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &mask, NULL);
    signal(SIGPIPE, SIG_IGN);
    int sfd = signalfd(-1, &mask, SFD_NONBLOCK | SFD_CLOEXEC);

    if (ops_attach(s, false, err, sizeof(err)) != 0) {
        fprintf(stderr, "artss: %s\n", err);
        return ARTSS_EXIT_TROUBLE;
    }

    char users_dir[1100];
    snprintf(users_dir, sizeof(users_dir), "%s.layouts", o.users_path);
    struct con_config ccfg = {endpoint(&o, s->core, 3), o.users_path, o.web_dir, users_dir};
    /* After the signal mask: the console's thread inherits it, so SIGTERM reaches signalfd. */
    struct con_server *con = con_server_start(s, &ccfg, err, sizeof(err));
    if (con == NULL) {
        fprintf(stderr, "artss: %s\n", err);
        return ARTSS_EXIT_TROUBLE;
    }

    pthread_t th;
    if (pthread_create(&th, NULL, sim_thread_main, s) != 0) {
        fprintf(stderr, "artss: cannot start the simulation thread\n");
        return ARTSS_EXIT_TROUBLE;
    }
    evlog_add(&s->log, 0, EV_INFO, "kernel", NULL, "artss %s started: scenario %s, spacecraft %s",
              ARTSS_VERSION, s->core->cfg.scen->name, s->core->cfg.sc->name);
    bool autostart = s->core->cfg.scen->autostart && !o.paused;
    if (autostart) {
        sim_lock(s);
        sim_start(s, NULL, err, sizeof(err));
        sim_unlock(s);
    }
    if (xpd->enabled) /* before the banner, whose last line tells scripts it is complete */
        printf("  transponder    %s   (%u baud, serial M&C link)\n", xpd->device, xpd->baud);
    banner_fleet(s, links);
    banner(s, &o, srv, ttc, con);

    const char *why = "shutdown";
    while (!srv->shutdown && !con_server_shutdown_requested(con)) {
        io_run_once(&loop, 20);
        ctl_server_poll(srv);
        for (int i = 0; i < s->nfleet && i < s->fleet_min; i++)
            if (links[i] != NULL)
                ttc_poll(links[i]);
        xpd_poll(xpd);
        evlog_flush_file(&s->log);
        struct signalfd_siginfo si;
        if (sfd >= 0 && read(sfd, &si, sizeof(si)) == (ssize_t)sizeof(si)) {
            why = si.ssi_signo == SIGINT ? "interrupted" : "terminated";
            break;
        }
    }
    ctl_server_poll(srv); /* deliver the last events before saying goodbye */
    sim_lock(s);
    atomic_store(&s->stop, true);
    pthread_cond_signal(&s->wake);
    evlog_add(&s->log, s->core->t_ns, EV_INFO, "kernel", NULL, "artss stopping: %s", why);
    sim_unlock(s);
    pthread_join(th, NULL);
    con_server_stop(con);
    ops_detach(s);
    ctl_server_close(srv, why);
    for (int i = 0; i < s->fleet_min; i++) {
        if (links[i] != NULL)
            ttc_close(links[i]);
        free(links[i]);
    }
    free(links);
    xpd_close(xpd);
    free(xpd);
    io_close(&loop);
    if (sfd >= 0)
        close(sfd);
    printf("artss: %s\n", why);
    sim_destroy(s);
    free(srv);
    free(s);
    return 0;
}
