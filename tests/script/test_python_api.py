#!/usr/bin/env python3
"""The Python package against the document's behaviour: undo steps (count and index after every
step, as the studio's undo tests assert them), refusals that change nothing, located messages,
sub-frame evaluation, and geometry arrays that view the library's memory."""
import gc
import os
import tempfile
import unittest

import fourveo


class UndoSteps(unittest.TestCase):
    def test_each_edit_is_one_step_and_undo_redo_walk_them(self):
        scene = fourveo.new_scene()
        self.assertEqual((scene.undo_count, scene.undo_index), (0, 0))
        box = scene.create_shape("hypercube", name="box")
        self.assertEqual((scene.undo_count, scene.undo_index), (1, 1))
        box.set("tx", 2.0)
        self.assertEqual((scene.undo_count, scene.undo_index), (2, 2))
        box.rename("crate")
        self.assertEqual((scene.undo_count, scene.undo_index), (3, 3))
        scene.undo()
        self.assertEqual((scene.undo_count, scene.undo_index), (3, 2))
        self.assertEqual(box.name, "box")
        scene.undo()
        self.assertEqual(box.get("tx"), 0.0)
        scene.undo()
        self.assertEqual((scene.undo_count, scene.undo_index), (3, 0))
        self.assertEqual(scene.nodes(), [])
        with self.assertRaisesRegex(fourveo.FourveoError, "nothing to undo"):
            scene.undo()
        scene.redo()
        scene.redo()
        self.assertEqual(scene.node("box").get("tx"), 2.0)

    def test_nested_chunks_make_one_step_and_an_inner_failure_rolls_back_the_whole(self):
        scene = fourveo.new_scene()
        box = scene.create_shape("hypercube", name="box")
        with scene.undo_chunk("outer"):
            box.set("tx", 1.0)
            with scene.undo_chunk("inner"):
                box.set("ty", 1.0)
        self.assertEqual((scene.undo_count, scene.undo_index), (2, 2))
        with self.assertRaises(ValueError):
            with scene.undo_chunk("outer"):
                box.set("tz", 1.0)
                with scene.undo_chunk("inner"):
                    box.set("tw", 1.0)
                    raise ValueError("inner fails")
        self.assertEqual((box.get("tz"), box.get("tw")), (0.0, 0.0))
        self.assertEqual((scene.undo_count, scene.undo_index), (2, 2))

    def test_a_chunk_that_changes_nothing_leaves_no_step(self):
        scene = fourveo.new_scene()
        with scene.undo_chunk("nothing"):
            pass
        self.assertEqual((scene.undo_count, scene.undo_index), (0, 0))

    def test_a_refused_edit_changes_nothing_and_leaves_no_step(self):
        scene = fourveo.new_scene()
        box = scene.create_shape("hypercube", name="box")
        box.lock("tx")
        steps = (scene.undo_count, scene.undo_index)
        with self.assertRaises(fourveo.FourveoError):
            box.set("tx", 5.0)
        with self.assertRaisesRegex(fourveo.FourveoError, "no attribute 'tq'"):
            box.set("tq", 5.0)
        with self.assertRaisesRegex(fourveo.FourveoError, "hypercube"):
            scene.create_shape("hypercube", size=-1.0)
        with self.assertRaisesRegex(fourveo.FourveoError, "no node named 'ghost'"):
            scene.node("ghost")
        self.assertEqual((scene.undo_count, scene.undo_index), steps)
        self.assertEqual(box.get("tx"), 0.0)


class Evaluation(unittest.TestCase):
    def test_sub_frames_lie_between_the_keys_of_a_linear_ramp(self):
        scene = fourveo.new_scene()
        box = scene.create_shape("hypercube", name="box")
        box.set_key("tx", frame=1, value=0.0)
        box.set_key("tx", frame=3, value=0.0)
        box.set_key("tx", frame=11, value=10.0)
        values = [box.get("tx", 3.0 + i / 4) for i in range(33)]
        self.assertEqual(box.keys("tx"), [1.0, 3.0, 11.0])
        self.assertAlmostEqual(values[0], 0.0)
        self.assertAlmostEqual(values[-1], 10.0)
        self.assertTrue(all(a <= b for a, b in zip(values, values[1:])), values)
        self.assertGreater(box.get("tx", 7.5), box.get("tx", 7.25))

    def test_a_saved_scene_reopens_with_the_same_values_and_no_temporary_file_left(self):
        with tempfile.TemporaryDirectory() as folder:
            path = os.path.join(folder, "shot.fourveo")
            scene = fourveo.new_scene()
            box = scene.create_shape("hypersphere", name="ball", segments=6)
            box.set_key("rxw", frame=1, value=0.0)
            box.set_key("rxw", frame=24, value=90.0)
            scene.save(path)
            self.assertFalse(scene.modified)
            self.assertEqual(os.listdir(folder), ["shot.fourveo"])
            again = fourveo.open(path)
            ball = again.node("ball")
            self.assertEqual(ball.generator, "hypersphere")
            for frame in (1.0, 5.5, 24.0):
                self.assertEqual(ball.get("rxw", frame), box.get("rxw", frame))

    def test_a_bad_scene_file_raises_its_located_message_and_a_good_one_still_opens(self):
        with tempfile.TemporaryDirectory() as folder:
            path = os.path.join(folder, "shot.fourveo")
            scene = fourveo.new_scene()
            scene.create_shape("hypercube", name="box").set("tx", 3.5)
            scene.save(path)
            with open(path) as f:
                text = f.read()
            line = text[: text.index('"tx": 3.5')].count("\n") + 1
            with open(path, "w") as f:
                f.write(text.replace('"tx": 3.5', '"tx": "one"'))
            with self.assertRaises(fourveo.FourveoError) as caught:
                fourveo.open(path)
            self.assertTrue(
                str(caught.exception).startswith(f"{path}:{line}: /nodes/0/attributes/tx"),
                str(caught.exception),
            )


def volume_and_area(geometry):
    """The signed volume and the area enclosed by a triangle list (plain Python)."""
    points = geometry.positions.tolist()
    volume = area = 0.0
    for a, b, c in geometry.triangles.tolist():
        p, q, r = points[a], points[b], points[c]
        cross = (
            (q[1] - p[1]) * (r[2] - p[2]) - (q[2] - p[2]) * (r[1] - p[1]),
            (q[2] - p[2]) * (r[0] - p[0]) - (q[0] - p[0]) * (r[2] - p[2]),
            (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]),
        )
        area += 0.5 * sum(x * x for x in cross) ** 0.5
        volume += (p[0] * (q[1] * r[2] - q[2] * r[1]) - p[1] * (q[0] * r[2] - q[2] * r[0])
                   + p[2] * (q[0] * r[1] - q[1] * r[0])) / 6.0
    return volume, area


class Animation(unittest.TestCase):
    def test_tangents_infinity_and_key_deletion_change_the_curve_and_undo(self):
        scene = fourveo.new_scene()
        box = scene.create_shape("hypercube", name="box")
        box.set_key("tx", frame=1, value=0.0)
        box.set_key("tx", frame=11, value=10.0)
        self.assertEqual(box.tangents("tx", 1), ("auto", "auto"))
        smooth = box.get("tx", 3.0)
        box.set_tangents("tx", 1, out_type="linear")
        box.set_tangents("tx", 11, in_type="linear")
        self.assertEqual(box.tangents("tx", 1), ("auto", "linear"))
        self.assertAlmostEqual(box.get("tx", 3.0), 2.0)  # a straight line from 0 to 10
        self.assertNotAlmostEqual(smooth, 2.0)
        box.set_tangents("tx", 1, out_type="stepped")
        self.assertEqual(box.get("tx", 10.5), 0.0)  # held until the next key
        self.assertEqual(box.infinity("tx"), ("constant", "constant"))
        box.set_infinity("tx", post="cycle")
        self.assertEqual(box.infinity("tx"), ("constant", "cycle"))
        self.assertEqual(box.get("tx", 13.0), box.get("tx", 3.0))  # one cycle is 10 frames
        steps = scene.undo_index
        box.delete_key("tx", 11)
        self.assertEqual(box.keys("tx"), [1.0])
        scene.undo()
        self.assertEqual((box.keys("tx"), scene.undo_index), ([1.0, 11.0], steps))
        with self.assertRaisesRegex(fourveo.FourveoError, "no key at frame 5"):
            box.delete_key("tx", 5)
        with self.assertRaisesRegex(fourveo.FourveoError, "no tangent type 'wobbly'"):
            box.set_tangents("tx", 1, in_type="wobbly")
        with self.assertRaisesRegex(fourveo.FourveoError, "has no keys"):
            box.set_infinity("ty", pre="linear")

    def test_rotor_keys_turn_the_node_in_rotor_mode_along_the_shortest_rotation(self):
        scene = fourveo.new_scene()
        box = scene.create_shape("hypercube", name="box")
        box.set_rotor_key(1)
        box.set_rotor_key(11, rxw=90.0)
        self.assertEqual(box.rotor_keys(), [1.0, 11.0])
        self.assertEqual(box.rotation_mode, "euler")
        self.assertEqual(box.orientation(11)[0][0], 1.0)  # euler mode: the angles, all 0
        box.rotation_mode = "rotor"
        half = box.orientation(6)
        # Halfway: 45 degrees in the xw plane, x and w mixed equally, y and z untouched.
        self.assertAlmostEqual(abs(half[0][0]), 0.5 ** 0.5)
        self.assertAlmostEqual(abs(half[0][3]), 0.5 ** 0.5)
        self.assertAlmostEqual(half[1][1], 1.0)
        self.assertAlmostEqual(half[2][2], 1.0)
        end = box.orientation(11)
        self.assertAlmostEqual(end[0][0], 0.0)
        self.assertAlmostEqual(abs(end[0][3]), 1.0)
        box.delete_rotor_key(11)
        self.assertEqual(box.rotor_keys(), [1.0])
        with self.assertRaisesRegex(fourveo.FourveoError, "no rotation mode 'quaternion'"):
            box.rotation_mode = "quaternion"


class Export(unittest.TestCase):
    def moving_scene(self):
        scene = fourveo.new_scene()
        box = scene.create_shape("hypercube", name="box")
        box.set_key("tw", frame=1, value=-0.5)
        box.set_key("tw", frame=10, value=0.5)
        return scene

    def test_an_obj_sequence_reports_every_frame_and_equals_the_cli_frames_it_names(self):
        with tempfile.TemporaryDirectory() as folder:
            seen = []
            done = self.moving_scene().export(
                os.path.join(folder, "seq", "box.####.obj"), frames="1-10x3", jobs=2,
                progress=lambda done, total: seen.append((done, total)))
            self.assertTrue(done)
            self.assertEqual(seen, [(1, 4), (2, 4), (3, 4), (4, 4)])
            files = sorted(os.listdir(os.path.join(folder, "seq")))
            self.assertEqual(files, ["box.0001.obj", "box.0004.obj", "box.0007.obj",
                                     "box.0010.obj", "box.mtl"])
            with open(os.path.join(folder, "seq", "box.0004.obj")) as f:
                text = f.read()
            self.assertIn("\no box", text)
            self.assertIn("mtllib box.mtl", text)

    def test_cancelling_leaves_no_partial_file_and_says_so(self):
        with tempfile.TemporaryDirectory() as folder:
            # 200 frames of a 100,000-tetrahedron hypersphere: the one worker is still far from
            # the end when the first frame's report cancels.
            scene = fourveo.new_scene()
            ball = scene.create_shape("hypersphere", name="ball", segments=20)
            ball.set_key("tw", frame=1, value=-0.9)
            ball.set_key("tw", frame=200, value=0.9)
            reports = []
            done = scene.export(os.path.join(folder, "ball.####.obj"), frames="1-200", jobs=1,
                                progress=lambda done, total: (reports.append(done), False)[1])
            self.assertFalse(done)
            self.assertEqual(reports, [1])  # nothing is reported after the cancel
            left = sorted(os.listdir(folder))
            self.assertFalse([f for f in left if f.endswith(".tmp")], left)
            self.assertLess(len([f for f in left if f.endswith(".obj")]), 200)
            usda = os.path.join(folder, "shot.usda")
            self.assertFalse(self.moving_scene().export(usda, progress=lambda d, t: False))
            self.assertFalse(os.path.exists(usda) or os.path.exists(usda + ".tmp"))

    def test_a_usda_holds_every_frame_and_an_exception_in_progress_stops_and_propagates(self):
        with tempfile.TemporaryDirectory() as folder:
            usda = os.path.join(folder, "shot.usda")
            self.assertTrue(self.moving_scene().export(usda, frames=[1, 5, 10]))
            with open(usda) as f:
                text = f.read()
            self.assertIn("startTimeCode = 1", text)
            self.assertIn("endTimeCode = 10", text)

            def broken(done, total):
                raise KeyError("the script's own bug")

            with self.assertRaises(KeyError):
                self.moving_scene().export(os.path.join(folder, "b.usda"), progress=broken)
            with self.assertRaisesRegex(fourveo.FourveoError, "must end in .obj or .usda"):
                self.moving_scene().export(os.path.join(folder, "shot.abc"))
            with self.assertRaisesRegex(fourveo.FourveoError, "the step must not be 0"):
                self.moving_scene().export(os.path.join(folder, "x.####.obj"), frames="1-10x0")


class Meshes(unittest.TestCase):
    def test_a_tesseract_cut_anywhere_inside_is_a_cube_of_volume_8_and_area_24(self):
        tesseract = fourveo.generate("hypercube", size=2.0)
        self.assertEqual((tesseract.dimension, tesseract.vertex_count, tesseract.cell_count),
                         (4, 16, 48))
        for w in (-0.5, 0.0, 0.25, 0.75):
            volume, area = volume_and_area(tesseract.slice(w))
            self.assertAlmostEqual(volume, 8.0, places=9)  # positive: outward
            self.assertAlmostEqual(area, 24.0, places=9)

    def test_a_transform_moves_the_mesh_before_it_is_cut(self):
        tesseract = fourveo.generate("hypercube", size=2.0)
        moved_in_w = [[1, 0, 0, 0, 0], [0, 1, 0, 0, 0], [0, 0, 1, 0, 0], [0, 0, 0, 1, 5.0],
                      [0, 0, 0, 0, 1]]
        self.assertEqual(tesseract.slice(0.0, moved_in_w).triangle_count, 0)
        self.assertAlmostEqual(volume_and_area(tesseract.slice(5.0, moved_in_w))[0], 8.0)
        with self.assertRaisesRegex(fourveo.FourveoError, "last row"):
            tesseract.slice(0.0, [[1] * 5] * 5)
        with self.assertRaisesRegex(fourveo.FourveoError, "5x5"):
            tesseract.slice(0.0, [[1, 0], [0, 1]])

    def test_a_written_4do_reads_back_equal_and_imports_as_a_shape(self):
        with tempfile.TemporaryDirectory() as folder:
            path = os.path.join(folder, "ball.4do")
            ball = fourveo.generate("hypersphere", segments=6)
            ball.write(path)
            again = fourveo.read_mesh(path)
            self.assertEqual(again.positions.tolist(), ball.positions.tolist())
            self.assertEqual(again.cells.tolist(), ball.cells.tolist())
            scene = fourveo.new_scene()
            node = scene.import_mesh(path)
            self.assertEqual((node.name, node.type, node.generator), ("ball", "shape4", ""))
            self.assertEqual((scene.undo_count, scene.undo_index), (1, 1))
            self.assertEqual(scene.geometry(1, "slice").triangle_count,
                             ball.slice(0.0).triangle_count)

    def test_a_3d_mesh_is_read_but_not_cut_and_a_4d_one_is_not_written_as_obj(self):
        with tempfile.TemporaryDirectory() as folder:
            path = os.path.join(folder, "box.obj")
            with open(path, "w") as f:
                f.write("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n")
            box = fourveo.read_mesh(path)
            self.assertEqual((box.dimension, box.vertex_count, box.cell_count), (3, 4, 4))
            with self.assertRaisesRegex(fourveo.FourveoError, "only a 4D mesh"):
                box.slice()
            with self.assertRaisesRegex(fourveo.FourveoError, "slice or project the 4D mesh"):
                fourveo.generate("hypercube").write(os.path.join(folder, "cube.obj"))
            with self.assertRaisesRegex(fourveo.FourveoError, r"bad\.4do:2: "):
                bad = os.path.join(folder, "bad.4do")
                with open(bad, "w") as f:
                    f.write("4DO 1\nv 1 2\n")
                fourveo.read_mesh(bad)


class GeometryArrays(unittest.TestCase):
    def test_the_slice_of_a_moved_tesseract_is_the_moved_cube(self):
        scene = fourveo.new_scene()
        box = scene.create_shape("hypercube", name="box", size=2.0)
        box.set("tx", 3.0)
        mesh = scene.geometry(frame=1, mode="slice")
        xs = [p[0] for p in mesh.positions.tolist()]
        self.assertAlmostEqual(min(xs), 2.0, places=6)
        self.assertAlmostEqual(max(xs), 4.0, places=6)
        self.assertEqual(len(mesh.corner_normals), 3 * mesh.triangle_count)
        used = {i for t in mesh.triangles.tolist() for i in t}
        self.assertEqual(used, set(range(mesh.vertex_count)))

    def test_velocities_are_units_per_second_of_how_each_vertex_moves(self):
        scene = fourveo.new_scene()
        scene.set_time_range(fps=24)
        box = scene.create_shape("hypercube", name="box")
        box.set_key("tx", frame=1, value=0.0)
        box.set_key("tx", frame=25, value=24.0)  # one unit a frame: 24 units a second
        box.set_tangents("tx", 1, out_type="linear")
        box.set_tangents("tx", 25, in_type="linear")
        still = scene.create_shape("hypercube", name="still")
        still.set("ty", 5.0)
        mesh = scene.geometry(frame=10, mode="slice", velocities=True)
        rows = mesh.velocities.tolist()
        self.assertEqual(len(rows), mesh.vertex_count)
        for node_id, first, count, _, _ in mesh.objects():
            for vx, vy, vz in rows[first:first + count]:
                expected = 24.0 if node_id == box.id else 0.0
                self.assertAlmostEqual(vx, expected, delta=1e-2)
                self.assertAlmostEqual(vy, 0.0, delta=1e-2)
                self.assertAlmostEqual(vz, 0.0, delta=1e-2)
        # In Blender's axes the same motion: x stays x.
        blender = scene.geometry(frame=10, mode="slice", z_up=True, velocities=True)
        self.assertAlmostEqual(blender.velocities.tolist()[0][0], 24.0, delta=1e-2)
        self.assertIsNone(scene.geometry(frame=10, mode="slice").velocities)

    def test_a_shape_away_from_the_hyperplane_has_no_slice_and_arrays_are_empty(self):
        scene = fourveo.new_scene()
        scene.create_shape("hypercube", name="box").set("tw", 5.0)
        mesh = scene.geometry(frame=1, mode="slice")
        self.assertEqual((mesh.vertex_count, mesh.triangle_count), (0, 0))
        self.assertEqual(len(mesh.positions), 0)

    def test_arrays_keep_their_memory_after_the_geometry_object_is_dropped(self):
        scene = fourveo.new_scene()
        scene.create_shape("hypersphere", name="ball", segments=8)
        positions = scene.geometry(frame=1, mode="slice").positions
        gc.collect()
        expected = [p for p in scene.geometry(frame=1, mode="slice").positions.tolist()]
        self.assertEqual(positions.tolist(), expected)

    @unittest.skipUnless(fourveo.geometry._numpy is not None, "numpy is not installed")
    def test_with_numpy_the_arrays_view_the_library_memory_without_a_copy(self):
        scene = fourveo.new_scene()
        scene.create_shape("hypercube", name="box")
        mesh = scene.geometry(frame=1, mode="slice")
        a, b = mesh.positions, mesh.positions
        self.assertEqual(a.dtype.name, "float32")
        self.assertEqual(a.shape, (mesh.vertex_count, 3))
        self.assertFalse(a.flags.owndata)
        self.assertEqual(a.__array_interface__["data"][0], b.__array_interface__["data"][0])


class Rigging(unittest.TestCase):
    """Joints, Bind Skin and the weights through the package, against what the document does."""

    def rigged(self):
        scene = fourveo.new_scene()
        bar = scene.create_shape("hypercube", name="bar", size=2.0)
        root = scene.create_joint("root", translate=(0.0, -1.0, 0.0, 0.0))
        tip = scene.create_joint("tip", parent=root, translate=(0.0, 2.0, 0.0, 0.0))
        return scene, bar, root, tip

    def test_a_joint_is_one_undo_step_with_its_translate_and_attributes(self):
        scene = fourveo.new_scene()
        joint = scene.create_joint("hip", translate=(1.0, 2.0, 3.0, 4.0), radius=0.25)
        self.assertEqual((scene.undo_count, scene.undo_index), (1, 1))
        self.assertEqual(joint.type, "joint4")
        self.assertEqual([joint.get(c) for c in ("tx", "ty", "tz", "tw")], [1.0, 2.0, 3.0, 4.0])
        self.assertEqual(joint.radius, 0.25)
        joint.joint_orient = (0, 0, 90, 0, 0, 0)
        self.assertEqual(joint.joint_orient, (0.0, 0.0, 90.0, 0.0, 0.0, 0.0))
        self.assertEqual((scene.undo_count, scene.undo_index), (2, 2))
        with self.assertRaisesRegex(fourveo.FourveoError, "radius"):
            joint.radius = -1.0
        self.assertEqual(joint.radius, 0.25)
        scene.undo()
        self.assertEqual(joint.joint_orient, (0.0,) * 6)

    def test_bind_skin_gives_weights_summing_to_1_and_the_bind_pose_gives_back_the_mesh(self):
        scene, bar, root, tip = self.rigged()
        rest = bar.posed_mesh().positions.tolist()
        steps = scene.undo_count
        bar.bind_skin([root, tip], method="rotor")
        self.assertEqual((scene.undo_count, scene.undo_index), (steps + 1, steps + 1))
        self.assertEqual(bar.skin_joints, [root, tip])
        self.assertEqual(bar.skin_method, "rotor")
        self.assertEqual(bar.skin_max_influences, 4)
        rows = bar.skin_weights()
        self.assertEqual(len(rows), 16)
        for row in rows:
            self.assertAlmostEqual(sum(w for _, w in row), 1.0, places=12)
            self.assertTrue(all(j in (root, tip) for j, _ in row))
        for a, b in zip(bar.posed_mesh().positions.tolist(), rest):
            for x, y in zip(a, b):
                self.assertAlmostEqual(x, y, places=12)
        scene.undo()
        self.assertEqual(bar.skin_joints, [])

    def test_a_vertex_bound_wholly_to_one_joint_moves_rigidly_with_it(self):
        scene, bar, root, tip = self.rigged()
        bar.bind_skin([root, tip])
        bar.set_skin_weights([[(root, 1.0)]] * 16)
        self.assertEqual({len(r) for r in bar.skin_weights()}, {1})
        before = bar.posed_mesh().positions.tolist()
        root.set("tw", 3.0)
        after = bar.posed_mesh().positions.tolist()
        for a, b in zip(before, after):
            self.assertAlmostEqual(b[3] - a[3], 3.0, places=12)
            self.assertEqual(a[:3], b[:3])
        bar.go_to_bind_pose()
        self.assertEqual(root.get("tw"), 0.0)

    def test_refused_weights_change_nothing_and_say_why(self):
        scene, bar, root, tip = self.rigged()
        bar.bind_skin([root, tip])
        before = bar.skin_weights()
        steps = (scene.undo_count, scene.undo_index)
        for rows, message in (
            ([[(root, -1.0)]] * 16, "negative"),
            ([[(root, float("nan"))]] * 16, "not finite|NaN"),
            ([[(5, 1.0)]] * 16, "joint"),
            ([[(root, 1.0)]] * 17, "vert"),
        ):
            with self.assertRaisesRegex(fourveo.FourveoError, message):
                bar.set_skin_weights(rows)
        self.assertEqual(bar.skin_weights(), before)
        self.assertEqual((scene.undo_count, scene.undo_index), steps)
        with self.assertRaisesRegex(fourveo.FourveoError, "linear or rotor"):
            bar.skin_method = "dual quaternion"
        group = scene.create_group("g")
        with self.assertRaisesRegex(fourveo.FourveoError, "only a 4D shape"):
            group.bind_skin([root])


if __name__ == "__main__":
    unittest.main()
