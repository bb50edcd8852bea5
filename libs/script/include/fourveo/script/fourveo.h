#ifndef FOURVEO_SCRIPT_FOURVEO_H
#define FOURVEO_SCRIPT_FOURVEO_H
/* The scripting C ABI (docs/architecture.md, "Scripting"): plain C over opaque handles, so that
 * one build serves every Python (through ctypes) and any other language with a C FFI.
 *
 * Errors: a function that fails returns NULL, 0 (a node id) or -1 and changes nothing;
 * fv_last_error() then gives the message, for the calling thread, until its next failure.
 * Strings and arrays returned belong to the handle: valid until the next call that edits or
 * frees it. Node ids are never 0. Frames are real numbers (sub-frames evaluate between keys). */
#include <stddef.h>
#include <stdint.h>

#if defined(_WIN32)
#define FV_API __declspec(dllexport)
#else
#define FV_API __attribute__((visibility("default")))
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* Raised when a function changes meaning; the Python package refuses another version. */
#define FV_ABI_VERSION 1

typedef struct fv_scene fv_scene;
typedef struct fv_geometry fv_geometry;
typedef struct fv_mesh fv_mesh;
typedef uint64_t fv_node_id;

FV_API int fv_abi_version(void);
/* Fourveo's version, "0.1.0". */
FV_API const char *fv_version(void);
/* The message of this thread's last failed call ("" before any). */
FV_API const char *fv_last_error(void);

/* --- scenes ---------------------------------------------------------------------------- */
/* The document open in the program that runs the script (the studio's Script Editor), borrowed:
 * fv_scene_free leaves it alone. NULL outside such a program (script_runner.h). */
FV_API fv_scene *fv_studio_scene(void);
/* A new empty scene (frames 1-120 at 24 fps), or NULL when the plugins cannot be loaded. */
FV_API fv_scene *fv_scene_new(void);
/* The scene in a .fourveo file, or NULL ("file:line: ..." in fv_last_error()). Warnings (a
 * generator whose plugin is missing) are kept: fv_scene_warning(). */
FV_API fv_scene *fv_scene_open(const char *path);
FV_API void fv_scene_free(fv_scene *scene);
FV_API size_t fv_scene_warning_count(const fv_scene *scene);
FV_API const char *fv_scene_warning(const fv_scene *scene, size_t index);
/* Writes the scene (a temporary file renamed over the old one: never half a file) and marks
 * it saved. */
FV_API int fv_scene_save(fv_scene *scene, const char *path);
/* The file it was opened from or last saved to, "" for a new scene. */
FV_API const char *fv_scene_path(const fv_scene *scene);
/* 1 when edited since it was opened or saved. */
FV_API int fv_scene_modified(const fv_scene *scene);

FV_API void fv_scene_time_range(const fv_scene *scene, double *start, double *end, double *fps);
/* One undo step; refused when end < start or fps <= 0. */
FV_API int fv_scene_set_time_range(fv_scene *scene, double start, double end, double fps);
FV_API double fv_scene_current_frame(const fv_scene *scene);
/* Playback state, as in the studio: no undo step. */
FV_API void fv_scene_set_current_frame(fv_scene *scene, double frame);

/* --- nodes ----------------------------------------------------------------------------- */
/* The ids of every node in id order into out[0..capacity); returns how many there are. */
FV_API size_t fv_scene_nodes(const fv_scene *scene, fv_node_id *out, size_t capacity);
/* The node called `name`, or 0. */
FV_API fv_node_id fv_scene_find(const fv_scene *scene, const char *name);
/* NULL for an unknown id. Types: "group", "shape4", "object3", "camera4". */
FV_API const char *fv_node_name(const fv_scene *scene, fv_node_id node);
FV_API const char *fv_node_type(const fv_scene *scene, fv_node_id node);
/* The parent, 0 for a top-level node; the generator ("" for an imported mesh, NULL for a node
 * that is no 4D shape). */
FV_API fv_node_id fv_node_parent(const fv_scene *scene, fv_node_id node);
FV_API const char *fv_node_generator(const fv_scene *scene, fv_node_id node);

/* Makes a node: type "group", "camera4" or "shape4" (then `generator` names a shape generator
 * of any loaded plugin, with `count` parameters by name). The name is made unique. Returns the
 * new id, or 0. One undo step. */
FV_API fv_node_id fv_scene_create(fv_scene *scene, const char *type, const char *name,
                                  fv_node_id parent, const char *generator,
                                  const char *const *parameter_names,
                                  const double *parameter_values, size_t count);
/* Deletes nodes with their children: one undo step. */
FV_API int fv_scene_delete(fv_scene *scene, const fv_node_id *nodes, size_t count);
FV_API int fv_node_rename(fv_scene *scene, fv_node_id node, const char *name);
/* Moves the nodes under `parent` (0: top level), keeping their world placement at the current
 * frame when keep_world is 1. */
FV_API int fv_scene_reparent(fv_scene *scene, const fv_node_id *nodes, size_t count,
                             fv_node_id parent, int keep_world);

/* --- attributes ------------------------------------------------------------------------ */
/* Attributes are the scene file's channel names: tx ty tz tw, rxy rxz rxw ryz ryw rzw (degrees),
 * sx sy sz sw, hxy ... (shear), visibility, ... (docs/scene-format.md). */
FV_API int fv_node_get(const fv_scene *scene, fv_node_id node, const char *attribute, double frame,
                       double *value);
/* Maya's setAttr: the value the attribute shows at the current frame. A static attribute
 * takes it; an animated one shows it "changed, not keyed" until it is keyed or the frame
 * changes. Refused for a locked or unknown attribute and an invalid value. One undo step. */
FV_API int fv_node_set(fv_scene *scene, fv_node_id node, const char *attribute, double value);
/* Maya's setKeyframe: a key at `frame` (snapped to a whole frame) with clamped auto tangents;
 * a key already there takes the value. One undo step. */
FV_API int fv_node_set_key(fv_scene *scene, fv_node_id node, const char *attribute, double frame,
                           double value);
/* The frames of the attribute's keys into out[0..capacity); returns how many there are. */
FV_API size_t fv_node_key_frames(const fv_scene *scene, fv_node_id node, const char *attribute,
                                 double *out, size_t capacity);
FV_API int fv_node_locked(const fv_scene *scene, fv_node_id node, const char *attribute);
FV_API int fv_node_set_locked(fv_scene *scene, fv_node_id node, const char *attribute, int locked);

/* Imports a mesh file as a node: a 4D mesh (4DO, 4OFF, tesserxel .obj4) as a shape4 holding
 * it, a 3D mesh (OBJ) as an object3, through the format plugins. One undo step. */
FV_API fv_node_id fv_scene_import(fv_scene *scene, const char *path, const char *name,
                                  fv_node_id parent);

/* Deletes the attribute's key at `frame` (within 1e-6). One undo step. */
FV_API int fv_node_delete_key(fv_scene *scene, fv_node_id node, const char *attribute,
                              double frame);
/* The tangent types of the key at `frame`, as Maya names them in the scene format: "auto",
 * "spline", "linear", "flat", "stepped", "stepped-next", "fixed". NULL leaves a side as it is.
 * One undo step. */
FV_API int fv_node_set_tangents(fv_scene *scene, fv_node_id node, const char *attribute,
                                double frame, const char *in_type, const char *out_type);
FV_API int fv_node_tangents(const fv_scene *scene, fv_node_id node, const char *attribute,
                            double frame, const char **in_type, const char **out_type);
/* What the curve does before its first and after its last key: "constant", "linear", "cycle",
 * "cycle-with-offset", "oscillate". NULL leaves a side as it is. One undo step. */
FV_API int fv_node_set_infinity(fv_scene *scene, fv_node_id node, const char *attribute,
                                const char *pre, const char *post);
FV_API int fv_node_infinity(const fv_scene *scene, fv_node_id node, const char *attribute,
                            const char **pre, const char **post);

/* Rotor keys (a node's orientation keyed as 4D rotations, interpolated without gimbal lock).
 * The rotor is given by its six plane angles in degrees, xy xz xw yz yw zw, composed in the
 * fixed rotate order (docs/conventions.md). The track turns the node while its rotation mode is
 * "rotor" (fv_node_set_rotation_mode); keying leaves the mode as it is. One undo step. */
FV_API int fv_node_set_rotor_key(fv_scene *scene, fv_node_id node, double frame,
                                 const double *plane_angles_degrees);
FV_API int fv_node_delete_rotor_key(fv_scene *scene, fv_node_id node, double frame);
FV_API size_t fv_node_rotor_key_frames(const fv_scene *scene, fv_node_id node, double *out,
                                       size_t capacity);
/* The orientation at `frame` as the 4x4 rotation matrix it applies (row-major, 16 values). */
FV_API int fv_node_orientation(const fv_scene *scene, fv_node_id node, double frame,
                               double *matrix);
/* "euler" or "rotor". */
FV_API const char *fv_node_rotation_mode(const fv_scene *scene, fv_node_id node);
FV_API int fv_node_set_rotation_mode(fv_scene *scene, fv_node_id node, const char *mode);

/* --- undo ------------------------------------------------------------------------------ */
FV_API int fv_scene_undo(fv_scene *scene);
FV_API int fv_scene_redo(fv_scene *scene);
/* The number of undo steps and the position in them (QUndoStack's count and index). */
FV_API int fv_scene_undo_count(const fv_scene *scene);
FV_API int fv_scene_undo_index(const fv_scene *scene);
/* Everything pushed between begin and end is one undo step named `name`. end with keep = 0
 * undoes the chunk instead (a script that failed). Chunks nest. */
FV_API void fv_scene_begin_chunk(fv_scene *scene, const char *name);
FV_API int fv_scene_end_chunk(fv_scene *scene, int keep);

/* --- geometry -------------------------------------------------------------------------- */
/* fv_scene_geometry's flags. Z_UP: Blender's axes, (x, y, z) of view space (Y up, as OBJ files
 * are) as (x, -z, y), which is what Blender's OBJ importer makes of them (a rotation: windings
 * and normals stay right). */
#define FV_GEOMETRY_Z_UP 1
/* VELOCITIES: a velocity per vertex (fv_geometry_velocities), in units per second at the scene's
 * fps: how each vertex moves, from the same geometry a hundredth of a frame later (or earlier).
 * An object whose triangles differ there (a cut passing a vertex) gets zero velocities. What
 * Cycles' motion blur reads from a mesh's "velocity" attribute. */
#define FV_GEOMETRY_VELOCITIES 2

/* The evaluated scene at `frame` as the viewport shows it, in view space: every visible 4D
 * shape's cross-section ("slice"), projection ("projection") or both ("both"), or each as its
 * display mode says (NULL), and the visible 3D objects, as one triangle list, object after
 * object (fv_geometry_object). */
FV_API fv_geometry *fv_scene_geometry(const fv_scene *scene, double frame, const char *mode,
                                      int flags);
FV_API void fv_geometry_free(fv_geometry *geometry);
FV_API size_t fv_geometry_vertex_count(const fv_geometry *geometry);
FV_API size_t fv_geometry_triangle_count(const fv_geometry *geometry);
/* x y z per vertex. */
FV_API const float *fv_geometry_positions(const fv_geometry *geometry);
/* Three vertex indices per triangle, counter-clockwise seen from outside. */
FV_API const uint32_t *fv_geometry_triangles(const fv_geometry *geometry);
/* x y z per triangle corner (3 per triangle: Blender's loop normals, Maya's face-vertex
 * normals). */
FV_API const float *fv_geometry_corner_normals(const fv_geometry *geometry);
/* x y z per vertex, units per second; NULL without FV_GEOMETRY_VELOCITIES. */
FV_API const float *fv_geometry_velocities(const fv_geometry *geometry);
/* The node each triangle belongs to. */
FV_API const fv_node_id *fv_geometry_triangle_nodes(const fv_geometry *geometry);
/* The triangles again, each index counted from its object's first vertex: an object's part of
 * the arrays is a mesh of its own (fv_geometry_object gives where it lies). */
FV_API const uint32_t *fv_geometry_local_triangles(const fv_geometry *geometry);
/* The objects in the arrays (a visible object with nothing at this frame has none). */
FV_API size_t fv_geometry_object_count(const fv_geometry *geometry);
/* Where object `index` lies: its node, and its vertices' and triangles' first index and count. */
FV_API int fv_geometry_object(const fv_geometry *geometry, size_t index, fv_node_id *node,
                              size_t *first_vertex, size_t *vertex_count, size_t *first_triangle,
                              size_t *triangle_count);

/* --- export ------------------------------------------------------------------------------ */
/* Called on the calling thread after each frame is written: frames done, frames in all, and the
 * `user` pointer given to fv_scene_export. Returning non-zero stops the export. */
typedef int (*fv_progress)(size_t done, size_t total, void *user);

/* Writes the scene's frames as fourveo-cli export does: an OBJ sequence (output
 * DIR/name.####.obj, one shared DIR/name.mtl) or one USD layer (output FILE.usda). `frames`: a
 * frame set in fourveo-cli's grammar ("1-120", "1-10x3,20", sub-frames "1-2x0.25"), NULL for
 * the scene's whole frames;
 * `mode`: "slice", "projection", "both" or NULL (each shape's display mode); `jobs`: frames
 * written at once (0: one per core). Returns 0 when every frame was written, 1 when `progress`
 * stopped it (no partial file is left: a finished OBJ frame stays, a .usda is not written), -1
 * on an error (a frame that failed, a bad frame set, a folder that cannot be made). */
FV_API int fv_scene_export(fv_scene *scene, const char *output, const char *frames,
                           const char *mode, int jobs, fv_progress progress, void *user);

/* --- rigging ---------------------------------------------------------------------------- */
/* Joints are nodes of type "joint4" (fv_scene_create), keyed like any node (tx ... rzw, sx ...).
 * Every edit below is one undo step; a refused one returns -1 and changes nothing. */
/* A joint's orient (six plane angles in degrees, xy xz xw yz yw zw) and display radius. */
FV_API int fv_joint_attributes(const fv_scene *scene, fv_node_id joint, double *orient,
                               double *radius);
FV_API int fv_joint_set_attributes(fv_scene *scene, fv_node_id joint, const double *orient,
                                   double radius);
/* Bind Skin: binds a 4D shape to `count` joints at the current frame with automatic weights
 * (bone heat, else closest distance), `method` "linear" or "rotor" (NULL: linear) and at most
 * `max_influences` joints per vertex (0: 4). Returns 0, or 1 when bone heat could not weight
 * the mesh and closest distance did (fv_last_note says why), -1 on an error. */
FV_API int fv_node_bind_skin(fv_scene *scene, fv_node_id shape, const fv_node_id *joints,
                             size_t count, const char *method, int max_influences);
/* What the last call that returned a note said (Bind Skin's fallback); "" otherwise. */
FV_API const char *fv_last_note(void);
FV_API int fv_node_unbind_skin(fv_scene *scene, fv_node_id shape);
/* Sets the skin's joints back to their channel values at bind time (keys where animated). */
FV_API int fv_node_go_to_bind_pose(fv_scene *scene, fv_node_id shape);
/* The skin's joints in their weight order (at most `capacity` into `out`); returns how many
 * there are, 0 for a shape without a skin (and for a node that is not one, the error set). */
FV_API size_t fv_node_skin_joints(const fv_scene *scene, fv_node_id shape, fv_node_id *out,
                                  size_t capacity);
/* "linear" or "rotor"; NULL without a skin. */
FV_API const char *fv_node_skin_method(const fv_scene *scene, fv_node_id shape);
FV_API int fv_node_set_skin_method(fv_scene *scene, fv_node_id shape, const char *method);
/* The most joints a vertex follows, -1 without a skin. Lowering it keeps each vertex's heaviest
 * and renormalises them. */
FV_API int fv_node_skin_max_influences(const fv_scene *scene, fv_node_id shape);
FV_API int fv_node_set_skin_max_influences(fv_scene *scene, fv_node_id shape, int count);
/* The weights as compressed rows: vertex v's influences are entries offsets[v] ..
 * offsets[v + 1] - 1, each a joint (an index into fv_node_skin_joints) and a weight, heaviest
 * first, summing to 1. fv_node_skin_weight_sizes gives the vertex and entry counts to size the
 * arrays (offsets: vertices + 1) that fv_node_skin_weights fills. */
FV_API int fv_node_skin_weight_sizes(const fv_scene *scene, fv_node_id shape, size_t *vertices,
                                     size_t *entries);
FV_API int fv_node_skin_weights(const fv_scene *scene, fv_node_id shape, uint32_t *offsets,
                                uint32_t *joints, double *weights);
/* Replaces the weights (the same rows; each vertex's sorted and renormalised as the skin
 * requires). Refused: a joint index past the skin's joints, a negative, NaN or infinite weight,
 * a vertex whose weights sum to 0, other than one row per vertex of the mesh. */
FV_API int fv_node_set_skin_weights(fv_scene *scene, fv_node_id shape, const uint32_t *offsets,
                                    size_t vertices, const uint32_t *joints, const double *weights);
/* The 4D shape as the scene poses it at `frame`, in world space (skinned: deformed), as a new
 * mesh (fourveo-cli pose). */
FV_API fv_mesh *fv_scene_posed_mesh(const fv_scene *scene, fv_node_id shape, double frame);

/* --- meshes on their own ----------------------------------------------------------------- */
/* A 4D mesh from a shape generator with `count` parameters by name, or NULL. */
FV_API fv_mesh *fv_mesh_generate(const char *generator, const char *const *parameter_names,
                                 const double *parameter_values, size_t count);
/* Reads any format a plugin reads, by extension: 4DO, 4OFF, .obj4 (4D), OBJ (3D). */
FV_API fv_mesh *fv_mesh_read(const char *path);
/* Writes by extension (a temporary file renamed: never half a file). */
FV_API int fv_mesh_write(const fv_mesh *mesh, const char *path);
FV_API void fv_mesh_free(fv_mesh *mesh);
/* 4 for a tetrahedral 4D mesh, 3 for a triangle mesh. */
FV_API int fv_mesh_dimension(const fv_mesh *mesh);
FV_API size_t fv_mesh_vertex_count(const fv_mesh *mesh);
/* Tetrahedra (4D) or triangles (3D). */
FV_API size_t fv_mesh_cell_count(const fv_mesh *mesh);
/* dimension() doubles per vertex. */
FV_API const double *fv_mesh_positions(const fv_mesh *mesh);
/* 4 (4D) or 3 (3D) vertex indices per cell. */
FV_API const uint32_t *fv_mesh_cells(const fv_mesh *mesh);
/* The cross-section of a 4D mesh with the hyperplane w = `w` after `transform` (a row-major 5x5
 * affine matrix, NULL: none), as triangles; node ids are 0. */
FV_API fv_geometry *fv_mesh_slice(fv_mesh *mesh, const double *transform, double w);
/* The projection of a 4D mesh after `transform` to 3D: parallel (drops w) or, with
 * eye_distance > 0, perspective from the eye at w = eye_distance. */
FV_API fv_geometry *fv_mesh_project(fv_mesh *mesh, const double *transform, double eye_distance);

#ifdef __cplusplus
}
#endif

#endif
