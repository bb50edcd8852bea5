# Run by blender_test.cpp inside Blender:
#   blender -b --factory-startup --python-exit-code 1 --python blender_import_check.py -- MANIFEST
# MANIFEST (JSON) lists OBJ files with, per object, the vertex and face counts and the bounds
# fourveo-cli wrote. Each file is imported into an empty scene with Blender's own OBJ importer
# (forward -Z, up Y) and checked: same objects, same counts, bounds turned to Blender's Z up,
# every edge shared by exactly two faces (manifold), and the object's material from the .mtl
# with its Kd as the Principled BSDF's base colour.
# Any mismatch raises, so Blender exits with code 1.
import json
import sys

import bmesh
import bpy

manifest = json.load(open(sys.argv[sys.argv.index("--") + 1]))
importer = manifest.get("importer", "new")


def fail(message):
    raise RuntimeError("fourveo: " + message)


def import_obj(path):
    bpy.ops.wm.read_factory_settings(use_empty=True)
    if importer == "new":
        bpy.ops.wm.obj_import(filepath=path, forward_axis="NEGATIVE_Z", up_axis="Y")
    else:
        bpy.ops.import_scene.obj(filepath=path, axis_forward="-Z", axis_up="Y", split_mode="ON")


checked = 0
for entry in manifest["files"]:
    path = entry["file"]
    import_obj(path)
    meshes = {o.name: o for o in bpy.context.scene.objects if o.type == "MESH"}
    expected = entry["objects"]
    if sorted(meshes) != sorted(expected):
        fail("%s: objects %s, expected %s" % (path, sorted(meshes), sorted(expected)))
    for name, want in expected.items():
        obj = meshes[name]
        mesh = obj.data
        if len(mesh.vertices) != want["vertices"] or len(mesh.polygons) != want["faces"]:
            fail("%s: %s has %d vertices and %d faces, expected %d and %d" % (
                path, name, len(mesh.vertices), len(mesh.polygons), want["vertices"],
                want["faces"]))
        bm = bmesh.new()
        bm.from_mesh(mesh)
        bad = [e.index for e in bm.edges if len(e.link_faces) != 2 or not e.is_manifold]
        bm.free()
        if bad:
            fail("%s: %s has %d non-manifold edges" % (path, name, len(bad)))
        # OBJ (x, y, z) with Y up arrives in Blender as (x, -z, y).
        lo, hi = want["min"], want["max"]
        blo = (lo[0], -hi[2], lo[1])
        bhi = (hi[0], -lo[2], hi[1])
        world = [obj.matrix_world @ v.co for v in mesh.vertices]
        for axis in range(3):
            got_lo = min(p[axis] for p in world)
            got_hi = max(p[axis] for p in world)
            if abs(got_lo - blo[axis]) > 1e-4 or abs(got_hi - bhi[axis]) > 1e-4:
                fail("%s: %s spans %g..%g on Blender axis %d, expected %g..%g" % (
                    path, name, got_lo, got_hi, axis, blo[axis], bhi[axis]))
        material = obj.active_material
        if material is None or material.name.split(".")[0] != want["material"]:
            fail("%s: %s has material %s, expected %s" % (
                path, name, material.name if material else None, want["material"]))
        bsdf = [n for n in material.node_tree.nodes if n.type == "BSDF_PRINCIPLED"]
        colour = list(bsdf[0].inputs["Base Color"].default_value)[:3] if bsdf else None
        if colour is None or max(abs(a - b) for a, b in zip(colour, want["kd"])) > 1e-5:
            fail("%s: %s has base colour %s, expected Kd %s" % (path, name, colour, want["kd"]))
        checked += 1

print("FOURVEO-BLENDER-OK %d files, %d objects" % (len(manifest["files"]), checked))
