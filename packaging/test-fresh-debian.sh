#!/bin/sh
# Installs the Debian package on a fresh, minimal Debian 12 (debootstrap --variant=minbase, in a
# chroot: nothing of this machine's libraries) with `dpkg -i` and `apt-get -f install`, as a user
# would, and uses it: the dependencies the package declares must be enough. Used by .ci/run.
#   packaging/test-fresh-debian.sh build/artss_VERSION-1_ARCH.deb
#   packaging/test-fresh-debian.sh --prepare    (only the pristine system, e.g. ahead of time)
# The pristine system is kept in $ARTSS_BOOKWORM (default /var/tmp/artss-bookworm) and copied for
# each run, so a second run does not download it again. Needs root.
set -eu
base=${ARTSS_BOOKWORM:-/var/tmp/artss-bookworm}
# The mirror this machine's apt uses, else Debian's own.
mirror=$(sed -n 's/^URIs: *\([^ ]*\).*/\1/p' /etc/apt/sources.list.d/debian.sources 2>/dev/null |
         head -n 1)
mirror=${mirror:-http://deb.debian.org/debian}
passed=0
ok() { passed=$((passed + 1)); echo "PASS  $*"; }
fail() { echo "FAIL  $*"; echo "fresh-debian: $passed passed, 1 failed"; exit 1; }

if [ ! -x "$base/usr/bin/apt-get" ]; then
    command -v debootstrap >/dev/null ||
        apt-get -o DPkg::Lock::Timeout=600 install -y -qq --no-install-recommends debootstrap
    rm -rf "$base.new"
    debootstrap --variant=minbase bookworm "$base.new" "$mirror" >"$base.log" 2>&1 ||
        { tail -20 "$base.log"; fail "debootstrap bookworm from $mirror"; }
    mv "$base.new" "$base"
fi
[ "$1" = --prepare ] && exit 0
deb=$(realpath "$1")
root=$(mktemp -d /var/tmp/artss-fresh.XXXXXX)
trap 'rm -rf "$root"' EXIT
cp -a "$base/." "$root/"
cp "$deb" "$root/tmp/"
in_root() { chroot "$root" /usr/bin/env -i PATH=/usr/sbin:/usr/bin:/sbin:/bin HOME=/root \
                DEBIAN_FRONTEND=noninteractive LC_ALL=C.UTF-8 /bin/sh -c "$1"; }
name=$(basename "$deb")

# dpkg alone stops at the missing libraries; apt-get -f install brings them and configures it.
in_root "dpkg -i /tmp/$name" >/dev/null 2>&1 && fail "dpkg -i succeeded without the dependencies"
in_root "apt-get update -qq && apt-get -f install -y -qq --no-install-recommends" \
    >"$root/apt.log" 2>&1 || { tail -20 "$root/apt.log"; fail "apt-get -f install"; }
in_root "dpkg-query -W -f='\${Status}' artss" | grep -q "install ok installed" ||
    fail "artss is not installed"
ok "dpkg -i $name, then apt-get -f install pulled its dependencies"

in_root "getent passwd artss" | grep -q ':/var/lib/artss:' || fail "no system user artss"
ok "the system user artss exists"
for f in /usr/lib/systemd/system/artss@.service /usr/share/man/man1/artss.1.gz \
         /usr/share/doc/artss/copyright /usr/share/artss/web/index.html; do
    in_root "test -f $f" || fail "$f missing"
done
ok "unit, man page, copyright and console page installed"

in_root "cd /tmp && artss --check" | grep -q "^configuration ok" || fail "artss --check"
for p in artss artss-cli artss-tmdump artss-tcsend artss-xpdsim; do
    in_root "$p --version" | grep -q "^$p " || fail "$p --version"
done
ok "artss --check, and every program runs (its libraries are there)"

in_root "cd /tmp && printf '+1 tc TC_NOOP\nexpect TC.ACC_COUNT == 1 within 5\n' >noop.evt &&
         artss run --events noop.evt" | grep -q "1 checks, 1 passed, 0 failed" ||
    fail "artss run on a short procedure"
ok "artss run on a short procedure"

in_root "apt-get install -y -qq --no-install-recommends libxml2-utils" >/dev/null 2>&1 ||
    fail "installing xmllint"
in_root "cd /tmp && artss export xtce -o geo.xml &&
         XML_CATALOG_FILES=/usr/share/artss/data/xtce/catalog.xml xmllint --nonet --noout \
             --schema /usr/share/artss/data/xtce/xtce-1.2.xsd geo.xml" 2>&1 |
    grep -q "geo.xml validates" || fail "the XTCE export does not validate offline"
ok "artss export xtce validates offline (docs/xtce-validation.md)"

in_root "apt-get remove -y -qq artss" >/dev/null 2>&1 || fail "apt-get remove artss"
in_root "test ! -e /usr/bin/artss && getent passwd artss >/dev/null" ||
    fail "remove left the program or took the user"
ok "apt-get remove artss: programs gone, user kept"
echo "fresh-debian: $passed passed, 0 failed"
