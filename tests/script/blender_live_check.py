# Runs inside Blender (blender -b --factory-startup --python THIS -- STEP ARGS...), driven by
# blender_live_test.py: the live Fourveo scene of the add-on resources/blender/fourveo_import.py
# as a user meets it. Exits non-zero (--python-exit-code 1) on the first failed check.
#
#   link PACKAGE_DIR SCENE OBJ_DIR BLEND   install the add-on, link SCENE, compare the meshes at
#                                           frames 1, 30 and 60 with fourveo-cli's OBJ export in
#                                           OBJ_DIR, set up a 64x64 Cycles render, save BLEND
#   objrender OBJ_DIR BLEND OUT_DIR         render the OBJ frames 1, 30, 59 with the live link
#                                           hidden, as OUT_DIR/obj_####.png
#   reload PACKAGE_DIR SCENE                the link follows the file when it changes, and a
#                                           broken or missing file keeps the previous mesh
#   skinned PACKAGE_DIR SCENE OBJ_DIR       link the skinned SCENE, compare its meshes at frames
#                                           1, 60 and 120 with the OBJ export in OBJ_DIR
#                                           (tentacle.####.obj), check that they bend
#   timing PACKAGE_DIR SCENE...             frame-change times (printed, not asserted)
import os
import sys
import time

import bpy

STEP = sys.argv[sys.argv.index("--") + 1]
ARGS = sys.argv[sys.argv.index("--") + 2:]
FRAMES = (1, 30, 60)


def check(condition, message):
    if not condition:
        raise SystemExit("FAIL: " + message)
    print("ok: " + message)


def enable_addon(package_dir):
    addon = os.path.join(os.path.dirname(__file__), "..", "..", "resources", "blender",
                         "fourveo_import.py")
    bpy.ops.preferences.addon_install(filepath=os.path.abspath(addon))
    bpy.ops.preferences.addon_enable(module="fourveo_import")
    # The package comes from the add-on's preference, as in a Blender with its own Python.
    bpy.context.preferences.addons["fourveo_import"].preferences.package_folder = package_dir
    bpy.ops.wm.save_userpref()  # the farm render (another Blender) finds the add-on enabled


def live_collection():
    found = [c for c in bpy.data.collections if c.get("fourveo_scene")]
    check(len(found) == 1, "one collection is linked to a Fourveo scene")
    return found[0]


def read_obj(path):
    """{object name: (positions in Blender axes, triangles from the object's first vertex)}."""
    objects, current, first = {}, None, 0
    positions = []
    with open(path) as f:
        for line in f:
            words = line.split()
            if not words:
                continue
            if words[0] == "o":
                current = objects.setdefault(words[1], ([], []))
                first = len(positions)
            elif words[0] == "v":
                x, y, z = (float(w) for w in words[1:4])
                positions.append((x, -z, y))  # Fourveo's Y up as Blender's OBJ importer turns it
                current[0].append(positions[-1])
            elif words[0] == "f":
                corners = [int(w.split("/")[0]) - 1 - first for w in words[1:]]
                if len(corners) != 3:
                    raise SystemExit(f"FAIL: {path}: a face that is not a triangle")
                current[1].append(tuple(corners))
    return objects


def mesh_of(obj):
    positions = [tuple(v.co) for v in obj.data.vertices]
    triangles = [tuple(p.vertices) for p in obj.data.polygons]
    return positions, triangles


def compare_with_export(collection, obj_dir, prefix, frames):
    """At each frame, every linked object's mesh is fourveo-cli export's OBJ of that frame
    (OBJ_DIR/PREFIX.####.obj): positions to 1e-6, the same triangles, its one material kept."""
    scene = bpy.context.scene
    materials = {o.name: o.data.materials[0] for o in collection.objects}
    for frame in frames:
        scene.frame_set(frame)
        exported = read_obj(os.path.join(obj_dir, "%s.%04d.obj" % (prefix, frame)))
        for obj in collection.objects:
            positions, triangles = mesh_of(obj)
            want_positions, want_triangles = exported.get(obj.name, ([], []))
            check(len(positions) == len(want_positions),
                  f"frame {frame}: {obj.name} has the export's {len(want_positions)} vertices")
            worst = max((abs(a - b) for p, q in zip(positions, want_positions)
                         for a, b in zip(p, q)), default=0.0)
            check(worst <= 1e-6, f"frame {frame}: {obj.name}'s vertices are the export's "
                                 f"(largest difference {worst:.2g})")
            check(triangles == want_triangles,
                  f"frame {frame}: {obj.name} has the export's {len(want_triangles)} triangles")
            check(obj.data.materials[0] == materials[obj.name] and len(obj.data.materials) == 1,
                  f"frame {frame}: {obj.name} keeps its one material")


def step_skinned(package_dir, scene_path, obj_dir):
    """The skinned hyper-tentacle linked live: the add-on shows the deformed cross-section the
    export writes, frame by frame, and it bends (its vertices differ between the frames)."""
    enable_addon(package_dir)
    bpy.data.objects.remove(bpy.data.objects["Cube"])
    check(bpy.ops.import_scene.fourveo_scene(filepath=scene_path) == {"FINISHED"},
          "the skinned scene links")
    collection = live_collection()
    names = sorted(o.name for o in collection.objects)
    check("tentacle" in names, f"the tentacle is linked ({names})")
    frames = (1, 60, 120)
    compare_with_export(collection, obj_dir, "tentacle", frames)
    tentacle = collection.objects["tentacle"]
    shapes = []
    for frame in frames:
        bpy.context.scene.frame_set(frame)
        shapes.append(mesh_of(tentacle)[0])
    check(shapes[0] != shapes[1] and shapes[1] != shapes[2],
          "the tentacle's cross-section changes as the chain bends")


def step_link(package_dir, scene_path, obj_dir, blend):
    enable_addon(package_dir)
    scene = bpy.context.scene
    bpy.data.objects.remove(bpy.data.objects["Cube"])  # the factory scene's cube
    result = bpy.ops.import_scene.fourveo_scene(filepath=scene_path)
    check(result == {"FINISHED"}, "File > Import > Fourveo Scene links the scene")
    collection = live_collection()
    names = sorted(o.name for o in collection.objects)
    check(names == ["ground", "hypercube", "hypersphere"],
          f"one object per Fourveo shape and 3D object ({names})")
    material_count = len(bpy.data.materials)
    compare_with_export(collection, obj_dir, "pt", FRAMES)
    meshes_before = len(bpy.data.meshes)
    for frame in range(1, 61, 7):
        scene.frame_set(frame)
    check(len(bpy.data.materials) == material_count, "no material is made per frame")
    check(len(bpy.data.meshes) == meshes_before, "a frame change makes no new mesh")
    # Sub-frames: a motion-blur step between two frames shows geometry between them.
    sphere = collection.objects["hypersphere"]
    scene.frame_set(45, subframe=0.0)
    at45 = mesh_of(sphere)[0]
    scene.frame_set(45, subframe=0.5)
    half = mesh_of(sphere)[0]
    scene.frame_set(46, subframe=0.0)
    at46 = mesh_of(sphere)[0]
    check(half != at45 and half != at46, "sub-frame 45.5 shows neither frame 45 nor frame 46")
    # Motion blur: with it on, every mesh has the "velocity" point attribute Cycles reads; the
    # static ground does not move, the travelling hypersphere does. Without it, none is made.
    check(all(o.data.attributes.get("velocity") is None for o in collection.objects),
          "without motion blur the meshes carry no velocities")
    scene.render.use_motion_blur = True
    scene.frame_set(45)
    for obj in collection.objects:
        attribute = obj.data.attributes.get("velocity")
        check(attribute is not None and len(attribute.data) == len(obj.data.vertices),
              f"{obj.name} has a velocity per vertex")
    ground = [tuple(v.vector) for v in collection.objects["ground"].data.attributes["velocity"].data]
    check(all(v == (0.0, 0.0, 0.0) for v in ground), "the static ground has zero velocities")
    moving = [tuple(v.vector) for v in sphere.data.attributes["velocity"].data]
    check(any(any(abs(c) > 1e-3 for c in v) for v in moving), "the hypersphere's vertices move")
    scene.render.use_motion_blur = False
    scene.frame_set(46)
    check(all(o.data.attributes.get("velocity") is None for o in collection.objects),
          "motion blur turned off again: the velocities go")
    render = scene.render
    render.engine = "CYCLES"
    scene.cycles.samples = 16
    scene.cycles.device = "CPU"
    scene.cycles.use_denoising = False  # Debian's Blender has no OpenImageDenoise
    scene.cycles.seed = 1
    render.resolution_x = render.resolution_y = 64
    render.resolution_percentage = 100
    render.image_settings.file_format = "PNG"
    scene.frame_set(1)
    bpy.ops.wm.save_as_mainfile(filepath=blend)


def render_to(path):
    bpy.context.scene.render.filepath = path
    bpy.ops.render.render(write_still=True)


def step_objrender(obj_dir, blend, out_dir):
    bpy.ops.wm.open_mainfile(filepath=blend)
    scene = bpy.context.scene
    live = live_collection()
    live.hide_render = True
    for frame in (1, 30, 59):
        scene.frame_set(frame)
        before = set(bpy.data.objects)
        bpy.ops.wm.obj_import(filepath=os.path.join(obj_dir, "pt.%04d.obj" % frame))
        imported = [o for o in bpy.data.objects if o not in before]
        render_to(os.path.join(out_dir, "obj_%04d.png" % frame))
        for obj in imported:
            bpy.data.objects.remove(obj)


def step_reload(package_dir, scene_path):
    enable_addon(package_dir)
    sys.path.insert(0, package_dir)
    import fourveo

    scene = bpy.context.scene
    check(bpy.ops.import_scene.fourveo_scene(filepath=scene_path) == {"FINISHED"},
          "the copy of the scene links")
    collection = live_collection()
    ground = collection.objects["ground"]
    scene.frame_set(10)
    before = mesh_of(ground)[0]
    # The artist moves the ground in the studio and saves.
    time.sleep(0.05)  # a new modification time, even on a coarse clock
    edited = fourveo.open(scene_path)
    edited.node("ground").set("tx", edited.node("ground").get("tx") + 2.0)
    edited.save()
    scene.frame_set(11)
    scene.frame_set(10)
    after = mesh_of(ground)[0]
    moved = [b[0] - a[0] for a, b in zip(before, after)]
    check(len(after) == len(before) and all(abs(d - 2.0) < 1e-5 for d in moved),
          "after the file changes on disk the ground is 2 further along x")
    check(collection["fourveo_error"] == "", "no error is kept after a good reload")
    # A broken file: the reload says where it is wrong and the meshes stay as they were.
    with open(scene_path) as f:
        text = f.read()
    with open(scene_path, "w") as f:
        f.write(text.replace('"nodes"', '"nodes": 3, "nodez"', 1))
    try:
        bpy.ops.scene.fourveo_reload()
        reported = ""
    except RuntimeError as report:  # an operator's ERROR report, raised in a script
        reported = str(report)
    error = collection["fourveo_error"]
    check(error and error in reported,
          f"Reload Fourveo Scenes reports the broken file's error in Blender's report ({reported})")
    check(error.startswith(scene_path + ":") and error.split(":")[1].isdigit(),
          f"the error names the file and line ({error})")
    scene.frame_set(12)
    scene.frame_set(10)
    check(mesh_of(ground)[0] == after, "the broken file leaves the previous mesh")
    os.remove(scene_path)
    scene.frame_set(11)
    scene.frame_set(10)
    check("No such file" in collection["fourveo_error"] and mesh_of(ground)[0] == after,
          f"a deleted file leaves the previous mesh ({collection['fourveo_error']})")
    with open(scene_path, "w") as f:
        f.write(text)
    check(bpy.ops.scene.fourveo_reload() == {"FINISHED"}, "the file back, the reload succeeds")


def step_timing(package_dir, *scenes):
    enable_addon(package_dir)
    for path in scenes:
        for obj in list(bpy.data.objects):
            bpy.data.objects.remove(obj)
        for c in list(bpy.data.collections):
            bpy.data.collections.remove(c)
        check(bpy.ops.import_scene.fourveo_scene(filepath=path) == {"FINISHED"},
              f"{os.path.basename(path)} links")
        scene = bpy.context.scene
        for blur in (False, True):  # with motion blur the velocities are computed too
            scene.render.use_motion_blur = blur
            times = []
            for frame in range(2, 26):
                start = time.perf_counter()
                scene.frame_set(frame)
                times.append(time.perf_counter() - start)
            triangles = sum(len(o.data.polygons) for c in bpy.data.collections
                            for o in c.objects)
            times.sort()
            print("timing: %s%s: frame change %.1f ms median, %.1f ms slowest of %d (%d "
                  "triangles shown)" % (os.path.basename(path),
                                        " with motion blur" if blur else "",
                                        1e3 * times[len(times) // 2], 1e3 * times[-1],
                                        len(times), triangles))


{"link": step_link, "objrender": step_objrender, "reload": step_reload,
 "skinned": step_skinned, "timing": step_timing}[STEP](*ARGS)
