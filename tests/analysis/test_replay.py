"""Replay pictures from a trajectory CSV: the strip, the GIF, the boxes' geometry, bad input."""

import math

import numpy as np

import synthetic
from helpers import TempDirCase, assert_image, run_tool


class Replay(TempDirCase):
    @classmethod
    def setUpClass(cls):
        super().setUpClass()
        cls.traj = synthetic.write_trajectory(cls.tmp / "walk.csv", steps=12)
        cls.result = run_tool("replay.py", cls.traj, "--times", "0,0.6,1.2", "--out",
                              cls.tmp / "out")

    def test_exit_code_is_zero(self):
        self.assertEqual(self.result.returncode, 0, self.result.stderr)

    def test_strip_is_written_as_png_and_pdf(self):
        assert_image(self, self.tmp / "out" / "walk_strip.png")
        assert_image(self, self.tmp / "out" / "walk_strip.pdf")

    def test_gif_has_one_frame_per_step(self):
        from PIL import Image
        path = self.tmp / "out" / "walk.gif"
        assert_image(self, path)
        with Image.open(path) as gif:
            self.assertEqual(gif.n_frames, 13)

    def test_times_outside_the_trajectory_are_bad_input(self):
        result = run_tool("replay.py", self.traj, "--times", "0,9", "--no-gif", "--out",
                          self.tmp / "bad")
        self.assertEqual(result.returncode, 2)
        self.assertIn("--times", result.stderr)

    def test_missing_column_is_bad_input(self):
        path = self.tmp / "short.csv"
        path.write_text("time,body,x,y,z\n0,body,0,0,0\n")
        result = run_tool("replay.py", path, "--no-gif")
        self.assertEqual(result.returncode, 2)
        self.assertIn("short.csv", result.stderr)
        self.assertIn("column qw", result.stderr)


class BoxGeometry(TempDirCase):
    def test_quarter_turn_about_z_swaps_the_extents(self):
        from morphodev_analysis import trajectory
        c, s = math.cos(math.pi / 4), math.sin(math.pi / 4)
        row = {"x": 1.0, "y": 2.0, "z": 0.5, "qw": c, "qx": 0.0, "qy": 0.0, "qz": s,
               "sx": 0.3, "sy": 0.1, "sz": 0.02}
        corners = trajectory.box_corners(row)
        self.assertAlmostEqual(np.ptp(corners[:, 0]), 0.1)
        self.assertAlmostEqual(np.ptp(corners[:, 1]), 0.3)
        self.assertAlmostEqual(np.ptp(corners[:, 2]), 0.02)
        np.testing.assert_allclose(corners.mean(axis=0), [1.0, 2.0, 0.5])

    def test_rotation_is_orthonormal_for_unnormalised_quaternions(self):
        from morphodev_analysis import trajectory
        r = trajectory.rotation(2.0, 0.4, -1.0, 0.3)
        np.testing.assert_allclose(r @ r.T, np.eye(3), atol=1e-12)
        self.assertAlmostEqual(np.linalg.det(r), 1.0)


if __name__ == "__main__":
    import unittest
    unittest.main()
