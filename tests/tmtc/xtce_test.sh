#!/bin/sh
# The XTCE export validates against the XTCE 1.2 schema (xmllint, no network: the XML namespace
# schema it imports comes from the catalog in DATA_DIR/xtce), for the shipped databases and for a
# test database with every encoding, calibration and data word kind.
#   xtce_test.sh TMDUMP DATA_DIR OUT_DIR
set -eu
DUMP=$1 DATA=$2 OUT=$3
HERE=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$OUT"
fail() { echo "FAIL: $*"; exit 1; }
validate() {
    XML_CATALOG_FILES=$DATA/xtce/catalog.xml xmllint --nonet --noout --schema "$DATA/xtce/xtce-1.2.xsd" "$1"
}

ARTSS_DATA_DIR=$DATA "$DUMP" --spacecraft artss-geo --export-xtce "$OUT/artss-geo.xml"
validate "$OUT/artss-geo.xml"
# The validator does judge: an element the schema does not know is refused.
sed 's/xtce:TelemetryMetaData>/xtce:TelemetryMetaDatum>/g' "$OUT/artss-geo.xml" >"$OUT/broken.xml"
if validate "$OUT/broken.xml" 2>"$OUT/broken.err"; then fail "an invalid document validated"; fi
grep -q "fails to validate" "$OUT/broken.err" || fail "not refused by the schema"
grep -q "TelemetryMetaDatum" "$OUT/broken.err" || fail "the refusal does not name the bad element"
for name in FDM_ROLL FDM_SMA TC_LAST_REJECT MinorFrame MinorFrame24 DwellPacket TC_ARM TC_CNT_RESET; do
    grep -q "name=\"$name\"" "$OUT/artss-geo.xml" || fail "$name missing"
done
grep -q 'consequenceLevel="critical"' "$OUT/artss-geo.xml" || fail "no critical command"
grep -q '<xtce:ParameterValueChange><xtce:ParameterRef parameterRef="TC_ACC_COUNT"/>' \
    "$OUT/artss-geo.xml" || fail "increment verifier of TC_NOOP"
grep -q '<xtce:AbsoluteTimeParameterType name="CUC_TIME_T"' "$OUT/artss-geo.xml" || fail "CUC time type"
grep -q '<xtce:CRC width="16"' "$OUT/artss-geo.xml" || fail "packet CRC as error detection"

# The standard link with PUS services: link settings, PUS report containers, service 1 verifiers.
ARTSS_DATA_DIR=$DATA "$DUMP" --spacecraft artss-geo --link ccsds --export-xtce "$OUT/ccsds.xml"
validate "$OUT/ccsds.xml"
for name in PUSReport PUS_1_1 PUS_1_2 PUS_1_7 PUS_1_8 PUS_3_25 PUS_5_2 PUS_9_2 PUS_17_2 \
    PUS_ARE_YOU_ALIVE ccsds.tm.frame_length ccsds.tc.farm_window; do
    grep -q "name=\"$name\"" "$OUT/ccsds.xml" || fail "$name missing from the ccsds export"
done
grep -q '<xtce:AcceptedVerifier><xtce:ContainerRef containerRef="PUS_1_1"/>' "$OUT/ccsds.xml" ||
    fail "service 1 acceptance verifier"

"$DUMP" --db "$HERE/xtce-db" --export-xtce "$OUT/kinds.xml"
validate "$OUT/kinds.xml"
grep -q '<xtce:SplineCalibrator' "$OUT/kinds.xml" || fail "table calibration not exported"
grep -q 'exponent="2"' "$OUT/kinds.xml" || fail "second-degree term missing"
grep -q 'encoding="IEEE754_1985"' "$OUT/kinds.xml" || fail "float32 encoding missing"
grep -q '<xtce:EnumeratedArgumentType name="SWITCH_SET_DATA_T">' "$OUT/kinds.xml" || fail "enum argument"
grep -q 'binaryValue="1BE8"' "$OUT/kinds.xml" || fail "TC header for APID 1000 (0x1BE8)"
# SWITCH is word 12 bit 3: bit (12 + 12) * 8 + 3 = 195 from the packet start.
grep -A1 'parameterRef="SWITCH"' "$OUT/kinds.xml" | grep -q '<xtce:FixedValue>195<' || fail "SWITCH position"
grep -A1 '<xtce:CompleteVerifier>' "$OUT/kinds.xml" | grep -q 'parameterRef="SWITCH" value="ON"' || fail "verifier"
grep -q 'timeToStopChecking="PT52S"' "$OUT/kinds.xml" || fail "subcommutated verifier window"
echo "XTCE exports validate"
