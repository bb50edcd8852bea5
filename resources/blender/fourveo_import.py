# Fourveo for Blender (3.4 and later): a live Fourveo scene, and the OBJ sequence importer.
#
# File > Import > Fourveo Scene (.fourveo) links a scene file: one object per Fourveo object,
# whose mesh the Fourveo library rebuilds at every frame change (sub-frames too), and which
# follows the file when the studio saves it. It needs the Python package `fourveo` (installed
# with Fourveo, or a folder given in the add-on's preferences); the logic is the package's
# fourveo.blender. See docs/blender.md, "A live Fourveo scene".
#
# fourveo-cli export writes a 4D scene as one OBJ file per frame (name.0001.obj, ...) with one
# shared name.mtl. This add-on imports such a sequence as ONE object whose mesh follows the
# current frame: one mesh datablock per frame file, swapped by a frame_change_post handler.
#
# Install: Edit > Preferences > Add-ons > Install..., pick this file, enable "Import-Export:
# Fourveo OBJ Sequence". Then File > Import > Fourveo OBJ Sequence (.obj) and pick any frame
# file of the sequence. See docs/blender.md.
#
# The OBJ reader is Fourveo's own: it reads what Fourveo's writer writes (v, vt, vn, f, l, o,
# usemtl, mtllib, # comments) and stops with "file:line: what is wrong" on anything else, so a
# file from another program is refused rather than half read.

bl_info = {
    "name": "Fourveo OBJ Sequence",
    "author": "Fourveo",
    "version": (0, 2, 0),
    "blender": (3, 4, 0),
    "location": "File > Import > Fourveo Scene (.fourveo), Fourveo OBJ Sequence (.obj)",
    "description": "Link a Fourveo scene live (meshes rebuilt at every frame), or import a "
    "fourveo-cli OBJ export (name.####.obj) as one object whose mesh follows the current frame",
    "category": "Import-Export",
}

import bisect
import operator
import os
import re
import sys
from array import array

import bpy
from bpy.app.handlers import persistent
from bpy.props import (BoolProperty, CollectionProperty, IntProperty, PointerProperty,
                       StringProperty)
from bpy_extras.io_utils import ImportHelper, axis_conversion, orientation_helper


class FourveoError(Exception):
    """A file that cannot be read, with "file:line: what is wrong" as its message."""


# ---------------------------------------------------------------------------------------------
# Finding the sequence
# ---------------------------------------------------------------------------------------------

# name.0001.obj: the frame number is the last run of digits before the extension. A '-' right
# before it is its sign when a separator (or nothing) comes before the '-': Fourveo writes frame
# -1 as name.-001.obj, but shot-0001.obj is frame 1 of "shot-".
_FRAME_FILE = re.compile(r"^(.*?)(\d+)(\.obj)$", re.IGNORECASE)


def split_frame_file(filename):
    """(prefix, frame, extension) of a frame file name, or None when it has no frame number."""
    m = _FRAME_FILE.match(filename)
    if not m:
        return None
    prefix, digits, ext = m.groups()
    frame = int(digits)
    if prefix.endswith("-") and (len(prefix) == 1 or prefix[-2] in "._ "):
        prefix, frame = prefix[:-1], -frame
    return prefix, frame, ext


def find_sequence(path):
    """The frame files next to `path` that share its name: (folder, prefix, {frame: filename})."""
    folder, filename = os.path.split(os.path.abspath(path))
    parts = split_frame_file(filename)
    if parts is None:
        raise FourveoError(
            "%s: not a frame of a sequence (expected name.####.obj, as fourveo-cli export "
            "writes); for one OBJ file use File > Import > Wavefront (.obj)" % path)
    prefix, _, ext = parts
    pattern = re.compile("^" + re.escape(prefix) + r"(-?\d+)" + re.escape(ext) + "$")
    frames = {}
    try:
        names = os.listdir(folder)
    except OSError as e:
        raise FourveoError("%s: cannot list the folder: %s" % (folder, e.strerror))
    for name in names:
        m = pattern.match(name)
        if not m:
            continue
        frame = int(m.group(1))
        if frame in frames:
            raise FourveoError("%s: frame %d is also %s; the sequence must have one file a "
                               "frame" % (os.path.join(folder, name), frame, frames[frame]))
        frames[frame] = name
    if not frames:
        raise FourveoError("%s: no such file" % path)
    return folder, prefix, frames


def sequence_name(prefix):
    """The object's name: the files' name without the frame number ("pt." -> "pt")."""
    return prefix.rstrip("._- ") or "fourveo"


# ---------------------------------------------------------------------------------------------
# Reading: the .mtl and one frame's .obj
# ---------------------------------------------------------------------------------------------


def _numbers(path, lineno, words, count, what):
    if len(words) != count + 1:
        raise FourveoError("%s:%d: %s needs %d numbers, found %d" %
                           (path, lineno, what, count, len(words) - 1))
    try:
        return [float(w) for w in words[1:]]
    except ValueError:
        raise FourveoError("%s:%d: %s: not a number in '%s'" %
                           (path, lineno, what, " ".join(words[1:])))


def read_mtl(path):
    """[(name, (r, g, b), alpha)] in file order, as Fourveo's writer writes them: newmtl, Kd, d."""
    try:
        with open(path, "rb") as f:
            text = f.read().decode("utf-8")
    except OSError as e:
        raise FourveoError("%s: cannot read the material library: %s" % (path, e.strerror))
    except UnicodeDecodeError:
        raise FourveoError("%s: not UTF-8 text" % path)
    materials = []
    for lineno, line in enumerate(text.split("\n"), 1):
        words = line.split()
        if not words or words[0].startswith("#"):
            continue
        key = words[0]
        if key == "newmtl":
            name = line.strip()[len("newmtl"):].strip()
            if not name:
                raise FourveoError("%s:%d: newmtl without a name" % (path, lineno))
            if any(m[0] == name for m in materials):
                raise FourveoError("%s:%d: material '%s' is defined twice" % (path, lineno, name))
            materials.append([name, (0.8, 0.8, 0.8), 1.0])
        elif key in ("Kd", "d"):
            if not materials:
                raise FourveoError("%s:%d: %s before any newmtl" % (path, lineno, key))
            if key == "Kd":
                materials[-1][1] = tuple(_numbers(path, lineno, words, 3, "Kd"))
            else:
                materials[-1][2] = _numbers(path, lineno, words, 1, "d")[0]
        else:
            raise FourveoError("%s:%d: '%s' is not written by Fourveo (this add-on reads newmtl, "
                               "Kd and d)" % (path, lineno, key))
    return [tuple(m) for m in materials]


class ObjFrame:
    """One frame file, flattened into the arrays a Blender mesh is made from."""

    def __init__(self):
        self.positions = array("f")  # x y z per vertex
        self.normals = array("f")  # x y z per vn
        self.loop_vertex = array("i")  # vertex per face corner
        self.loop_normal = array("i")  # vn per face corner, -1 for none
        self.face_start = array("i")  # first corner of each face
        self.face_size = array("i")
        self.face_material = array("i")  # index into the sequence's material list
        self.edges = array("i")  # vertex pairs of `l` lines
        self.objects = []  # names of the `o` groups, in file order
        self.mtllibs = []


def _index(path, lineno, text, count, what):
    """A 1-based (or negative, relative) OBJ index as a 0-based one; checked against `count`."""
    try:
        i = int(text)
    except ValueError:
        raise FourveoError("%s:%d: '%s' is not a %s index" % (path, lineno, text, what))
    j = i - 1 if i > 0 else count + i
    if i == 0 or not 0 <= j < count:
        raise FourveoError("%s:%d: %s index %d is out of range (%d so far)" %
                           (path, lineno, what, i, count))
    return j


# Runs of face lines in one of the four corner forms Fourveo writes, all triangles: checked by
# one regular expression, then converted with C-speed splits and maps.
_FACE_FORMS = {
    "v": (r"\d+", 1),
    "v/vt": (r"\d+/\d+", 2),
    "v//vn": (r"\d+//\d+", 2),
    "v/vt/vn": (r"\d+/\d+/\d+", 3),
}
_FACE_RUNS = {
    form: re.compile(r"(?:f %s %s %s\n)*" % (c, c, c)) for form, (c, _) in _FACE_FORMS.items()
}


def _corner_form(corner):
    if "//" in corner:
        return "v//vn"
    return ("v", "v/vt", "v/vt/vn", None)[min(corner.count("/"), 3)]


def _one_based(values, count):
    """`values` (1-based, all positive) as 0-based, or None when one is out of range."""
    if values and (min(values) < 1 or max(values) > count):
        return None
    return array("i", map((-1).__add__, values))


class _ObjReader:
    """Reads one frame file. Runs of v, vn and f lines go through a bulk path; a run it does
    not recognise exactly, and every other line, goes through `line()`, which also gives the
    "file:line: what is wrong" messages."""

    def __init__(self, path, material_index):
        self.path = path
        self.material_index = material_index
        self.out = ObjFrame()
        self.nv = self.nvn = self.nvt = 0
        self.material = -1

    def read(self, text):
        lines = text.split("\n")
        n = len(lines)
        i = 0
        while i < n:
            line = lines[i]
            if line[:2] in ("v ", "f ") or line[:3] == "vn ":
                prefix = "vn " if line[:3] == "vn " else line[:2]
                j = i + 1
                while j < n and lines[j].startswith(prefix):
                    j += 1
                run = lines[i:j]
                if prefix == "f ":
                    done = self.faces(run, i + 1)
                else:
                    done = self.vectors(run, prefix == "v ")
                if not done:
                    for k in range(i, j):
                        self.line(lines[k], k + 1)
                i = j
            else:
                self.line(line, i + 1)
                i += 1
        return self.out

    def vectors(self, run, positions):
        tokens = " ".join(run).split()
        m = len(run)
        key = "v" if positions else "vn"
        if len(tokens) != 4 * m or tokens.count(key) != m or tokens[0::4].count(key) != m:
            return False
        del tokens[0::4]
        try:
            values = array("f", map(float, tokens))
        except ValueError:
            return False
        if positions:
            self.out.positions.extend(values)
            self.nv += m
        else:
            self.out.normals.extend(values)
            self.nvn += m
        return True

    def faces(self, run, lineno):
        if self.material < 0 and self.material_index:
            raise FourveoError("%s:%d: face before any usemtl" % (self.path, lineno))
        words = run[0].split()
        form = _corner_form(words[1]) if len(words) == 4 else None
        if form is None:
            return False
        text = "\n".join(run) + "\n"
        if not _FACE_RUNS[form].fullmatch(text):
            return False
        tokens = text.replace("/", " ").split()
        per_corner = _FACE_FORMS[form][1]
        stride = 1 + 3 * per_corner
        del tokens[0::stride]
        values = array("i", map(int, tokens))
        vertices = _one_based(values[0::per_corner], self.nv)
        if vertices is None:
            return False
        a, b, c = vertices[0::3], vertices[1::3], vertices[2::3]
        if any(map(operator.eq, a, b)) or any(map(operator.eq, b, c)) or any(
                map(operator.eq, a, c)):
            return False
        if form in ("v/vt", "v/vt/vn"):
            if _one_based(values[1::per_corner], self.nvt) is None:
                return False
        m = len(run)
        if form in ("v//vn", "v/vt/vn"):
            normals = _one_based(values[per_corner - 1::per_corner], self.nvn)
            if normals is None:
                return False
        else:
            normals = array("i", [-1]) * (3 * m)
        out = self.out
        start = len(out.loop_vertex)
        out.loop_vertex.extend(vertices)
        out.loop_normal.extend(normals)
        out.face_start.extend(range(start, start + 3 * m, 3))
        out.face_size.extend(array("i", [3]) * m)
        out.face_material.extend(array("i", [max(self.material, 0)]) * m)
        return True

    def line(self, line, lineno):
        path, out = self.path, self.out
        words = line.split()
        if not words:
            return
        key = words[0]
        if key == "v":
            out.positions.extend(_numbers(path, lineno, words, 3, "v"))
            self.nv += 1
        elif key == "vn":
            out.normals.extend(_numbers(path, lineno, words, 3, "vn"))
            self.nvn += 1
        elif key == "vt":
            # Fourveo writes 3D texture coordinates (u v w) only when asked; they are checked
            # and counted so that faces can refer to them, but not imported.
            if len(words) not in (3, 4):
                _numbers(path, lineno, words, 3, "vt")
            _numbers(path, lineno, words, len(words) - 1, "vt")
            self.nvt += 1
        elif key == "f":
            self.face(words[1:], lineno)
        elif key == "l":
            ends = [_index(path, lineno, w.split("/")[0], self.nv, "vertex") for w in words[1:]]
            if len(ends) < 2:
                raise FourveoError("%s:%d: a line needs at least 2 vertices" % (path, lineno))
            for a, b in zip(ends, ends[1:]):
                if a == b:
                    raise FourveoError("%s:%d: a line from a vertex to itself" % (path, lineno))
                out.edges.append(a)
                out.edges.append(b)
        elif key == "o":
            out.objects.append(line.strip()[1:].strip())
        elif key == "usemtl":
            name = line.strip()[len("usemtl"):].strip()
            if name not in self.material_index:
                raise FourveoError("%s:%d: material '%s' is not in the sequence's material "
                                   "library" % (path, lineno, name))
            self.material = self.material_index[name]
        elif key == "mtllib":
            out.mtllibs.append(line.strip()[len("mtllib"):].strip())
        elif key.startswith("#"):
            return
        else:
            raise FourveoError("%s:%d: '%s' is not written by Fourveo's OBJ writer (this add-on "
                               "reads v, vt, vn, f, l, o, usemtl and mtllib)" %
                               (path, lineno, key))

    def face(self, corners, lineno):
        path, out = self.path, self.out
        if len(corners) < 3:
            raise FourveoError("%s:%d: a face needs at least 3 corners, found %d" %
                               (path, lineno, len(corners)))
        if self.material < 0 and self.material_index:
            raise FourveoError("%s:%d: face before any usemtl" % (path, lineno))
        vertices, normals = [], []
        for corner in corners:
            parts = corner.split("/")
            if len(parts) > 3:
                raise FourveoError("%s:%d: '%s' is not v, v/vt, v//vn or v/vt/vn" %
                                   (path, lineno, corner))
            vertices.append(_index(path, lineno, parts[0], self.nv, "vertex"))
            if len(parts) >= 2 and parts[1]:
                _index(path, lineno, parts[1], self.nvt, "texture coordinate")
            normals.append(_index(path, lineno, parts[2], self.nvn, "normal")
                           if len(parts) == 3 else -1)
        if len(set(vertices)) != len(vertices):
            raise FourveoError("%s:%d: the face uses a vertex twice" % (path, lineno))
        if -1 in normals and any(k >= 0 for k in normals):
            raise FourveoError("%s:%d: some corners have a normal and some not" % (path, lineno))
        out.face_start.append(len(out.loop_vertex))
        out.face_size.append(len(corners))
        out.face_material.append(max(self.material, 0))
        out.loop_vertex.extend(vertices)
        out.loop_normal.extend(normals)


def read_obj(path, material_index):
    """Reads one Fourveo frame file. `material_index` maps the .mtl's names to slot numbers."""
    try:
        with open(path, "rb") as f:
            text = f.read().decode("utf-8")
    except OSError as e:
        raise FourveoError("%s: cannot read: %s" % (path, e.strerror))
    except UnicodeDecodeError:
        raise FourveoError("%s: not UTF-8 text" % path)
    return _ObjReader(path, material_index).read(text)


# ---------------------------------------------------------------------------------------------
# Building Blender data
# ---------------------------------------------------------------------------------------------


def axis_permutation(axis_forward, axis_up):
    """The axis conversion as (source axis, sign) per Blender axis: it is always a signed
    permutation, so converting is slicing and negating arrays, no per-vertex Python."""
    m = axis_conversion(from_forward=axis_forward, from_up=axis_up).to_3x3()
    perm = []
    for row in range(3):
        col = max(range(3), key=lambda c: abs(m[row][c]))
        perm.append((col, 1.0 if m[row][col] > 0 else -1.0))
    return perm


def _converted(xyz, perm):
    out = array("f", bytes(4 * len(xyz)))
    for axis, (source, sign) in enumerate(perm):
        column = xyz[source::3]
        out[axis::3] = column if sign > 0 else array("f", map(operator.neg, column))
    return out


def _corner_normals(frame, perm):
    """The file's normals (axis-converted) per face corner as tuples; (0, 0, 0) for none."""
    it = iter(_converted(frame.normals, perm))
    normals = list(zip(it, it, it))
    none = (0.0, 0.0, 0.0)
    return [normals[i] if i >= 0 else none for i in frame.loop_normal]


def _flat_faces(frame, corner_normals):
    """A face is flat when all its corners carry the same normal (or none): that is how
    Fourveo's writer marks creases. Corners with different normals mean smooth shading."""
    if len(corner_normals) == 3 * len(frame.face_start):  # all triangles: no Python loop
        a, b, c = corner_normals[0::3], corner_normals[1::3], corner_normals[2::3]
        return list(map(operator.and_, map(operator.eq, a, b), map(operator.eq, a, c)))
    flat = []
    for start, size in zip(frame.face_start, frame.face_size):
        first = corner_normals[start]
        flat.append(all(corner_normals[k] == first for k in range(start + 1, start + size)))
    return flat


def build_mesh(name, frame, materials, perm):
    """A mesh for one frame: vertices axis-converted, faces with their material slots, edges
    from `l` lines (Freestyle-marked), smooth/flat shading and custom normals from the file."""
    mesh = bpy.data.meshes.new(name)
    nv = len(frame.positions) // 3
    mesh.vertices.add(nv)
    mesh.vertices.foreach_set("co", _converted(frame.positions, perm))
    ne = len(frame.edges) // 2
    if ne:
        mesh.edges.add(ne)
        mesh.edges.foreach_set("vertices", frame.edges)
    nl, nf = len(frame.loop_vertex), len(frame.face_start)
    mesh.loops.add(nl)
    mesh.loops.foreach_set("vertex_index", frame.loop_vertex)
    mesh.polygons.add(nf)
    mesh.polygons.foreach_set("loop_start", frame.face_start)
    if not bpy.types.MeshPolygon.bl_rna.properties["loop_total"].is_readonly:
        mesh.polygons.foreach_set("loop_total", frame.face_size)  # later: from loop_start
    for material in materials:
        mesh.materials.append(material)
    if materials and nf:
        mesh.polygons.foreach_set("material_index", frame.face_material)
    corner_normals = _corner_normals(frame, perm)
    flat = _flat_faces(frame, corner_normals)
    mesh.polygons.foreach_set("use_smooth", [not x for x in flat])
    try:
        mesh.update(calc_edges=True, calc_edges_loose=ne > 0)
    except TypeError:
        mesh.update(calc_edges=True)
    if ne and "use_freestyle_mark" in bpy.types.MeshEdge.bl_rna.properties:
        # The `l` lines are a projection's feature edges; most lie on faces, so they are not
        # loose: they are marked for Freestyle, which can draw them as lines. (Computing the
        # face edges reorders the edges, so they are found by their vertices.)
        lines = set(map(frozenset, zip(frame.edges[0::2], frame.edges[1::2])))
        ends = array("i", bytes(8 * len(mesh.edges)))
        mesh.edges.foreach_get("vertices", ends)
        marks = [frozenset(e) in lines for e in zip(ends[0::2], ends[1::2])]
        mesh.edges.foreach_set("use_freestyle_mark", marks)
    if nl and not all(flat):
        # The file's normals per corner, kept exactly as custom normals; corners without a
        # normal get (0, 0, 0), which Blender reads as "the computed normal".
        if hasattr(mesh, "use_auto_smooth"):  # Blender < 4.1 needs it for custom normals
            mesh.use_auto_smooth = True
            mesh.auto_smooth_angle = 3.14159265
        mesh.normals_split_custom_set(corner_normals)
    return mesh


def make_material(name, colour, alpha):
    """A Principled BSDF material with the .mtl's Kd as base colour and d as alpha."""
    material = bpy.data.materials.new(name)
    material.diffuse_color = (colour[0], colour[1], colour[2], alpha)  # Solid view
    material.use_nodes = True
    bsdf = next((n for n in material.node_tree.nodes if n.type == "BSDF_PRINCIPLED"), None)
    if bsdf is not None:
        bsdf.inputs["Base Color"].default_value = (colour[0], colour[1], colour[2], 1.0)
        bsdf.inputs["Alpha"].default_value = alpha
    if alpha < 1.0 and hasattr(material, "blend_method"):
        material.blend_method = "BLEND"  # Eevee shows the transparency
    return material


# ---------------------------------------------------------------------------------------------
# What the object remembers (saved in the .blend)
# ---------------------------------------------------------------------------------------------


class FourveoSequenceFrame(bpy.types.PropertyGroup):
    frame: IntProperty(name="Frame")
    filename: StringProperty(name="File")
    # The frame's mesh when the sequence is kept in memory; the pointer is a user of the mesh,
    # so the meshes are saved with the .blend.
    mesh: PointerProperty(name="Mesh", type=bpy.types.Mesh)


class FourveoSequenceMaterial(bpy.types.PropertyGroup):
    # `name` (from PropertyGroup) is the .mtl's material name.
    material: PointerProperty(name="Material", type=bpy.types.Material)


class FourveoSequence(bpy.types.PropertyGroup):
    is_sequence: BoolProperty(name="Fourveo Sequence", default=False)
    directory: StringProperty(name="Folder", subtype="DIR_PATH",
                              description="Where the frame files are (read when the sequence "
                              "is not kept in memory)")
    frames: CollectionProperty(type=FourveoSequenceFrame)  # ascending
    materials: CollectionProperty(type=FourveoSequenceMaterial)  # slot order
    keep_in_memory: BoolProperty(name="Keep Sequence in Memory", default=True)
    axis_forward: StringProperty(default="-Z")
    axis_up: StringProperty(default="Y")
    shown_frame: IntProperty(name="Shown Frame")  # the file frame whose mesh is shown


def _held_frame(frames, frame):
    """Index of the file frame shown at scene frame `frame`: the frame itself, the one before it
    in a gap, and the first or last outside the sequence (held, like Stop-motion-OBJ)."""
    i = bisect.bisect_right(frames, frame) - 1
    return max(i, 0)


def _load_frame_mesh(obj, item):
    seq = obj.fourveo_sequence
    index = {m.name: k for k, m in enumerate(seq.materials)}
    path = os.path.join(bpy.path.abspath(seq.directory), item.filename)
    frame = read_obj(path, index)
    perm = axis_permutation(seq.axis_forward, seq.axis_up)
    return build_mesh("%s.%04d" % (obj.name, item.frame), frame,
                      [m.material for m in seq.materials], perm)


def show_frame(obj, scene_frame):
    """Puts the mesh of the file frame held at `scene_frame` into `obj`. Raises FourveoError when
    a frame read from disk (sequence not kept in memory) cannot be read."""
    seq = obj.fourveo_sequence
    if not seq.frames:
        return
    frames = [it.frame for it in seq.frames]
    item = seq.frames[_held_frame(frames, scene_frame)]
    if seq.keep_in_memory:
        # Only what changed is written: every write tags the object for another evaluation.
        if item.mesh is not None and obj.data != item.mesh:
            obj.data = item.mesh
        if seq.shown_frame != item.frame:
            seq.shown_frame = item.frame
        return
    if seq.shown_frame == item.frame:
        return
    old = obj.data
    obj.data = _load_frame_mesh(obj, item)
    seq.shown_frame = item.frame
    if old is not None and old.users == 0:
        bpy.data.meshes.remove(old)


def _is_sequence(obj):
    # is_property_set first: reading a PropertyGroup pointer that was never set creates it, and
    # the handler looks at every object of the scene.
    return (obj is not None and obj.type == "MESH" and obj.is_property_set("fourveo_sequence")
            and obj.fourveo_sequence.is_sequence)


@persistent
def fourveo_frame_change_post(scene, depsgraph=None):
    for obj in scene.objects:
        if not _is_sequence(obj):
            continue
        if obj.mode == "EDIT":
            continue  # the mesh being edited stays until a frame change after Edit Mode
        try:
            show_frame(obj, scene.frame_current)
        except FourveoError as e:
            # A handler cannot report to the UI; the console has it, and the last mesh stays.
            print("Fourveo: %s: %s" % (obj.name, e), file=sys.stderr)
    # The live scenes (one handler for both kinds, defined below), only when some are linked.
    if any(c.get("fourveo_scene") for c in bpy.data.collections):
        live = _live_if_loaded()
        if live is not None:
            live.on_frame_change(scene)


# ---------------------------------------------------------------------------------------------
# The import operator
# ---------------------------------------------------------------------------------------------


def import_sequence(context, filepath, keep_in_memory, axis_forward, axis_up):
    """Imports the sequence `filepath` belongs to; returns the new object. Raises FourveoError
    and leaves nothing behind when a file cannot be read."""
    folder, prefix, frame_files = find_sequence(filepath)
    frames = sorted(frame_files)
    # The material library: the first mtllib of the picked file (every frame names the same).
    picked = os.path.join(folder, os.path.basename(filepath))
    library = None
    try:
        with open(picked, "rb") as f:
            for raw in f:
                line = raw.decode("utf-8", "replace").strip()
                if line.startswith("mtllib"):
                    library = line[len("mtllib"):].strip()
                    break
                if line.startswith(("v ", "f ", "o ")):
                    break
    except OSError as e:
        raise FourveoError("%s: cannot read: %s" % (picked, e.strerror))
    mtl = read_mtl(os.path.join(folder, library)) if library else []
    created_meshes, created_materials = [], []
    try:
        for name, colour, alpha in mtl:
            created_materials.append(make_material(name, colour, alpha))
        index = {m[0]: k for k, m in enumerate(mtl)}
        perm = axis_permutation(axis_forward, axis_up)
        base = sequence_name(prefix)
        shown = frames[_held_frame(frames, context.scene.frame_current)]
        load = frames if keep_in_memory else [shown]
        wm = context.window_manager
        wm.progress_begin(0, len(load))
        meshes = {}
        try:
            for k, frame in enumerate(load):
                path = os.path.join(folder, frame_files[frame])
                data = read_obj(path, index)
                for name in data.mtllibs:
                    if name != library:
                        raise FourveoError("%s: mtllib %s, but the sequence's library is %s" %
                                           (path, name, library or "none"))
                mesh = build_mesh("%s.%04d" % (base, frame), data, created_materials, perm)
                created_meshes.append(mesh)
                meshes[frame] = mesh
                wm.progress_update(k + 1)
        finally:
            wm.progress_end()
    except BaseException:
        for mesh in created_meshes:
            bpy.data.meshes.remove(mesh)
        for material in created_materials:
            bpy.data.materials.remove(material)
        raise

    obj = bpy.data.objects.new(base, meshes[shown])
    seq = obj.fourveo_sequence
    seq.directory = folder
    seq.keep_in_memory = keep_in_memory
    seq.axis_forward, seq.axis_up = axis_forward, axis_up
    for frame in frames:
        item = seq.frames.add()
        item.frame = frame
        item.filename = frame_files[frame]
        if keep_in_memory:
            item.mesh = meshes[frame]
    for (name, _, _), material in zip(mtl, created_materials):
        m = seq.materials.add()
        m.name = name
        m.material = material
    seq.shown_frame = shown
    seq.is_sequence = True
    (context.collection or context.scene.collection).objects.link(obj)
    for other in context.view_layer.objects:
        other.select_set(False)
    obj.select_set(True)
    context.view_layer.objects.active = obj
    return obj


@orientation_helper(axis_forward="-Z", axis_up="Y")
class IMPORT_SCENE_OT_fourveo_sequence(bpy.types.Operator, ImportHelper):
    """Import a Fourveo OBJ sequence (name.####.obj) as one object whose mesh follows the frame"""

    bl_idname = "import_scene.fourveo_sequence"
    bl_label = "Import Fourveo OBJ Sequence"
    bl_options = {"REGISTER", "UNDO", "PRESET"}

    filename_ext = ".obj"
    filter_glob: StringProperty(default="*.obj", options={"HIDDEN"})
    keep_in_memory: BoolProperty(
        name="Keep Sequence in Memory",
        description="Read every frame now and keep its mesh (saved with the .blend, fast to "
        "scrub and safe to render); off: read only the shown frame from disk on every frame "
        "change (small .blend, needs the OBJ files)",
        default=True)

    def execute(self, context):
        try:
            obj = import_sequence(context, self.filepath, self.keep_in_memory,
                                  self.axis_forward, self.axis_up)
        except FourveoError as e:
            self.report({"ERROR"}, str(e))
            return {"CANCELLED"}
        seq = obj.fourveo_sequence
        self.report({"INFO"}, "Fourveo: %s, frames %d-%d (%d files)" %
                    (obj.name, seq.frames[0].frame, seq.frames[-1].frame, len(seq.frames)))
        return {"FINISHED"}


class OBJECT_PT_fourveo_sequence(bpy.types.Panel):
    """Where the object's frames come from (Object Properties)."""

    bl_label = "Fourveo Sequence"
    bl_space_type = "PROPERTIES"
    bl_region_type = "WINDOW"
    bl_context = "object"
    bl_options = {"DEFAULT_CLOSED"}

    @classmethod
    def poll(cls, context):
        return _is_sequence(context.object)

    def draw(self, context):
        seq = context.object.fourveo_sequence
        layout = self.layout
        layout.prop(seq, "directory")  # editable: the OBJ files may move
        if seq.frames:
            layout.label(text="Frames %d-%d (%d files)" %
                         (seq.frames[0].frame, seq.frames[-1].frame, len(seq.frames)))
            shown = next((it.filename for it in seq.frames if it.frame == seq.shown_frame), "")
            layout.label(text="Shown: " + shown)
        layout.label(text="Kept in memory" if seq.keep_in_memory else
                     "Read from disk on every frame change")
        layout.label(text="Axes: forward %s, up %s" % (seq.axis_forward, seq.axis_up))


# ---------------------------------------------------------------------------------------------
# A live Fourveo scene (version 2): the logic is the fourveo package's fourveo.blender
# ---------------------------------------------------------------------------------------------


def _fourveo_blender():
    """fourveo.blender, from where Python finds it or from the folder in the preferences."""
    try:
        import fourveo.blender as live
        return live
    except ImportError:
        pass
    addon = bpy.context.preferences.addons.get(__name__)
    folder = addon.preferences.package_folder if addon else ""
    folder = bpy.path.abspath(folder) if folder else ""
    if folder and os.path.isdir(folder) and folder not in sys.path:
        sys.path.append(folder)
    try:
        import fourveo.blender as live
        return live
    except ImportError as error:
        raise FourveoError(
            "the Python package fourveo is not found (%s): install Fourveo, or give its "
            "folder (build/default/python, /usr/lib/python3/dist-packages) in the add-on's "
            "preferences" % error) from None


def _live_if_loaded():
    """fourveo.blender when it can be imported, else None (the handlers then do nothing)."""
    try:
        return _fourveo_blender()
    except FourveoError:
        return None


class FourveoPreferences(bpy.types.AddonPreferences):
    bl_idname = __name__

    package_folder: StringProperty(
        name="Fourveo Python folder",
        description="The folder that holds the Python package fourveo, when this Blender's "
        "Python does not find it by itself (a Blender with its own Python)",
        subtype="DIR_PATH")

    def draw(self, context):
        self.layout.prop(self, "package_folder")


class IMPORT_SCENE_OT_fourveo_scene(bpy.types.Operator, ImportHelper):
    """Link a Fourveo scene: one object per Fourveo object, rebuilt at every frame change"""

    bl_idname = "import_scene.fourveo_scene"
    bl_label = "Import Fourveo Scene"
    bl_options = {"REGISTER", "UNDO"}

    filename_ext = ".fourveo"
    filter_glob: StringProperty(default="*.fourveo", options={"HIDDEN"})

    def execute(self, context):
        try:
            live = _fourveo_blender()
            link = live.link(context, self.filepath)
        except Exception as error:  # FourveoError from either module: the located message
            if type(error).__name__ != "FourveoError":
                raise
            self.report({"ERROR"}, str(error))
            return {"CANCELLED"}
        _start_polling()
        collection = link.collection
        self.report({"INFO"}, "Fourveo: %s linked, %d objects" %
                    (collection.name, len(collection.objects)))
        return {"FINISHED"}


class SCENE_OT_fourveo_reload(bpy.types.Operator):
    """Read the linked Fourveo scenes again (Blender also does when their files change)"""

    bl_idname = "scene.fourveo_reload"
    bl_label = "Reload Fourveo Scenes"

    def execute(self, context):
        try:
            live = _fourveo_blender()
        except FourveoError as error:
            self.report({"ERROR"}, str(error))
            return {"CANCELLED"}
        failed = [m for m in (live.reload(link) for link in live.links()) if m]
        for message in failed:
            self.report({"ERROR"}, message)
        return {"CANCELLED"} if failed else {"FINISHED"}


@persistent
def fourveo_live_load_post(dummy=None):
    if "fourveo.blender" in sys.modules:
        sys.modules["fourveo.blender"].forget()  # the links of the .blend that was open
    if any(c.get("fourveo_scene") for c in bpy.data.collections):
        live = _live_if_loaded()
        if live is not None and live.links():
            _start_polling()


def _poll_files():
    live = _live_if_loaded()
    return live.poll_files() if live is not None else None


def _start_polling():
    if not bpy.app.background and not bpy.app.timers.is_registered(_poll_files):
        bpy.app.timers.register(_poll_files, first_interval=1.0, persistent=True)


def menu_import_scene(self, context):
    self.layout.operator(IMPORT_SCENE_OT_fourveo_scene.bl_idname, text="Fourveo Scene (.fourveo)")


def menu_import(self, context):
    self.layout.operator(IMPORT_SCENE_OT_fourveo_sequence.bl_idname,
                         text="Fourveo OBJ Sequence (.obj)")


_classes = (FourveoSequenceFrame, FourveoSequenceMaterial, FourveoSequence,
            IMPORT_SCENE_OT_fourveo_sequence, OBJECT_PT_fourveo_sequence, FourveoPreferences,
            IMPORT_SCENE_OT_fourveo_scene, SCENE_OT_fourveo_reload)

_HANDLERS = (("frame_change_post", "fourveo_frame_change_post"),
             ("load_post", "fourveo_live_load_post"))


def _remove_handlers():
    # By name, so a handler left by an earlier copy of the add-on (reloaded scripts) goes too.
    for kind, name in _HANDLERS:
        handlers = getattr(bpy.app.handlers, kind)
        for h in [h for h in handlers if getattr(h, "__name__", "") == name]:
            handlers.remove(h)


def register():
    for cls in _classes:
        bpy.utils.register_class(cls)
    bpy.types.Object.fourveo_sequence = PointerProperty(type=FourveoSequence)
    bpy.types.TOPBAR_MT_file_import.append(menu_import_scene)
    bpy.types.TOPBAR_MT_file_import.append(menu_import)
    _remove_handlers()
    bpy.app.handlers.frame_change_post.append(fourveo_frame_change_post)
    bpy.app.handlers.load_post.append(fourveo_live_load_post)


def unregister():
    _remove_handlers()
    if bpy.app.timers.is_registered(_poll_files):
        bpy.app.timers.unregister(_poll_files)
    live = _live_if_loaded()
    if live is not None:
        live.forget()
    bpy.types.TOPBAR_MT_file_import.remove(menu_import)
    bpy.types.TOPBAR_MT_file_import.remove(menu_import_scene)
    del bpy.types.Object.fourveo_sequence
    for cls in reversed(_classes):
        bpy.utils.unregister_class(cls)


if __name__ == "__main__":
    register()
