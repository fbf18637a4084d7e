#!/bin/sh
# Smoke test of the artss-cli program: --help lists every flag with its default, and a command
# against a port where nothing listens exits 2 with the reason on stderr.
# usage: cli_smoke.sh PATH/TO/artss-cli
set -u
cli="$1"
fail() { echo "FAIL: $*" >&2; exit 1; }

help=$("$cli" --help) || fail "--help exited $?"
for want in "--host H" "default 127.0.0.1" "--port P" "default 5100" "--timeout S" "default 5," \
            "--count N" "--help" "ARTSS_CONTROL"; do
    case "$help" in *"$want"*) ;; *) fail "--help lacks '$want'" ;; esac
done

# Port 1 on the loopback: nothing listens there (it is privileged and unused).
err=$("$cli" --port 1 --timeout 2 status 2>&1 >/dev/null)
rc=$?
[ "$rc" -eq 2 ] || fail "status against a closed port exited $rc, expected 2"
case "$err" in *"cannot connect to 127.0.0.1:1"*) ;; *) fail "unexpected message: $err" ;; esac

# ARTSS_CONTROL is honoured: the message names its host and port.
err=$(ARTSS_CONTROL=127.0.0.1:2 "$cli" --timeout 2 status 2>&1 >/dev/null)
case "$err" in *"127.0.0.1:2"*) ;; *) fail "ARTSS_CONTROL ignored: $err" ;; esac

# A syntax error is refused locally (exit 1) before any connection is tried.
err=$("$cli" --port 1 speed fast 2>&1 >/dev/null)
rc=$?
[ "$rc" -eq 1 ] || fail "speed fast exited $rc, expected 1"
[ "$err" = "error: speed: expected a number from 0.1 to 100 or 'max', got 'fast'" ] ||
    fail "unexpected message: $err"
echo "cli_smoke: ok"
