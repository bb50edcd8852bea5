#!/usr/bin/env bash
# Fourveo's two commands:
#   ./studio.sh        install what is missing, build, and open the studio on the demo scene
#   ./studio.sh test   install what is missing, build, and run every test
# Works as root or, through sudo, as a normal user on Debian 12. Fast when nothing needs doing.
set -euo pipefail
cd "$(dirname "$0")"
mode=${1:-run}
case "$mode" in
run | test) ;;
-h | --help)
    sed -n '2,5p' "$0" | sed 's/^# \{0,1\}//'
    exit 0
    ;;
*)
    echo "usage: ./studio.sh [test]" >&2
    exit 2
    ;;
esac

# 1. Debian packages, listed once in deps/debian-packages.txt.
mapfile -t wanted < <(sed -e 's/#.*//' -e '/^[[:space:]]*$/d' deps/debian-packages.txt | tr -d ' ')
missing=()
installed=$(dpkg-query -W -f='${Package} ${db:Status-Status}\n' "${wanted[@]}" 2>/dev/null || true)
for pkg in "${wanted[@]}"; do
    grep -qx "$pkg installed" <<<"$installed" || missing+=("$pkg")
done
if ((${#missing[@]})); then
    echo "studio.sh: installing ${missing[*]}"
    sudo=()
    if [ "$(id -u)" -ne 0 ]; then
        command -v sudo >/dev/null || { echo "studio.sh: need root or sudo to install packages" >&2; exit 1; }
        sudo=(sudo)
    fi
    "${sudo[@]}" apt-get update -qq
    DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# 2. Configure once, then build incrementally. ccache keys on paths relative to the checkout and
#    ignores the working directory, so a fresh clone elsewhere reuses the cache.
export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=1
if [ ! -f build/default/build.ninja ]; then
    cmake --preset default
fi
cmake --build --preset default

# 3. Tests, or the demo.
if [ "$mode" = test ]; then
    # Tests that need a GL context run under a virtual X server.
    exec xvfb-run -a -s "-screen 0 1280x720x24" ctest --preset default -j2
fi
# With a display, open the studio (on the demo scene); without one (ssh, a container), write
# the demo's OBJ files instead.
if [ -n "${DISPLAY:-}" ] || [ -n "${WAYLAND_DISPLAY:-}" ]; then
    exec build/default/bin/fourveo
fi
echo "studio.sh: no display (DISPLAY is not set), so the demo writes OBJ files instead of opening the studio"
exec resources/demo/hypercube-demo.sh build/default/bin/fourveo-cli build/demo
