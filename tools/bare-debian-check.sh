#!/usr/bin/env bash
# tools/bare-debian-check.sh [--fresh] [--seed-ccache DIR] [--systems LIST] [WORK_DIR]
#
# Proof, on really bare Debian 12 systems, that the README's two commands and the .deb work.
# Not run by CI: it downloads 514 packages (276 MB) and builds Fourveo from a cold cache (the
# first system's install and build took 25 minutes on 2 cores). Run it as root on a Debian machine with network access to
# its apt mirror; WORK_DIR (default /var/tmp/fourveo-bare) keeps the base system between runs.
#
#   base     debootstrap --variant=minbase bookworm from the mirror this machine's apt uses:
#            Debian's essential packages and apt, nothing else. Made once (--fresh: anew).
#   test     a copy of base with a clean clone of this checkout's HEAD in /root/fourveo:
#            `./studio.sh test` as root (installs the package list, builds, runs every test,
#            the package check and the .deb test among them).
#   user     a copy of base with sudo and a user `artist` who may use it (as on a desktop):
#            `./studio.sh` as artist with no display (installs through sudo, builds, writes
#            the command-line demo).
#   install  a copy of base: `apt-get install ./fourveo_<version>_amd64.deb` (the package the
#            test system built), then fourveo-cli generate and slice, and the studio under
#            xvfb-run (xvfb is installed for that, not by the package).
#
# The systems share an apt archive folder and a ccache folder, only so that the second one
# neither downloads nor compiles again; each installs its packages itself. --systems test,install
# (any of test, user, install; default all three) makes only those systems. --seed-ccache DIR
# first copies a ccache folder (e.g. ~/.cache/ccache) into the shared one: ccache knows the
# compiler by its size and time stamp, which dpkg sets from the package, so a cache made by the
# same compiler package elsewhere is used. A hit still needs every header the compile reads,
# with the same content, in the new system; linking and the tests run for real.
set -euo pipefail

fresh=0
seed=
systems=test,user,install
while [ $# -gt 0 ]; do
    case "$1" in
    --fresh) fresh=1 ;;
    --seed-ccache) seed=${2:?--seed-ccache needs a folder}; shift ;;
    --systems) systems=${2:?--systems needs a list such as test,install}; shift ;;
    -*)
        echo "usage: tools/bare-debian-check.sh [--fresh] [--seed-ccache DIR] [--systems LIST] [WORK_DIR]" >&2
        exit 2
        ;;
    *) break ;;
    esac
    shift
done
work=${1:-/var/tmp/fourveo-bare}
repo=$(cd "$(dirname "$0")/.." && pwd)
[ "$(id -u)" -eq 0 ] || { echo "bare-debian-check: run it as root" >&2; exit 1; }
mkdir -p "$work/logs" "$work/apt-archives/partial" "$work/ccache"
if [ -n "$seed" ]; then
    cp -a "$seed/." "$work/ccache/"
fi
chmod -R a+rwX "$work/ccache"
started=$(date +%s)

say() { printf '\n== %s (%ds)\n' "$*" $(($(date +%s) - started)); }

# The mirror and the sources of this machine's apt (deb822 .sources or a sources.list).
sources_file=$(ls /etc/apt/sources.list.d/debian.sources 2>/dev/null || true)
if [ -n "$sources_file" ]; then
    mirror=$(awk '/^URIs:/ {print $2; exit}' "$sources_file")
else
    sources_file=/etc/apt/sources.list
    mirror=$(awk '$1 == "deb" && $3 ~ /^bookworm/ {print $2; exit}' "$sources_file")
fi
[ -n "$mirror" ] || { echo "bare-debian-check: no bookworm mirror in $sources_file" >&2; exit 1; }

command -v debootstrap >/dev/null || {
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq debootstrap
}

if [ "$fresh" = 1 ] || [ ! -x "$work/base/usr/bin/apt-get" ]; then
    say "debootstrap --variant=minbase bookworm from $mirror"
    rm -rf "$work/base"
    debootstrap --variant=minbase bookworm "$work/base" "$mirror" >"$work/logs/debootstrap.log"
fi

mounted=()
cleanup() {
    local i
    for ((i = ${#mounted[@]} - 1; i >= 0; i--)); do
        umount -l "${mounted[i]}" 2>/dev/null || true
    done
}
trap cleanup EXIT

# new_system NAME: a fresh copy of base at $work/NAME, with this machine's apt sources and
# name server, and /proc, /sys, /dev, /dev/pts, /dev/shm, the shared apt archives and ccache.
new_system() {
    local root="$work/$1"
    for m in "${mounted[@]}"; do
        case "$m" in "$root"/*) umount -l "$m" 2>/dev/null || true ;; esac
    done
    rm -rf "$root"
    cp -a "$work/base" "$root"
    rm -f "$root/etc/apt/sources.list"
    mkdir -p "$root/etc/apt/sources.list.d"
    cp "$sources_file" "$root/etc/apt/sources.list.d/"
    cp /etc/resolv.conf "$root/etc/resolv.conf"
    mkdir -p "$root/var/cache/fourveo-ccache"
    mount -t proc proc "$root/proc" && mounted+=("$root/proc")
    mount -t sysfs sys "$root/sys" && mounted+=("$root/sys")
    mount --bind /dev "$root/dev" && mounted+=("$root/dev")
    mount -t devpts devpts "$root/dev/pts" && mounted+=("$root/dev/pts")
    mount -t tmpfs shm "$root/dev/shm" && mounted+=("$root/dev/shm")
    mount --bind "$work/apt-archives" "$root/var/cache/apt/archives" &&
        mounted+=("$root/var/cache/apt/archives")
    mount --bind "$work/ccache" "$root/var/cache/fourveo-ccache" &&
        mounted+=("$root/var/cache/fourveo-ccache")
}

# in_system NAME COMMAND...: runs a bash command line inside the system, with a clean
# environment (no DISPLAY), logging to $work/logs/NAME.log.
in_system() {
    local name=$1
    shift
    chroot "$work/$name" /usr/bin/env -i HOME=/root PATH=/usr/sbin:/usr/bin:/sbin:/bin \
        LANG=C.UTF-8 CCACHE_DIR=/var/cache/fourveo-ccache CCACHE_UMASK=000 /bin/bash -c "$*"
}

clone_into() { # clone_into DIR OWNER
    git -c advice.detachedHead=false clone --quiet --no-hardlinks "$repo" "$1"
    git -C "$1" checkout --quiet --detach "$(git -C "$repo" rev-parse HEAD)"
    chown -R "$2" "$1"
}

wanted() { [[ ",$systems," == *",$1,"* ]]; }

status=0
step() { # step NAME LOG COMMAND...: runs and reports one step; a failure is remembered
    local name=$1 log=$2 t0 rc
    shift 2
    t0=$(date +%s)
    set +e
    "$@" >"$log" 2>&1
    rc=$?
    set -e
    printf -- '-- %s: exit %d after %ds; the last lines of %s:\n' "$name" "$rc" \
        $(($(date +%s) - t0)) "$log"
    tail -n 8 "$log" | sed 's/^/   /'
    [ "$rc" -eq 0 ] || status=1
}

if wanted test; then
    say "test: ./studio.sh test as root on a bare system"
    new_system test
    clone_into "$work/test/root/fourveo" root:root
    step "./studio.sh test (root)" "$work/logs/test.log" \
        in_system test "cd /root/fourveo && ./studio.sh test"
fi

if wanted user; then
    say "user: ./studio.sh as a user with sudo, no display"
    new_system user
    in_system user "apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq sudo" \
        >"$work/logs/user-setup.log" 2>&1
    in_system user "useradd --create-home --shell /bin/bash artist &&
        echo 'artist ALL=(ALL) NOPASSWD: ALL' > /etc/sudoers.d/artist && chmod 0440 /etc/sudoers.d/artist"
    clone_into "$work/user/home/artist/fourveo" 1000:1000
    chmod -R a+rwX "$work/ccache" # what root's build added, for the user's build
    step "./studio.sh (artist, through sudo)" "$work/logs/user.log" \
        in_system user "runuser -u artist -- /usr/bin/env -i HOME=/home/artist \
            PATH=/usr/bin:/bin LANG=C.UTF-8 CCACHE_DIR=/var/cache/fourveo-ccache \
            CCACHE_UMASK=000 bash -c 'cd ~/fourveo && ./studio.sh'"
fi

if wanted install; then
    say "install: apt-get install ./fourveo_*.deb on a bare system"
    new_system install
    deb=$(ls "$work"/test/root/fourveo/build/default/packages/fourveo_*_amd64.deb 2>/dev/null | head -n 1 || true)
    if [ -z "$deb" ]; then
        echo "-- install: no fourveo_*_amd64.deb was built by the test system"
        status=1
    else
        cp "$deb" "$work/install/root/"
        step "apt-get install ./$(basename "$deb")" "$work/logs/install.log" \
            in_system install "cd /root && apt-get update -qq && DEBIAN_FRONTEND=noninteractive \
                apt-get install -y ./$(basename "$deb")"
        step "fourveo-cli generate and slice" "$work/logs/install-cli.log" \
            in_system install "cd /tmp && fourveo-cli --version &&
                fourveo-cli generate hypercube -o a.4do && fourveo-cli slice a.4do -o a.obj &&
                grep -c '^v ' a.obj && ls /usr/share/man/man1/fourveo* /usr/share/applications/fourveo.desktop"
        step "xvfb-run fourveo --measure-startup" "$work/logs/install-studio.log" \
            in_system install "DEBIAN_FRONTEND=noninteractive apt-get install -y -qq xvfb xauth &&
                cd /tmp && xvfb-run -a -s '-screen 0 1440x900x24' fourveo --measure-startup"
    fi
fi

say "done: $([ "$status" -eq 0 ] && echo 'every step passed' || echo 'a step FAILED')"
exit "$status"
