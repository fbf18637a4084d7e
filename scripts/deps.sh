#!/bin/sh
# Installs the Debian packages ARTSS needs to build, run and test, and only those that are missing,
# so that `make run` and `make test` work on a fresh Debian 12 machine and cost nothing afterwards.
set -eu

# Build and run: compiler, CMake, the libraries named in the README's dependency table, lowdown
# for the man pages, and what configuring the build needs because the tests are part of it
# (cmocka, xmllint, python3).
RUNTIME="build-essential cmake pkg-config liberfa-dev libcyaml-dev libyaml-dev libreadline-dev
         libsqlite3-dev libcmocka-dev libxml2-utils libnova-dev python3 libwebsockets-dev
         libsodium-dev libfec-dev lowdown"
# Tests only: sanitizer runtimes, the formatter, Wireshark's tshark for the TM link test,
# Debian's chromium for the web console's browser tests (playwright-core drives it headless),
# groff and systemd-analyze for the install test (man pages, the unit), and file, which CPack's
# dependency scan needs for `make package`.
TESTING="clang libclang-rt-14-dev clang-format tshark chromium groff-base systemd file"

want="$RUNTIME"
[ "${1:-}" = "--test" ] && want="$RUNTIME $TESTING"

missing=""
for p in $want; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
# Node.js and npm build the console page. A machine that has them from elsewhere (a nodejs
# package that bundles npm) keeps them; otherwise Debian's nodejs and npm come in.
command -v node >/dev/null 2>&1 || missing="$missing nodejs"
command -v npm >/dev/null 2>&1 || missing="$missing npm"
[ -z "$missing" ] && exit 0

echo "deps: installing:$missing"
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
# shellcheck disable=SC2086
$SUDO apt-get install -y -qq --no-install-recommends $missing
