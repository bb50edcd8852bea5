#!/usr/bin/env bash
# Makes the studio screenshots of README.md and docs/user-guide.md under a virtual X server:
#   tools/make-screenshots.sh [build/default]
# Each run uses a fresh settings folder, so the dock layout is the default one.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-build/default}/bin/fourveo
out=docs/images
home=$(mktemp -d)
trap 'rm -rf "$home"' EXIT
shot() { # shot NAME [studio options...]
    local name=$1
    shift
    HOME=$home XDG_CONFIG_HOME=$home/config XDG_DATA_HOME=$home/data QT3D_RENDERER=opengl \
        xvfb-run -a -s "-screen 0 1440x900x24" "$bin" --size 1440x900 --screenshot "$out/$name.png" "$@"
    echo "wrote $out/$name.png"
}
shot studio-demo --select hypercube # opens at frame 78
shot studio-hypergrid resources/scenes/hypergrid.fourveo --frame 40 --select hypergrid
shot studio-gallery resources/scenes/shape-gallery.fourveo --frame 20
