#!/usr/bin/env bash
# The installed inertc: `cmake --install` into a prefix, and the Debian package that
# `cpack -G DEB` builds, each run on the shipped deck and asked for its man page.
#
# The package is installed for real (apt-get install ./inertc_*.deb, which must find every
# dependency dpkg-shlibdeps wrote) when this runs as root under CI=true, as .ci/run does on its
# own machine, and removed again afterwards. Elsewhere (a developer's machine, shared with other
# work) apt-get only simulates the installation, which still checks that the dependencies
# resolve, and the package's files are unpacked into a scratch directory and run from there.
#
# Usage: test_install.sh BUILD_DIR
set -euo pipefail
build=$(cd "$1" && pwd)
source=$(cd "$(dirname "$0")/../.." && pwd)
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
export SOURCE_DATE_EPOCH=0

fail() { echo "FAIL: $*" >&2; exit 1; }

# An installed inertc (in $1/bin) adjusts the installed Arizona deck ($2) and prints its listing.
check_adjusts() {
  local bin=$1 deck=$2
  [ -f "$deck" ] || fail "no shipped deck at $deck"
  "$bin/inertc" "$deck" > "$scratch/listing.txt" || fail "$bin/inertc $deck exited $?"
  grep -q "ADJUSTED POSITIONS" "$scratch/listing.txt" || fail "no section 6 in the listing"
  grep -q "ACCEPTED: THE VARIANCE OF UNIT WEIGHT" "$scratch/listing.txt" \
    || fail "the chi-square test of the shipped deck is not accepted"
  "$bin/inertc-sim" --seed 7 > "$scratch/sim.dat" || fail "$bin/inertc-sim exited $?"
  "$bin/inertc" --check "$scratch/sim.dat" > /dev/null || fail "the simulated deck does not check"
}

# man renders a page (by name from MANPATH, or a file with -l) with the text $1 in it.
check_man() {
  local expected=$1
  shift
  MANWIDTH=80 man -P cat "$@" > "$scratch/man.txt" 2> "$scratch/man.err" || fail "man $* exited $?"
  [ ! -s "$scratch/man.err" ] || echo "(man $* said: $(cat "$scratch/man.err"))"
  grep -q "$expected" "$scratch/man.txt" || fail "man $*: no \"$expected\" in the page"
  head -n 4 "$scratch/man.txt"
}

echo "== groff -ww: the man pages have no mistakes groff can see"
for page in "$source"/docs/man/*.[15]; do
  LC_ALL=C.UTF-8 groff -ww -z -man -Tutf8 "$page" > "$scratch/groff.txt" 2>&1 \
    || fail "groff failed on $page"
  [ ! -s "$scratch/groff.txt" ] || fail "groff warns on $page: $(cat "$scratch/groff.txt")"
done

echo "== cmake --install into a prefix"
prefix="$scratch/prefix"
cmake --install "$build" --prefix "$prefix" > /dev/null
for f in bin/inertc bin/inertc-sim share/man/man1/inertc.1 share/man/man1/inertc-sim.1 \
         share/man/man5/inertc-deck.5 share/doc/inertc/README.md \
         share/doc/inertc/data/DECK-FORMAT.md share/doc/inertc/copyright \
         share/doc/inertc/LICENSE share/inertc/arizona.dat; do
  [ -e "$prefix/$f" ] || fail "cmake --install left out $f"
done
check_adjusts "$prefix/bin" "$prefix/share/inertc/arizona.dat"
MANPATH="$prefix/share/man" check_man "least squares adjustment" inertc
MANPATH="$prefix/share/man" check_man "80-column card images" 5 inertc-deck
MANPATH="$prefix/share/man" check_man "simulated decks" inertc-sim

echo "== cpack -G DEB"
(cd "$scratch" && cpack -G DEB --config "$build/CPackConfig.cmake" -B "$scratch/package" \
  > "$scratch/cpack.log" 2>&1) || { cat "$scratch/cpack.log" >&2; fail "cpack"; }
deb=$(ls "$scratch"/package/inertc_*.deb)
depends=$(dpkg-deb -f "$deb" Depends)
echo "Depends: $depends"
for lib in libcholmod libgeographiclib libfmt libgomp libstdc++ libc6; do
  grep -q "$lib" <<< "$depends" || fail "the package does not depend on $lib"
done
dpkg-deb -c "$deb" > "$scratch/contents.txt"
grep -q "\./usr/bin/inertc$" "$scratch/contents.txt" || fail "no /usr/bin/inertc in the package"
# Debian policy 12.5: every package has its copyright file, machine-readable (DEP-5) here.
grep -q "\./usr/share/doc/inertc/copyright$" "$scratch/contents.txt" \
  || fail "no /usr/share/doc/inertc/copyright in the package"
dpkg-deb --fsys-tarfile "$deb" | tar -xO ./usr/share/doc/inertc/copyright > "$scratch/copyright"
head -n 1 "$scratch/copyright" | grep -q "^Format: https://www.debian.org/doc/packaging-manuals/copyright-format/1.0/" \
  || fail "the package's copyright file is not in the machine-readable format"
grep -q "^License: GPL-3+" "$scratch/copyright" || fail "the copyright file does not say GPL-3+"
cmp -s "$scratch/copyright" "$source/cmake/copyright" || fail "the packaged copyright is not cmake/copyright"

if [ "$(id -u)" = 0 ] && [ "${CI:-}" = true ]; then
  echo "== apt-get install $deb"
  apt-get install -y --no-install-recommends "$deb" > "$scratch/apt.log" 2>&1 \
    || { cat "$scratch/apt.log" >&2; fail "apt-get install of the package"; }
  trap 'dpkg -r inertc > /dev/null 2>&1 || true; rm -rf "$scratch"' EXIT
  check_adjusts /usr/bin /usr/share/inertc/arizona.dat
  check_man "least squares adjustment" inertc
  check_man "80-column card images" 5 inertc-deck
else
  echo "== apt-get --simulate install $deb (not root under CI=true: no real installation)"
  apt-get install --simulate --no-install-recommends "$deb" > "$scratch/apt.log" 2>&1 \
    || { cat "$scratch/apt.log" >&2; fail "apt-get cannot resolve the package's dependencies"; }
  dpkg-deb -x "$deb" "$scratch/root"
  check_adjusts "$scratch/root/usr/bin" "$scratch/root/usr/share/inertc/arizona.dat"
  check_man "least squares adjustment" -l "$scratch/root/usr/share/man/man1/inertc.1"
fi
