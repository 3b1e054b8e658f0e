"""The Python environment reproduces the C++ side bit for bit: the episodes `bench demos` records
(images, proprio, object state, simulation states, expert actions, rewards) are those a Python loop
over the same seeds observes, and stepping several environments in parallel threads changes nothing."""

import sys
import threading
import unittest

import numpy as np

import motionbench
from helpers import TempDir, bench_demos

TASK = "metaworld/drawer-close"
SIZE = 32


def expert_episode(env, seed):
    """Rows like a demonstration file's: the observation and state before each step, the action, the reward."""
    obs, _ = env.reset(seed=seed)
    rows = []
    while True:
        action = env.expert_action()
        rows.append((obs, env.sim_state(), action))
        obs, reward, terminated, truncated, info = env.step(action)
        rows[-1] += (reward,)
        if terminated or truncated:
            return rows, info["success"]


class SameAsBenchDemos(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = TempDir()
        cls.path = cls.tmp.file("drawer.hdf5")
        bench_demos(cls.path, TASK, episodes=2, seed=7, size=SIZE, extra=["--view", "no-robot", "--mark"])
        cls.demos = motionbench.load_demos(cls.path)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_file_attributes(self):
        self.assertEqual(self.demos["env"], TASK)
        self.assertEqual(self.demos["view"], "no-robot")
        self.assertTrue(self.demos["marker"])
        self.assertEqual(self.demos["total"], sum(len(d["actions"]) for d in self.demos["demos"]))
        self.assertEqual([d["seed"] for d in self.demos["demos"]], [7, 8])

    def test_python_episodes_equal_the_recorded_ones(self):
        env = motionbench.make(TASK, view="no-robot", mark=True, size=SIZE)
        for demo in self.demos["demos"]:
            rows, success = expert_episode(env, demo["seed"])
            self.assertTrue(success)  # bench demos keeps only successful episodes
            self.assertEqual(len(rows), len(demo["actions"]))
            images = demo["obs"]["corner_image"]
            self.assertEqual(images.shape, (len(rows), SIZE, SIZE, 3))
            for t, (obs, state, action, reward) in enumerate(rows):
                np.testing.assert_array_equal(obs["corner_image"], images[t], err_msg=f"image of step {t}")
                np.testing.assert_array_equal(obs["proprio"].astype(np.float32), demo["obs"]["proprio"][t])
                np.testing.assert_array_equal(obs["object_state"].astype(np.float32), demo["obs"]["object_state"][t])
                np.testing.assert_array_equal(state, demo["states"][t], err_msg=f"simulation state of step {t}")
                np.testing.assert_array_equal(action.astype(np.float32), demo["actions"][t])
                self.assertEqual(np.float32(reward), demo["rewards"][t])
            self.assertEqual(demo["dones"][-1], 1)
            self.assertEqual(int(demo["dones"].sum()), 1)

    def test_render_is_the_observation_image(self):
        env = motionbench.make(TASK, view="no-robot", mark=True, size=SIZE)
        obs, _ = env.reset(seed=7)
        np.testing.assert_array_equal(env.render(), obs["corner_image"])
        np.testing.assert_array_equal(env.render("corner"), self.demos["demos"][0]["obs"]["corner_image"][0])

    def test_without_images(self):
        demos = motionbench.load_demos(self.path, images=False)
        self.assertEqual(set(demos["demos"][0]["obs"]), {"proprio", "object_state"})


class ParallelThreads(unittest.TestCase):
    def test_threads_give_the_sequential_results(self):
        seeds = [11, 12, 13, 14]
        sequential = {}
        env = motionbench.make(TASK, size=SIZE)
        for s in seeds:
            sequential[s] = expert_episode(env, s)[0]
        envs = {s: motionbench.make(TASK, size=SIZE) for s in seeds}
        parallel, errors = {}, []

        def run(s):
            try:
                parallel[s] = expert_episode(envs[s], s)[0]
            except Exception as e:  # reported below
                errors.append(e)

        threads = [threading.Thread(target=run, args=(s,)) for s in seeds]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        self.assertEqual(errors, [])
        for s in seeds:
            self.assertEqual(len(parallel[s]), len(sequential[s]))
            for a, b in zip(parallel[s], sequential[s]):
                np.testing.assert_array_equal(a[0]["corner_image"], b[0]["corner_image"])
                np.testing.assert_array_equal(a[1], b[1])

    def test_steps_release_the_gil(self):
        # With a switch interval far beyond the test, a thread gets the GIL only when its holder
        # releases it. The main thread steps its env; the other thread can step its own env in
        # between only if step() releases the GIL (otherwise it waits until the join).
        main_env, other_env = motionbench.make(TASK, size=SIZE), motionbench.make(TASK, size=SIZE)
        main_env.reset(seed=1)
        other_env.reset(seed=2)
        action = np.zeros(main_env.action_space.shape)
        progress, stop = [0], [False]

        def other():
            while not stop[0]:
                *_, terminated, truncated, _ = other_env.step(action)
                if terminated or truncated:
                    other_env.reset(seed=2)
                progress[0] += 1

        interval = sys.getswitchinterval()
        sys.setswitchinterval(1000.0)
        try:
            thread = threading.Thread(target=other)
            thread.start()
            seen = 0
            for _ in range(500):
                *_, terminated, truncated, _ = main_env.step(action)
                if terminated or truncated:
                    main_env.reset(seed=1)
                seen = progress[0]
                if seen > 0:
                    break
            stop[0] = True
            thread.join()
        finally:
            sys.setswitchinterval(interval)
        self.assertGreater(seen, 0, "the other thread never stepped while this one did: step() holds the GIL")

    def test_one_env_shared_by_threads_is_serialized(self):
        env = motionbench.make(TASK, size=SIZE)
        env.reset(seed=3)
        action = np.zeros(env.action_space.shape)
        steps_per_thread = 20

        def run():
            for _ in range(steps_per_thread):
                env.step(action)

        threads = [threading.Thread(target=run) for _ in range(3)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        # Each step adds action_repeat env steps; the horizon caps the count.
        _, _, _, _, info = env.step(action)
        expected = min(env.task_info["horizon"], (3 * steps_per_thread + 1) * env.task_info["action_repeat"])
        self.assertEqual(info["env_steps"], expected)


if __name__ == "__main__":
    unittest.main()
