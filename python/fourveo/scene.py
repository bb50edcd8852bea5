"""Scenes and their nodes: the documents a script opens, edits through their undo stack and
saves (docs/python.md, "Scenes", "Nodes", "Attributes and keys", "Undo", "Export")."""
import contextlib
import ctypes

from . import _library as _c
from .geometry import Geometry, Mesh

def scene():
    """The scene open in the studio, for scripts run in its Script Editor (Maya's scripts see
    the open scene the same way). Edits go through the studio's undo stack: Edit > Undo takes
    back a script's run as one step. Outside the studio: FourveoError."""
    handle = _c.lib.fv_studio_scene()
    if not handle:
        raise _c.error()
    return Scene(handle)


def new_scene():
    """An empty scene: frames 1 to 120 at 24 fps, no nodes (Maya's File > New Scene)."""
    handle = _c.lib.fv_scene_new()
    if not handle:
        raise _c.error()
    return Scene(handle)


def open(path):  # noqa: A001 - maya.cmds.file(o=True) and bpy.ops.wm.open_mainfile read so
    """The scene in a ``.fourveo`` file; FourveoError names the file, line and what is wrong."""
    handle = _c.lib.fv_scene_open(_c.encode(str(path)))
    if not handle:
        raise _c.error()
    return Scene(handle)


class Scene:
    """One open document with its own undo stack."""

    def __init__(self, handle):
        self._handle = handle

    def __del__(self):
        if getattr(self, "_handle", None):
            _c.lib.fv_scene_free(self._handle)
            self._handle = None

    # --- files and time ------------------------------------------------------------------
    @property
    def path(self):
        """The file it was opened from or last saved to ("" for a new scene)."""
        return _c.decode(_c.lib.fv_scene_path(self._handle))

    @property
    def modified(self):
        return bool(_c.lib.fv_scene_modified(self._handle))

    @property
    def warnings(self):
        """What opening it warned of (a generator whose plugin is missing)."""
        count = _c.lib.fv_scene_warning_count(self._handle)
        return [_c.decode(_c.lib.fv_scene_warning(self._handle, i)) for i in range(count)]

    def save(self, path=None):
        """Writes the scene (to `path`, else where it came from) through a temporary file, so
        the old file stays whole until the new one is complete."""
        target = str(path) if path is not None else self.path
        _c.check(_c.lib.fv_scene_save(self._handle, _c.encode(target)))

    def time_range(self):
        """(start, end, fps), as Maya's playbackOptions(min, max) and the scene's rate."""
        start, end, fps = ctypes.c_double(), ctypes.c_double(), ctypes.c_double()
        _c.lib.fv_scene_time_range(self._handle, start, end, fps)
        return start.value, end.value, fps.value

    def set_time_range(self, start=None, end=None, fps=None):
        """Changes any of the three (one undo step)."""
        old_start, old_end, old_fps = self.time_range()
        _c.check(
            _c.lib.fv_scene_set_time_range(
                self._handle,
                old_start if start is None else start,
                old_end if end is None else end,
                old_fps if fps is None else fps,
            )
        )

    @property
    def start(self):
        return self.time_range()[0]

    @property
    def end(self):
        return self.time_range()[1]

    @property
    def fps(self):
        return self.time_range()[2]

    @property
    def current_frame(self):
        """The frame the scene shows (Maya's currentTime, bpy's frame_current); setting it is
        playback state, no undo step. Any real number: 12.5 is between frames 12 and 13."""
        return _c.lib.fv_scene_current_frame(self._handle)

    @current_frame.setter
    def current_frame(self, frame):
        _c.lib.fv_scene_set_current_frame(self._handle, float(frame))

    # --- nodes ---------------------------------------------------------------------------
    def nodes(self):
        """Every node, in id order (Maya's ls())."""
        count = _c.lib.fv_scene_nodes(self._handle, None, 0)
        ids = (ctypes.c_uint64 * count)()
        _c.lib.fv_scene_nodes(self._handle, ids, count)
        return [Node(self, i) for i in ids]

    def node(self, name_or_id):
        """The node with this name or id; FourveoError when there is none."""
        if isinstance(name_or_id, Node):
            return name_or_id
        if isinstance(name_or_id, int):
            if not _c.lib.fv_node_name(self._handle, name_or_id):
                raise _c.error()
            return Node(self, name_or_id)
        found = _c.lib.fv_scene_find(self._handle, _c.encode(name_or_id))
        if not found:
            raise _c.error()
        return Node(self, found)

    def _create(self, node_type, name, parent, generator=None, parameters=None):
        created = _c.lib.fv_scene_create(
            self._handle,
            _c.encode(node_type),
            _c.encode(name or ""),
            _node_id(parent),
            _c.encode(generator),
            *_c.parameters(parameters or {}),
        )
        if not created:
            raise _c.error()
        return Node(self, created)

    def create_shape(self, generator, name=None, parent=None, **parameters):
        """A 4D shape from any loaded generator (plugins included) with its parameters, as
        ``fourveo-cli generate`` takes them: ``create_shape("hypersphere", segments=24)``."""
        return self._create("shape4", name, parent, generator, parameters)

    def create_group(self, name=None, parent=None):
        return self._create("group", name, parent)

    def create_joint(self, name=None, parent=None, translate=None, radius=None):
        """A 4D joint (Maya's joint): under `parent` (a joint or group, None for the top), at
        `translate` (x, y, z, w) in its parent's space, with a display `radius`. One undo step.
        """
        with self.undo_chunk("Create Joint"):
            joint = self._create("joint4", name, parent)
            for channel, value in zip(("tx", "ty", "tz", "tw"), translate or ()):
                joint.set(channel, value)
            if radius is not None:
                joint.radius = radius
        return joint

    def create_camera(self, name=None, parent=None):
        """A 4D camera; the scene's first becomes its active camera."""
        return self._create("camera4", name, parent)

    def import_mesh(self, path, name=None, parent=None):
        """A mesh file as a node: a 4D mesh (4DO, 4OFF, .obj4) as a shape4 that holds it, a 3D
        mesh (OBJ) as an object3 (the studio's File > Import). One undo step."""
        created = _c.lib.fv_scene_import(
            self._handle, _c.encode(str(path)), _c.encode(name or ""), _node_id(parent)
        )
        if not created:
            raise _c.error()
        return Node(self, created)

    def delete(self, *nodes):
        """Deletes nodes with their children, as one undo step."""
        ids = (ctypes.c_uint64 * len(nodes))(*[_node_id(n) for n in nodes])
        _c.check(_c.lib.fv_scene_delete(self._handle, ids, len(nodes)))

    def reparent(self, nodes, parent=None, keep_world=True):
        """Moves nodes under `parent` (None: top level), keeping where they are in the world at
        the current frame unless keep_world is False (Maya's parent, parent -r)."""
        nodes = [nodes] if isinstance(nodes, (Node, int, str)) else list(nodes)
        ids = (ctypes.c_uint64 * len(nodes))(*[_node_id(self.node(n)) for n in nodes])
        parent_id = _node_id(self.node(parent)) if parent is not None else 0
        _c.check(_c.lib.fv_scene_reparent(self._handle, ids, len(nodes), parent_id, int(keep_world)))

    # --- undo ----------------------------------------------------------------------------
    def undo(self):
        _c.check(_c.lib.fv_scene_undo(self._handle))

    def redo(self):
        _c.check(_c.lib.fv_scene_redo(self._handle))

    @property
    def undo_count(self):
        """How many undo steps there are (QUndoStack.count)."""
        return _c.lib.fv_scene_undo_count(self._handle)

    @property
    def undo_index(self):
        """How many of them are done (QUndoStack.index): undo() lowers it, redo() raises it."""
        return _c.lib.fv_scene_undo_index(self._handle)

    @contextlib.contextmanager
    def undo_chunk(self, name="Script"):
        """Everything done in the block is one undo step (Maya's undoInfo(openChunk=True));
        when the block raises, all of it is undone and the exception goes on."""
        _c.lib.fv_scene_begin_chunk(self._handle, _c.encode(name))
        try:
            yield self
        except BaseException:
            _c.lib.fv_scene_end_chunk(self._handle, 0)
            raise
        _c.lib.fv_scene_end_chunk(self._handle, 1)

    # --- export --------------------------------------------------------------------------
    def export(self, output, frames=None, mode=None, jobs=0, progress=None):
        """Writes the frames as ``fourveo-cli export`` does: an OBJ sequence
        (``"shots/pt/pt.####.obj"``, with one shared .mtl) or one USD layer (``"shot.usda"``).
        `frames`: a frame set in the CLI's grammar (``"1-120"``, ``"1-10x3,20"``), or a list of
        whole frames; None: the scene's range. `progress(done, total)` is called after each
        frame; returning False cancels (no partial file is left). Returns True when every frame
        was written, False when cancelled; raises FourveoError on an error."""
        if frames is not None and not isinstance(frames, str):
            frames = ",".join(str(int(f)) for f in frames)
        raised = []

        def report(done, total, _user):
            if progress is None:
                return 0
            try:
                return 0 if progress(done, total) is not False else 1
            except BaseException as error:  # stop, and raise it once the library returns
                raised.append(error)
                return 1

        callback = _c.progress_function(report)
        status = _c.lib.fv_scene_export(
            self._handle, _c.encode(str(output)), _c.encode(frames), _c.encode(mode), int(jobs),
            callback, None,
        )
        if raised:
            raise raised[0]
        if status < 0:
            raise _c.error()
        return status == 0

    # --- geometry ------------------------------------------------------------------------
    def geometry(self, frame=None, mode=None, z_up=False, velocities=False):
        """What the viewport shows at `frame` (default: the current frame) as arrays: every
        visible 4D shape's cross-section ("slice"), projection ("projection") or both, or each
        as its display mode says (None), and the visible 3D objects, in view space (Y up, as
        OBJ files are), or with z_up in Blender's axes: (x, y, z) as (x, -z, y). With
        velocities, Geometry.velocities says how each vertex moves (units per second)."""
        frame = self.current_frame if frame is None else float(frame)
        flags = (_c.GEOMETRY_Z_UP if z_up else 0) | (_c.GEOMETRY_VELOCITIES if velocities else 0)
        handle = _c.lib.fv_scene_geometry(self._handle, frame, _c.encode(mode), flags)
        if not handle:
            raise _c.error()
        return Geometry(handle)


class Node:
    """A node of a scene, by id: it stays the same node through renames and reparenting."""

    def __init__(self, scene, node_id):
        self.scene = scene
        self.id = int(node_id)

    def __eq__(self, other):
        return isinstance(other, Node) and other.scene is self.scene and other.id == self.id

    def __hash__(self):
        return hash((id(self.scene), self.id))

    def __repr__(self):
        return f"<fourveo.Node {self.id} {self.name!r} ({self.type})>"

    def _text(self, function):
        raw = function(self.scene._handle, self.id)
        if raw is None:
            raise _c.error()
        return _c.decode(raw)

    @property
    def name(self):
        return self._text(_c.lib.fv_node_name)

    @property
    def type(self):
        """"group", "shape4", "object3", "camera4" or "joint4"."""
        return self._text(_c.lib.fv_node_type)

    @property
    def generator(self):
        """The shape generator of a 4D shape ("" for an imported mesh), None for other nodes."""
        raw = _c.lib.fv_node_generator(self.scene._handle, self.id)
        return _c.decode(raw)

    @property
    def parent(self):
        """The parent node, None at the top level."""
        parent = _c.lib.fv_node_parent(self.scene._handle, self.id)
        return Node(self.scene, parent) if parent else None

    def rename(self, name):
        """Renames the node (made unique: "cube" → "cube1"); returns the name it got."""
        _c.check(_c.lib.fv_node_rename(self.scene._handle, self.id, _c.encode(name)))
        return self.name

    def get(self, attribute, frame=None):
        """The attribute's value at `frame` (default: the current frame), any real frame:
        ``get("tx", 12.5)`` (Maya's getAttr(time=...)). Angles in degrees."""
        frame = self.scene.current_frame if frame is None else float(frame)
        value = ctypes.c_double()
        _c.check(
            _c.lib.fv_node_get(self.scene._handle, self.id, _c.encode(attribute), frame, value)
        )
        return value.value

    def set(self, attribute, value):
        """Maya's setAttr: the value the attribute shows at the current frame (an animated one
        until it is keyed or the frame changes). One undo step."""
        _c.check(
            _c.lib.fv_node_set(self.scene._handle, self.id, _c.encode(attribute), float(value))
        )

    def set_key(self, attribute, frame=None, value=None):
        """Maya's setKeyframe: a key at `frame` (default: the current frame, snapped to a
        whole frame) with `value` (default: what the attribute shows there)."""
        frame = self.scene.current_frame if frame is None else float(frame)
        value = self.get(attribute, frame) if value is None else float(value)
        _c.check(
            _c.lib.fv_node_set_key(
                self.scene._handle, self.id, _c.encode(attribute), frame, value
            )
        )

    def keys(self, attribute):
        """The frames of the attribute's keys (Maya's keyframe(q=True, tc=True))."""
        count = _c.lib.fv_node_key_frames(
            self.scene._handle, self.id, _c.encode(attribute), None, 0
        )
        frames = (ctypes.c_double * count)()
        _c.lib.fv_node_key_frames(self.scene._handle, self.id, _c.encode(attribute), frames, count)
        if count == 0 and _c.lib.fv_node_locked(self.scene._handle, self.id, _c.encode(attribute)) < 0:
            raise _c.error()
        return list(frames)

    def delete_key(self, attribute, frame):
        """Deletes the attribute's key at `frame` (Maya's cutKey(time=(f, f)))."""
        _c.check(_c.lib.fv_node_delete_key(self.scene._handle, self.id, _c.encode(attribute),
                                           float(frame)))

    def set_tangents(self, attribute, frame, in_type=None, out_type=None):
        """The tangent types of the key at `frame` (Maya's keyTangent(itt=..., ott=...)):
        "auto", "spline", "linear", "flat", "stepped", "stepped-next", "fixed"; None leaves
        a side as it is."""
        _c.check(_c.lib.fv_node_set_tangents(
            self.scene._handle, self.id, _c.encode(attribute), float(frame), _c.encode(in_type),
            _c.encode(out_type)))

    def tangents(self, attribute, frame):
        """(in type, out type) of the key at `frame`."""
        in_type, out_type = ctypes.c_char_p(), ctypes.c_char_p()
        _c.check(_c.lib.fv_node_tangents(self.scene._handle, self.id, _c.encode(attribute),
                                         float(frame), in_type, out_type))
        return _c.decode(in_type.value), _c.decode(out_type.value)

    def set_infinity(self, attribute, pre=None, post=None):
        """What the curve does before its first and after its last key (Maya's setInfinity):
        "constant", "linear", "cycle", "cycle-with-offset", "oscillate"; None leaves a side."""
        _c.check(_c.lib.fv_node_set_infinity(self.scene._handle, self.id, _c.encode(attribute),
                                             _c.encode(pre), _c.encode(post)))

    def infinity(self, attribute):
        """(pre, post) infinity of the attribute's curve."""
        pre, post = ctypes.c_char_p(), ctypes.c_char_p()
        _c.check(_c.lib.fv_node_infinity(self.scene._handle, self.id, _c.encode(attribute),
                                         pre, post))
        return _c.decode(pre.value), _c.decode(post.value)

    @property
    def rotation_mode(self):
        """"euler" (the six angle attributes turn the node) or "rotor" (its rotor keys do)."""
        return self._text(_c.lib.fv_node_rotation_mode)

    @rotation_mode.setter
    def rotation_mode(self, mode):
        _c.check(_c.lib.fv_node_set_rotation_mode(self.scene._handle, self.id, _c.encode(mode)))

    def set_rotor_key(self, frame, rxy=0.0, rxz=0.0, rxw=0.0, ryz=0.0, ryw=0.0, rzw=0.0):
        """A rotor key at `frame`: the orientation the six plane angles (degrees, in the fixed
        rotate order) give, interpolated between keys along the shortest 4D rotation. It turns
        the node while rotation_mode is "rotor"."""
        angles = (ctypes.c_double * 6)(rxy, rxz, rxw, ryz, ryw, rzw)
        _c.check(_c.lib.fv_node_set_rotor_key(self.scene._handle, self.id, float(frame), angles))

    def delete_rotor_key(self, frame):
        _c.check(_c.lib.fv_node_delete_rotor_key(self.scene._handle, self.id, float(frame)))

    def rotor_keys(self):
        """The frames of the node's rotor keys."""
        count = _c.lib.fv_node_rotor_key_frames(self.scene._handle, self.id, None, 0)
        frames = (ctypes.c_double * count)()
        _c.lib.fv_node_rotor_key_frames(self.scene._handle, self.id, frames, count)
        return list(frames)

    def orientation(self, frame=None):
        """The 4x4 rotation the node applies at `frame` (rows of a list), from its rotor keys
        in rotor mode, else from its six angles."""
        frame = self.scene.current_frame if frame is None else float(frame)
        values = (ctypes.c_double * 16)()
        _c.check(_c.lib.fv_node_orientation(self.scene._handle, self.id, frame, values))
        return [list(values[4 * r:4 * r + 4]) for r in range(4)]

    def locked(self, attribute):
        return bool(
            _c.check(_c.lib.fv_node_locked(self.scene._handle, self.id, _c.encode(attribute)))
        )

    def lock(self, attribute, locked=True):
        """Maya's setAttr(lock=True): no edit changes a locked attribute."""
        _c.check(
            _c.lib.fv_node_set_locked(
                self.scene._handle, self.id, _c.encode(attribute), int(bool(locked))
            )
        )

    def unlock(self, attribute):
        self.lock(attribute, False)

    def reparent(self, parent=None, keep_world=True):
        self.scene.reparent([self], parent, keep_world)

    # --- joints ----------------------------------------------------------------------------
    def _joint_attributes(self):
        orient = (ctypes.c_double * 6)()
        radius = ctypes.c_double()
        _c.check(_c.lib.fv_joint_attributes(self.scene._handle, self.id, orient, radius))
        return tuple(orient), radius.value

    @property
    def joint_orient(self):
        """A joint's fixed rest rotation (Maya's jointOrient): six plane angles in degrees,
        xy xz xw yz yw zw, applied between its translate and its rotate."""
        return self._joint_attributes()[0]

    @joint_orient.setter
    def joint_orient(self, angles):
        values = [float(a) for a in angles]
        if len(values) != 6:
            raise _c.FourveoError("joint_orient: six plane angles are needed (xy xz xw yz yw zw)")
        _c.check(
            _c.lib.fv_joint_set_attributes(
                self.scene._handle, self.id, (ctypes.c_double * 6)(*values),
                self._joint_attributes()[1],
            )
        )

    @property
    def radius(self):
        """A joint's display radius."""
        return self._joint_attributes()[1]

    @radius.setter
    def radius(self, value):
        orient = (ctypes.c_double * 6)(*self._joint_attributes()[0])
        _c.check(_c.lib.fv_joint_set_attributes(self.scene._handle, self.id, orient, float(value)))

    # --- skins -----------------------------------------------------------------------------
    def bind_skin(self, joints, method="linear", max_influences=4):
        """Maya's Bind Skin on this 4D shape: binds it to `joints` at the current frame with
        automatic weights (bone heat; closest distance where bone heat cannot weight the mesh),
        `method` "linear" or "rotor". Returns None, or the message saying why closest distance
        was used. One undo step."""
        ids = [_node_id(j) for j in joints]
        status = _c.lib.fv_node_bind_skin(
            self.scene._handle, self.id, (ctypes.c_uint64 * len(ids))(*ids), len(ids),
            _c.encode(method), int(max_influences),
        )
        _c.check(status)
        return _c.decode(_c.lib.fv_last_note()) if status == 1 else None

    def unbind_skin(self):
        _c.check(_c.lib.fv_node_unbind_skin(self.scene._handle, self.id))

    def go_to_bind_pose(self):
        """Sets the skin's joints back to their values at bind time (keys where animated)."""
        _c.check(_c.lib.fv_node_go_to_bind_pose(self.scene._handle, self.id))

    @property
    def skin_joints(self):
        """The joints of the shape's skin in weight order; [] without a skin."""
        count = _c.lib.fv_node_skin_joints(self.scene._handle, self.id, None, 0)
        if count == 0:
            if self.type != "shape4":
                raise _c.error()
            return []
        ids = (ctypes.c_uint64 * count)()
        _c.lib.fv_node_skin_joints(self.scene._handle, self.id, ids, count)
        return [Node(self.scene, i) for i in ids]

    @property
    def skin_method(self):
        """"linear" or "rotor" (rotor blend keeps the volume where linear blend collapses)."""
        return self._text(_c.lib.fv_node_skin_method)

    @skin_method.setter
    def skin_method(self, method):
        _c.check(_c.lib.fv_node_set_skin_method(self.scene._handle, self.id, _c.encode(method)))

    @property
    def skin_max_influences(self):
        count = _c.lib.fv_node_skin_max_influences(self.scene._handle, self.id)
        _c.check(count)
        return count

    @skin_max_influences.setter
    def skin_max_influences(self, count):
        _c.check(
            _c.lib.fv_node_set_skin_max_influences(self.scene._handle, self.id, int(count))
        )

    def skin_weights(self):
        """Per vertex, its influences heaviest first as (joint, weight) pairs summing to 1."""
        vertices, entries = ctypes.c_size_t(), ctypes.c_size_t()
        _c.check(_c.lib.fv_node_skin_weight_sizes(self.scene._handle, self.id, vertices, entries))
        offsets = (ctypes.c_uint32 * (vertices.value + 1))()
        joints = (ctypes.c_uint32 * max(entries.value, 1))()
        weights = (ctypes.c_double * max(entries.value, 1))()
        _c.check(_c.lib.fv_node_skin_weights(self.scene._handle, self.id, offsets, joints, weights))
        nodes = self.skin_joints
        return [
            [(nodes[joints[i]], weights[i]) for i in range(offsets[v], offsets[v + 1])]
            for v in range(vertices.value)
        ]

    def set_skin_weights(self, rows):
        """Replaces the weights: one list per vertex of (joint, weight) pairs, the joint a Node
        of the skin or its index in skin_joints. Each vertex's are sorted, capped at
        skin_max_influences and renormalised. One undo step."""
        index = {joint.id: i for i, joint in enumerate(self.skin_joints)}
        offsets, joints, weights = [0], [], []
        for row in rows:
            for joint, weight in row:
                if isinstance(joint, Node):
                    if joint.id not in index:
                        raise _c.FourveoError(
                            f"set_skin_weights: {joint.name} is not a joint of the skin"
                        )
                    joint = index[joint.id]
                joints.append(int(joint))
                weights.append(float(weight))
            offsets.append(len(joints))
        n = max(len(joints), 1)
        _c.check(
            _c.lib.fv_node_set_skin_weights(
                self.scene._handle, self.id, (ctypes.c_uint32 * len(offsets))(*offsets),
                len(offsets) - 1, (ctypes.c_uint32 * n)(*joints), (ctypes.c_double * n)(*weights),
            )
        )

    def posed_mesh(self, frame=None):
        """The 4D shape as the scene poses it at `frame` (default: the current frame), in world
        space, skinned shapes deformed: a fourveo.Mesh (fourveo-cli pose)."""
        frame = self.scene.current_frame if frame is None else float(frame)
        handle = _c.lib.fv_scene_posed_mesh(self.scene._handle, self.id, frame)
        if not handle:
            raise _c.error()
        return Mesh(handle)


def _node_id(node):
    if node is None:
        return 0
    return node.id if isinstance(node, Node) else int(node)
