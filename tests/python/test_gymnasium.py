"""Where gymnasium is importable, motionbench registers every task with gymnasium.register, its Env
derives from gymnasium.Env and its spaces are gymnasium's. gymnasium is not a dependency of the
project: this test runs the module in a child Python against a stand-in `gymnasium` package that
records what motionbench asks of it (and, where the real one is installed, against that too)."""

import importlib.util
import os
import subprocess
import sys
import tempfile
import textwrap
import unittest

STAND_IN = {
    "gymnasium/__init__.py": """
        import numpy as np
        from . import spaces
        registry = {}
        def register(id, entry_point, kwargs=None, **rest):
            assert id not in registry, id
            registry[id] = (entry_point, dict(kwargs or {}))
        class Env:
            _np_random = None
            def reset(self, *, seed=None, options=None):
                if seed is not None:
                    self._np_random = np.random.default_rng(seed)
    """,
    "gymnasium/spaces.py": """
        import numpy as np
        class Box:
            def __init__(self, low, high, shape=None, dtype=np.float32):
                self.low, self.high, self.shape, self.dtype = low, high, tuple(shape), np.dtype(dtype)
        class Dict:
            def __init__(self, spaces):
                self.spaces = dict(spaces)
    """,
}

CHILD = """
import importlib, gymnasium, motionbench
ids = motionbench.tasks()
assert sorted(gymnasium.registry) == sorted(motionbench.gym_id(i) for i in ids), sorted(gymnasium.registry)
entry, kwargs = gymnasium.registry["motionbench/metaworld-drawer-close"]
module, name = entry.split(":")
env = getattr(importlib.import_module(module), name)(size=8, **kwargs)
assert isinstance(env, gymnasium.Env)
assert isinstance(env.action_space, gymnasium.spaces.Box), type(env.action_space)
assert isinstance(env.observation_space, gymnasium.spaces.Dict)
assert env.task_id == "metaworld/drawer-close"
obs, info = env.reset(seed=3)
assert env._np_random is not None and info["seed"] == 3
print("ok", len(ids))
"""

# With the real gymnasium: gymnasium.make by the registered id, and gymnasium's own check_env.
CHILD_REAL = """
import gymnasium, motionbench
from gymnasium.utils.env_checker import check_env
env = gymnasium.make("motionbench/metaworld-drawer-close", size=8)
assert env.unwrapped.task_id == "metaworld/drawer-close"
check_env(env.unwrapped)
print("ok")
"""


def run_child(path_entries, code=CHILD):
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(path_entries + [env.get("PYTHONPATH", "")])
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env)


class Gymnasium(unittest.TestCase):
    def test_registration_with_a_stand_in(self):
        with tempfile.TemporaryDirectory() as d:
            for rel, text in STAND_IN.items():
                os.makedirs(os.path.dirname(os.path.join(d, rel)), exist_ok=True)
                with open(os.path.join(d, rel), "w") as f:
                    f.write(textwrap.dedent(text))
            r = run_child([d])
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        self.assertTrue(r.stdout.startswith("ok"), r.stdout)

    @unittest.skipIf(importlib.util.find_spec("gymnasium") is None, "gymnasium is not installed")
    def test_registration_with_gymnasium(self):
        r = run_child([], CHILD_REAL)
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)

    def test_without_gymnasium_the_own_spaces(self):
        if importlib.util.find_spec("gymnasium") is not None:
            self.skipTest("gymnasium is installed")
        import motionbench
        from motionbench import spaces
        env = motionbench.make("metaworld/drawer-close", size=8)
        self.assertIsInstance(env.action_space, spaces.Box)
        self.assertIsInstance(env.observation_space, spaces.Dict)


if __name__ == "__main__":
    unittest.main()
