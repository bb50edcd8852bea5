# Run by blender_addon_test.cpp inside Blender, with BLENDER_USER_CONFIG/SCRIPTS/DATAFILES set to
# a temporary folder (the user's own Blender setup is never read or written):
#   blender -b --factory-startup --python-exit-code 1 --python blender_addon_check.py -- \
#       ADDON.py SEQUENCE_DIR PREFIX WORK_DIR PROJECTION_DIR
# Installs and enables resources/blender/fourveo_import.py as a user would (Preferences > Add-ons
# > Install), imports the sequence PREFIX####.obj of SEQUENCE_DIR through File > Import's
# operator and checks, against the OBJ and MTL files read here independently of the add-on:
# the mesh at the first, middle and last frame (vertex and face counts, every vertex after the
# forward -Z / up Y conversion, every face's corners, faces per material, smooth faces, custom
# normals, `l` lines as Freestyle-marked edges), the same on a projection's frames
# (PROJECTION_DIR, same file names), that the mesh changes with the frame, that frames outside the
# sequence hold the nearest one, the materials' base colours and alpha from Kd and d, that the
# handler is registered once and survives saving and reopening the file and disabling and
# enabling the add-on, the streaming mode (sequence not kept in memory), a gap in the numbers and
# an empty frame, and that broken files are refused with file:line messages and leave nothing
# behind.
# Any mismatch raises, so Blender exits with code 1.
import glob
import os
import re
import shutil
import sys

import addon_utils
import bpy

addon_path, sequence_dir, prefix, work_dir, projection_dir = sys.argv[sys.argv.index("--") + 1:][:5]
MODULE = "fourveo_import"


def fail(message):
    raise RuntimeError("fourveo add-on: " + message)


def check(condition, message):
    if not condition:
        fail(message)


# --- The files, read here without the add-on ------------------------------------------------


def read_mtl(path):
    materials, name = [], None
    for line in open(path):
        words = line.split()
        if words[:1] == ["newmtl"]:
            name = words[1]
            materials.append([name, None, 1.0])
        elif words[:1] == ["Kd"]:
            materials[-1][1] = [float(w) for w in words[1:4]]
        elif words[:1] == ["d"]:
            materials[-1][2] = float(words[1])
    return materials


def read_obj(path):
    v, vn, faces, lines, material = [], [], [], set(), None
    for line in open(path):
        words = line.split()
        if not words:
            continue
        if words[0] == "v":
            v.append([float(w) for w in words[1:4]])
        elif words[0] == "vn":
            vn.append([float(w) for w in words[1:4]])
        elif words[0] == "f":
            corners = [w.split("/") for w in words[1:]]
            normals = [vn[int(c[2]) - 1] if len(c) == 3 else None for c in corners]
            faces.append((material, normals, [int(c[0]) - 1 for c in corners]))
        elif words[0] == "l":
            ends = [int(w) - 1 for w in words[1:]]
            lines.update(frozenset(e) for e in zip(ends, ends[1:]))
        elif words[0] == "usemtl":
            material = words[1]
    per_material = {}
    for m, _, _ in faces:
        per_material[m] = per_material.get(m, 0) + 1
    # Smooth where the corners' normals differ, as Fourveo writes creases with one normal.
    smooth = sum(1 for _, n, _ in faces if n[0] is not None and any(x != n[0] for x in n))
    on_faces = set()
    for _, _, corners in faces:
        on_faces.update(frozenset(e) for e in zip(corners, corners[1:] + corners[:1]))
    return {"v": v, "faces": faces, "lines": lines, "loose": len(lines - on_faces),
            "per_material": per_material, "smooth": smooth}


files = sorted(glob.glob(os.path.join(sequence_dir, glob.escape(prefix) + "*.obj")))
frame_of = {int(re.search(r"(-?\d+)\.obj$", f).group(1)): f for f in files}
frames = sorted(frame_of)
check(len(frames) >= 3, "fewer than 3 frame files in %s" % sequence_dir)
first, middle, last = frames[0], frames[len(frames) // 2], frames[-1]
obj_files = {frame_of[f]: read_obj(frame_of[f]) for f in (first, middle, last)}
mtl = read_mtl(os.path.join(sequence_dir, prefix.rstrip(".") + ".mtl"))
check(mtl, "no materials in the .mtl")


# --- Install and enable, as Preferences > Add-ons > Install does ----------------------------

user_scripts = os.environ.get("BLENDER_USER_SCRIPTS", "")
check(user_scripts and os.path.isdir(user_scripts),
      "BLENDER_USER_SCRIPTS must name a temporary folder, not the user's own")
bpy.ops.preferences.addon_install(filepath=addon_path)
module = addon_utils.enable(MODULE, default_set=True, handle_error=lambda e: fail(repr(e)))
check(module is not None, "the add-on was not enabled")
check(os.path.realpath(module.__file__).startswith(os.path.realpath(user_scripts)),
      "the add-on ran from %s, not from the temporary user folder" % module.__file__)
check(module.bl_info["blender"] <= bpy.app.version, "bl_info asks for a newer Blender")
menu = [f for f in bpy.types.TOPBAR_MT_file_import._dyn_ui_initialize()
        if getattr(f, "__module__", "") == MODULE]
# Two entries: Fourveo Scene (.fourveo), the live link, and Fourveo OBJ Sequence (.obj).
check(len(menu) == 2, "File > Import has %d Fourveo entries, not 2" % len(menu))


def handlers():
    return [h for h in bpy.app.handlers.frame_change_post if getattr(h, "__module__", "") == MODULE]


check(len(handlers()) == 1, "%d frame_change_post handlers after enabling" % len(handlers()))

# --- Import, kept in memory (the default) ---------------------------------------------------

scene = bpy.context.scene
for o in list(scene.objects):
    bpy.data.objects.remove(o)
before = set(bpy.data.objects)
bpy.ops.import_scene.fourveo_sequence(filepath=frame_of[middle], axis_forward="-Z", axis_up="Y")
new = list(set(bpy.data.objects) - before)
check(len(new) == 1, "the import made %d objects, expected one" % len(new))
obj = new[0]
check(obj.type == "MESH", "the imported object is a %s" % obj.type)
# Another mesh object in the scene: the handler passes it by and adds nothing to it.
plain = bpy.data.objects.new("plain", bpy.data.meshes.new("plain"))
scene.collection.objects.link(plain)


def check_frame(obj, frame, label, frame_files=frame_of):
    """The object's mesh equals the OBJ file of `frame`."""
    path = frame_files[frame]
    if path not in obj_files:
        obj_files[path] = read_obj(path)
    want = obj_files[path]
    mesh = obj.data
    where = "%s at frame %d (%s)" % (obj.name, frame, label)
    check(len(mesh.vertices) == len(want["v"]) and len(mesh.polygons) == len(want["faces"]),
          "%s: %d vertices, %d faces; %s has %d and %d" %
          (where, len(mesh.vertices), len(mesh.polygons), path, len(want["v"]),
           len(want["faces"])))
    # `l` lines: their edges marked for Freestyle, loose where no face has them.
    loose = sum(1 for e in mesh.edges if e.is_loose)
    check(loose == want["loose"], "%s: %d loose edges, expected %d" % (where, loose, want["loose"]))
    marked = {frozenset(e.vertices) for e in mesh.edges if e.use_freestyle_mark}
    check(marked == want["lines"], "%s: %d Freestyle-marked edges, the file has %d lines" %
          (where, len(marked), len(want["lines"])))
    # Every vertex where the file has it, in the file's order, turned to Blender's Z up.
    worst = 0.0
    for v, (x, y, z) in zip(mesh.vertices, want["v"]):
        p = obj.matrix_world @ v.co
        worst = max(worst, abs(p[0] - x), abs(p[1] + z), abs(p[2] - y))
    check(worst < 1e-5, "%s: vertices differ from the file's (x, -z, y) by %g" % (where, worst))
    bad = [p.index for p, f in zip(mesh.polygons, want["faces"]) if list(p.vertices) != f[2]]
    check(not bad, "%s: %d faces have other corners than the file's, the first is face %d" %
          (where, len(bad), bad[0] if bad else -1))
    per_material = {}
    for p in mesh.polygons:
        name = mesh.materials[p.material_index].name.split(".")[0]
        per_material[name] = per_material.get(name, 0) + 1
    check(per_material == want["per_material"], "%s: faces per material %s, usemtl says %s" %
          (where, per_material, want["per_material"]))
    smooth = sum(1 for p in mesh.polygons if p.use_smooth)
    check(smooth == want["smooth"], "%s: %d smooth faces, expected %d" %
          (where, smooth, want["smooth"]))
    # The file's normals, turned like the vertices, are the corners' normals (custom normals are
    # stored at 16 bits, hence the tolerance).
    if hasattr(mesh, "calc_normals_split"):
        mesh.calc_normals_split()
        normals = [l.normal for l in mesh.loops]
    else:
        normals = [n.vector for n in mesh.corner_normals]
    worst = 0.0
    for p, (_, corner_normals, _) in zip(mesh.polygons, want["faces"]):
        if not p.use_smooth:
            continue
        for k, n in zip(p.loop_indices, corner_normals):
            expected = (n[0], -n[2], n[1])
            worst = max(worst, max(abs(normals[k][a] - expected[a]) for a in range(3)))
    check(worst < 2e-3, "%s: corner normals differ from the file's by %g" % (where, worst))


shown = {}
for frame, label in ((first, "first"), (middle, "middle"), (last, "last")):
    scene.frame_set(frame)
    check_frame(obj, frame, label)
    shown[frame] = obj.data
check(len({m.name for m in shown.values()}) == 3, "the same mesh at the three frames")
coords = {f: [tuple(v.co) for v in m.vertices] for f, m in shown.items()}
check(coords[first] != coords[middle] and coords[middle] != coords[last],
      "the mesh does not change between frames")

check(not plain.is_property_set("fourveo_sequence") and plain.data.name == "plain",
      "the handler changed an object that is no sequence")

# Frames outside the sequence hold the nearest frame, as Stop-motion-OBJ does.
scene.frame_set(first - 7)
check(obj.data == shown[first], "frame %d shows %s, not the first frame's mesh" %
      (first - 7, obj.data.name))
check_frame(obj, first, "held before the sequence")
scene.frame_set(last + 7)
check(obj.data == shown[last], "frame %d shows %s, not the last frame's mesh" %
      (last + 7, obj.data.name))
check_frame(obj, last, "held after the sequence")

# One slot per .mtl material, in its order, Kd as base colour and d as alpha, on every frame.
for frame, mesh in shown.items():
    names = [m.name.split(".")[0] for m in mesh.materials]
    check(names == [m[0] for m in mtl], "frame %d: slots %s, the .mtl has %s" %
          (frame, names, [m[0] for m in mtl]))
    check([m.name for m in mesh.materials] == [m.name for m in shown[first].materials],
          "frame %d has other materials than frame %d" % (frame, first))
for material, (name, kd, d) in zip(shown[first].materials, mtl):
    bsdf = [n for n in material.node_tree.nodes if n.type == "BSDF_PRINCIPLED"]
    check(len(bsdf) == 1, "material %s has %d Principled BSDFs" % (name, len(bsdf)))
    colour = list(bsdf[0].inputs["Base Color"].default_value)[:3]
    alpha = bsdf[0].inputs["Alpha"].default_value
    check(max(abs(a - b) for a, b in zip(colour, kd)) < 1e-6 and abs(alpha - d) < 1e-6,
          "material %s: base colour %s alpha %g, the .mtl has Kd %s d %g" %
          (name, colour, alpha, kd, d))

# --- Saved and reopened: the handler is still there, once, and the meshes were saved --------

sequence_object = obj.name
blend = os.path.join(work_dir, "sequence.blend")
bpy.ops.wm.save_as_mainfile(filepath=blend)
bpy.ops.wm.open_mainfile(filepath=blend, load_ui=False)
check(len(handlers()) == 1, "%d handlers after reopening the file" % len(handlers()))
scene = bpy.context.scene
obj = scene.objects[sequence_object]
for frame, label in ((middle, "middle, reopened"), (first, "first, reopened"),
                     (last, "last, reopened")):
    scene.frame_set(frame)
    check_frame(obj, frame, label)

# Disabling and enabling again (or reloading scripts) leaves one handler, not two.
addon_utils.disable(MODULE, default_set=True)
check(not handlers(), "a handler is left after disabling the add-on")
addon_utils.enable(MODULE, default_set=True, handle_error=lambda e: fail(repr(e)))
check(len(handlers()) == 1, "%d handlers after enabling again" % len(handlers()))
scene.frame_set(middle)
check_frame(obj, middle, "after enabling again")

# --- Streaming: only the shown frame's mesh exists ------------------------------------------

meshes_before = len(bpy.data.meshes)
before = set(bpy.data.objects)
bpy.ops.import_scene.fourveo_sequence(filepath=frame_of[first], keep_in_memory=False)
lazy = list(set(bpy.data.objects) - before)[0]
for frame in frames + [first - 3, last + 3]:
    scene.frame_set(frame)
for frame, label in ((first, "first, streamed"), (middle, "middle, streamed"),
                     (last, "last, streamed")):
    scene.frame_set(frame)
    check_frame(lazy, frame, label)
    check_frame(obj, frame, label + ", kept object")
check(len(bpy.data.meshes) == meshes_before + 1,
      "streaming left %d meshes, expected one" % (len(bpy.data.meshes) - meshes_before))

# --- A projection: faces and feature edges (`l` lines) -------------------------------------

projection_files = sorted(glob.glob(os.path.join(projection_dir, glob.escape(prefix) + "*.obj")))
projection_of = {int(re.search(r"(-?\d+)\.obj$", f).group(1)): f for f in projection_files}
check(projection_of, "no frame files in %s" % projection_dir)
before = set(bpy.data.objects)
bpy.ops.import_scene.fourveo_sequence(filepath=projection_files[0])
projected = list(set(bpy.data.objects) - before)[0]
for frame in sorted(projection_of):
    scene.frame_set(frame)
    check_frame(projected, frame, "projection", projection_of)
check(any(obj_files[f]["lines"] for f in projection_files), "the projection has no `l` lines")

# --- A gap holds the frame before it; a frame where nothing is there is an empty mesh --------


def copied_frame(frame, folder, name, insert_at=None, line_text=None, empty=False):
    """Frame `frame` of the sequence as folder/name.####.obj with the library folder/name.mtl."""
    shutil.copy(os.path.join(sequence_dir, prefix.rstrip(".") + ".mtl"),
                os.path.join(folder, name + ".mtl"))
    lines = open(frame_of[frame]).read().replace("mtllib " + prefix.rstrip(".") + ".mtl",
                                                 "mtllib " + name + ".mtl").split("\n")
    if empty:  # what fourveo-cli writes for a frame with no object: header and mtllib
        lines = [l for l in lines if l.startswith(("#", "mtllib"))] + [""]
    if insert_at is not None:
        lines.insert(insert_at, line_text)
    path = os.path.join(folder, "%s.%04d.obj" % (name, frame))
    open(path, "w").write("\n".join(lines))
    return path


sparse = os.path.join(work_dir, "sparse")
os.makedirs(sparse)
copied_frame(frames[0], sparse, "sparse")
copied_frame(frames[2], sparse, "sparse")
copied_frame(frames[3], sparse, "sparse", empty=True)
before = set(bpy.data.objects)
bpy.ops.import_scene.fourveo_sequence(filepath=os.path.join(sparse, "sparse.%04d.obj" % frames[2]))
gaps = list(set(bpy.data.objects) - before)[0]
scene.frame_set(frames[0])
at_first = gaps.data
scene.frame_set(frames[1])
check(gaps.data == at_first, "frame %d (a gap) shows %s, not frame %d's mesh" %
      (frames[1], gaps.data.name, frames[0]))
scene.frame_set(frames[3])
check(len(gaps.data.vertices) == 0 and len(gaps.data.polygons) == 0 and
      len(gaps.data.materials) == len(mtl), "the empty frame %d has %d vertices, %d materials" %
      (frames[3], len(gaps.data.vertices), len(gaps.data.materials)))
scene.frame_set(frames[2])
check(len(gaps.data.vertices) == len(read_obj(frame_of[frames[2]])["v"]),
      "frame %d has %d vertices" % (frames[2], len(gaps.data.vertices)))

# --- Broken files: refused with file:line, nothing left behind ------------------------------


def refused(insert_at, line_text, expect):
    folder = os.path.join(work_dir, "bad-%d" % insert_at)
    os.makedirs(folder)
    for k, f in enumerate(frames[:3]):
        if k == 1:
            copied_frame(f, folder, "bad", insert_at, line_text)
        else:
            copied_frame(f, folder, "bad")
    counts = (len(bpy.data.objects), len(bpy.data.meshes), len(bpy.data.materials))
    try:
        bpy.ops.import_scene.fourveo_sequence(filepath=os.path.join(folder,
                                                                    "bad.%04d.obj" % frames[0]))
    except RuntimeError as e:
        message = str(e)
    else:
        fail("a file with '%s' was imported" % line_text)
    where = "bad.%04d.obj:%d:" % (frames[1], insert_at + 1)
    check(where in message and expect in message,
          "the message for '%s' is %r, expected %s and %s" % (line_text, message, where, expect))
    check((len(bpy.data.objects), len(bpy.data.meshes), len(bpy.data.materials)) == counts,
          "a refused import left data behind")


text = open(frame_of[frames[1]]).read().split("\n")  # the frame that gets the bad line
after_mtllib = next(k for k, l in enumerate(text) if l.startswith("mtllib")) + 1
refused(after_mtllib, "g group", "'g' is not written by Fourveo")
refused(len(text) - 1, "f 1 2 999999", "out of range")

print("FOURVEO-ADDON-OK %d frames, checked at %d %d %d" % (len(frames), first, middle, last))
