#!/usr/bin/env python3
"""The live Fourveo scene in a real Blender (label blender; exit 77, a skip, without blender on
PATH). Each step runs blender_live_check.py in its own background Blender, with the user folders
in a temporary directory, so the add-on's installation never touches the real ones:

1. link: passing-through.fourveo linked through File > Import > Fourveo Scene; at frames 1, 30
   and 60 every Blender mesh equals fourveo-cli export's OBJ of that frame (positions to 1e-6,
   the same triangles), materials stay one per object, sub-frames interpolate; saved as a .blend.
2. The farm render: `blender -b shot.blend -s 1 -e 59 -j 29 -a` (as Flamenco and OpenCue run
   Blender) renders frames 1, 30 and 59 through the add-on in Cycles at 64x64.
3. objrender: the same frames rendered from the exported OBJ files with Blender's own importer;
   each pair differs by less than 1% (mean absolute pixel difference), and the three frames
   differ from one another.
4. skinned: hyper-tentacle.fourveo linked; at frames 1, 60 and 120 the skinned tentacle's mesh
   equals the OBJ export's, and it bends from frame to frame.
5. reload: the link follows the file when it is saved again; a broken or deleted file keeps the
   previous mesh and says where the file is wrong.
6. timing: frame-change times of hypergrid.fourveo and of a 1,053,696-tetrahedron hypersphere.

    blender_live_test.py SOURCE_DIR PACKAGE_DIR FOURVEO_CLI
"""
import os
import shutil
import subprocess
import sys
import tempfile
import zlib

SKIP = 77


def run(command, env, what):
    result = subprocess.run(command, env=env, capture_output=True, text=True, timeout=1200)
    for line in result.stdout.splitlines():
        if line.startswith(("ok: ", "FAIL: ", "timing: ")) or "Error" in line:
            print(line)
    if result.returncode != 0:
        print(result.stdout[-4000:], result.stderr[-4000:])
        sys.exit(f"FAIL: {what} (exit {result.returncode})")
    return result


def png_pixels(path):
    """The RGBA bytes of an 8-bit RGBA or RGB PNG as Blender writes it (no filter support
    beyond what zlib and the five PNG filters need)."""
    with open(path, "rb") as f:
        data = f.read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", path
    pos, chunks, header = 8, [], None
    while pos < len(data):
        length = int.from_bytes(data[pos:pos + 4], "big")
        kind = data[pos + 4:pos + 8]
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            header = body
        elif kind == b"IDAT":
            chunks.append(body)
        pos += 12 + length
    width, height = int.from_bytes(header[0:4], "big"), int.from_bytes(header[4:8], "big")
    depth, colour = header[8], header[9]
    assert depth == 8 and colour in (2, 6), f"{path}: only 8-bit RGB(A) is read here"
    channels = 4 if colour == 6 else 3
    raw = zlib.decompress(b"".join(chunks))
    stride = width * channels
    rows, previous = [], bytearray(stride)
    for y in range(height):
        kind = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for x in range(stride):
            left = line[x - channels] if x >= channels else 0
            up = previous[x]
            corner = previous[x - channels] if x >= channels else 0
            if kind == 1:
                line[x] = (line[x] + left) & 255
            elif kind == 2:
                line[x] = (line[x] + up) & 255
            elif kind == 3:
                line[x] = (line[x] + (left + up) // 2) & 255
            elif kind == 4:
                p = left + up - corner
                pa, pb, pc = abs(p - left), abs(p - up), abs(p - corner)
                line[x] = (line[x] + (left if pa <= pb and pa <= pc else up if pb <= pc else corner)) & 255
        rows.append(bytes(line))
        previous = line
    pixels = b"".join(rows)
    if channels == 3:
        return pixels, 3
    return pixels, 4


def mean_difference(a, b):
    """The mean absolute difference of the colour channels, as a fraction of 255."""
    pa, ca = png_pixels(a)
    pb, cb = png_pixels(b)
    assert len(pa) // ca == len(pb) // cb
    total = count = 0
    for i in range(len(pa) // ca):
        for c in range(3):
            total += abs(pa[i * ca + c] - pb[i * cb + c])
            count += 1
    return total / count / 255.0


def main():
    source, package, cli = sys.argv[1:4]
    blender = shutil.which("blender")
    if not blender:
        print("blender is not on PATH: skipped")
        sys.exit(SKIP)
    check = os.path.join(source, "tests", "script", "blender_live_check.py")
    with tempfile.TemporaryDirectory() as work:
        env = dict(os.environ)
        for folder in ("config", "scripts", "datafiles"):
            path = os.path.join(work, "user", folder)
            os.makedirs(path)
            env["BLENDER_USER_" + folder.upper()] = path
        scenes = os.path.join(source, "resources", "scenes")
        scene = os.path.join(scenes, "passing-through.fourveo")
        obj_dir = os.path.join(work, "obj")
        subprocess.run([cli, "export", scene, "-o", os.path.join(obj_dir, "pt.####.obj"),
                        "--frames", "1,30,59,60"], check=True, capture_output=True)
        blend = os.path.join(work, "shot.blend")
        base = [blender, "-b", "--factory-startup", "--python-exit-code", "1", "--python", check,
                "--"]
        run(base + ["link", package, scene, obj_dir, blend], env, "the link step")

        renders = os.path.join(work, "renders")
        os.makedirs(renders)
        run([blender, "-b", blend, "-o", os.path.join(renders, "live_####"), "-F", "PNG",
             "-s", "1", "-e", "59", "-j", "29", "-a"], env, "the farm-style render")
        run([blender, "-b", "--python-exit-code", "1", "--python", check, "--", "objrender",
             obj_dir, blend, renders], env, "the OBJ renders")
        frames = (1, 30, 59)
        live = [os.path.join(renders, "live_%04d.png" % f) for f in frames]
        for frame, path in zip(frames, live):
            difference = mean_difference(path, os.path.join(renders, "obj_%04d.png" % frame))
            verdict = "ok" if difference < 0.01 else "FAIL"
            print(f"{verdict}: frame {frame}: the live render differs from the OBJ render by "
                  f"{100 * difference:.3f}% (< 1%)")
            if verdict == "FAIL":
                sys.exit(1)
        for a, b in ((0, 1), (1, 2), (0, 2)):
            difference = mean_difference(live[a], live[b])
            verdict = "ok" if difference > 0.001 else "FAIL"
            print(f"{verdict}: frames {frames[a]} and {frames[b]} render differently "
                  f"({100 * difference:.2f}%)")
            if verdict == "FAIL":
                sys.exit(1)

        tentacle = os.path.join(scenes, "hyper-tentacle.fourveo")
        tentacle_dir = os.path.join(work, "tentacle")
        subprocess.run([cli, "export", tentacle, "-o",
                        os.path.join(tentacle_dir, "tentacle.####.obj"), "--frames", "1,60,120"],
                       check=True, capture_output=True)
        run(base + ["skinned", package, tentacle, tentacle_dir], env, "the skinned step")

        copy = os.path.join(work, "pt.fourveo")
        shutil.copyfile(scene, copy)
        run(base + ["reload", package, copy], env, "the reload step")

        big = os.path.join(work, "sphere1M.fourveo")
        subprocess.run([sys.executable, "-c",
                        "import fourveo, sys; s = fourveo.new_scene(); "
                        "b = s.create_shape('hypersphere', name='ball', segments=28); "
                        "b.set_key('tw', frame=1, value=-0.9); b.set_key('tw', frame=30, value=0.9);"
                        " s.save(sys.argv[1])", big],
                       check=True, env=dict(env, PYTHONPATH=package))
        run(base + ["timing", package, os.path.join(scenes, "hypergrid.fourveo"), big], env,
            "the timing step")


if __name__ == "__main__":
    main()
