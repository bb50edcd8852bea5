"""The C library under the package (libs/script, fourveo.h), loaded with ctypes.

ctypes is in every CPython, and the library holds no Python, so one build serves the system's
python3, the studio's interpreter and each Blender's own Python (3.10, 3.11, 3.13) alike.
"""
import ctypes
import os

from . import _paths

ABI_VERSION = 1
GEOMETRY_Z_UP = 1  # fourveo.h: FV_GEOMETRY_Z_UP
GEOMETRY_VELOCITIES = 2  # fourveo.h: FV_GEOMETRY_VELOCITIES


class FourveoError(Exception):
    """A call the library refused; the message is the CLI's (``scene.fourveo:12: ...``)."""

    __module__ = "fourveo"  # tracebacks say fourveo.FourveoError, where users catch it


def _load():
    path = os.environ.get("FOURVEO_LIBRARY") or _paths.LIBRARY
    try:
        lib = ctypes.CDLL(path)
    except OSError as error:
        raise ImportError(
            f"fourveo: cannot load {path} ({error}); set FOURVEO_LIBRARY to libfourveo_script.so"
        ) from None
    lib.fv_abi_version.restype = ctypes.c_int
    if lib.fv_abi_version() != ABI_VERSION:
        raise ImportError(
            f"fourveo: {path} has C ABI {lib.fv_abi_version()}, this package needs {ABI_VERSION}"
        )
    return lib


lib = _load()

scene_p = ctypes.c_void_p
geometry_p = ctypes.c_void_p
node_id = ctypes.c_uint64
c_str = ctypes.c_char_p
c_int = ctypes.c_int
c_size = ctypes.c_size_t
c_double = ctypes.c_double
double_p = ctypes.POINTER(ctypes.c_double)
node_p = ctypes.POINTER(ctypes.c_uint64)
uint32_p = ctypes.POINTER(ctypes.c_uint32)

progress_function = ctypes.CFUNCTYPE(c_int, c_size, c_size, ctypes.c_void_p)

_PROTOTYPES = {
    "fv_version": (c_str, []),
    "fv_last_error": (c_str, []),
    "fv_studio_scene": (scene_p, []),
    "fv_scene_new": (scene_p, []),
    "fv_scene_open": (scene_p, [c_str]),
    "fv_scene_free": (None, [scene_p]),
    "fv_scene_warning_count": (c_size, [scene_p]),
    "fv_scene_warning": (c_str, [scene_p, c_size]),
    "fv_scene_save": (c_int, [scene_p, c_str]),
    "fv_scene_path": (c_str, [scene_p]),
    "fv_scene_modified": (c_int, [scene_p]),
    "fv_scene_time_range": (None, [scene_p, double_p, double_p, double_p]),
    "fv_scene_set_time_range": (c_int, [scene_p, c_double, c_double, c_double]),
    "fv_scene_current_frame": (c_double, [scene_p]),
    "fv_scene_set_current_frame": (None, [scene_p, c_double]),
    "fv_scene_nodes": (c_size, [scene_p, node_p, c_size]),
    "fv_scene_find": (node_id, [scene_p, c_str]),
    "fv_node_name": (c_str, [scene_p, node_id]),
    "fv_node_type": (c_str, [scene_p, node_id]),
    "fv_node_parent": (node_id, [scene_p, node_id]),
    "fv_node_generator": (c_str, [scene_p, node_id]),
    "fv_scene_create": (
        node_id,
        [scene_p, c_str, c_str, node_id, c_str, ctypes.POINTER(c_str), double_p, c_size],
    ),
    "fv_scene_delete": (c_int, [scene_p, node_p, c_size]),
    "fv_node_rename": (c_int, [scene_p, node_id, c_str]),
    "fv_scene_reparent": (c_int, [scene_p, node_p, c_size, node_id, c_int]),
    "fv_node_get": (c_int, [scene_p, node_id, c_str, c_double, double_p]),
    "fv_node_set": (c_int, [scene_p, node_id, c_str, c_double]),
    "fv_node_set_key": (c_int, [scene_p, node_id, c_str, c_double, c_double]),
    "fv_node_key_frames": (c_size, [scene_p, node_id, c_str, double_p, c_size]),
    "fv_node_locked": (c_int, [scene_p, node_id, c_str]),
    "fv_node_set_locked": (c_int, [scene_p, node_id, c_str, c_int]),
    "fv_node_delete_key": (c_int, [scene_p, node_id, c_str, c_double]),
    "fv_node_set_tangents": (c_int, [scene_p, node_id, c_str, c_double, c_str, c_str]),
    "fv_node_tangents": (
        c_int, [scene_p, node_id, c_str, c_double, ctypes.POINTER(c_str), ctypes.POINTER(c_str)]
    ),
    "fv_node_set_infinity": (c_int, [scene_p, node_id, c_str, c_str, c_str]),
    "fv_node_infinity": (
        c_int, [scene_p, node_id, c_str, ctypes.POINTER(c_str), ctypes.POINTER(c_str)]
    ),
    "fv_node_set_rotor_key": (c_int, [scene_p, node_id, c_double, double_p]),
    "fv_node_delete_rotor_key": (c_int, [scene_p, node_id, c_double]),
    "fv_node_rotor_key_frames": (c_size, [scene_p, node_id, double_p, c_size]),
    "fv_node_orientation": (c_int, [scene_p, node_id, c_double, double_p]),
    "fv_node_rotation_mode": (c_str, [scene_p, node_id]),
    "fv_node_set_rotation_mode": (c_int, [scene_p, node_id, c_str]),
    "fv_scene_undo": (c_int, [scene_p]),
    "fv_scene_redo": (c_int, [scene_p]),
    "fv_scene_undo_count": (c_int, [scene_p]),
    "fv_scene_undo_index": (c_int, [scene_p]),
    "fv_scene_begin_chunk": (None, [scene_p, c_str]),
    "fv_scene_end_chunk": (c_int, [scene_p, c_int]),
    "fv_scene_import": (node_id, [scene_p, c_str, c_str, node_id]),
    "fv_scene_geometry": (geometry_p, [scene_p, c_double, c_str, c_int]),
    "fv_scene_export": (
        c_int, [scene_p, c_str, c_str, c_str, c_int, progress_function, ctypes.c_void_p]
    ),
    "fv_joint_attributes": (c_int, [scene_p, node_id, double_p, double_p]),
    "fv_joint_set_attributes": (c_int, [scene_p, node_id, double_p, c_double]),
    "fv_node_bind_skin": (c_int, [scene_p, node_id, node_p, c_size, c_str, c_int]),
    "fv_last_note": (c_str, []),
    "fv_node_unbind_skin": (c_int, [scene_p, node_id]),
    "fv_node_go_to_bind_pose": (c_int, [scene_p, node_id]),
    "fv_node_skin_joints": (c_size, [scene_p, node_id, node_p, c_size]),
    "fv_node_skin_method": (c_str, [scene_p, node_id]),
    "fv_node_set_skin_method": (c_int, [scene_p, node_id, c_str]),
    "fv_node_skin_max_influences": (c_int, [scene_p, node_id]),
    "fv_node_set_skin_max_influences": (c_int, [scene_p, node_id, c_int]),
    "fv_node_skin_weight_sizes": (
        c_int, [scene_p, node_id, ctypes.POINTER(c_size), ctypes.POINTER(c_size)]
    ),
    "fv_node_skin_weights": (c_int, [scene_p, node_id, uint32_p, uint32_p, double_p]),
    "fv_node_set_skin_weights": (c_int, [scene_p, node_id, uint32_p, c_size, uint32_p, double_p]),
    "fv_scene_posed_mesh": (ctypes.c_void_p, [scene_p, node_id, c_double]),
    "fv_mesh_generate": (ctypes.c_void_p, [c_str, ctypes.POINTER(c_str), double_p, c_size]),
    "fv_mesh_read": (ctypes.c_void_p, [c_str]),
    "fv_mesh_write": (c_int, [ctypes.c_void_p, c_str]),
    "fv_mesh_free": (None, [ctypes.c_void_p]),
    "fv_mesh_dimension": (c_int, [ctypes.c_void_p]),
    "fv_mesh_vertex_count": (c_size, [ctypes.c_void_p]),
    "fv_mesh_cell_count": (c_size, [ctypes.c_void_p]),
    "fv_mesh_positions": (ctypes.c_void_p, [ctypes.c_void_p]),
    "fv_mesh_cells": (ctypes.c_void_p, [ctypes.c_void_p]),
    "fv_mesh_slice": (geometry_p, [ctypes.c_void_p, double_p, c_double]),
    "fv_mesh_project": (geometry_p, [ctypes.c_void_p, double_p, c_double]),
    "fv_geometry_free": (None, [geometry_p]),
    "fv_geometry_vertex_count": (c_size, [geometry_p]),
    "fv_geometry_triangle_count": (c_size, [geometry_p]),
    "fv_geometry_positions": (ctypes.c_void_p, [geometry_p]),
    "fv_geometry_triangles": (ctypes.c_void_p, [geometry_p]),
    "fv_geometry_corner_normals": (ctypes.c_void_p, [geometry_p]),
    "fv_geometry_velocities": (ctypes.c_void_p, [geometry_p]),
    "fv_geometry_triangle_nodes": (ctypes.c_void_p, [geometry_p]),
    "fv_geometry_local_triangles": (ctypes.c_void_p, [geometry_p]),
    "fv_geometry_object_count": (c_size, [geometry_p]),
    "fv_geometry_object": (
        c_int,
        [geometry_p, c_size, node_p] + [ctypes.POINTER(c_size)] * 4,
    ),
}
for _name, (_restype, _argtypes) in _PROTOTYPES.items():
    _function = getattr(lib, _name)
    _function.restype = _restype
    _function.argtypes = _argtypes


def encode(text):
    return text.encode("utf-8") if text is not None else None


def decode(raw):
    return raw.decode("utf-8") if raw is not None else None


def error():
    """The FourveoError of the call that just failed."""
    return FourveoError(decode(lib.fv_last_error()))


def check(status):
    """Raises the last error when a call returned -1."""
    if status < 0:
        raise error()
    return status


def parameters(parameters):
    """A dict of parameters as the (names, values, count) of the C ABI."""
    names = (ctypes.c_char_p * len(parameters))(*[encode(k) for k in parameters])
    values = (ctypes.c_double * len(parameters))(*[float(v) for v in parameters.values()])
    return names, values, len(parameters)
