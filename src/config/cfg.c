/* Loading and validating the scenario and spacecraft files (schemas built from the registry). */
#include "config/cfg.h"

#include <errno.h>
#include <netdb.h>
#include <sys/socket.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "config/yamlload.h"
#include "config/yamlpos.h"
#include "kernel/simtime.h"
#include "models/registry.h"

int cfg_parse_speed(const char *s, double *speed)
{
    if (strcmp(s, "max") == 0) {
        *speed = 0.0;
        return 0;
    }
    char *end;
    errno = 0;
    double v = strtod(s, &end);
    if (errno != 0 || end == s || *end != '\0' || !isfinite(v) || v < 0.1 || v > 100.0)
        return -1;
    *speed = v;
    return 0;
}

int cfg_parse_link_addr(const char *s, bool *udp, char *host, size_t hostlen, uint16_t *port)
{
    *udp = strncmp(s, "udp:", 4) == 0;
    if (*udp || strncmp(s, "tcp:", 4) == 0)
        s += 4;
    return cfg_parse_addr(s, host, hostlen, port);
}

int cfg_parse_addr(const char *s, char *host, size_t hostlen, uint16_t *port)
{
    const char *colon = strrchr(s, ':');
    if (colon == NULL || colon == s || (size_t)(colon - s) >= hostlen)
        return -1;
    char *end;
    errno = 0;
    long p = strtol(colon + 1, &end, 10);
    if (errno != 0 || end == colon + 1 || *end != '\0' || p < 0 || p > 65535)
        return -1;
    memcpy(host, s, (size_t)(colon - s));
    host[colon - s] = '\0';
    *port = (uint16_t)p;
    return 0;
}

int cfg_check_host(const char *host, char *why, size_t whylen)
{
    /* A bracketed IPv6 literal ("[::1]") is looked up without its brackets. */
    char h[64];
    size_t n = strlen(host);
    if (n >= 2 && host[0] == '[' && host[n - 1] == ']' && n - 2 < sizeof(h))
        snprintf(h, sizeof(h), "%.*s", (int)(n - 2), host + 1);
    else
        snprintf(h, sizeof(h), "%s", host);
    struct addrinfo hints = {0}, *res = NULL;
    hints.ai_socktype = SOCK_STREAM;
    hints.ai_flags = AI_PASSIVE;
    int g = getaddrinfo(h, NULL, &hints, &res);
    if (g != 0) {
        snprintf(why, whylen, "'%s' is not an address or a known host name: %s", host,
                 gai_strerror(g));
        return -1;
    }
    freeaddrinfo(res);
    return 0;
}

static bool file_exists(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 && S_ISREG(st.st_mode);
}

/* ---- Scenario ---------------------------------------------------------------------------- */

static const cyaml_schema_field_t network_fields[] = {
    CYAML_FIELD_STRING_PTR("control", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL, struct cfg_network,
                           control, 1, 64),
    CYAML_FIELD_STRING_PTR("tm", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL, struct cfg_network, tm,
                           1, 64),
    CYAML_FIELD_STRING_PTR("tc", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL, struct cfg_network, tc,
                           1, 64),
    CYAML_FIELD_STRING_PTR("console", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL, struct cfg_network,
                           console, 1, 64),
    CYAML_FIELD_END};

static const cyaml_schema_field_t shared_port_fields[] = {
    CYAML_FIELD_STRING_PTR("name", CYAML_FLAG_POINTER, struct cfg_shared_port, name, 1,
                           CFG_SCNAME_MAX - 1),
    CYAML_FIELD_STRING_PTR("tm", CYAML_FLAG_POINTER, struct cfg_shared_port, tm, 1, 80),
    CYAML_FIELD_STRING_PTR("tc", CYAML_FLAG_POINTER, struct cfg_shared_port, tc, 1, 80),
    CYAML_FIELD_END};
static const cyaml_schema_field_t station_fields[] = {
    CYAML_FIELD_FLOAT("lon_deg", CYAML_FLAG_DEFAULT, struct cfg_station, lon_deg),
    CYAML_FIELD_FLOAT("half_width_deg", CYAML_FLAG_DEFAULT, struct cfg_station, half_width_deg),
    CYAML_FIELD_FLOAT("inc_max_deg", CYAML_FLAG_DEFAULT, struct cfg_station, inc_max_deg),
    CYAML_FIELD_FLOAT("ecc_max", CYAML_FLAG_DEFAULT, struct cfg_station, ecc_max), CYAML_FIELD_END};
static const cyaml_schema_value_t shared_port_entry = {
    CYAML_VALUE_MAPPING(CYAML_FLAG_DEFAULT, struct cfg_shared_port, shared_port_fields)};

/* A mapping field holding one registry model's section, placed in an array of pointers. */
static cyaml_schema_field_t section_field(const char *key, size_t index, size_t size,
                                          const cyaml_schema_field_t *fields)
{
    cyaml_schema_field_t f;
    memset(&f, 0, sizeof(f));
    f.key = key;
    f.data_offset = (uint32_t)(index * sizeof(void *));
    f.value.type = CYAML_MAPPING;
    f.value.flags = (enum cyaml_flag)(CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL);
    f.value.data_size = (uint32_t)size;
    f.value.mapping.fields = fields;
    return f;
}

static int build_scenario_schema(struct cfg *c)
{
    int n;
    const struct model_def *const *reg = registry_models(&n);
    c->scen_initial_fields = calloc((size_t)n + 1, sizeof(cyaml_schema_field_t));
    if (c->scen_initial_fields == NULL)
        return -1;
    int k = 0;
    for (int i = 0; i < n; i++)
        if (reg[i]->init_fields != NULL)
            c->scen_initial_fields[k++] =
                section_field(reg[i]->name, (size_t)i, reg[i]->init_size, reg[i]->init_fields);

    const cyaml_schema_field_t fixed[] = {
        CYAML_FIELD_STRING_PTR("name", CYAML_FLAG_POINTER, struct cfg_scenario_doc, name, 1, 64),
        CYAML_FIELD_STRING_PTR("description", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL,
                               struct cfg_scenario_doc, description, 0, 256),
        CYAML_FIELD_STRING_PTR("spacecraft", CYAML_FLAG_POINTER, struct cfg_scenario_doc,
                               spacecraft, 1, 64),
        CYAML_FIELD_STRING_PTR("epoch", CYAML_FLAG_POINTER, struct cfg_scenario_doc, epoch, 1, 40),
        CYAML_FIELD_FLOAT("ut1_utc", CYAML_FLAG_OPTIONAL, struct cfg_scenario_doc, ut1_utc),
        CYAML_FIELD_UINT("seed", CYAML_FLAG_OPTIONAL, struct cfg_scenario_doc, seed),
        CYAML_FIELD_STRING_PTR("speed", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL,
                               struct cfg_scenario_doc, speed, 1, 16),
        CYAML_FIELD_BOOL("autostart", CYAML_FLAG_OPTIONAL, struct cfg_scenario_doc, autostart),
        CYAML_FIELD_MAPPING_PTR("network", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL,
                                struct cfg_scenario_doc, network, network_fields),
        CYAML_FIELD_STRING_PTR("link", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL,
                               struct cfg_scenario_doc, link, 1, 32),
        CYAML_FIELD_MAPPING_PTR("station", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL,
                                struct cfg_scenario_doc, station, station_fields),
    };
    size_t nfixed = sizeof(fixed) / sizeof(fixed[0]);
    c->scen_fields = calloc(nfixed + 4, sizeof(cyaml_schema_field_t));
    if (c->scen_fields == NULL)
        return -1;
    memcpy(c->scen_fields, fixed, sizeof(fixed));
    /* `initial` holds an array of n section pointers, itself loaded as a mapping. */
    cyaml_schema_field_t *ini = &c->scen_fields[nfixed];
    ini->key = "initial";
    ini->data_offset = (uint32_t)offsetof(struct cfg_scenario_doc, initial);
    ini->value.type = CYAML_MAPPING;
    ini->value.flags = (enum cyaml_flag)(CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL);
    ini->value.data_size = (uint32_t)(((size_t)n + 1) * sizeof(void *));
    ini->value.mapping.fields = c->scen_initial_fields;

    /* `fleet`: a sequence of members, each with its own `initial` of the same schema. */
    const cyaml_schema_field_t mfixed[] = {
        CYAML_FIELD_STRING_PTR("name", CYAML_FLAG_POINTER, struct cfg_fleet_member, name, 1,
                               CFG_SCNAME_MAX - 1),
        CYAML_FIELD_STRING_PTR("spacecraft", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL,
                               struct cfg_fleet_member, spacecraft, 1, 64),
        CYAML_FIELD_UINT_PTR("seed", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL,
                             struct cfg_fleet_member, seed),
        CYAML_FIELD_STRING_PTR("link", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL,
                               struct cfg_fleet_member, link, 1, 32),
        CYAML_FIELD_STRING_PTR("tm", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL,
                               struct cfg_fleet_member, tm, 1, 80),
        CYAML_FIELD_STRING_PTR("tc", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL,
                               struct cfg_fleet_member, tc, 1, 80),
        CYAML_FIELD_STRING_PTR("shared_port", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL,
                               struct cfg_fleet_member, shared_port, 1, CFG_SCNAME_MAX - 1),
        CYAML_FIELD_UINT_PTR("spacecraft_id", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL,
                             struct cfg_fleet_member, scid),
        CYAML_FIELD_UINT_PTR("apid_offset", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL,
                             struct cfg_fleet_member, apid_offset),
        CYAML_FIELD_UINT_PTR("phase_ms", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL,
                             struct cfg_fleet_member, phase_ms),
        CYAML_FIELD_MAPPING_PTR("station", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL,
                                struct cfg_fleet_member, station, station_fields),
    };
    size_t nm = sizeof(mfixed) / sizeof(mfixed[0]);
    c->member_fields = calloc(nm + 2, sizeof(cyaml_schema_field_t));
    if (c->member_fields == NULL)
        return -1;
    memcpy(c->member_fields, mfixed, sizeof(mfixed));
    c->member_fields[nm] = *ini;
    c->member_fields[nm].data_offset = (uint32_t)offsetof(struct cfg_fleet_member, initial);
    c->member_entry.type = CYAML_MAPPING;
    c->member_entry.flags = CYAML_FLAG_DEFAULT;
    c->member_entry.data_size = sizeof(struct cfg_fleet_member);
    c->member_entry.mapping.fields = c->member_fields;
    cyaml_schema_field_t *fl = &c->scen_fields[nfixed + 1];
    fl->key = "fleet";
    fl->data_offset = (uint32_t)offsetof(struct cfg_scenario_doc, fleet);
    fl->count_offset = (uint32_t)offsetof(struct cfg_scenario_doc, fleet_count);
    fl->count_size = sizeof(unsigned);
    fl->value.type = CYAML_SEQUENCE;
    fl->value.flags = (enum cyaml_flag)(CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL);
    fl->value.data_size = sizeof(struct cfg_fleet_member);
    fl->value.sequence.entry = &c->member_entry;
    fl->value.sequence.min = 1;
    fl->value.sequence.max = CFG_FLEET_MAX;
    cyaml_schema_field_t *sp = &c->scen_fields[nfixed + 2];
    sp->key = "shared_ports";
    sp->data_offset = (uint32_t)offsetof(struct cfg_scenario_doc, shared_ports);
    sp->count_offset = (uint32_t)offsetof(struct cfg_scenario_doc, shared_ports_count);
    sp->count_size = sizeof(unsigned);
    sp->value.type = CYAML_SEQUENCE;
    sp->value.flags = (enum cyaml_flag)(CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL);
    sp->value.data_size = sizeof(struct cfg_shared_port);
    sp->value.sequence.entry = &shared_port_entry;
    sp->value.sequence.min = 1;
    sp->value.sequence.max = CFG_FLEET_MAX;

    c->scen_top.type = CYAML_MAPPING;
    c->scen_top.flags = CYAML_FLAG_POINTER;
    c->scen_top.data_size = sizeof(struct cfg_scenario_doc);
    c->scen_top.mapping.fields = c->scen_fields;
    return 0;
}

/* ---- Spacecraft -------------------------------------------------------------------------- */

static const cyaml_schema_value_t model_name_entry = {
    CYAML_VALUE_STRING(CYAML_FLAG_POINTER, char, 1, 32),
};

static int build_spacecraft_schema(struct cfg *c)
{
    int n;
    const struct model_def *const *reg = registry_models(&n);
    c->sc_fields = calloc((size_t)n + 4, sizeof(cyaml_schema_field_t));
    if (c->sc_fields == NULL)
        return -1;
    const cyaml_schema_field_t fixed[] = {
        CYAML_FIELD_STRING_PTR("name", CYAML_FLAG_POINTER, struct cfg_spacecraft_doc, name, 1, 64),
        CYAML_FIELD_STRING_PTR("description", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL,
                               struct cfg_spacecraft_doc, description, 0, 256),
        CYAML_FIELD_SEQUENCE("models", CYAML_FLAG_POINTER, struct cfg_spacecraft_doc, models,
                             &model_name_entry, 0, CFG_MAX_MODELS),
    };
    memcpy(c->sc_fields, fixed, sizeof(fixed));
    int k = 3;
    for (int i = 0; i < n; i++) {
        if (reg[i]->params_fields == NULL)
            continue;
        c->sc_fields[k] =
            section_field(reg[i]->name, (size_t)i, reg[i]->params_size, reg[i]->params_fields);
        c->sc_fields[k].data_offset += (uint32_t)offsetof(struct cfg_spacecraft_doc, sections);
        k++;
    }
    c->sc_top.type = CYAML_MAPPING;
    c->sc_top.flags = CYAML_FLAG_POINTER;
    c->sc_top.data_size = sizeof(struct cfg_spacecraft_doc);
    c->sc_top.mapping.fields = c->sc_fields;
    return 0;
}

/* ---- Validation ---------------------------------------------------------------------------- */

static int check_scenario(struct cfg *c, char *err, size_t errlen)
{
    const struct cfg_scenario_doc *s = c->scen;
    const char *p = c->scenario_path;
    char why[200];
    struct simtime_epoch ep;
    if (simtime_parse_utc(s->epoch, s->ut1_utc, &ep, why, sizeof(why)) != 0)
        return yl_fail(err, errlen, p, "epoch", "%s", why);
    if (fabs(s->ut1_utc) > 0.9)
        return yl_fail(err, errlen, p, "ut1_utc",
                       "UT1-UTC is kept within 0.9 s by leap seconds, got %g", s->ut1_utc);
    c->speed = 1.0;
    if (s->speed != NULL && cfg_parse_speed(s->speed, &c->speed) != 0)
        return yl_fail(err, errlen, p, "speed",
                       "expected a factor from 0.1 to 100 or 'max', got '%s'", s->speed);
    if (s->network != NULL) {
        const char *keys[] = {"control", "tm", "tc", "console"};
        const char *vals[] = {s->network->control, s->network->tm, s->network->tc,
                              s->network->console};
        for (int i = 0; i < 4; i++) {
            char host[64], kp[32];
            uint16_t port;
            if (vals[i] == NULL)
                continue;
            bool udp;
            bool link = i == 1 || i == 2; /* the TTC ports also take tcp: or udp: */
            snprintf(kp, sizeof(kp), "network.%s", keys[i]);
            if ((link ? cfg_parse_link_addr(vals[i], &udp, host, sizeof(host), &port)
                      : cfg_parse_addr(vals[i], host, sizeof(host), &port)) != 0)
                return yl_fail(err, errlen, p, kp, "expected %sHOST:PORT, got '%s'",
                               link ? "[tcp:|udp:]" : "", vals[i]);
            if (cfg_check_host(host, why, sizeof(why)) != 0)
                return yl_fail(err, errlen, p, kp, "%s", why);
        }
    }
    return 0;
}

static int check_spacecraft(struct cfg *c, char *err, size_t errlen)
{
    const struct cfg_spacecraft_doc *d = c->sc;
    const char *p = c->spacecraft_path;
    int n;
    const struct model_def *const *reg = registry_models(&n);
    char kp[CFG_PATH_MAX];
    for (unsigned i = 0; i < d->models_count; i++) {
        snprintf(kp, sizeof(kp), "models[%u]", i);
        const struct model_def *m = registry_find(d->models[i]);
        if (m == NULL)
            return yl_fail(err, errlen, p, kp,
                           "no model named '%s' in this build (see `artss "
                           "--list-models`)",
                           d->models[i]);
        for (int r = 0; r < n; r++) {
            if (reg[r] == m) {
                if (c->enabled[r])
                    return yl_fail(err, errlen, p, kp, "model '%s' is listed twice", m->name);
                c->enabled[r] = true;
            }
        }
    }
    for (int r = 0; r < n; r++) {
        const struct model_def *m = reg[r];
        if (!c->enabled[r]) {
            if (d->sections[r] != NULL)
                return yl_fail(err, errlen, p, m->name, "section given but '%s' is not in `models`",
                               m->name);
            continue;
        }
        if (m->params_fields != NULL && d->sections[r] == NULL)
            return yl_fail(err, errlen, p, "models",
                           "model '%s' is listed but its section '%s:' is missing", m->name,
                           m->name);
        if (m->check_params != NULL && d->sections[r] != NULL) {
            char field[128] = "", why[300] = "";
            if (m->check_params(d->sections[r], field, sizeof(field), why, sizeof(why)) != 0) {
                snprintf(kp, sizeof(kp), "%s%s%s", m->name, field[0] ? "." : "", field);
                return yl_fail(err, errlen, p, kp, "%s", why);
            }
        }
    }
    return 0;
}

static int check_initial(struct cfg *c, char *err, size_t errlen)
{
    int n;
    const struct model_def *const *reg = registry_models(&n);
    if (c->scen->initial == NULL) {
        /* Without initial conditions a model would start from zeros (an orbit at the centre of
         * the Earth): a scenario must give them when its spacecraft runs such a model. */
        char need[300] = "";
        for (int r = 0; r < n; r++)
            if (c->enabled[r] && reg[r]->init_fields != NULL)
                snprintf(need + strlen(need), sizeof(need) - strlen(need), "%s%s",
                         need[0] ? ", " : "", reg[r]->name);
        if (need[0] != '\0')
            return yl_fail(err, errlen, c->scenario_path, "initial",
                           "no `initial:` section, but the models %s take initial conditions",
                           need);
        return 0;
    }
    for (int r = 0; r < n; r++) {
        if (c->scen->initial[r] != NULL && !c->enabled[r]) {
            char kp[64];
            snprintf(kp, sizeof(kp), "initial.%s", reg[r]->name);
            return yl_fail(err, errlen, c->scenario_path, kp,
                           "spacecraft '%s' does not run model '%s'", c->sc->name, reg[r]->name);
        }
    }
    return 0;
}

/* ---- Loading ----------------------------------------------------------------------------- */

static void resolve_scenario(const char *data_dir, const char *scenario, char *path, size_t len)
{
    size_t n = strlen(scenario);
    bool looks_like_path =
        strchr(scenario, '/') != NULL || (n > 5 && strcmp(scenario + n - 5, ".yaml") == 0);
    if (looks_like_path)
        snprintf(path, len, "%s", scenario);
    else
        snprintf(path, len, "%s/scenarios/%s.yaml", data_dir, scenario);
}

int cfg_parse_override(const char *text, struct cfg_override *o, char *why, size_t whylen)
{
    const char *colon = strchr(text, ':'), *eq = strchr(text, '=');
    size_t pre = colon != NULL ? (size_t)(colon - text) : 0;
    if (colon != NULL && pre == 8 && strncmp(text, "scenario", 8) == 0)
        o->file = CFG_SCENARIO;
    else if (colon != NULL && pre == 10 && strncmp(text, "spacecraft", 10) == 0)
        o->file = CFG_SPACECRAFT;
    else
        return snprintf(why, whylen,
                        "'%s': expected scenario:KEY.PATH=VALUE or "
                        "spacecraft:KEY.PATH=VALUE",
                        text),
               -1;
    if (eq == NULL || eq < colon || eq == colon + 1 ||
        (size_t)(eq - colon - 1) >= sizeof(o->path) || strlen(eq + 1) >= sizeof(o->value))
        return snprintf(why, whylen,
                        "'%s': expected a key path, '=' and a value (at most %zu "
                        "and %zu bytes)",
                        text, sizeof(o->path) - 1, sizeof(o->value) - 1),
               -1;
    snprintf(o->path, sizeof(o->path), "%.*s", (int)(eq - colon - 1), colon + 1);
    snprintf(o->value, sizeof(o->value), "%s", eq + 1);
    return 0;
}

/* The overrides of one file, as yamlload takes them. */
static int overrides_for(const struct cfg_overrides *ov, enum cfg_file file,
                         struct yl_override *out)
{
    int n = 0;
    for (int i = 0; ov != NULL && i < ov->n; i++)
        if (ov->o[i].file == file)
            out[n++] = (struct yl_override){ov->o[i].path, ov->o[i].value};
    return n;
}

/* A check made after loading may reject an overridden value: the message says which were. */
static void note_overrides(const struct cfg_overrides *ov, char *err, size_t errlen)
{
    if (ov == NULL || ov->n == 0 || strstr(err, "(overridden: ") != NULL)
        return;
    size_t n = strlen(err);
    for (int i = 0; i < ov->n && n < errlen; i++) {
        int k = snprintf(err + n, errlen - n, "%s%s:%s=%s", i == 0 ? " (overridden: " : ", ",
                         ov->o[i].file == CFG_SCENARIO ? "scenario" : "spacecraft", ov->o[i].path,
                         ov->o[i].value);
        if (k < 0)
            return;
        n += (size_t)k;
    }
    if (n < errlen)
        snprintf(err + n, errlen - n, ")");
}

static const struct cfg_shared_port *find_shared(const struct cfg_scenario_doc *s, const char *name)
{
    for (unsigned i = 0; i < s->shared_ports_count; i++)
        if (strcmp(s->shared_ports[i].name, name) == 0)
            return &s->shared_ports[i];
    return NULL;
}

/* The TM and TC addresses of a fleet member or shared port (KP: its key path), when given. */
static int check_ports(const char *p, const char *kp, const char *tm, const char *tc, char *err,
                       size_t errlen)
{
    const char *ports[2] = {tm, tc};
    for (int q = 0; q < 2; q++) {
        char host[64], why[200], key[80];
        uint16_t port;
        bool udp;
        if (ports[q] == NULL)
            continue;
        snprintf(key, sizeof(key), "%s.%s", kp, q == 0 ? "tm" : "tc");
        if (cfg_parse_link_addr(ports[q], &udp, host, sizeof(host), &port) != 0)
            return yl_fail(err, errlen, p, key, "expected [tcp:|udp:]HOST:PORT, got '%s'",
                           ports[q]);
        if (cfg_check_host(host, why, sizeof(why)) != 0)
            return yl_fail(err, errlen, p, key, "%s", why);
    }
    return 0;
}

/* A station-keeping box at KEY ("station" or "fleet[3].station"): numbers a geostationary box
 * can have. */
static int check_station(const char *p, const char *key, const struct cfg_station *st, char *err,
                         size_t errlen)
{
    char kp[96]; /* KEY (at most 63) and a field name */
    const char *field = NULL, *why = NULL;
    double v = 0;
    if (!(st->lon_deg >= -180.0 && st->lon_deg < 360.0))
        field = "lon_deg", v = st->lon_deg, why = "a longitude from -180 to 360 deg East";
    else if (!(st->half_width_deg > 0.0 && st->half_width_deg <= 10.0))
        field = "half_width_deg", v = st->half_width_deg, why = "above 0 and at most 10 deg";
    else if (!(st->inc_max_deg >= 0.0 && st->inc_max_deg <= 10.0))
        field = "inc_max_deg", v = st->inc_max_deg, why = "from 0 to 10 deg";
    else if (!(st->ecc_max >= 0.0 && st->ecc_max < 0.1))
        field = "ecc_max", v = st->ecc_max, why = "from 0 to below 0.1 (a near-circular orbit)";
    if (field == NULL)
        return 0;
    snprintf(kp, sizeof(kp), "%s.%s", key, field);
    return yl_fail(err, errlen, p, kp, "%g: expected %s", v, why);
}

/* Checks the `fleet:` list and makes member K the spacecraft this cfg describes: its settings are
 * swapped into the scenario document (swapped, not copied, so each libcyaml pointer is still
 * freed once). */
static int apply_member(struct cfg *c, int k, char *err, size_t errlen)
{
    struct cfg_scenario_doc *s = c->scen;
    const char *p = c->scenario_path;
    c->member = k;
    if (s->station != NULL && check_station(p, "station", s->station, err, errlen) != 0)
        return -1;
    if (s->fleet == NULL) {
        if (k != 0) {
            snprintf(err, errlen, "%s: no `fleet:` list, so no spacecraft #%d", p, k);
            return -1;
        }
        snprintf(c->sc_name, sizeof(c->sc_name), "%s", s->name);
        return 0;
    }
    for (unsigned i = 0; i < s->fleet_count; i++) {
        const struct cfg_fleet_member *m = &s->fleet[i];
        char kp[64];
        snprintf(kp, sizeof(kp), "fleet[%u].name", i);
        for (const char *q = m->name; *q != '\0'; q++)
            if (!((*q >= 'a' && *q <= 'z') || (*q >= 'A' && *q <= 'Z') ||
                  (*q >= '0' && *q <= '9') || *q == '_' || *q == '-'))
                return yl_fail(err, errlen, p, kp,
                               "'%s': a name is letters, digits, '_' and '-' (it prefixes pool "
                               "names as NAME:ENTRY)",
                               m->name);
        for (unsigned j = 0; j < i; j++)
            if (strcmp(s->fleet[j].name, m->name) == 0)
                return yl_fail(err, errlen, p, kp, "'%s' names fleet[%u] already", m->name, j);
        snprintf(kp, sizeof(kp), "fleet[%u].phase_ms", i);
        if (m->phase_ms != NULL && (*m->phase_ms % 10 != 0 || *m->phase_ms >= 60000))
            return yl_fail(err, errlen, p, kp,
                           "%llu: expected a whole number of 10 ms ticks from 0 to 59990",
                           (unsigned long long)*m->phase_ms);
        snprintf(kp, sizeof(kp), "fleet[%u].station", i);
        if (m->station != NULL && check_station(p, kp, m->station, err, errlen) != 0)
            return -1;
        snprintf(kp, sizeof(kp), "fleet[%u]", i);
        if (check_ports(p, kp, m->tm, m->tc, err, errlen) != 0)
            return -1;
        if (m->shared_port != NULL) {
            snprintf(kp, sizeof(kp), "fleet[%u].shared_port", i);
            if (m->tm != NULL || m->tc != NULL)
                return yl_fail(err, errlen, p, kp,
                               "a spacecraft has either its own tm/tc ports or a shared port");
            if (find_shared(s, m->shared_port) == NULL)
                return yl_fail(err, errlen, p, kp,
                               "no entry '%s' in shared_ports:", m->shared_port);
        }
        if (m->scid != NULL && *m->scid > 1023) {
            snprintf(kp, sizeof(kp), "fleet[%u].spacecraft_id", i);
            return yl_fail(err, errlen, p, kp, "%llu: a spacecraft id is 0 to 1023 (10 bits)",
                           (unsigned long long)*m->scid);
        }
        if (m->apid_offset != NULL && *m->apid_offset > 2046) {
            snprintf(kp, sizeof(kp), "fleet[%u].apid_offset", i);
            return yl_fail(err, errlen, p, kp, "%llu: an APID is 0 to 2046",
                           (unsigned long long)*m->apid_offset);
        }
    }
    for (unsigned i = 0; i < s->shared_ports_count; i++) {
        const struct cfg_shared_port *sp = &s->shared_ports[i];
        char kp[64];
        snprintf(kp, sizeof(kp), "shared_ports[%u].name", i);
        for (unsigned j = 0; j < i; j++)
            if (strcmp(s->shared_ports[j].name, sp->name) == 0)
                return yl_fail(err, errlen, p, kp, "'%s' names shared_ports[%u] already", sp->name,
                               j);
        snprintf(kp, sizeof(kp), "shared_ports[%u]", i);
        if (check_ports(p, kp, sp->tm, sp->tc, err, errlen) != 0)
            return -1;
    }
    if (k < 0 || (unsigned)k >= s->fleet_count) {
        snprintf(err, errlen, "%s: the fleet has %u spacecraft, no #%d", p, s->fleet_count, k);
        return -1;
    }
    struct cfg_fleet_member *m = &s->fleet[k];
    snprintf(c->sc_name, sizeof(c->sc_name), "%s", m->name);
    char *t;
    if (m->spacecraft != NULL) {
        t = s->spacecraft, s->spacecraft = m->spacecraft, m->spacecraft = t;
        c->member_sc = true;
    }
    if (m->link != NULL) {
        t = s->link, s->link = m->link, m->link = t;
    }
    if (m->seed != NULL)
        s->seed = *m->seed;
    if (m->station != NULL) {
        struct cfg_station *st = s->station;
        s->station = m->station;
        m->station = st;
    }
    /* Each member runs its slower models and TM frames on its own ticks, so that a large fleet
     * does not do all its 2 s work in one tick (docs/fleet.md). */
    c->phase_ms = m->phase_ms != NULL ? (int64_t)*m->phase_ms : (int64_t)(k % 200) * 10;
    c->tm = m->tm;
    c->tc = m->tc;
    if (m->shared_port != NULL) {
        const struct cfg_shared_port *sp = find_shared(s, m->shared_port);
        c->shared_port = sp->name;
        c->tm = sp->tm;
        c->tc = sp->tc;
    }
    c->has_scid = m->scid != NULL;
    c->scid = m->scid != NULL ? (uint16_t)*m->scid : 0;
    c->apid_offset = m->apid_offset != NULL ? (uint16_t)*m->apid_offset : 0;
    if (m->initial != NULL) {
        if (s->initial == NULL) {
            s->initial = m->initial;
            m->initial = NULL;
        } else {
            int n;
            registry_models(&n);
            for (int r = 0; r < n; r++) {
                if (m->initial[r] == NULL)
                    continue;
                void *v = s->initial[r];
                s->initial[r] = m->initial[r];
                m->initial[r] = v;
            }
        }
    }
    return 0;
}

int cfg_load(struct cfg *c, const char *data_dir, const char *scenario, char *err, size_t errlen)
{
    return cfg_load_at(c, data_dir, scenario, 0, NULL, err, errlen);
}

int cfg_load_over(struct cfg *c, const char *data_dir, const char *scenario,
                  const struct cfg_overrides *ov, char *err, size_t errlen)
{
    return cfg_load_at(c, data_dir, scenario, 0, ov, err, errlen);
}

int cfg_load_member(struct cfg *c, const char *data_dir, const char *scenario, int member,
                    char *err, size_t errlen)
{
    return cfg_load_at(c, data_dir, scenario, member, NULL, err, errlen);
}

int cfg_fleet_size(const char *data_dir, const char *scenario, char *err, size_t errlen)
{
    struct cfg *c = malloc(sizeof(*c));
    if (c == NULL) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    int n = -1;
    if (cfg_load_member(c, data_dir, scenario, 0, err, errlen) == 0) {
        n = c->scen->fleet != NULL ? (int)c->scen->fleet_count : 1;
        cfg_free(c);
    }
    free(c);
    return n;
}

int cfg_load_at(struct cfg *c, const char *data_dir, const char *scenario, int member,
                const struct cfg_overrides *ov, char *err, size_t errlen)
{
    struct yl_override yo[CFG_MAX_OVERRIDES];
    memset(c, 0, sizeof(*c));
    snprintf(c->data_dir, sizeof(c->data_dir), "%s", data_dir);
    resolve_scenario(data_dir, scenario, c->scenario_path, sizeof(c->scenario_path));
    if (!file_exists(c->scenario_path)) {
        snprintf(err, errlen, "scenario '%s': no such file %s", scenario, c->scenario_path);
        return -1;
    }
    if (build_scenario_schema(c) != 0 || build_spacecraft_schema(c) != 0) {
        snprintf(err, errlen, "out of memory building configuration schemas");
        cfg_free(c);
        return -1;
    }
    if (yl_load_over(c->scenario_path, &c->scen_top, (void **)&c->scen, yo,
                     overrides_for(ov, CFG_SCENARIO, yo), err, errlen) != 0 ||
        check_scenario(c, err, errlen) != 0 || apply_member(c, member, err, errlen) != 0)
        goto fail;

    const char *sc = c->scen->spacecraft;
    /* Where the name came from: the scenario, or the member that gave its own. */
    char sc_key[48] = "spacecraft";
    if (c->member_sc)
        snprintf(sc_key, sizeof(sc_key), "fleet[%d].spacecraft", member);
    if (strchr(sc, '/') != NULL || strcmp(sc, "..") == 0 || strcmp(sc, ".") == 0) {
        yl_fail(err, errlen, c->scenario_path, sc_key,
                "expected a spacecraft name (a directory under %s/spacecraft), got '%s'", data_dir,
                sc);
        goto fail;
    }
    snprintf(c->spacecraft_dir, sizeof(c->spacecraft_dir), "%s/spacecraft/%s", data_dir, sc);
    snprintf(c->spacecraft_path, sizeof(c->spacecraft_path), "%s/spacecraft.yaml",
             c->spacecraft_dir);
    if (!file_exists(c->spacecraft_path)) {
        yl_fail(err, errlen, c->scenario_path, sc_key, "no spacecraft '%s' (%s missing)", sc,
                c->spacecraft_path);
        goto fail;
    }
    if (yl_load_over(c->spacecraft_path, &c->sc_top, (void **)&c->sc, yo,
                     overrides_for(ov, CFG_SPACECRAFT, yo), err, errlen) != 0 ||
        check_spacecraft(c, err, errlen) != 0 || check_initial(c, err, errlen) != 0)
        goto fail;
    return 0;
fail:
    note_overrides(ov, err, errlen);
    cfg_free(c);
    return -1;
}

void cfg_free(struct cfg *c)
{
    yl_free(&c->scen_top, c->scen);
    yl_free(&c->sc_top, c->sc);
    free(c->scen_initial_fields);
    free(c->scen_fields);
    free(c->member_fields);
    free(c->sc_fields);
    c->scen = NULL;
    c->sc = NULL;
    c->scen_initial_fields = c->scen_fields = c->sc_fields = c->member_fields = NULL;
}
