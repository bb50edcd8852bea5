"""Fourveo from Python: scenes, nodes, attributes, undo and geometry (docs/python.md).

    import fourveo
    scene = fourveo.open("shot.fourveo")
    cube = scene.node("cube")
    with scene.undo_chunk("Move up"):
        cube.set("ty", 1.5)
    mesh = scene.geometry(frame=12.5)

Every edit is a document command, undone as the studio undoes it; errors raise FourveoError
with the messages fourveo-cli prints.
"""
from ._library import FourveoError
from . import _library as _c
from .geometry import Geometry, Mesh, generate, read_mesh
from .scene import Node, Scene, new_scene, open, scene

__all__ = [
    "FourveoError",
    "Geometry",
    "Mesh",
    "Node",
    "Scene",
    "generate",
    "new_scene",
    "open",
    "read_mesh",
    "scene",
    "version",
]


def version():
    """Fourveo's version, as ``fourveo-cli --version`` prints it."""
    return _c.decode(_c.lib.fv_version())
