"""A policy written in Python that replays the expert's actions reaches the expert's success on
metaworld/drawer-close: the same episodes succeed as in `bench demos` (the C++ expert) on the
same seeds, and at least 98 % of them (the clonable-expert bar; docs/metaworld.md reports 200/200)."""

import re
import unittest

import motionbench
from helpers import TempDir, bench_demos

TASK = "metaworld/drawer-close"
SEEDS = list(range(1000, 1050))  # held-out seeds of the clonable-expert check


class ExpertReplay(unittest.TestCase):
    def test_python_replay_matches_the_cpp_expert(self):
        env = motionbench.make(TASK, images=False)
        result = motionbench.evaluate(env, lambda obs: env.expert_action(), SEEDS)
        self.assertEqual(result["seeds"], SEEDS)
        tmp = TempDir()
        try:
            out = bench_demos(tmp.file("d.hdf5"), TASK, episodes=len(SEEDS), seed=SEEDS[0], size=8)
            kept = [d["seed"] for d in motionbench.load_demos(tmp.file("d.hdf5"), images=False)["demos"]]
        finally:
            tmp.cleanup()
        m = re.search(r"(\d+) of (\d+) expert episodes succeeded", out)
        self.assertIsNotNone(m, out)
        self.assertEqual(int(m.group(1)), result["successes"])
        self.assertEqual(kept, [s for s, ok in zip(SEEDS, result["success"]) if ok])
        self.assertGreaterEqual(result["rate"], 0.98)

    def test_evaluation_seeds_are_bench_runs(self):
        self.assertEqual(motionbench.evaluation_seeds(3, run_seed=1), [1100000, 1100001, 1100002])
        self.assertEqual(motionbench.evaluation_seeds(2, run_seed=0, eval_seed=5), [5, 6])

    def test_a_policy_doing_nothing_fails(self):
        env = motionbench.make(TASK, images=False)
        result = motionbench.evaluate(env, lambda obs: [0.0] * env.action_space.shape[0], SEEDS[:3])
        self.assertEqual(result["successes"], 0)
        self.assertEqual(result["steps"], 3 * env.max_episode_steps)


if __name__ == "__main__":
    unittest.main()
