"""Bad task ids, views, sizes, actions and files raise Python exceptions carrying the C++ messages."""

import os
import tempfile
import unittest

import numpy as np

import motionbench

TASK = "metaworld/drawer-close"


class BadInput(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.env = motionbench.make(TASK, size=8)

    def setUp(self):
        self.env.reset(seed=0)

    def test_unknown_task(self):
        with self.assertRaisesRegex(ValueError, r"unknown task id 'metaworld/no-such-task' \(known: .*drawer-close"):
            motionbench.make("metaworld/no-such-task")

    def test_bad_view_and_size(self):
        with self.assertRaisesRegex(ValueError, "sideways"):
            motionbench.make(TASK, view="sideways")
        with self.assertRaisesRegex(ValueError, r"bad image size 4: size must be in 8\.\.4096"):
            motionbench.make(TASK, size=4)

    def test_wrong_number_of_entries(self):
        with self.assertRaisesRegex(ValueError, r"metaworld/drawer-close: action has 3 entries, expected 4"):
            self.env.step(np.zeros(3))

    def test_wrong_rank(self):
        with self.assertRaisesRegex(ValueError, r"action must be a 1-D array of 4 values, got shape \(1, 4\)"):
            self.env.step(np.zeros((1, 4)))

    def test_non_finite_entries(self):
        with self.assertRaisesRegex(ValueError, r"metaworld/drawer-close: action entry 2 is not finite"):
            self.env.step([0.0, 0.0, float("nan"), 0.0])
        with self.assertRaisesRegex(ValueError, "action entry 0 is not finite"):
            self.env.step(np.array([np.inf, 0, 0, 0], np.float32))

    def test_a_refused_action_leaves_the_episode_unchanged(self):
        before = self.env.sim_state()
        with self.assertRaises(ValueError):
            self.env.step(np.full(4, np.nan))
        np.testing.assert_array_equal(self.env.sim_state(), before)
        _, _, _, _, info = self.env.step(np.zeros(4))
        self.assertEqual(info["env_steps"], self.env.task_info["action_repeat"])

    def test_not_numbers(self):
        with self.assertRaises((TypeError, ValueError)):
            self.env.step(["a", "b", "c", "d"])

    def test_unknown_camera(self):
        with self.assertRaisesRegex(ValueError, "has no camera 'top'"):
            self.env.render("top")

    def test_missing_and_damaged_demo_files(self):
        with tempfile.TemporaryDirectory() as d:
            missing = os.path.join(d, "missing.hdf5")
            with self.assertRaisesRegex(RuntimeError, "missing.hdf5"):
                motionbench.load_demos(missing)
            junk = os.path.join(d, "junk.hdf5")
            with open(junk, "w") as f:
                f.write("not an HDF5 file")
            with self.assertRaisesRegex(RuntimeError, "junk.hdf5"):
                motionbench.load_demos(junk)


if __name__ == "__main__":
    unittest.main()
