/* Shared TTC ports (docs/fleet.md, "Shared ports"): the checks made when a fleet is built, each
 * refusal naming the scenario file, line and field; a fleet member's spacecraft id and APID offset
 * as its telemetry and telecommands then carry them. Scenarios are written here beside the test
 * and use the shipped spacecraft data (ARTSS_DATA_DIR). */
#include "testutil.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "kernel/sim.h"
#include "tmtc/ccsds.h"
#include "tmtc/tms.h"

#define SCEN "test_fleet_share.yaml"

static const char *const head =
    "name: s\nspacecraft: artss-geo\nepoch: 2027-03-15T00:00:00Z\n"
    "initial:\n"
    "  fdm: {orbit: geo, lon_deg: 116.0, attitude: nadir, rpy_deg: [0, 0, 0],\n"
    "        wheel_rpm: [5000.0, 0.0]}\n"
    "  eps: {soc: 1.0, stowed: false, sada_hold: false}\n"
    "  payload: {operational: true, link: {enabled: false, device: /dev/null, baud: 9600,\n"
    "            parity: none, stop_bits: 1}}\n"
    "shared_ports:\n"
    "  - {name: P, tm: 127.0.0.1:0, tc: 127.0.0.1:0}\n"
    "fleet:\n";

/* Builds the fleet of head + MEMBERS: NULL with the reason in err when refused. */
static struct sim_core **build(const char *members, int *n, struct evlog *log, char *err,
                               size_t errlen)
{
    FILE *f = fopen(SCEN, "w");
    assert_non_null(f);
    fputs(head, f);
    fputs(members, f);
    fclose(f);
    return sim_fleet_build(getenv("ARTSS_DATA_DIR"), SCEN, NULL, log, n, err, errlen);
}

static void refused(const char *members, const char *const want[3])
{
    struct evlog log;
    char err[1024] = "";
    assert_int_equal(evlog_init(&log, NULL, err, sizeof(err)), 0);
    int n = 0;
    struct sim_core **f = build(members, &n, &log, err, sizeof(err));
    if (f != NULL)
        fail_msg("accepted: %s", members);
    for (int i = 0; i < 3 && want[i] != NULL; i++)
        if (strstr(err, want[i]) == NULL)
            fail_msg("'%s' not in: %s", want[i], err);
    evlog_close(&log);
}

static void test_refusals(void **st)
{
    (void)st;
    /* Two spacecraft with the link profile's spacecraft id 42 on one frame port. */
    refused("  - {name: A, link: ccsds, shared_port: P}\n"
            "  - {name: B, link: ccsds, shared_port: P}\n",
            (const char *const[]){SCEN ":", "fleet[1].spacecraft_id", "spacecraft id 42 is A's"});
    /* The same APIDs on one packet port. */
    refused("  - {name: A, shared_port: P}\n"
            "  - {name: B, shared_port: P}\n",
            (const char *const[]){SCEN ":", "fleet[1].apid_offset", "APID 100 is A's"});
    /* An offset that leaves one APID set but overlaps the other. */
    refused("  - {name: A, shared_port: P}\n"
            "  - {name: B, shared_port: P, apid_offset: 1}\n",
            (const char *const[]){"fleet[1].apid_offset", "APID 101 is A's", NULL});
    /* Two links on one stream. */
    refused("  - {name: A, link: ccsds, shared_port: P}\n"
            "  - {name: B, shared_port: P}\n",
            (const char *const[]){"fleet[1].link", "differs from A's", "in profile"});
    /* Config: a port that does not exist, ports and a shared port at once, ranges. */
    refused("  - {name: A, shared_port: Q}\n",
            (const char *const[]){"fleet[0].shared_port", "no entry 'Q'", NULL});
    refused("  - {name: A, shared_port: P, tm: 127.0.0.1:0}\n",
            (const char *const[]){"fleet[0].shared_port", "either its own", NULL});
    refused("  - {name: A, spacecraft_id: 1024}\n",
            (const char *const[]){"fleet[0].spacecraft_id", "0 to 1023", NULL});
    refused("  - {name: A, apid_offset: 1946}\n",
            (const char *const[]){"fleet[0].apid_offset", "moves APID 101 to 2047", NULL});
}

/* The id that tells a spacecraft apart is the one its units carry. */
static void test_identity_on_the_link(void **st)
{
    (void)st;
    struct evlog log;
    char err[1024] = "";
    assert_int_equal(evlog_init(&log, NULL, err, sizeof(err)), 0);
    int n = 0;
    struct sim_core **f = build("  - {name: A, shared_port: P}\n"
                                "  - {name: B, shared_port: P, apid_offset: 200}\n"
                                "  - {name: C, link: ccsds, spacecraft_id: 0x2B}\n",
                                &n, &log, err, sizeof(err));
    if (f == NULL)
        fail_msg("%s", err);
    assert_int_equal(n, 3);
    assert_int_equal(f[0]->tms->tcdb->apid, 16);
    assert_int_equal(f[1]->tms->tcdb->apid, 216);
    assert_int_equal(f[2]->tms->link.prof.scid, 0x2B);
    /* 2 s: the first minor frame of each; its packet's APID is 100 + the offset. */
    for (int t = 0; t < 201; t++)
        for (int k = 0; k < n; k++)
            sim_core_tick(f[k], &log);
    for (int k = 0; k < 2; k++) {
        const struct tms_packet *p = &f[k]->tms->ring[0];
        assert_true(f[k]->tms->next_seq >= 1);
        struct ccsds_hdr h;
        ccsds_hdr_get(p->data, &h);
        assert_int_equal(h.apid, k == 0 ? 100 : 300);
    }
    /* C's TM frames carry its own spacecraft id (bits 2-11 of the first two octets). */
    assert_true(f[2]->tms->next_fseq >= 1);
    assert_int_equal((ccsds_get16(f[2]->tms->fring[0].data) >> 4) & 0x3FF, 0x2B);
    sim_fleet_free(f, n);
    evlog_close(&log);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_refusals),
        cmocka_unit_test(test_identity_on_the_link),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
