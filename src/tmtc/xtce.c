/* XTCE 1.2 writer (see xtce.h). Element order follows the XSD sequences exactly, since a
 * validating importer rejects anything else. */
#include "tmtc/xtce.h"

#include "link/lk_pus.h"

#include <errno.h>
#include <string.h>

#include "tmtc/ccsds.h"
#include "tmtc/tc.h"
#include "tmtc/tm.h"
#include "util/xmlesc.h"

#define NS "xtce:"

static void unitset(FILE *o, const char *unit, const char *ind)
{
    if (unit[0] == '\0')
        return;
    fprintf(o, "%s<" NS "UnitSet><" NS "Unit>", ind);
    xml_escape(o, unit);
    fprintf(o, "</" NS "Unit></" NS "UnitSet>\n");
}

static void poly_calibrator(FILE *o, const double *c, int n, const char *ind)
{
    fprintf(o, "%s<" NS "DefaultCalibrator><" NS "PolynomialCalibrator>\n", ind);
    for (int k = 0; k < n; k++)
        fprintf(o, "%s  <" NS "Term coefficient=\"%.17g\" exponent=\"%d\"/>\n", ind, c[k], k);
    fprintf(o, "%s</" NS "PolynomialCalibrator></" NS "DefaultCalibrator>\n", ind);
}

static bool identity(const struct tm_calib *c)
{
    return c->kind == TM_CAL_POLY && c->n == 2 && c->poly[0] == 0.0 && c->poly[1] == 1.0;
}

static void alarm_ranges(FILE *o, const struct tm_limits *l)
{
    fprintf(o, "      <" NS "StaticAlarmRanges>\n");
    if (l->has_soft)
        fprintf(o, "        <" NS "WarningRange minInclusive=\"%.17g\" maxInclusive=\"%.17g\"/>\n",
                l->soft_lo, l->soft_hi);
    if (l->has_hard)
        fprintf(o, "        <" NS "CriticalRange minInclusive=\"%.17g\" maxInclusive=\"%.17g\"/>\n",
                l->hard_lo, l->hard_hi);
    fprintf(o, "      </" NS "StaticAlarmRanges>\n");
}

/* Limits with a context are a context alarm and no default one: outside the context XTCE's
 * default applies, which is none, as in the simulator. A state parameter compares by its raw
 * value (its states' names cannot be ordered); a calibrated one by its engineering value. */
static void alarm(FILE *o, const struct tmdb *db, const struct tm_limits *l)
{
    static const char *const ops[] = {"==", "!=", "&lt;", "&lt;=", "&gt;", "&gt;="};
    if (!l->has_soft && !l->has_hard)
        return;
    if (l->nwhen == 0) {
        fprintf(o, "      <" NS "DefaultAlarm>\n");
        alarm_ranges(o, l);
        fprintf(o, "      </" NS "DefaultAlarm>\n");
        return;
    }
    fprintf(o, "      <" NS "ContextAlarmList><" NS "ContextAlarm>\n");
    alarm_ranges(o, l);
    fprintf(o, "      <" NS "ContextMatch><" NS "ComparisonList>\n");
    for (int k = 0; k < l->nwhen; k++) {
        const struct tm_param *c = &db->p[l->when[k].param];
        fprintf(o,
                "        <" NS "Comparison parameterRef=\"%s\" useCalibratedValue=\"%s\" "
                "comparisonOperator=\"%s\" value=\"%.17g\"/>\n",
                c->name, c->cal.kind == TM_CAL_STATES ? "false" : "true", ops[l->when[k].op],
                l->when[k].value);
    }
    fprintf(o, "      </" NS "ComparisonList></" NS "ContextMatch>\n");
    fprintf(o, "      </" NS "ContextAlarm></" NS "ContextAlarmList>\n");
}

static void param_type(FILE *o, const struct tmdb *db, const struct tm_param *p)
{
    const char *enc = p->type == TM_RAW_SIGNED ? "twosComplement" : "unsigned";
    if (p->cal.kind == TM_CAL_STATES) {
        fprintf(o, "    <" NS "EnumeratedParameterType name=\"%s_T\">\n", p->name);
        unitset(o, p->unit, "      ");
        fprintf(o, "      <" NS "IntegerDataEncoding sizeInBits=\"%d\" encoding=\"%s\"/>\n",
                p->bits, enc);
        fprintf(o, "      <" NS "EnumerationList>\n");
        for (int k = 0; k < p->cal.n; k++)
            fprintf(o, "        <" NS "Enumeration value=\"%lld\" label=\"%s\"/>\n",
                    (long long)p->cal.states[k].raw, p->cal.states[k].name);
        fprintf(o, "      </" NS "EnumerationList>\n");
        fprintf(o, "    </" NS "EnumeratedParameterType>\n");
        return;
    }
    fprintf(o, "    <" NS "FloatParameterType name=\"%s_T\" sizeInBits=\"64\">\n", p->name);
    unitset(o, p->unit, "      ");
    if (p->type == TM_RAW_FLOAT32) {
        fprintf(o, "      <" NS "FloatDataEncoding sizeInBits=\"32\" encoding=\"IEEE754_1985\"");
        if (identity(&p->cal)) {
            fprintf(o, "/>\n");
        } else {
            fprintf(o, ">\n");
            poly_calibrator(o, p->cal.poly, p->cal.n, "        ");
            fprintf(o, "      </" NS "FloatDataEncoding>\n");
        }
    } else {
        fprintf(o, "      <" NS "IntegerDataEncoding sizeInBits=\"%d\" encoding=\"%s\">\n", p->bits,
                enc);
        if (p->cal.kind == TM_CAL_POLY) {
            poly_calibrator(o, p->cal.poly, p->cal.n, "        ");
        } else {
            /* extrapolate=false: outside the table the value is clamped, as tm_calib does. */
            fprintf(o, "        <" NS "DefaultCalibrator><" NS
                       "SplineCalibrator order=\"1\" extrapolate=\"false\">\n");
            for (int k = 0; k < p->cal.n; k++)
                fprintf(o, "          <" NS "SplinePoint raw=\"%.17g\" calibrated=\"%.17g\"/>\n",
                        p->cal.t_raw[k], p->cal.t_eng[k]);
            fprintf(o, "        </" NS "SplineCalibrator></" NS "DefaultCalibrator>\n");
        }
        fprintf(o, "      </" NS "IntegerDataEncoding>\n");
    }
    alarm(o, db, &p->lim);
    fprintf(o, "    </" NS "FloatParameterType>\n");
}

/* The header fields of the packet and of the frame, as unsigned integers of their widths. */
struct hdr_field {
    const char *name, *desc;
    int bits, offset; /* offset in bits from the packet start */
};
static const struct hdr_field tm_hdr[] = {
    {"CCSDS_VERSION", "Packet version number", 3, 0},
    {"CCSDS_TYPE", "Packet type (0 telemetry)", 1, 3},
    {"CCSDS_SEC_HDR", "Secondary header flag", 1, 4},
    {"CCSDS_APID", "Application process ID", 11, 5},
    {"CCSDS_SEQ_FLAGS", "Sequence flags", 2, 16},
    {"CCSDS_SEQ_COUNT", "Packet sequence count", 14, 18},
    {"CCSDS_LENGTH", "Packet data length minus 1", 16, 32},
    {"TIME_COARSE", "CUC coarse time, TAI seconds since 1958-01-01", 32, 48},
    {"TIME_FINE", "CUC fine time, 1/65536 s", 16, 80},
};
static const struct hdr_field frame_hdr[] = {
    {"FRAME_SYNC", "Minor frame sync pattern 0xFAF320", 24, TM_PKT_HDR_LEN * 8},
    {"MINOR_FRAME_ID", "Minor frame ID 0-24", 8, TM_PKT_HDR_LEN * 8 + 24},
    {"FRAME_COUNTER", "Minor frame counter", 16, TM_PKT_HDR_LEN * 8 + 32},
};
static const int uint_sizes[] = {1, 2, 3, 4, 8, 11, 14, 16, 24, 32};

static void location(FILE *o, long bits, const char *ind)
{
    fprintf(o,
            "%s  <" NS "LocationInContainerInBits referenceLocation=\"containerStart\"><" NS
            "FixedValue>%ld</" NS "FixedValue></" NS "LocationInContainerInBits>\n",
            ind, bits);
}

static void entry(FILE *o, const char *name, long bits)
{
    fprintf(o, "        <" NS "ParameterRefEntry parameterRef=\"%s\">\n", name);
    location(o, bits, "        ");
    fprintf(o, "        </" NS "ParameterRefEntry>\n");
}

static long param_bits(const struct tm_param *p)
{
    return (long)(TM_PKT_HDR_LEN + p->word) * 8 + p->bit;
}

static void restriction(FILE *o, const char *base, const char *param, const char *value)
{
    fprintf(o, "      <" NS "BaseContainer containerRef=\"%s\">\n", base);
    fprintf(o,
            "        <" NS "RestrictionCriteria><" NS
            "Comparison parameterRef=\"%s\" value=\"%s\"/></" NS "RestrictionCriteria>\n",
            param, value);
    fprintf(o, "      </" NS "BaseContainer>\n");
}

/* PUS-C report fields (docs/link.md section 5), in bits from the packet start. */
static const struct hdr_field pus_fields[] = {
    {"PUS_VERSION", "PUS version (2)", 4, 48},
    {"PUS_TIME_STATUS", "Spacecraft time reference status", 4, 52},
    {"PUS_SERVICE", "Service type", 8, 56},
    {"PUS_SUBTYPE", "Message subtype", 8, 64},
    {"PUS_COUNTER", "Message type counter", 16, 72},
    {"PUS_DEST", "Destination ID", 16, 88},
};
#define PUS_DATA_BITS (LK_PUS_TM_HDR * 8)
static const struct hdr_field pus_data[] = {
    {"REQ_PACKET_ID", "Verified request: its packet ID (version, type, flag, APID)", 16,
     PUS_DATA_BITS},
    {"REQ_SEQ_CTRL", "Verified request: its sequence flags and count", 16, PUS_DATA_BITS + 16},
    {"FAILURE_CODE", "Failure code: the TC reject reason, or 100 execution failed", 16,
     PUS_DATA_BITS + 32},
    {"PROGRESS_STEP", "Progress step", 8, PUS_DATA_BITS + 32},
    {"HK_SID", "Housekeeping structure ID", 16, PUS_DATA_BITS},
    {"EVENT_ID",
     "Event definition ID: below 32768 the TM parameter number of a limit transition; from "
     "32768, 32768 plus the model number of one of the spacecraft's own events",
     16, PUS_DATA_BITS},
    {"EVENT_FROM", "Limit level before (0 nominal 1 soft low 2 soft high 3 hard low 4 hard high)",
     8, PUS_DATA_BITS + 16},
    {"EVENT_TO", "Limit level after", 8, PUS_DATA_BITS + 24},
    {"EVENT_RAW", "Raw sample, right-aligned", 32, PUS_DATA_BITS + 32},
    {"EVENT_TEXT_LEN", "Length of the event text in octets", 8, PUS_DATA_BITS + 16},
    {"TIME_PFIELD", "P-field of the time that follows (0x1E)", 8, PUS_DATA_BITS},
};

/* An entry of a service 5 report, there only for limit events (below LK_PUS_EVENT_MODEL) or
 * only for the spacecraft's own events. */
static void event_entry(FILE *o, const char *name, long bits, bool own)
{
    fprintf(o, "        <" NS "ParameterRefEntry parameterRef=\"%s\">\n", name);
    location(o, bits, "        ");
    fprintf(o,
            "          <" NS "IncludeCondition><" NS
            "Comparison parameterRef=\"EVENT_ID\" comparisonOperator=\"%s\" "
            "value=\"%u\"/></" NS "IncludeCondition>\n        </" NS "ParameterRefEntry>\n",
            own ? "&gt;=" : "&lt;", LK_PUS_EVENT_MODEL);
}

static void pus_parameters(FILE *o)
{
    for (size_t k = 0; k < sizeof(pus_fields) / sizeof(pus_fields[0]); k++)
        fprintf(o,
                "    <" NS "Parameter name=\"%s\" parameterTypeRef=\"U%d_T\" "
                "shortDescription=\"%s\"/>\n",
                pus_fields[k].name, pus_fields[k].bits, pus_fields[k].desc);
    for (size_t k = 0; k < sizeof(pus_data) / sizeof(pus_data[0]); k++)
        fprintf(o,
                "    <" NS "Parameter name=\"%s\" parameterTypeRef=\"U%d_T\" "
                "shortDescription=\"%s\"/>\n",
                pus_data[k].name, pus_data[k].bits, pus_data[k].desc);
    fprintf(o, "    <" NS "Parameter name=\"EVENT_TEXT\" parameterTypeRef=\"EVENT_TEXT_T\" "
               "shortDescription=\"What the spacecraft's event says (its event-log text)\"/>\n");
    fprintf(o, "    <" NS "Parameter name=\"PUS_TIME\" parameterTypeRef=\"CUC_TIME_T\" "
               "shortDescription=\"Report time (TAI)\"/>\n"
               "    <" NS "Parameter name=\"TIME_REPORT\" parameterTypeRef=\"CUC_TIME_T\" "
               "shortDescription=\"On-board time of a TM[9,2]\"/>\n");
}

static void pus_entry(FILE *o, const char *name)
{
    for (size_t k = 0; k < sizeof(pus_data) / sizeof(pus_data[0]); k++)
        if (strcmp(pus_data[k].name, name) == 0)
            entry(o, name, pus_data[k].offset);
}

/* One report type: derived from PUSReport, restricted to its service and subtype. */
static void pus_report(FILE *o, const struct tmdb *tm, int service, int subtype)
{
    fprintf(o, "    <" NS "SequenceContainer name=\"PUS_%d_%d\">\n      <" NS "EntryList>\n",
            service, subtype);
    if (service == 1) {
        pus_entry(o, "REQ_PACKET_ID");
        pus_entry(o, "REQ_SEQ_CTRL");
        if (subtype % 2 == 0)
            pus_entry(o, "FAILURE_CODE");
        else if (subtype == 5)
            pus_entry(o, "PROGRESS_STEP");
    } else if (service == 3) {
        pus_entry(o, "HK_SID");
        long at = PUS_DATA_BITS + 16;
        for (int i = 0; i < tm->nparams; i++)
            if (tm->p[i].prime) {
                entry(o, tm->p[i].name, at);
                at += tm->p[i].bits;
            }
    } else if (service == 5) {
        pus_entry(o, "EVENT_ID");
        event_entry(o, "EVENT_FROM", PUS_DATA_BITS + 16, false);
        event_entry(o, "EVENT_TO", PUS_DATA_BITS + 24, false);
        event_entry(o, "EVENT_RAW", PUS_DATA_BITS + 32, false);
        event_entry(o, "EVENT_TEXT_LEN", PUS_DATA_BITS + 16, true);
        event_entry(o, "EVENT_TEXT", PUS_DATA_BITS + 24, true);
    } else if (service == 9) {
        pus_entry(o, "TIME_PFIELD");
        entry(o, "TIME_REPORT", PUS_DATA_BITS + 8);
    }
    fprintf(o,
            "      </" NS "EntryList>\n      <" NS "BaseContainer containerRef=\"PUSReport\">\n"
            "        <" NS "RestrictionCriteria><" NS "ComparisonList>\n"
            "          <" NS "Comparison parameterRef=\"PUS_SERVICE\" value=\"%d\"/>\n"
            "          <" NS "Comparison parameterRef=\"PUS_SUBTYPE\" value=\"%d\"/>\n"
            "        </" NS "ComparisonList></" NS "RestrictionCriteria>\n      </" NS
            "BaseContainer>\n    </" NS "SequenceContainer>\n",
            service, subtype);
}

static void pus_containers(FILE *o, const struct tmdb *tm, int apid)
{
    fprintf(o, "    <" NS "SequenceContainer name=\"PUSReport\" abstract=\"true\" "
               "shortDescription=\"PUS-C TM packet: primary header, PUS header with CUC "
               "time\">\n      <" NS "EntryList>\n");
    for (size_t k = 0; k < sizeof(pus_fields) / sizeof(pus_fields[0]); k++)
        entry(o, pus_fields[k].name, pus_fields[k].offset);
    entry(o, "PUS_TIME", 104);
    fprintf(o, "      </" NS "EntryList>\n");
    char v[8];
    snprintf(v, sizeof(v), "%d", apid);
    restriction(o, "CCSDSPacket", "CCSDS_APID", v);
    fprintf(o, "    </" NS "SequenceContainer>\n");
    for (int k = 0; k < LK_PUS_KINDS; k++) {
        uint8_t sv, st;
        lk_pus_kind((enum lk_pus_kind)k, &sv, &st);
        pus_report(o, tm, sv, st);
    }
}

/* APID_OFFSET: a fleet member's, added to the frame and dwell APIDs (pus_apid is already its). */
static void telemetry(FILE *o, const struct tmdb *tm, int pus_apid, unsigned apid_offset)
{
    fprintf(o, "  <" NS "TelemetryMetaData>\n    <" NS "ParameterTypeSet>\n");
    for (size_t k = 0; k < sizeof(uint_sizes) / sizeof(uint_sizes[0]); k++)
        fprintf(o,
                "    <" NS "IntegerParameterType name=\"U%d_T\" signed=\"false\"><" NS
                "IntegerDataEncoding sizeInBits=\"%d\" encoding=\"unsigned\"/></" NS
                "IntegerParameterType>\n",
                uint_sizes[k], uint_sizes[k]);
    /* The CUC as one 48-bit count of 2^-16 s from the CCSDS epoch (P-field 0x1E, implicit). */
    fprintf(o, "    <" NS "AbsoluteTimeParameterType name=\"CUC_TIME_T\" shortDescription=\"CUC "
               "4+2 octets, P-field 0x1E (not transmitted)\">\n"
               "      <" NS "Encoding scale=\"0.0000152587890625\" offset=\"0\" units=\"seconds\">"
               "<" NS "IntegerDataEncoding sizeInBits=\"48\" encoding=\"unsigned\"/></" NS
               "Encoding>\n      <" NS "ReferenceTime><" NS "Epoch>TAI</" NS "Epoch></" NS
               "ReferenceTime>\n    </" NS "AbsoluteTimeParameterType>\n");
    /* The packet error control, checked by the ground over the whole packet before it. */
    fprintf(o, "    <" NS "IntegerParameterType name=\"PEC_T\" signed=\"false\"><" NS
               "IntegerDataEncoding sizeInBits=\"16\" encoding=\"unsigned\"><" NS
               "ErrorDetectCorrect><" NS "CRC width=\"16\" reference=\"start\" "
               "bitsFromReference=\"0\"><" NS "Polynomial>1021</" NS "Polynomial><" NS
               "InitRemainder>FFFF</" NS "InitRemainder><" NS "FinalXOR>0000</" NS "FinalXOR></" NS
               "CRC></" NS "ErrorDetectCorrect></" NS "IntegerDataEncoding></" NS
               "IntegerParameterType>\n");
    /* A service 5 event's text: as many octets as EVENT_TEXT_LEN before it says. */
    if (pus_apid >= 0)
        fprintf(o,
                "    <" NS "StringParameterType name=\"EVENT_TEXT_T\"><" NS
                "StringDataEncoding encoding=\"US-ASCII\"><" NS "Variable maxSizeInBits=\"%d\"><" NS
                "DynamicValue><" NS "ParameterInstanceRef parameterRef=\"EVENT_TEXT_LEN\"/><" NS
                "LinearAdjustment slope=\"8\"/></" NS "DynamicValue></" NS "Variable></" NS
                "StringDataEncoding></" NS "StringParameterType>\n",
                LK_PUS_EVENT_TEXT_MAX * 8);
    for (int i = 0; i < tm->nparams; i++)
        param_type(o, tm, &tm->p[i]);
    fprintf(o, "    </" NS "ParameterTypeSet>\n    <" NS "ParameterSet>\n");
    fprintf(o,
            "    <" NS "Parameter name=\"PACKET_TIME\" parameterTypeRef=\"CUC_TIME_T\" "
            "shortDescription=\"Sampling time of the packet (TAI)\"/>\n"
            "    <" NS "Parameter name=\"PACKET_CRC\" parameterTypeRef=\"PEC_T\" "
            "shortDescription=\"Packet error control: CRC-16-CCITT of all octets before it\"/>\n");
    for (size_t k = 0; k < sizeof(tm_hdr) / sizeof(tm_hdr[0]); k++)
        fprintf(o,
                "    <" NS "Parameter name=\"%s\" parameterTypeRef=\"U%d_T\" "
                "shortDescription=\"%s\"/>\n",
                tm_hdr[k].name, tm_hdr[k].bits, tm_hdr[k].desc);
    for (size_t k = 0; k < sizeof(frame_hdr) / sizeof(frame_hdr[0]); k++)
        fprintf(o,
                "    <" NS "Parameter name=\"%s\" parameterTypeRef=\"U%d_T\" "
                "shortDescription=\"%s\"/>\n",
                frame_hdr[k].name, frame_hdr[k].bits, frame_hdr[k].desc);
    fprintf(o, "    <" NS "Parameter name=\"DWELL_COUNT\" parameterTypeRef=\"U8_T\" "
               "shortDescription=\"Number of dwell samples in the packet\"/>\n");
    for (int j = 1; j <= TM_DWELL_MAX; j++)
        fprintf(o,
                "    <" NS "Parameter name=\"DWELL_PARAM_%d\" parameterTypeRef=\"U16_T\" "
                "shortDescription=\"Dwell sample %d: parameter number\"/>\n"
                "    <" NS "Parameter name=\"DWELL_RAW_%d\" parameterTypeRef=\"U32_T\" "
                "shortDescription=\"Dwell sample %d: raw bits, right-aligned\"/>\n",
                j, j, j, j);
    for (int i = 0; i < tm->nparams; i++) {
        const struct tm_param *p = &tm->p[i];
        fprintf(o, "    <" NS "Parameter name=\"%s\" parameterTypeRef=\"%s_T\"", p->name, p->name);
        if (p->desc[0] != '\0') {
            fprintf(o, " shortDescription=\"");
            xml_escape(o, p->desc);
            fprintf(o, "\"");
        }
        fprintf(o, "/>\n");
    }
    if (pus_apid >= 0)
        pus_parameters(o);
    fprintf(o, "    </" NS "ParameterSet>\n    <" NS "ContainerSet>\n");

    /* One root for every packet on the link (a ground system's stream takes one root), then the
     * ARTSS packets with their CUC time and, with PUS services, the PUS reports. */
    fprintf(o, "    <" NS "SequenceContainer name=\"CCSDSPacket\" abstract=\"true\" "
               "shortDescription=\"CCSDS space packet primary header\">\n"
               "      <" NS "EntryList>\n");
    for (size_t k = 0; k < sizeof(tm_hdr) / sizeof(tm_hdr[0]); k++)
        if (tm_hdr[k].offset < CCSDS_PRIMARY_LEN * 8)
            entry(o, tm_hdr[k].name, tm_hdr[k].offset);
    fprintf(o, "      </" NS "EntryList>\n    </" NS "SequenceContainer>\n");
    fprintf(o, "    <" NS "SequenceContainer name=\"TMPacket\" abstract=\"true\" "
               "shortDescription=\"ARTSS TM space packet with CUC time\">\n"
               "      <" NS "EntryList>\n");
    for (size_t k = 0; k < sizeof(tm_hdr) / sizeof(tm_hdr[0]); k++)
        if (tm_hdr[k].offset >= CCSDS_PRIMARY_LEN * 8)
            entry(o, tm_hdr[k].name, tm_hdr[k].offset);
    entry(o, "PACKET_TIME", CCSDS_PRIMARY_LEN * 8);
    fprintf(o,
            "      </" NS "EntryList>\n      <" NS "BaseContainer containerRef=\"CCSDSPacket\"/>\n"
            "    </" NS "SequenceContainer>\n");

    fprintf(o,
            "    <" NS "SequenceContainer name=\"MinorFrame\" "
            "shortDescription=\"256-word minor frame, APID %u; prime parameters\">\n"
            "      <" NS "EntryList>\n",
            TM_APID_FRAME + apid_offset);
    for (size_t k = 0; k < sizeof(frame_hdr) / sizeof(frame_hdr[0]); k++)
        entry(o, frame_hdr[k].name, frame_hdr[k].offset);
    for (int i = 0; i < tm->nparams; i++)
        if (tm->p[i].prime)
            entry(o, tm->p[i].name, param_bits(&tm->p[i]));
    entry(o, "PACKET_CRC", (TM_PKT_FRAME_LEN - 2) * 8);
    fprintf(o, "      </" NS "EntryList>\n");
    char apid[8];
    snprintf(apid, sizeof(apid), "%u", TM_APID_FRAME + apid_offset);
    restriction(o, "TMPacket", "CCSDS_APID", apid);
    fprintf(o, "    </" NS "SequenceContainer>\n");

    /* Subcommutation: one container per minor frame ID, holding what that frame carries. */
    for (int k = 0; k < TM_MINOR_FRAMES; k++) {
        fprintf(o,
                "    <" NS "SequenceContainer name=\"MinorFrame%02d\">\n      <" NS "EntryList>\n",
                k);
        for (int i = 0; i < tm->nparams; i++)
            if (!tm->p[i].prime && tm_param_in_frame(&tm->p[i], k))
                entry(o, tm->p[i].name, param_bits(&tm->p[i]));
        fprintf(o, "      </" NS "EntryList>\n");
        char id[8];
        snprintf(id, sizeof(id), "%d", k);
        restriction(o, "MinorFrame", "MINOR_FRAME_ID", id);
        fprintf(o, "    </" NS "SequenceContainer>\n");
    }

    fprintf(o,
            "    <" NS "SequenceContainer name=\"DwellPacket\" "
            "shortDescription=\"Dwell samples, APID %u, every 0.25 s\">\n      <" NS "EntryList>\n",
            TM_APID_DWELL + apid_offset);
    entry(o, "DWELL_COUNT", TM_PKT_HDR_LEN * 8);
    for (int j = 1; j <= TM_DWELL_MAX; j++) {
        long at = (TM_PKT_HDR_LEN + 2 + (j - 1) * TM_DWELL_ENTRY) * 8;
        for (int half = 0; half < 2; half++) {
            fprintf(o, "        <" NS "ParameterRefEntry parameterRef=\"DWELL_%s_%d\">\n",
                    half ? "RAW" : "PARAM", j);
            location(o, at + half * 16, "        ");
            fprintf(o,
                    "          <" NS "IncludeCondition><" NS
                    "Comparison parameterRef=\"DWELL_COUNT\" comparisonOperator=\"&gt;=\" "
                    "value=\"%d\"/></" NS "IncludeCondition>\n",
                    j);
            fprintf(o, "        </" NS "ParameterRefEntry>\n");
        }
    }
    fprintf(o, "      </" NS "EntryList>\n");
    snprintf(apid, sizeof(apid), "%u", TM_APID_DWELL + apid_offset);
    restriction(o, "TMPacket", "CCSDS_APID", apid);
    fprintf(o, "    </" NS "SequenceContainer>\n");
    if (pus_apid >= 0)
        pus_containers(o, tm, pus_apid);
    fprintf(o, "    </" NS "ContainerSet>\n  </" NS "TelemetryMetaData>\n");
}

static void arg_type(FILE *o, const struct tc_def *c)
{
    if (c->data == TC_DATA_STATES) {
        fprintf(o, "    <" NS "EnumeratedArgumentType name=\"%s_DATA_T\">\n", c->mnemonic);
        fprintf(o, "      <" NS "IntegerDataEncoding sizeInBits=\"32\" encoding=\"unsigned\"/>\n");
        fprintf(o, "      <" NS "EnumerationList>\n");
        for (int k = 0; k < c->nstates; k++)
            fprintf(o, "        <" NS "Enumeration value=\"%lld\" label=\"%s\"/>\n",
                    (long long)c->states[k].raw, c->states[k].name);
        fprintf(o, "      </" NS "EnumerationList>\n    </" NS "EnumeratedArgumentType>\n");
        return;
    }
    fprintf(o, "    <" NS "FloatArgumentType name=\"%s_DATA_T\" sizeInBits=\"64\">\n", c->mnemonic);
    unitset(o, c->unit, "      ");
    fprintf(o, "      <" NS "IntegerDataEncoding sizeInBits=\"32\" encoding=\"unsigned\">\n");
    double poly[2] = {c->c0, c->c1};
    poly_calibrator(o, poly, 2, "        ");
    fprintf(o, "      </" NS "IntegerDataEncoding>\n");
    fprintf(o,
            "      <" NS "ValidRangeSet><" NS "ValidRange minInclusive=\"%.17g\" "
            "maxInclusive=\"%.17g\"/></" NS "ValidRangeSet>\n",
            c->min, c->max);
    fprintf(o, "    </" NS "FloatArgumentType>\n");
}

static void fixed(FILE *o, const char *name, const char *hex, int bits)
{
    fprintf(o,
            "          <" NS "FixedValueEntry name=\"%s\" binaryValue=\"%s\" "
            "sizeInBits=\"%d\"/>\n",
            name, hex, bits);
}

static const char *verify_text(const struct tc_def *c, char *buf, size_t n)
{
    switch (c->verify) {
    case TC_VERIFY_NONE:
        return "none";
    case TC_VERIFY_VALUE:
        snprintf(buf, n, "%s = %g", c->verify_param, c->verify_value);
        break;
    case TC_VERIFY_STATE:
        snprintf(buf, n, "%s = %s", c->verify_param, c->verify_state);
        break;
    case TC_VERIFY_DATA:
        snprintf(buf, n, "%s = the command's value", c->verify_param);
        break;
    case TC_VERIFY_INCREMENT:
        snprintf(buf, n, "%s increments", c->verify_param);
        break;
    }
    return buf;
}

/* A verifier for expectations a comparison can state (a number or a state). The window lets the
 * parameter come round once: 4 s (two minor frames) when prime, 52 s (a major frame) otherwise.
 * 'data' and 'increment' have no plain XTCE comparison and stay in the long description. */
static void container_verifier(FILE *o, const char *kind, const char *container, int seconds)
{
    fprintf(o,
            "        <" NS "%s><" NS "ContainerRef containerRef=\"%s\"/><" NS
            "CheckWindow timeToStopChecking=\"PT%dS\"/></" NS "%s>\n",
            kind, container, seconds, kind);
}

/* What shows that the command was accepted and executed: the telemetry it changes (a value, a
 * state, or an increment), and with PUS services the service 1 reports (docs/link.md). */
static void verifier(FILE *o, const struct tmdb *tm, const struct tc_def *c, bool pus)
{
    int k = tmdb_find(tm, c->verify_param);
    bool tm_check = k >= 0 && (c->verify == TC_VERIFY_VALUE || c->verify == TC_VERIFY_STATE ||
                               c->verify == TC_VERIFY_INCREMENT);
    if (!tm_check && !pus)
        return;
    fprintf(o, "      <" NS "VerifierSet>\n");
    if (pus)
        container_verifier(o, "AcceptedVerifier", "PUS_1_1", 4);
    if (tm_check) {
        int window = tm->p[k].prime ? 4 : 52; /* two minor frames, or a major frame and one */
        fprintf(o, "        <" NS "CompleteVerifier>");
        if (c->verify == TC_VERIFY_INCREMENT) {
            fprintf(o,
                    "<" NS "ParameterValueChange><" NS "ParameterRef parameterRef=\"%s\"/><" NS
                    "Change value=\"1\"/></" NS "ParameterValueChange>",
                    c->verify_param);
        } else {
            char value[64];
            if (c->verify == TC_VERIFY_VALUE)
                snprintf(value, sizeof(value), "%.17g", c->verify_value);
            else
                snprintf(value, sizeof(value), "%s", c->verify_state);
            fprintf(o, "<" NS "Comparison parameterRef=\"%s\" value=\"%s\"/>", c->verify_param,
                    value);
        }
        fprintf(o, "<" NS "CheckWindow timeToStopChecking=\"PT%dS\"/></" NS "CompleteVerifier>\n",
                window);
    }
    if (pus) {
        container_verifier(o, "CompleteVerifier", "PUS_1_7", 4);
        container_verifier(o, "FailedVerifier", "PUS_1_2", 4);
    }
    fprintf(o, "      </" NS "VerifierSet>\n");
}

static void command(FILE *o, const struct tmdb *tm, const struct tcdb *tc, const struct tc_def *c,
                    bool pus)
{
    fprintf(o, "    <" NS "MetaCommand name=\"%s\"", c->mnemonic);
    if (c->desc[0] != '\0') {
        fprintf(o, " shortDescription=\"");
        xml_escape(o, c->desc);
        fprintf(o, "\"");
    }
    char vb[128];
    fprintf(o,
            ">\n      <" NS "LongDescription>Target %s, handler %s. Verification in "
            "telemetry: %s.</" NS "LongDescription>\n",
            c->target, c->handler, verify_text(c, vb, sizeof(vb)));
    if (c->data != TC_DATA_NONE)
        fprintf(o,
                "      <" NS "ArgumentList><" NS "Argument name=\"DATA\" "
                "argumentTypeRef=\"%s_DATA_T\"/></" NS "ArgumentList>\n",
                c->mnemonic);
    fprintf(o, "      <" NS "CommandContainer name=\"%s_PKT\">\n        <" NS "EntryList>\n",
            c->mnemonic);
    char hex[16];
    uint16_t w0 = (uint16_t)((1u << 12) | (1u << 11) | (tc->apid & CCSDS_APID_MAX));
    snprintf(hex, sizeof(hex), "%04X", w0);
    fixed(o, "CCSDS_ID", hex, 16);
    fixed(o, "CCSDS_SEQ", "C000", 16);
    snprintf(hex, sizeof(hex), "%04X", TC_PKT_LEN - CCSDS_PRIMARY_LEN - 1);
    fixed(o, "CCSDS_LENGTH", hex, 16);
    /* With PUS services the ground asks for every service 1 report (acknowledgement flags). */
    snprintf(hex, sizeof(hex), "%02X%02X%02X%04X", (TC_PUS_VERSION << 4) | (pus ? 0xF : 0),
             TC_PUS_SERVICE, TC_PUS_SUBTYPE, TC_SOURCE_GROUND);
    fixed(o, "PUS_HEADER", hex, 40);
    snprintf(hex, sizeof(hex), "%04X", c->opcode);
    fixed(o, "OPCODE", hex, 16);
    if (c->data != TC_DATA_NONE)
        fprintf(o, "          <" NS "ArgumentRefEntry argumentRef=\"DATA\"/>\n");
    else
        fixed(o, "DATA", "00000000", 32);
    fprintf(o, "        </" NS "EntryList>\n      </" NS "CommandContainer>\n");
    if (c->critical)
        fprintf(o,
                "      <" NS "DefaultSignificance consequenceLevel=\"critical\" "
                "reasonForWarning=\"needs TC_ARM naming it at most %g s before\"/>\n",
                c->arm_window_s);
    verifier(o, tm, c, pus);
    fprintf(o, "    </" NS "MetaCommand>\n");
}

/* TC[17,1]: the test service's are-you-alive, answered by TM[17,2]. */
static void are_you_alive(FILE *o, const struct tcdb *tc)
{
    char hex[16];
    fprintf(o,
            "    <" NS "MetaCommand name=\"%s\" shortDescription=\"PUS TC[17,1] "
            "are-you-alive; answered by TM[17,2]\">\n"
            "      <" NS "CommandContainer name=\"%s_PKT\">\n        <" NS "EntryList>\n",
            TC_MNEMONIC_17_1, TC_MNEMONIC_17_1);
    snprintf(hex, sizeof(hex), "%04X", (1u << 12) | (1u << 11) | (tc->apid & CCSDS_APID_MAX));
    fixed(o, "CCSDS_ID", hex, 16);
    fixed(o, "CCSDS_SEQ", "C000", 16);
    fixed(o, "CCSDS_LENGTH", "0006", 16);
    snprintf(hex, sizeof(hex), "%02X1101%04X", (TC_PUS_VERSION << 4) | 0xF, TC_SOURCE_GROUND);
    fixed(o, "PUS_HEADER", hex, 40);
    fprintf(o, "        </" NS "EntryList>\n      </" NS "CommandContainer>\n"
               "      <" NS "VerifierSet>\n");
    container_verifier(o, "AcceptedVerifier", "PUS_1_1", 4);
    container_verifier(o, "CompleteVerifier", "PUS_17_2", 4);
    fprintf(o, "      </" NS "VerifierSet>\n    </" NS "MetaCommand>\n");
}

static void commands(FILE *o, const struct tmdb *tm, const struct tcdb *tc, bool pus)
{
    fprintf(o, "  <" NS "CommandMetaData>\n");
    bool any = false;
    for (int i = 0; i < tc->ncmds; i++)
        any = any || tc->c[i].data != TC_DATA_NONE;
    if (any) {
        fprintf(o, "    <" NS "ArgumentTypeSet>\n");
        for (int i = 0; i < tc->ncmds; i++)
            if (tc->c[i].data != TC_DATA_NONE)
                arg_type(o, &tc->c[i]);
        fprintf(o, "    </" NS "ArgumentTypeSet>\n");
    }
    fprintf(o, "    <" NS "MetaCommandSet>\n");
    for (int i = 0; i < tc->ncmds; i++)
        command(o, tm, tc, &tc->c[i], pus);
    if (pus)
        are_you_alive(o, tc);
    fprintf(o, "    </" NS "MetaCommandSet>\n  </" NS "CommandMetaData>\n");
}

static void ancillary(FILE *o, const char *name, const char *fmt, unsigned v)
{
    fprintf(o, "    <" NS "AncillaryData name=\"%s\">", name);
    fprintf(o, fmt, v);
    fprintf(o, "</" NS "AncillaryData>\n");
}

/* The link below the packets: XTCE has no transfer-frame model, so the settings a ground system
 * needs are name/value pairs (docs/ground-systems.md lists them). */
static void link_settings(FILE *o, const struct lk_profile *p, const struct xtce_member *m)
{
    fprintf(o, "  <" NS "AncillaryDataSet>\n");
    /* A fleet member: which one, and how its APIDs are moved (its id is ccsds.spacecraft_id). */
    if (m != NULL) {
        fprintf(o, "    <" NS "AncillaryData name=\"fleet.member\">%s</" NS "AncillaryData>\n",
                m->name);
        ancillary(o, "fleet.apid_offset", "%u", m->apid_offset);
    }
    fprintf(o, "    <" NS "AncillaryData name=\"link.profile\">%s</" NS "AncillaryData>\n",
            lk_kind_name(p->kind));
    fprintf(o, "    <" NS "AncillaryData name=\"packet.crc\">CRC-16-CCITT poly 0x1021 init 0xFFFF, "
               "no reflection, no final XOR, over the whole packet; last 2 octets of every TM and "
               "TC packet</" NS "AncillaryData>\n");
    fprintf(o,
            "    <" NS "AncillaryData name=\"packet.time\">CUC P-field 0x1E: 4 coarse + 2 "
            "fine octets, TAI from 1958-01-01T00:00:00, not transmitted</" NS "AncillaryData>\n");
    if (p->kind == LK_PROFILE_CCSDS) {
        ancillary(o, "ccsds.spacecraft_id", "%u", p->scid);
        ancillary(o, "ccsds.tm.frame_length", "%u", p->tm_frame_len);
        fprintf(o,
                "    <" NS "AncillaryData name=\"ccsds.tm.asm\">1ACFFC1D</" NS "AncillaryData>\n");
        ancillary(o, "ccsds.tm.ocf", "%u", p->tm_ocf);
        ancillary(o, "ccsds.tm.fecf", "%u", p->tm_fecf);
        ancillary(o, "ccsds.tm.randomise", "%u", p->tm_randomise);
        ancillary(o, "ccsds.tm.reed_solomon_depth", "%u", p->tm_rs_depth);
        ancillary(o, "ccsds.tm.vc_hk", "%u", p->vc_hk);
        ancillary(o, "ccsds.tm.vc_dwell", "%u", p->vc_dwell);
        ancillary(o, "ccsds.tm.vc_pus", "%u", p->vc_pus);
        ancillary(o, "ccsds.tm.vc_idle", "%u", p->vc_idle);
        ancillary(o, "ccsds.tc.vc", "%u", p->tc_vc);
        ancillary(o, "ccsds.tc.segment_header", "%u", p->tc_segment_header);
        ancillary(o, "ccsds.tc.fecf", "%u", p->tc_fecf);
        ancillary(o, "ccsds.tc.randomise", "%u", p->tc_randomise);
        ancillary(o, "ccsds.tc.frame_max", "%u", p->tc_frame_max);
        ancillary(o, "ccsds.tc.farm_window", "%u", p->farm_window);
    }
    fprintf(o, "  </" NS "AncillaryDataSet>\n");
}

int xtce_export(const struct tmdb *tm, const struct tcdb *tc, const struct lk_profile *link,
                const struct xtce_member *member, FILE *out, char *err, size_t errlen)
{
    fprintf(out, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    fprintf(out,
            "<!-- Generated by ARTSS from %s%s%s. The TC packet error control (CRC-16-CCITT "
            "over the whole packet, 2 bytes) must be appended by the ground system. -->\n",
            tm->path, tc != NULL ? " and " : "", tc != NULL ? tc->path : "");
    /* A fleet member's document is named by the member, so that a ground system holding the
     * documents of several spacecraft of one type keeps them apart. */
    fprintf(out,
            "<" NS "SpaceSystem xmlns:xtce=\"http://www.omg.org/spec/XTCE/20180204\" "
            "name=\"%s\">\n",
            member != NULL              ? member->name
            : tm->spacecraft[0] != '\0' ? tm->spacecraft
                                        : "ARTSS");
    if (link != NULL)
        link_settings(out, link, member);
    fprintf(out,
            "  <" NS "Header version=\"%s\" "
            "classification=\"NotClassified\" validationStatus=\"Working\"/>\n",
            ARTSS_VERSION);
    bool pus = link != NULL && link->pus && tc != NULL;
    telemetry(out, tm, pus ? tc->apid : -1, member != NULL ? member->apid_offset : 0u);
    if (tc != NULL)
        commands(out, tm, tc, pus);
    fprintf(out, "</" NS "SpaceSystem>\n");
    if (ferror(out)) {
        snprintf(err, errlen, "writing the XTCE document failed: %s", strerror(errno));
        return -1;
    }
    return 0;
}

int xtce_export_file(const struct tmdb *tm, const struct tcdb *tc, const struct lk_profile *link,
                     const struct xtce_member *member, const char *path, char *err, size_t errlen)
{
    FILE *f = fopen(path, "w");
    if (f == NULL) {
        snprintf(err, errlen, "%s: %s", path, strerror(errno));
        return -1;
    }
    int rc = xtce_export(tm, tc, link, member, f, err, errlen);
    if (fclose(f) != 0 && rc == 0) {
        snprintf(err, errlen, "%s: %s", path, strerror(errno));
        rc = -1;
    }
    return rc;
}
