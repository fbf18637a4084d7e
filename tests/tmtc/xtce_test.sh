#!/bin/sh
# The XTCE export of the shipped databases validates against the XTCE 1.2 schema (xmllint, no
# network: the XML namespace schema it imports comes from a local catalog).
#   xtce_test.sh TMDUMP DATA_DIR XSD OUT
set -eu
DUMP=$1 DATA=$2 XSD=$3 OUT=$4
HERE=$(cd "$(dirname "$0")" && pwd)
ARTSS_DATA_DIR=$DATA "$DUMP" --spacecraft artss-geo --export-xtce "$OUT"
XML_CATALOG_FILES=$HERE/catalog.xml xmllint --nonet --noout --schema "$XSD" "$OUT"
# What an importer needs is there: every parameter and command, the frame containers.
for name in FDM_ROLL FDM_SMA TC_LAST_REJECT MinorFrame MinorFrame24 DwellPacket TC_ARM TC_CNT_RESET; do
    grep -q "name=\"$name\"" "$OUT" || { echo "FAIL: $name missing from $OUT"; exit 1; }
done
grep -q 'consequenceLevel="critical"' "$OUT" || { echo "FAIL: no critical command"; exit 1; }
echo "XTCE export validates"
