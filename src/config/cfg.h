/* Configuration as data: the scenario (epoch, speed, network addresses, initial conditions, which
 * spacecraft) and the spacecraft file (which models run, each model's parameters). Both are loaded
 * with libcyaml against schemas built from the model registry, then validated; a bad file is
 * refused with "file:line: field: reason" before anything starts. */
#ifndef ARTSS_CFG_H
#define ARTSS_CFG_H

#include <cyaml/cyaml.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#define CFG_MAX_MODELS 64
#define CFG_PATH_MAX   512
#define CFG_FLEET_MAX  4096 /* spacecraft in one scenario's `fleet:` list */
#define CFG_SCNAME_MAX 32   /* a fleet member's name, with its NUL */

struct cfg_network {
    char *control;
    char *tm;
    char *tc;
    char *console;
};

/* A spacecraft's station-keeping box (`station:`, the scenario's or a fleet member's own): what
 * the console's station-keeping view judges the spacecraft against (docs/fleet.md). */
struct cfg_station {
    double lon_deg;        /* the station's longitude, degrees East (-180 to 360) */
    double half_width_deg; /* the box: this much either side in longitude and in latitude */
    double inc_max_deg;    /* the largest inclination the box allows */
    double ecc_max;        /* the largest eccentricity */
};

/* One entry of a scenario's `fleet:` list: a spacecraft of the fleet. Whatever it leaves out comes
 * from the scenario around it; an `initial` section it gives replaces the scenario's whole section
 * of that model. */
struct cfg_fleet_member {
    char *name;        /* how commands address it (`sc NAME`, `NAME:FDM.ALT`) */
    char *spacecraft;  /* NULL: the scenario's */
    uint64_t *seed;    /* NULL: the scenario's */
    char *link;        /* NULL: the scenario's */
    char *tm, *tc;     /* its own TTC ports; NULL: no TTC link (the first member: the scenario's) */
    char *shared_port; /* the name of a `shared_ports:` entry it uses instead of tm/tc; NULL */
    uint64_t *scid;    /* `spacecraft_id`: replaces the link profile's; NULL: the profile's */
    uint64_t *apid_offset;       /* added to every APID the spacecraft uses (TM and TC); NULL: 0 */
    uint64_t *phase_ms;          /* its schedule phase; NULL: 10 ms times its place in the list */
    struct cfg_station *station; /* its station-keeping box; NULL: the scenario's */
    void **initial;              /* NULL, or one pointer per registry model as in the scenario */
};

/* One entry of a scenario's `shared_ports:` list: a TM and a TC port that several spacecraft of
 * the fleet share, told apart by spacecraft id (frames) or APID (packets): docs/fleet.md. */
struct cfg_shared_port {
    char *name;
    char *tm, *tc;
};

/* Layouts libcyaml loads into (pointer members are owned by libcyaml and freed with cyaml_free). */
struct cfg_scenario_doc {
    char *name;
    char *description;
    char *spacecraft;
    char *epoch;
    double ut1_utc;
    uint64_t seed;
    char *speed;
    bool autostart;
    struct cfg_network *network;
    char *link;     /* link profile variant: <spacecraft>/link-<link>.yaml; NULL for link.yaml */
    void **initial; /* one pointer per registry model: its initial conditions, or NULL */
    struct cfg_fleet_member *fleet; /* NULL: one spacecraft, as the fields above say */
    unsigned fleet_count;
    struct cfg_shared_port *shared_ports; /* NULL: none */
    unsigned shared_ports_count;
    struct cfg_station *station; /* the station-keeping box (a member's own after cfg_load) */
};

struct cfg_spacecraft_doc {
    char *name;
    char *description;
    char **models;
    unsigned models_count;
    void *sections[CFG_MAX_MODELS]; /* one per registry model, NULL when absent */
};

struct cfg {
    char data_dir[CFG_PATH_MAX];
    char scenario_path[CFG_PATH_MAX + 32];
    char spacecraft_dir[CFG_PATH_MAX + 96]; /* data_dir + "/spacecraft/" + a 64-byte name */
    char spacecraft_path[CFG_PATH_MAX + 128];
    struct cfg_scenario_doc *scen;
    struct cfg_spacecraft_doc *sc;
    double speed;                 /* 0 = as fast as possible */
    int member;                   /* which `fleet:` entry this spacecraft is; 0 without a fleet */
    char sc_name[CFG_SCNAME_MAX]; /* the member's name; the spacecraft's without a fleet */
    const char *tm, *tc;          /* the member's own TTC ports (NULL: the scenario's network) */
    const char *shared_port;      /* the name of the shared port it uses; NULL: none */
    bool has_scid;                /* the member sets its spacecraft id (scid) */
    uint16_t scid;
    uint16_t apid_offset;         /* added to each of its APIDs (0: as the databases say) */
    int64_t phase_ms;             /* schedule phase (kernel/sim.h: sim_core_due) */
    bool member_sc;               /* the member names its own spacecraft data */
    bool enabled[CFG_MAX_MODELS]; /* by registry index */
    /* Schemas built for this load; kept because cyaml_free needs them. */
    cyaml_schema_field_t *scen_initial_fields;
    cyaml_schema_field_t *scen_fields;
    cyaml_schema_field_t *member_fields;
    cyaml_schema_value_t member_entry;
    cyaml_schema_value_t scen_top;
    cyaml_schema_field_t *sc_fields;
    cyaml_schema_value_t sc_top;
};

/* Resolves SCENARIO (a path to a .yaml file, or a name under <data_dir>/scenarios/), loads it and
 * the spacecraft it names, and validates both. Returns 0, or -1 with the first problem in err. */
int cfg_load(struct cfg *c, const char *data_dir, const char *scenario, char *err, size_t errlen);
/* The same with values replaced before validation (campaign dispersions and seeds): each names
 * the scenario file or the spacecraft file and a key path in it ("initial.fdm.lon_deg",
 * "esa.bias_roll_deg", "fdm.inertia_kgm2.xx"); the value then passes the same schema and checks
 * as one written there (config/yamlload.h). */
#define CFG_MAX_OVERRIDES 32
enum cfg_file { CFG_SCENARIO, CFG_SPACECRAFT };
struct cfg_override {
    enum cfg_file file;
    char path[128];
    char value[128];
};
struct cfg_overrides {
    int n;
    struct cfg_override o[CFG_MAX_OVERRIDES];
};
/* Parses "scenario:KEY.PATH=VALUE" or "spacecraft:KEY.PATH=VALUE" (artss --set) into O.
 * 0, or -1 with the reason in why. */
int cfg_parse_override(const char *text, struct cfg_override *o, char *why, size_t whylen);
int cfg_load_over(struct cfg *c, const char *data_dir, const char *scenario,
                  const struct cfg_overrides *ov, char *err, size_t errlen);
/* The same for the MEMBER-th spacecraft of a fleet scenario (cfg_load is member 0; a scenario
 * without `fleet:` has only member 0). The member's settings replace the scenario's. */
int cfg_load_member(struct cfg *c, const char *data_dir, const char *scenario, int member,
                    char *err, size_t errlen);
/* How many spacecraft SCENARIO names (1 without `fleet:`), or -1 with the reason in err. */
int cfg_fleet_size(const char *data_dir, const char *scenario, char *err, size_t errlen);
/* Both: member MEMBER of the fleet, with the overrides OV (NULL for none) applied to the scenario
 * (for every member) and to the member's spacecraft file. */
int cfg_load_at(struct cfg *c, const char *data_dir, const char *scenario, int member,
                const struct cfg_overrides *ov, char *err, size_t errlen);
void cfg_free(struct cfg *c);

/* Whether HOST is an address or a host name this machine resolves. 0, or -1 with the reason. */
int cfg_check_host(const char *host, char *why, size_t whylen);
/* Parses "host:port" (IPv4 dotted or "localhost"; port 0 means any free port). */
int cfg_parse_addr(const char *s, char *host, size_t hostlen, uint16_t *port);
/* The same with an optional transport, "tcp:HOST:PORT" (the default) or "udp:HOST:PORT", for the
 * TTC link's ports. */
int cfg_parse_link_addr(const char *s, bool *udp, char *host, size_t hostlen, uint16_t *port);

/* Parses a speed: a factor from 0.1 to 100, or "max" (0). */
int cfg_parse_speed(const char *s, double *speed);

#endif
