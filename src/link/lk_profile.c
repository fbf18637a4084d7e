/* link.yaml: schema, defaults and checks (see lk_profile.h). */
#include "link/lk_profile.h"

#include <stdio.h>
#include <string.h>
#include <sys/stat.h>

#include "config/yamlload.h"
#include "link/lk_rs.h"

/* Every field optional: pointers, so that "absent" (keep the default) differs from 0. */
struct y_tm {
    int64_t *frame_length;
    int *ocf, *fecf, *randomise;
    int64_t *vc_hk, *vc_dwell, *vc_pus, *vc_idle, *idle_ms, *rs_depth;
};
struct y_tc {
    int64_t *vc, *frame_max, *window;
    int *segment_header, *fecf, *randomise;
};
struct y_pus {
    int64_t *time_report_frames;
};
struct y_link {
    int kind;
    int *pus;
    struct y_pus *pus_opts;
    int64_t *scid;
    struct y_tm *tm;
    struct y_tc *tc;
};

static const cyaml_strval_t y_kinds[] = {{"packet", LK_PROFILE_PACKET},
                                         {"ccsds", LK_PROFILE_CCSDS}};
static const cyaml_strval_t y_bools[] = {{"false", 0}, {"true", 1}, {"no", 0}, {"yes", 1}};

#define Y_BOOL(key, type, member)                                                                  \
    CYAML_FIELD_ENUM_PTR(key, CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL | CYAML_FLAG_STRICT, type,  \
                         member, y_bools, CYAML_ARRAY_LEN(y_bools))
#define Y_INT(key, type, member)                                                                   \
    CYAML_FIELD_INT_PTR(key, CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL, type, member)

static const cyaml_schema_field_t y_tm_fields[] = {
    Y_INT("frame_length", struct y_tm, frame_length),
    Y_BOOL("ocf", struct y_tm, ocf),
    Y_BOOL("fecf", struct y_tm, fecf),
    Y_BOOL("randomise", struct y_tm, randomise),
    Y_INT("vc_hk", struct y_tm, vc_hk),
    Y_INT("vc_dwell", struct y_tm, vc_dwell),
    Y_INT("vc_pus", struct y_tm, vc_pus),
    Y_INT("vc_idle", struct y_tm, vc_idle),
    Y_INT("idle_frame_ms", struct y_tm, idle_ms),
    Y_INT("reed_solomon", struct y_tm, rs_depth),
    CYAML_FIELD_END,
};
static const cyaml_schema_field_t y_tc_fields[] = {
    Y_INT("vc", struct y_tc, vc),
    Y_INT("frame_max", struct y_tc, frame_max),
    Y_INT("window", struct y_tc, window),
    Y_BOOL("segment_header", struct y_tc, segment_header),
    Y_BOOL("fecf", struct y_tc, fecf),
    Y_BOOL("randomise", struct y_tc, randomise),
    CYAML_FIELD_END,
};
static const cyaml_schema_field_t y_pus_fields[] = {
    Y_INT("time_report_frames", struct y_pus, time_report_frames),
    CYAML_FIELD_END,
};
static const cyaml_schema_field_t y_link_fields[] = {
    Y_BOOL("pus", struct y_link, pus),
    CYAML_FIELD_MAPPING_PTR("pus_services", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL, struct y_link,
                            pus_opts, y_pus_fields),
    CYAML_FIELD_ENUM("profile", CYAML_FLAG_STRICT, struct y_link, kind, y_kinds,
                     CYAML_ARRAY_LEN(y_kinds)),
    Y_INT("spacecraft_id", struct y_link, scid),
    CYAML_FIELD_MAPPING_PTR("tm", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL, struct y_link, tm,
                            y_tm_fields),
    CYAML_FIELD_MAPPING_PTR("tc", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL, struct y_link, tc,
                            y_tc_fields),
    CYAML_FIELD_END,
};
static const cyaml_schema_value_t y_link_schema = {
    CYAML_VALUE_MAPPING(CYAML_FLAG_POINTER, struct y_link, y_link_fields),
};

void lk_profile_default(struct lk_profile *p)
{
    memset(p, 0, sizeof(*p));
    p->kind = LK_PROFILE_PACKET;
    p->tm_frame_len = 1115; /* a common choice: 5 RS(255,223) codewords' worth less the ASM */
    p->tm_ocf = p->tm_fecf = true;
    p->vc_hk = 0;
    p->vc_dwell = 1;
    p->vc_pus = 2;
    p->vc_idle = 7;
    p->idle_ms = 1000;
    p->tc_segment_header = p->tc_fecf = true;
    p->tc_frame_max = LK_TCF_MAX;
    p->farm_window = 10;
    p->pus_time_every = 8; /* 16 s */
}

/* Takes an optional integer: absent keeps *dst, present must lie in lo..hi. */
static int opt_int(const char *path, const char *key, const int64_t *v, int64_t lo, int64_t hi,
                   uint16_t *dst, char *err, size_t errlen)
{
    if (v == NULL)
        return 0;
    if (*v < lo || *v > hi)
        return yl_fail(err, errlen, path, key, "%lld is outside %lld..%lld", (long long)*v,
                       (long long)lo, (long long)hi);
    *dst = (uint16_t)*v;
    return 0;
}

static void opt_bool(const int *v, bool *dst)
{
    if (v != NULL)
        *dst = *v != 0;
}

static int convert(const char *path, const struct y_link *y, struct lk_profile *p, char *err,
                   size_t errlen)
{
    p->kind = (enum lk_kind)y->kind;
    uint16_t v[9] = {0,          p->tm_frame_len, p->vc_hk,        p->vc_dwell,
                     p->vc_idle, p->tc_vc,        p->tc_frame_max, p->farm_window,
                     0};
    if (opt_int(path, "spacecraft_id", y->scid, 0, 1023, &v[0], err, errlen) != 0 ||
        (y->pus_opts != NULL &&
         opt_int(path, "pus_services.time_report_frames", y->pus_opts->time_report_frames, 1, 1000,
                 &p->pus_time_every, err, errlen) != 0))
        return -1;
    opt_bool(y->pus, &p->pus);
    const struct y_tm *tm = y->tm;
    const struct y_tc *tc = y->tc;
    if (tm != NULL && (opt_int(path, "tm.frame_length", tm->frame_length, LK_TMF_MIN, LK_TMF_MAX,
                               &v[1], err, errlen) != 0 ||
                       opt_int(path, "tm.vc_hk", tm->vc_hk, 0, 7, &v[2], err, errlen) != 0 ||
                       opt_int(path, "tm.vc_dwell", tm->vc_dwell, 0, 7, &v[3], err, errlen) != 0 ||
                       opt_int(path, "tm.vc_idle", tm->vc_idle, 0, 7, &v[4], err, errlen) != 0 ||
                       opt_int(path, "tm.vc_pus", tm->vc_pus, 0, 7, &v[8], err, errlen) != 0 ||
                       opt_int(path, "tm.idle_frame_ms", tm->idle_ms, 250, 60000, &p->idle_ms, err,
                               errlen) != 0 ||
                       opt_int(path, "tm.reed_solomon", tm->rs_depth, 0, LK_RS_DEPTH_MAX,
                               &p->tm_rs_depth, err, errlen) != 0))
        return -1;
    if (p->tm_rs_depth != 0 && !lk_rs_depth_ok(p->tm_rs_depth))
        return yl_fail(err, errlen, path, "tm.reed_solomon",
                       "interleaving depth %u: 131.0-B allows 1 to 5 or 8 (0: no code)",
                       p->tm_rs_depth);
    if (p->tm_rs_depth != 0 && v[1] != LK_RS_K * p->tm_rs_depth)
        return yl_fail(err, errlen, path, "tm.frame_length",
                       "%u octets with Reed-Solomon depth %u: the frame must be 223 x %u = %u "
                       "octets (virtual fill is not supported)",
                       v[1], p->tm_rs_depth, p->tm_rs_depth, LK_RS_K * p->tm_rs_depth);
    if (p->idle_ms % 250 != 0)
        return yl_fail(err, errlen, path, "tm.idle_frame_ms",
                       "%u: a multiple of 250 (the subsystem tick) is needed", p->idle_ms);
    if (tc != NULL &&
        (opt_int(path, "tc.vc", tc->vc, 0, 63, &v[5], err, errlen) != 0 ||
         opt_int(path, "tc.frame_max", tc->frame_max, 32, LK_TCF_MAX, &v[6], err, errlen) != 0 ||
         opt_int(path, "tc.window", tc->window, 2, 254, &v[7], err, errlen) != 0))
        return -1;
    p->scid = v[0];
    p->tm_frame_len = v[1];
    p->vc_hk = (uint8_t)v[2];
    p->vc_dwell = (uint8_t)v[3];
    p->vc_idle = (uint8_t)v[4];
    p->tc_vc = (uint8_t)v[5];
    p->tc_frame_max = v[6];
    p->farm_window = (uint8_t)v[7];
    p->vc_pus = (uint8_t)v[8];
    if (tm != NULL) {
        opt_bool(tm->ocf, &p->tm_ocf);
        opt_bool(tm->fecf, &p->tm_fecf);
        opt_bool(tm->randomise, &p->tm_randomise);
    }
    if (tc != NULL) {
        opt_bool(tc->segment_header, &p->tc_segment_header);
        opt_bool(tc->fecf, &p->tc_fecf);
        opt_bool(tc->randomise, &p->tc_randomise);
    }
    if (p->farm_window % 2 != 0)
        return yl_fail(err, errlen, path, "tc.window",
                       "%u: the FARM-1 window must be even (232.1-B)", p->farm_window);
    if (p->vc_idle == p->vc_hk || p->vc_idle == p->vc_dwell || p->vc_idle == p->vc_pus)
        return yl_fail(err, errlen, path, "tm.vc_idle",
                       "virtual channel %u also carries packets; idle frames need their own",
                       p->vc_idle);
    return 0;
}

int lk_profile_load(const char *dir, const char *variant, struct lk_profile *p, char *err,
                    size_t errlen)
{
    lk_profile_default(p);
    bool named = variant != NULL && variant[0] != '\0';
    if (named) {
        for (const char *c = variant; *c; c++)
            if (!((*c >= 'a' && *c <= 'z') || (*c >= '0' && *c <= '9') || *c == '-' || *c == '_') ||
                c - variant >= LK_VARIANT_MAX) {
                snprintf(err, errlen, "link variant '%s': use at most %d of a-z 0-9 - _", variant,
                         LK_VARIANT_MAX);
                return -1;
            }
        snprintf(p->path, sizeof(p->path), "%s/link-%s.yaml", dir, variant);
    } else {
        snprintf(p->path, sizeof(p->path), "%s/link.yaml", dir);
    }
    struct stat st;
    if (stat(p->path, &st) != 0) {
        if (named) {
            snprintf(err, errlen, "%s: no such link profile", p->path);
            return -1;
        }
        p->path[0] = '\0';
        return 0;
    }
    struct y_link *y = NULL;
    if (yl_load(p->path, &y_link_schema, (void **)&y, err, errlen) != 0)
        return -1;
    int rc = convert(p->path, y, p, err, errlen);
    yl_free(&y_link_schema, y);
    return rc;
}

size_t lk_profile_tm_data_len(const struct lk_profile *p)
{
    return (size_t)p->tm_frame_len - 6u - (p->tm_ocf ? 4u : 0u) - (p->tm_fecf ? 2u : 0u);
}

const char *lk_kind_name(enum lk_kind k)
{
    return k == LK_PROFILE_CCSDS ? "ccsds" : "packet";
}
