#!/usr/bin/env bash
# The bundled demo: a hypercube rotated 30° in the xw plane, cut by the 3D world at a few w
# offsets. Each cut is an ordinary OBJ file that Blender, Maya or Houdini open directly.
# Usage: hypercube-demo.sh FOURVEO_CLI OUTPUT_DIR
set -euo pipefail
cli=${1:?path to fourveo-cli}
out=${2:?output folder}
mkdir -p "$out"
out=$(cd "$out" && pwd)
"$cli" generate hypercube size=2 -o "$out/hypercube.4do" >/dev/null
for w in -0.9 -0.6 -0.3 0 0.3 0.6 0.9; do
    "$cli" slice "$out/hypercube.4do" --rotate xw=30 --w "$w" -o "$out/hypercube-xw30.w$w.obj" >/dev/null
done
"$cli" project "$out/hypercube.4do" --rotate xw=30 --perspective 3 --with-slice -o "$out/hypercube-xw30.projection.obj" >/dev/null
echo "Fourveo demo: a hypercube rotated 30° in xw, sliced at w = -0.9 ... 0.9"
echo "Wrote these files to $out:"
ls -1 "$out"
echo "Open them in Blender with File > Import > Wavefront (.obj), forward -Z, up Y."
