"""A live Fourveo scene in Blender: the add-on's File > Import > Fourveo Scene (.fourveo).

The scene file is linked, not converted: one Blender object per Fourveo 4D shape and 3D object,
whose mesh is rebuilt from the library at every frame change, sub-frames included (motion-blur
steps), with no OBJ files in between. Only the shown frame is in memory. Each object keeps one
material. When the .fourveo file changes on disk the scene is read again (the artist saves in
the studio and Blender follows); a file that cannot be read leaves the previous meshes and says
why, with the file, line and what is wrong.

What is kept in the .blend is the collection with the file's path (custom property
"fourveo_scene") and its objects (custom property "fourveo_node": the node id), so a .blend
saved with a link relinks on load, as farm renders (blender -b shot.blend -a) need.

Needs bpy: imported by the add-on, inside Blender only.
"""
import math
import os
from array import array

import bpy

from . import FourveoError
from . import open as open_scene

SCENE_PROPERTY = "fourveo_scene"  # on the collection: the linked .fourveo file
ERROR_PROPERTY = "fourveo_error"  # on the collection: why the last reload failed, or ""
NODE_PROPERTY = "fourveo_node"  # on each object: the node it shows
VELOCITY_ATTRIBUTE = "velocity"  # the point attribute Cycles' motion blur reads
CREASE_DEGREES = 30.0  # Fourveo's own crease angle for cross-section normals (slice.h)

_links = {}  # collection name -> Link


class Link:
    """One linked .fourveo file: its scene, its collection, and the file's time stamp."""

    def __init__(self, collection, path):
        self.collection_name = collection.name
        self.path = os.path.abspath(path)
        self.scene = None
        self.mtime = None
        self.shown_frame = None

    @property
    def collection(self):
        return bpy.data.collections.get(self.collection_name)

    def load(self):
        """Reads the file again; on failure keeps the previous scene and raises FourveoError."""
        try:
            mtime = os.stat(self.path).st_mtime_ns
        except OSError as error:
            raise FourveoError(f"{self.path}: {error.strerror}") from None
        scene = open_scene(self.path)  # raises FourveoError with the located message
        self.scene, self.mtime, self.shown_frame = scene, mtime, None
        self._make_objects()

    def changed_on_disk(self):
        try:
            return os.stat(self.path).st_mtime_ns != self.mtime
        except OSError:
            return self.mtime is not None  # deleted: the next load says so

    def _objects_by_node(self):
        collection = self.collection
        if collection is None:
            return {}
        return {obj.get(NODE_PROPERTY): obj for obj in collection.objects
                if obj.get(NODE_PROPERTY) is not None}

    def _make_objects(self):
        """An object (with a mesh and one material) for every shape4 and object3 node that has
        none yet; nodes the file no longer has lose theirs."""
        collection = self.collection
        existing = self._objects_by_node()
        wanted = [n for n in self.scene.nodes() if n.type in ("shape4", "object3")]
        for node in wanted:
            if node.id in existing:
                existing[node.id].name = node.name
                continue
            mesh = bpy.data.meshes.new(node.name)
            mesh.materials.append(_material(node))
            obj = bpy.data.objects.new(node.name, mesh)
            obj[NODE_PROPERTY] = node.id
            collection.objects.link(obj)
        ids = {n.id for n in wanted}
        for node_id, obj in existing.items():
            if node_id not in ids:
                mesh = obj.data
                bpy.data.objects.remove(obj)
                if mesh is not None and mesh.users == 0:
                    bpy.data.meshes.remove(mesh)

    def show(self, frame, velocities=False):
        """Rebuilds every object's mesh for `frame` (a real number: 12.25 is a sub-frame), with
        the "velocity" attribute when `velocities` (the render has motion blur: computing them
        costs a second evaluation, which scrubbing without blur need not pay)."""
        if self.scene is None:
            return
        geometry = self.scene.geometry(frame, z_up=True, velocities=velocities)
        positions = _array("f", geometry.flat("positions"))
        velocity = _array("f", geometry.flat("velocities")) if velocities else None
        triangles = _array("i", geometry.flat("local_triangles"))
        placed = {}
        for node_id, first_vertex, vertex_count, first_triangle, triangle_count in geometry.objects():
            placed[node_id] = (first_vertex, vertex_count, first_triangle, triangle_count)
        for node_id, obj in self._objects_by_node().items():
            first_vertex, vertex_count, first_triangle, triangle_count = placed.get(
                node_id, (0, 0, 0, 0))
            _fill_mesh(obj.data,
                       positions[3 * first_vertex:3 * (first_vertex + vertex_count)],
                       triangles[3 * first_triangle:3 * (first_triangle + triangle_count)],
                       vertex_count, triangle_count,
                       velocity[3 * first_vertex:3 * (first_vertex + vertex_count)]
                       if velocity is not None else None)
        self.shown_frame = frame


def _array(code, view):
    """An array.array copy of a flat view, made in C (one memcpy): Blender's foreach_set takes
    array.array and numpy buffers, not every memoryview (3.4 refuses a cast one)."""
    values = array(code)
    values.frombytes(view.tobytes() if hasattr(view, "dtype") else view.cast("B"))
    return values


def _material(node):
    """One Principled BSDF material per object, coloured as the node is at its scene's start
    (what fourveo-cli export's .mtl says: Kd, d)."""
    start = node.scene.time_range()[0]
    colour = [node.get(c, start) for c in ("colorR", "colorG", "colorB", "colorA")]
    material = bpy.data.materials.new(node.name)
    material.diffuse_color = colour
    material.use_nodes = True
    bsdf = next((n for n in material.node_tree.nodes if n.type == "BSDF_PRINCIPLED"), None)
    if bsdf is not None:
        bsdf.inputs["Base Color"].default_value = (colour[0], colour[1], colour[2], 1.0)
        bsdf.inputs["Alpha"].default_value = colour[3]
    if colour[3] < 1.0:
        material.blend_method = "BLEND"
    return material


def _fill_mesh(mesh, positions, triangles, vertex_count, triangle_count, velocities):
    """Replaces the mesh's geometry (its material stays): foreach_set from the library's
    arrays, no per-vertex Python. The "velocity" point attribute is what Cycles' motion blur
    reads (units per second), so a changing cross-section blurs as it moves."""
    mesh.clear_geometry()
    if triangle_count:
        mesh.vertices.add(vertex_count)
        mesh.loops.add(3 * triangle_count)
        mesh.polygons.add(triangle_count)
        mesh.vertices.foreach_set("co", positions)
        mesh.loops.foreach_set("vertex_index", triangles)
        mesh.polygons.foreach_set("loop_start", array("i", range(0, 3 * triangle_count, 3)))
        mesh.polygons.foreach_set("loop_total", array("i", [3]) * triangle_count)
        mesh.polygons.foreach_set("use_smooth", array("b", [1]) * triangle_count)
        if velocities is not None:
            velocity = mesh.attributes.get(VELOCITY_ATTRIBUTE) or mesh.attributes.new(
                VELOCITY_ATTRIBUTE, "FLOAT_VECTOR", "POINT")
            velocity.data.foreach_set("vector", velocities)
    stale = mesh.attributes.get(VELOCITY_ATTRIBUTE)
    if velocities is None and stale is not None:
        mesh.attributes.remove(stale)  # no motion blur: no velocities left from an earlier frame
    # Smooth across the cut, sharp at creases: the look of Fourveo's own normals.
    mesh.use_auto_smooth = True
    mesh.auto_smooth_angle = math.radians(CREASE_DEGREES)
    mesh.update()


def link(context, path):
    """Links `path` into the scene as a new collection; returns the Link. FourveoError when
    the file cannot be read (nothing is made then)."""
    scene = open_scene(path)  # fails before anything is made in Blender
    del scene
    name = "Fourveo " + os.path.splitext(os.path.basename(path))[0]
    collection = bpy.data.collections.new(name)
    collection[SCENE_PROPERTY] = os.path.abspath(path)
    collection[ERROR_PROPERTY] = ""
    context.scene.collection.children.link(collection)
    live = Link(collection, path)
    live.load()
    _links[collection.name] = live
    live.show(current_frame(context.scene), wants_velocities(context.scene))
    return live


def current_frame(scene):
    return scene.frame_current + scene.frame_subframe


def wants_velocities(scene):
    """Cycles reads the velocity attribute for motion blur; without blur it is not made."""
    return bool(scene.render.use_motion_blur)


def links():
    """The live links of the open .blend, relinked from its collections when it was loaded."""
    for collection in bpy.data.collections:
        path = collection.get(SCENE_PROPERTY)
        if path and collection.name not in _links:
            live = Link(collection, path)
            try:
                live.load()
                collection[ERROR_PROPERTY] = ""
            except FourveoError as error:
                collection[ERROR_PROPERTY] = str(error)
                print(f"Fourveo: {error}")
            _links[collection.name] = live
    for name in [n for n in _links if bpy.data.collections.get(n) is None]:
        del _links[name]
    return list(_links.values())


def reload(live):
    """Reads the file again and shows the current frame; on failure the previous meshes stay
    and the collection's fourveo_error holds the located message (returned too)."""
    collection = live.collection
    try:
        live.load()
    except FourveoError as error:
        collection[ERROR_PROPERTY] = str(error)
        return str(error)
    collection[ERROR_PROPERTY] = ""
    live.show(current_frame(bpy.context.scene), wants_velocities(bpy.context.scene))
    return ""


def on_frame_change(scene):
    """frame_change_post: each link shows the new frame, after a reload if its file changed."""
    for live in links():
        if live.changed_on_disk():
            message = reload(live)
            if message:
                print(f"Fourveo: {message}")
        live.show(current_frame(scene), wants_velocities(scene))


def poll_files():
    """A timer: reloads the links whose file changed, so Blender follows the studio's saves
    without a frame change. Returns the seconds to the next poll."""
    for live in links():
        if live.changed_on_disk():
            message = reload(live)
            if message:
                print(f"Fourveo: {message}")
    return 1.0


def forget():
    """Drops every link (the add-on is disabled, or another .blend is loaded)."""
    _links.clear()
