#!/usr/bin/env bash
# Build, or reuse, LIGGGHTS 3.8.0 from Debian's source package with the
# project's contact law compiled in, and leave it at build/bin/liggghts.
#
#   custom_contact/build_engine.sh            # what `make engine` runs
#   custom_contact/build_engine.sh --cached   # exit 0 if this engine is built and cached, else 1
#
# The source is Debian's `liggghts` source package (orig tarball only; its
# debian/ part is not served here), checked against a pinned sha256, patched
# with custom_contact/patches/*.patch and pruned by custom_contact/exclude.txt.
#
# Cache (outside the clone, shared by every clone on the machine):
#   $CACHE/src/<tarball>                  the verified tarball
#   $CACHE/tree-<tree key>/src            patched, pruned source tree
#   $CACHE/tree-<tree key>/obj            ninja build directory
#   $CACHE/bin-<engine key>/liggghts      finished binary + engine.json
# tree key   = hash(tarball sha256, patches, exclude list, CMakeLists, flags)
# engine key = hash(tree key, law sources, whitelist)
# The law sources and the whitelist are synced into the tree only when their
# content changed, so editing a law header recompiles only what includes it.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(dirname "$here")
CACHE=${BED_IMPACT_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/bed-impact-dem}
TARBALL=liggghts_3.8.0+repack1.orig.tar.xz
TARBALL_SHA256=c18721d9a870c5170f03b91e4f1ffe13335c66ed1f0ff2c64ebd3be91c37867a
TOPDIR=LIGGGHTS-PUBLIC-3.8.0
CXXFLAGS_ENGINE="-O2 -funroll-loops -fstrict-aliasing -std=c++11 -Wno-deprecated-declarations"
JOBS=${JOBS:-$(nproc)}

say() { printf '[engine] %s\n' "$*" >&2; }
die() { printf '[engine] error: %s\n' "$*" >&2; exit 1; }

hash_files() { cat "$@" | sha256sum | cut -c1-16; }

# --- system packages ---------------------------------------------------------
need_pkgs=(g++ make cmake ninja-build xz-utils patch libopenmpi-dev openmpi-bin dpkg-dev)
ensure_packages() {
  local missing=()
  for p in "${need_pkgs[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  if [ "$(id -u)" -eq 0 ]; then
    say "installing ${missing[*]}"
    # one apt-get at a time: the Makefile's other set-up steps may install beside this one
    local lock="${TMPDIR:-/tmp}/bed-impact-dem-apt.lock"
    flock "$lock" apt-get update -qq >&2
    flock "$lock" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
  else
    die "missing Debian packages: ${missing[*]} (run: sudo apt-get install ${missing[*]})"
  fi
}

# --- the source: Debian's source package -------------------------------------
# apt-get source needs a deb-src entry; derive it from the machine's own deb
# entries (deb822 .sources files and one-line sources.list) in a private apt
# configuration, so the system's apt state is untouched and no host is named.
fetch_tarball() {
  local dest="$CACHE/src/$TARBALL"
  if [ -f "$dest" ] && echo "$TARBALL_SHA256  $dest" | sha256sum -c --quiet - 2>/dev/null; then
    return 0
  fi
  say "fetching Debian source package liggghts"
  local apt="$CACHE/apt"
  rm -rf "$apt" && mkdir -p "$apt/sources.list.d" "$apt/lists/partial" "$apt/dl"
  : > "$apt/sources.list"
  local f
  for f in /etc/apt/sources.list.d/*.sources; do
    [ -f "$f" ] || continue
    sed -E 's/^Types:.*$/Types: deb-src/' "$f" > "$apt/sources.list.d/$(basename "$f")"
  done
  if [ -f /etc/apt/sources.list ]; then
    sed -nE 's/^deb[[:space:]]/deb-src /p' /etc/apt/sources.list > "$apt/sources.list"
  fi
  local opts=(-o "Dir::Etc::SourceList=$apt/sources.list" -o "Dir::Etc::SourceParts=$apt/sources.list.d"
              -o "Dir::State::Lists=$apt/lists" -o "APT::Sandbox::User=root")
  apt-get "${opts[@]}" update -qq >&2 || die "apt-get update for the deb-src entries failed"
  # The .debian.tar.xz of 3.8.0+repack1 is not served (404), so apt-get source
  # exits non-zero after the orig tarball arrived; the checksum decides.
  (cd "$apt/dl" && apt-get "${opts[@]}" source --download-only liggghts >"$CACHE/apt-source.log" 2>&1) || true
  [ -f "$apt/dl/$TARBALL" ] || die "Debian's source package did not deliver $TARBALL"
  echo "$TARBALL_SHA256  $apt/dl/$TARBALL" | sha256sum -c --quiet - ||
    die "$TARBALL has the wrong sha256 (expected $TARBALL_SHA256)"
  mkdir -p "$CACHE/src" && mv "$apt/dl/$TARBALL" "$dest"
  rm -rf "$apt"
}

# --- keys ----------------------------------------------------------------------
law_files=("$here"/src/*.h)
tree_key=$( { echo "$TARBALL_SHA256 $CXXFLAGS_ENGINE"; cat "$here"/patches/*.patch "$here/exclude.txt" "$here/engine/CMakeLists.txt" "$here/engine/hot_sources.txt"; } | sha256sum | cut -c1-16)
law_sha256=$(cat "${law_files[@]}" | sha256sum | cut -d' ' -f1)
engine_key=$( { echo "$tree_key $law_sha256"; cat "$here/style_contact_model.whitelist"; } | sha256sum | cut -c1-16)
tree="$CACHE/tree-$tree_key"
bindir="$CACHE/bin-$engine_key"

link_result() {
  # touch nothing that is already right: Snakemake reruns what is older than the engine
  mkdir -p "$root/build/bin"
  [ "$(readlink "$root/build/bin/liggghts" 2>/dev/null)" = "$bindir/liggghts" ] ||
    ln -sfn "$bindir/liggghts" "$root/build/bin/liggghts"
  cmp -s "$bindir/engine.json" "$root/build/engine.json" || cp "$bindir/engine.json" "$root/build/engine.json"
  say "engine ready: build/bin/liggghts -> $bindir/liggghts"
}

built() { [ -x "$bindir/liggghts" ] && [ -f "$bindir/engine.json" ]; }
if [ "${1:-}" = "--cached" ]; then
  built
  exit $?
fi
if built; then
  link_result
  exit 0
fi

ensure_packages
mkdir -p "$CACHE"
exec 9>"$CACHE/.lock-$tree_key"
flock 9   # one build of a tree at a time, whichever clone asks
if [ -x "$bindir/liggghts" ]; then link_result; exit 0; fi

fetch_tarball

# --- prepare the tree (once per tree key) ---------------------------------------
if [ ! -f "$tree/.prepared" ]; then
  say "preparing source tree $tree"
  rm -rf "$tree" && mkdir -p "$tree"
  tar -xf "$CACHE/src/$TARBALL" -C "$tree"
  mv "$tree/$TOPDIR/src" "$tree/src" && rm -rf "$tree/$TOPDIR"
  for p in "$here"/patches/*.patch; do
    patch -s -p1 -d "$tree" < "$p" || die "patch $(basename "$p") does not apply"
  done
  (cd "$tree/src" && grep -vE '^\s*(#|$)' "$here/exclude.txt" | while read -r pat; do
    # shellcheck disable=SC2086
    rm -f $pat
  done)
  # packages (POEMS, VORONOI, ...) stay uninstalled; their dirs are not built
  echo '#define LIGGGHTS_VERSION "LIGGGHTS-PUBLIC 3.8.0 (Debian 3.8.0+repack1, bed-impact-dem build)"' > "$tree/src/version_liggghts.h"
  touch "$tree/.prepared"
fi

# --- sync the law and the whitelist (content-compared: mtimes kept if equal) -----
sync_file() { cmp -s "$1" "$2" 2>/dev/null || cp "$1" "$2"; }
for f in "${law_files[@]}"; do sync_file "$f" "$tree/src/$(basename "$f")"; done
sync_file "$here/style_contact_model.whitelist" "$tree/src/style_contact_model.whitelist"
(cd "$tree/src" && sh Make.sh style >/dev/null && sh Make.sh models >/dev/null) ||
  die "LIGGGHTS's Make.sh could not generate the style headers"

# --- compile ---------------------------------------------------------------------
say "compiling (ninja -j$JOBS); a cold build takes a few minutes"
t0=$(date +%s)
if [ ! -f "$tree/obj/build.ninja" ]; then
  cmake -S "$here/engine" -B "$tree/obj" -G Ninja -DCMAKE_BUILD_TYPE=None \
    -DCMAKE_CXX_COMPILER=mpic++ -DCMAKE_CXX_FLAGS="$CXXFLAGS_ENGINE" \
    -DLIGGGHTS_SRC="$tree/src" >"$tree/cmake.log" 2>&1 || { cat "$tree/cmake.log" >&2; die "cmake failed"; }
fi
ninja -C "$tree/obj" -j "$JOBS" >"$tree/ninja.log" 2>&1 &
ninja_pid=$!
ticks=0
while kill -0 "$ninja_pid" 2>/dev/null; do   # visible progress on a long build, every 15 s
  sleep 1
  ticks=$((ticks + 1))
  if [ $((ticks % 15)) -eq 0 ]; then
    progress=$(grep -o '^\[[0-9]*/[0-9]*\]' "$tree/ninja.log" | tail -1 || true)
    if [ -n "$progress" ]; then say "compiled $progress files ($(( $(date +%s) - t0 )) s)"; fi
  fi
done
wait "$ninja_pid" || { tail -40 "$tree/ninja.log" >&2; die "compilation failed (log: $tree/ninja.log)"; }
t1=$(date +%s)
say "compiled in $((t1 - t0)) s"

# --- publish ----------------------------------------------------------------------
tmp=$(mktemp -d "$CACHE/.bin-XXXXXX")
cp "$tree/obj/liggghts" "$tmp/liggghts"
cat > "$tmp/engine.json" <<JSON
{
  "engine": "LIGGGHTS-PUBLIC 3.8.0",
  "engine_source": "Debian source package liggghts 3.8.0+repack1 ($TARBALL)",
  "engine_source_sha256": "$TARBALL_SHA256",
  "patches_sha256": "$(cat "$here"/patches/*.patch "$here/exclude.txt" | sha256sum | cut -d' ' -f1)",
  "law_source_sha256": "$law_sha256",
  "whitelist_sha256": "$(sha256sum < "$here/style_contact_model.whitelist" | cut -d' ' -f1)",
  "cxxflags": "$CXXFLAGS_ENGINE",
  "compiler": "$(mpic++ --version | head -1)",
  "engine_key": "$engine_key",
  "build_seconds": $((t1 - t0))
}
JSON
rm -rf "$bindir" && mv "$tmp" "$bindir"
link_result
