"""Geometry as arrays: a frame of a scene (Geometry) and meshes on their own (Mesh), viewing the
library's memory without a copy (docs/python.md, "Geometry", "Meshes")."""
import ctypes

from . import _library as _c
from ._library import FourveoError

try:  # numpy views the arrays without a copy where it is present; it is not required
    import numpy as _numpy
except ImportError:
    _numpy = None


def generate(generator, **parameters):
    """A 4D mesh from any loaded shape generator, as ``fourveo-cli generate`` makes it:
    ``generate("hypersphere", segments=40)``."""
    handle = _c.lib.fv_mesh_generate(_c.encode(generator), *_c.parameters(parameters))
    if not handle:
        raise _c.error()
    return Mesh(handle)


def read_mesh(path):
    """A mesh file through the format plugins, by extension: 4DO, 4OFF and tesserxel's .obj4
    give a 4D mesh, OBJ a 3D one. FourveoError says ``file:line: what is wrong``."""
    handle = _c.lib.fv_mesh_read(_c.encode(str(path)))
    if not handle:
        raise _c.error()
    return Mesh(handle)


class Geometry:
    """One frame's triangles, owned by the library: the arrays view its memory without a copy
    and stay valid as long as this object (each array keeps it alive)."""

    def __init__(self, handle):
        self._handle = handle
        self.vertex_count = _c.lib.fv_geometry_vertex_count(handle)
        self.triangle_count = _c.lib.fv_geometry_triangle_count(handle)

    def __del__(self):
        if getattr(self, "_handle", None):
            _c.lib.fv_geometry_free(self._handle)
            self._handle = None

    def _array(self, address, ctype, rows, columns, numpy_type):
        return Geometry._view(self, address, ctype, rows, columns, numpy_type)

    _ARRAYS = {
        # name: (address function, value type, columns, numpy type)
        "positions": ("fv_geometry_positions", ctypes.c_float, 3, "float32"),
        "triangles": ("fv_geometry_triangles", ctypes.c_uint32, 3, "uint32"),
        "local_triangles": ("fv_geometry_local_triangles", ctypes.c_uint32, 3, "uint32"),
        "corner_normals": ("fv_geometry_corner_normals", ctypes.c_float, 3, "float32"),
        "velocities": ("fv_geometry_velocities", ctypes.c_float, 3, "float32"),
        "triangle_nodes": ("fv_geometry_triangle_nodes", ctypes.c_uint64, 1, "uint64"),
    }

    def flat(self, name):
        """One of the arrays ("positions", "triangles", "local_triangles", "corner_normals",
        "triangle_nodes") as one flat row, without a copy: what Blender's foreach_set takes."""
        function, ctype, columns, numpy_type = self._ARRAYS[name]
        rows = self.vertex_count if name in ("positions", "velocities") else self.triangle_count
        if name == "corner_normals":
            rows *= 3
        address = getattr(_c.lib, function)(self._handle)
        return Geometry._view(self, address, ctype, rows * columns, 1, numpy_type)

    @staticmethod
    def _view(owner, address, ctype, rows, columns, numpy_type):
        """`rows` × `columns` values of `ctype` at `address`, viewed without a copy; the view
        keeps `owner` (whose handle owns the memory) alive."""
        count = rows * columns
        if count == 0 or not address:
            raw = (ctype * 0)()
        else:
            raw = (ctype * count).from_address(address)
        raw._owner = owner  # the ctypes array keeps the owner (and its memory) alive
        if _numpy is not None:
            array = _numpy.frombuffer(raw, dtype=numpy_type, count=count)
            return array.reshape((rows, columns)) if columns > 1 else array
        # Without numpy: a memoryview of the same memory, shaped the same way (Blender's
        # foreach_set takes either).
        code = {ctypes.c_float: "f", ctypes.c_double: "d", ctypes.c_uint32: "I", ctypes.c_uint64: "Q"}[
            ctype
        ]
        bytes_view = memoryview(raw).cast("B")
        if columns > 1 and rows > 0:  # memoryview cannot take a shape with a zero in it
            return bytes_view.cast(code, (rows, columns))
        return bytes_view.cast(code)

    @property
    def positions(self):
        """float32, (vertex_count, 3): x y z in view space."""
        return self._array(
            _c.lib.fv_geometry_positions(self._handle), ctypes.c_float, self.vertex_count, 3, "float32"
        )

    @property
    def triangles(self):
        """uint32, (triangle_count, 3): vertex indices, counter-clockwise seen from outside."""
        return self._array(
            _c.lib.fv_geometry_triangles(self._handle), ctypes.c_uint32, self.triangle_count, 3, "uint32"
        )

    @property
    def corner_normals(self):
        """float32, (3 · triangle_count, 3): a normal per triangle corner (Blender's loop
        normals, in the order of the triangles)."""
        return self._array(
            _c.lib.fv_geometry_corner_normals(self._handle),
            ctypes.c_float,
            3 * self.triangle_count,
            3,
            "float32",
        )

    @property
    def velocities(self):
        """float32, (vertex_count, 3): how each vertex moves, in units per second (only when
        asked for: scene.geometry(velocities=True); None otherwise). The same geometry a
        hundredth of a frame away gives them; an object whose triangles change there has zeros."""
        address = _c.lib.fv_geometry_velocities(self._handle)
        if not address:
            return None
        return self._array(address, ctypes.c_float, self.vertex_count, 3, "float32")

    @property
    def local_triangles(self):
        """uint32, (triangle_count, 3): the triangles with each index counted from the first
        vertex of its object, so that an object's rows are a mesh of their own."""
        return self._array(
            _c.lib.fv_geometry_local_triangles(self._handle), ctypes.c_uint32, self.triangle_count, 3, "uint32"
        )

    def objects(self):
        """Where each object lies in the arrays, object after object: a list of
        (node_id, first_vertex, vertex_count, first_triangle, triangle_count)."""
        found = []
        node = ctypes.c_uint64()
        numbers = [ctypes.c_size_t() for _ in range(4)]
        for index in range(_c.lib.fv_geometry_object_count(self._handle)):
            _c.check(_c.lib.fv_geometry_object(self._handle, index, node, *numbers))
            found.append((node.value,) + tuple(n.value for n in numbers))
        return found

    @property
    def triangle_nodes(self):
        """uint64, (triangle_count,): the id of the node each triangle belongs to."""
        return self._array(
            _c.lib.fv_geometry_triangle_nodes(self._handle), ctypes.c_uint64, self.triangle_count, 1, "uint64"
        )



def _transform(matrix):
    """A 5x5 affine matrix (nested sequences or a numpy array) as 25 doubles, or None."""
    if matrix is None:
        return None
    rows = [list(map(float, row)) for row in matrix]
    if len(rows) != 5 or any(len(row) != 5 for row in rows):
        raise FourveoError("transform: a 5x5 matrix is needed (4D affine, homogeneous)")
    return (ctypes.c_double * 25)(*[v for row in rows for v in row])


class Mesh:
    """A mesh outside any scene: 4D (tetrahedra) or 3D (triangles)."""

    def __init__(self, handle):
        self._handle = handle
        self.dimension = _c.lib.fv_mesh_dimension(handle)
        self.vertex_count = _c.lib.fv_mesh_vertex_count(handle)
        self.cell_count = _c.lib.fv_mesh_cell_count(handle)

    def __del__(self):
        if getattr(self, "_handle", None):
            _c.lib.fv_mesh_free(self._handle)
            self._handle = None

    def __repr__(self):
        kind = "tetrahedra" if self.dimension == 4 else "triangles"
        return f"<fourveo.Mesh {self.dimension}D: {self.vertex_count} vertices, {self.cell_count} {kind}>"

    @property
    def positions(self):
        """float64, (vertex_count, dimension)."""
        return Geometry._view(
            self, _c.lib.fv_mesh_positions(self._handle), ctypes.c_double,
            self.vertex_count, self.dimension, "float64",
        )

    @property
    def cells(self):
        """uint32, (cell_count, 4) tetrahedra or (cell_count, 3) triangles."""
        return Geometry._view(
            self, _c.lib.fv_mesh_cells(self._handle), ctypes.c_uint32,
            self.cell_count, self.dimension, "uint32",
        )

    def write(self, path):
        """Writes by extension (.4do, .off, .obj4 for 4D; .obj for 3D), atomically."""
        _c.check(_c.lib.fv_mesh_write(self._handle, _c.encode(str(path))))

    def slice(self, w=0.0, transform=None):
        """The cross-section with the hyperplane w = `w` after `transform` (5x5): a Geometry."""
        handle = _c.lib.fv_mesh_slice(self._handle, _transform(transform), float(w))
        if not handle:
            raise _c.error()
        return Geometry(handle)

    def project(self, transform=None, eye_distance=None):
        """The projection to 3D after `transform`: parallel (drops w), or perspective from the
        eye at w = eye_distance."""
        handle = _c.lib.fv_mesh_project(
            self._handle, _transform(transform), float(eye_distance or 0.0)
        )
        if not handle:
            raise _c.error()
        return Geometry(handle)
