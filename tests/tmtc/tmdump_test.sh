#!/bin/sh
# artss-tmdump end to end: decodes a clean stream written by the real formatter, then one with a
# missing and a corrupted packet, and must report exactly those.
#   tmdump_test.sh MKSTREAM TMDUMP DATA_DIR WORK_DIR
set -eu
MK=$1 DUMP=$2 DATA=$3 WORK=$4
TM=$DATA/spacecraft/artss-geo/tm.yaml
mkdir -p "$WORK" && cd "$WORK"
fail() { echo "FAIL: $*"; exit 1; }

"$MK" "$TM" clean.bin 60
"$DUMP" --spacecraft artss-geo --file clean.bin > clean.txt || fail "clean stream: exit $?"
grep -q "summary: 60 packets (60 frames, 0 dwell), 2 complete major frames, 0 bad, 0 gaps" clean.txt ||
    fail "clean summary: $(tail -1 clean.txt)"
# FDM.ROLL was 10 counts of 0.0054931640625 deg; SMA 42164.5 km is exact in float32.
[ "$(grep -c 'FDM_ROLL  *0.0549316406 deg' clean.txt)" = 60 ] || fail "FDM_ROLL not in all 60 frames"
[ "$(grep -c 'FDM_SMA  *42164.5 km' clean.txt)" = 12 ] || fail "FDM_SMA not in 12 of 60 frames"
grep -q "minor frame 24 counter 24" clean.txt || fail "frame 24 missing"
"$DUMP" --spacecraft artss-geo --file clean.bin --major > major.txt
[ "$(grep -c '^major frame' major.txt)" = 2 ] || fail "--major: expected 2 major frames"
[ "$(grep -c 'FDM_SMA' major.txt)" = 10 ] || fail "--major: FDM_SMA 5 times per major frame"

# Packet 30 left out, packet 40 with a flipped bit: it is the 40th in the file (offset 39*270).
"$MK" "$TM" bad.bin 60 --gap 30 --corrupt 40
set +e
"$DUMP" --spacecraft artss-geo --file bad.bin --quiet > bad.txt
rc=$?
set -e
[ $rc = 1 ] || fail "damaged stream: exit $rc, expected 1"
grep -q "GAP at byte 8100: frame counter 31, expected 30 (1 minor frames missing)" bad.txt ||
    fail "gap not reported: $(cat bad.txt)"
grep -q "GAP at byte 8100: APID 100 sequence count 31, expected 30 (1 packets missing)" bad.txt ||
    fail "sequence gap not reported"
grep -q "BAD at byte 10530: bad CRC" bad.txt || fail "corrupted packet not reported: $(cat bad.txt)"
grep -q "frame counter 41, expected 40" bad.txt || fail "frame lost to corruption not counted"
grep -q "58 packets (58 frames, 0 dwell), 1 complete major frames, 1 bad, 4 gaps (2 minor frames missing)" bad.txt ||
    fail "damaged summary: $(tail -1 bad.txt)"

# Dwell packets interleaved.
"$MK" "$TM" dwell.bin 5 --dwell
"$DUMP" --spacecraft artss-geo --file dwell.bin > dwell.txt || fail "dwell stream: exit $?"
[ "$(grep -c '^dwell at' dwell.txt)" = 5 ] || fail "expected 5 dwell packets"
grep -q "10 packets (5 frames, 5 dwell)" dwell.txt || fail "dwell summary: $(tail -1 dwell.txt)"

# Garbage before the first packet is skipped and reported once.
printf 'garbage!' > junk.bin && cat clean.bin >> junk.bin
set +e
"$DUMP" --spacecraft artss-geo --file junk.bin --quiet > junk.txt
rc=$?
set -e
[ $rc = 1 ] || fail "garbage: exit $rc, expected 1"
grep -q "60 packets (60 frames, 0 dwell), 2 complete major frames, 0 bad, 0 gaps (0 minor frames missing), 8 bytes skipped" junk.txt ||
    fail "garbage: $(tail -1 junk.txt)"
[ "$(grep -c '^BAD' junk.txt)" = 1 ] || fail "garbage reported more than once"
"$DUMP" --help | grep -q -- "--export-xtce" || fail "--help"
echo "artss-tmdump: all checks passed"
