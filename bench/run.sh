#!/bin/sh
# Runs every benchmark against the build in $1 (default build/) and prints their figures.
# `make bench` calls this; the numbers measured on the project's machine are in bench/README.md.
set -eu
BUILD=${1:-build}
for b in "$BUILD"/bench/bench_*; do
    [ -x "$b" ] || continue
    echo "== $(basename "$b")"
    "$b"
done
echo "== bench_campaign"
python3 "$(dirname "$0")/bench_campaign.py" "$BUILD"
echo "== bench_rec"
python3 "$(dirname "$0")/bench_rec.py" "$BUILD"
echo "== bench_link"
python3 "$(dirname "$0")/bench_link.py" "$BUILD" 10 10
echo "== bench_console"
ARTSS_BIN="$BUILD/artss" node "$(dirname "$0")/bench_console.mjs"
echo "== bench_feed"
ARTSS_BIN="$BUILD/artss" node "$(dirname "$0")/bench_feed.mjs" 1000 60
echo "== bench_leop"
python3 "$(dirname "$0")/bench_leop.py" "$BUILD" 3
