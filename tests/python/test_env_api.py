"""The Gymnasium API as gymnasium's check_env checks it: spaces and the observations in them, the
signatures and return types of reset and step, seeding and step determinism, dtypes, render."""

import inspect
import re
import unittest

import numpy as np

import motionbench

TASK = "metaworld/drawer-close"
SIZE = 16


def equal_obs(a, b):
    return a.keys() == b.keys() and all(a[k].dtype == b[k].dtype and np.array_equal(a[k], b[k]) for k in a)


class Spaces(unittest.TestCase):
    def setUp(self):
        self.env = motionbench.make(TASK, size=SIZE)

    def test_action_space(self):
        space = self.env.action_space
        self.assertEqual(space.shape, (self.env.task_info["action_dim"],))
        self.assertEqual(space.dtype, np.float32)
        np.testing.assert_array_equal(space.low, -np.ones(space.shape, np.float32))
        np.testing.assert_array_equal(space.high, np.ones(space.shape, np.float32))
        self.assertTrue(space.contains(np.zeros(space.shape, np.float32)))
        self.assertFalse(space.contains(np.full(space.shape, 2, np.float32)))
        self.assertFalse(space.contains(np.zeros(space.shape[0] + 1, np.float32)))

    def test_seeded_samples_repeat_and_lie_in_the_space(self):
        space = self.env.action_space
        space.seed(5)
        a = [space.sample() for _ in range(3)]
        space.seed(5)
        b = [space.sample() for _ in range(3)]
        for x, y in zip(a, b):
            np.testing.assert_array_equal(x, y)
            self.assertIn(x, space)
        self.assertFalse(np.array_equal(a[0], a[1]))
        self.env.observation_space.seed(3)
        self.assertIn(self.env.observation_space.sample(), self.env.observation_space)

    def test_observation_space(self):
        space = self.env.observation_space
        self.assertEqual(set(space.keys()), {"corner_image", "proprio", "object_state"})
        image = space["corner_image"]
        self.assertEqual((image.shape, image.dtype), ((SIZE, SIZE, 3), np.uint8))
        self.assertEqual((image.low.min(), image.high.max()), (0, 255))
        self.assertEqual(space["proprio"].shape, (self.env.task_info["proprio_dim"],))
        self.assertEqual(space["object_state"].dtype, np.float64)

    def test_observations_lie_in_the_space(self):
        obs, info = self.env.reset(seed=1)
        self.assertIn(obs, self.env.observation_space)
        self.assertIsInstance(info, dict)
        for _ in range(5):
            obs, *_ = self.env.step(self.env.action_space.sample())
            self.assertIn(obs, self.env.observation_space)
        for key, value in obs.items():
            self.assertEqual(value.dtype, self.env.observation_space[key].dtype, key)

    def test_without_images_the_space_has_only_state(self):
        env = motionbench.make(TASK, images=False)
        obs, _ = env.reset(seed=1)
        self.assertEqual(set(obs), {"proprio", "object_state"})
        self.assertIn(obs, env.observation_space)


class ResetAndStep(unittest.TestCase):
    def setUp(self):
        self.env = motionbench.make(TASK, size=SIZE)

    def test_signatures(self):
        reset = inspect.signature(self.env.reset).parameters
        self.assertIsNone(reset["seed"].default)
        self.assertIsNone(reset["options"].default)
        self.assertEqual(list(inspect.signature(self.env.step).parameters), ["action"])

    def test_return_types(self):
        result = self.env.reset(seed=0, options={})
        self.assertIsInstance(result, tuple)
        self.assertEqual(len(result), 2)
        result = self.env.step(self.env.action_space.sample())
        self.assertEqual(len(result), 5)
        obs, reward, terminated, truncated, info = result
        self.assertIsInstance(obs, dict)
        self.assertIsInstance(reward, float)
        self.assertIs(type(terminated), bool)
        self.assertIs(type(truncated), bool)
        self.assertIsInstance(info, dict)
        self.assertEqual(set(info), {"success", "predicate", "env_steps", "success_steps"})

    def test_reset_seeding(self):
        obs_1, _ = self.env.reset(seed=123)
        rng_1 = self.env.np_random.bit_generator.state
        obs_2, info_2 = self.env.reset()
        obs_3, _ = self.env.reset(seed=123)
        rng_3 = self.env.np_random.bit_generator.state
        obs_4, info_4 = self.env.reset()
        self.assertTrue(equal_obs(obs_1, obs_3))
        self.assertTrue(equal_obs(obs_2, obs_4))
        self.assertEqual(info_2["seed"], info_4["seed"])
        self.assertEqual(rng_1, rng_3)
        self.env.reset(seed=456)
        self.assertNotEqual(self.env.np_random.bit_generator.state, rng_1)
        obs_5, _ = self.env.reset(seed=124)
        self.assertFalse(equal_obs(obs_1, obs_5))  # the object placement depends on the seed

    def test_step_determinism(self):
        self.env.action_space.seed(123)
        action = self.env.action_space.sample()
        self.env.reset(seed=123)
        first = self.env.step(action)
        rng = self.env.np_random.bit_generator.state
        self.env.reset(seed=123)
        second = self.env.step(action)
        self.assertEqual(self.env.np_random.bit_generator.state, rng)  # stepping draws nothing
        self.assertTrue(equal_obs(first[0], second[0]))
        self.assertEqual(first[1:], second[1:])
        self.assertIs(first[3], False)

    def test_observations_share_the_cpp_buffers(self):
        obs, _ = self.env.reset(seed=2)
        for key, value in obs.items():
            self.assertFalse(value.flags.owndata, key)  # a view of the C++ object, not a copy
            self.assertIsNotNone(value.base, key)

    def test_truncated_at_the_horizon(self):
        self.env.reset(seed=4)
        zero = np.zeros(self.env.action_space.shape)
        for t in range(self.env.max_episode_steps):
            _, _, terminated, truncated, info = self.env.step(zero)
            self.assertFalse(terminated)
            self.assertEqual(truncated, t == self.env.max_episode_steps - 1)
        self.assertEqual(info["env_steps"], self.env.task_info["horizon"])

    def test_render(self):
        self.env.reset(seed=0)
        image = self.env.render()
        self.assertEqual((image.shape, image.dtype), ((SIZE, SIZE, 3), np.uint8))
        self.assertEqual(self.env.render_mode, "rgb_array")
        self.assertIn("rgb_array", self.env.metadata["render_modes"])


class Module(unittest.TestCase):
    def test_tasks(self):
        ids = motionbench.tasks()
        self.assertEqual(ids, sorted(ids))
        self.assertIn(TASK, ids)
        self.assertEqual({i.split("/")[0] for i in ids}, {"metaworld", "robosuite", "kitchen"})

    def test_one_task_of_each_suite(self):
        for suite in ("metaworld", "robosuite", "kitchen"):
            task = next(i for i in motionbench.tasks() if i.startswith(suite + "/"))
            env = motionbench.make(task, size=8)
            obs, _ = env.reset(seed=0)
            self.assertIn(obs, env.observation_space, task)
            obs, *_ = env.step(env.expert_action())
            self.assertIn(obs, env.observation_space, task)
            self.assertEqual(env.expert_action().shape, env.action_space.shape)

    def test_gymnasium_ids(self):
        # gymnasium ids are [namespace/]name[-vN] with neither part holding a "/".
        pattern = re.compile(r"^[\w:-]+/[\w:.-]+$")
        for task in motionbench.tasks():
            name = motionbench.gym_id(task)
            self.assertRegex(name, pattern)
            self.assertEqual(name, "motionbench/" + task.replace("/", "-"))


if __name__ == "__main__":
    unittest.main()
