"""motionbench.Env: one task with the Gymnasium API (reset, step, spaces, render).

Observations are dicts laid out like the obs/ group of a `bench demos` file:
"<camera>_image" (size, size, 3) uint8 RGB per observation camera (left out with images=False),
"proprio" (P,) float64 and "object_state" (S,) float64, the arrays sharing memory with the C++
observation (no copies). Actions are (action_dim,) arrays in [-1, 1] (entries outside are clipped).
"""

import numpy as np

from . import _core

try:  # gymnasium's Env and spaces where it is installed; the module's own otherwise
    import gymnasium as _gym
    from gymnasium import spaces as _spaces
    _Base = _gym.Env
except ImportError:
    _gym = None
    from . import spaces as _spaces
    _Base = object


class Env(_Base):
    """A motionbench task as a Gymnasium environment (a gymnasium.Env where gymnasium is installed).

    reset(seed=S) starts the same episode as the C++ Task::reset(S), `bench demos --seed S` and the
    evaluation episode of seed S in `bench run`; reset() without a seed draws the episode's seed
    from self.np_random (seeded by the last reset with a seed). info["success"] is Task::episodeSuccess(),
    the rule `bench run` scores evaluation episodes with: the episode succeeded once the task's
    predicate held on more than success_steps policy steps; `terminated` becomes true then.
    `truncated` becomes true at the horizon (max_episode_steps policy steps).
    """

    metadata = {"render_modes": ["rgb_array"]}

    def __init__(self, task_id, view="full", mark=False, size=224, images=True, render_mode="rgb_array"):
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode must be 'rgb_array' or None, got {render_mode!r}")
        self._core = _core.Env(task_id, view, bool(mark), int(size), bool(images))
        facts = self._core.info()
        self.task_info = facts  #: the task's facts (horizon, action_repeat, cameras, ...) and the observation sizes
        self.task_id = facts["id"]
        self.render_mode = render_mode
        self.max_episode_steps = facts["max_policy_steps"]
        self.metadata = {"render_modes": ["rgb_array"],
                         "render_fps": 1.0 / (facts["env_step_seconds"] * facts["action_repeat"])}
        self.action_space = _spaces.Box(-1.0, 1.0, shape=(facts["action_dim"],), dtype=np.float32)
        obs = {}
        if images:
            for camera in facts["cameras"]:
                obs[camera + "_image"] = _spaces.Box(0, 255, shape=(size, size, 3), dtype=np.uint8)
        obs["proprio"] = _spaces.Box(-np.inf, np.inf, shape=(facts["proprio_dim"],), dtype=np.float64)
        obs["object_state"] = _spaces.Box(-np.inf, np.inf, shape=(facts["object_state_dim"],), dtype=np.float64)
        self.observation_space = _spaces.Dict(obs)
        self._np_random = None
        self.episode_seed = None  #: the seed of the current episode (None before the first reset)

    @property
    def np_random(self):
        """The Generator that draws the episode seeds of reset() without a seed."""
        if self._np_random is None:
            self._np_random = np.random.default_rng()
        return self._np_random

    @np_random.setter
    def np_random(self, value):
        self._np_random = value

    def reset(self, *, seed=None, options=None):
        """Starts an episode: of `seed` if given (and reseeds np_random), else of a seed drawn from np_random.

        Returns (observation, info) with info = {"seed": episode seed, "success": False}. `options` is not used.
        """
        if seed is not None:
            if _gym is not None:
                super().reset(seed=seed)
            else:
                self._np_random = np.random.default_rng(seed)
            episode_seed = int(seed)
        else:
            episode_seed = int(self.np_random.integers(0, 2**63))
        self.episode_seed = episode_seed
        return self._core.reset(episode_seed)

    def step(self, action):
        """Applies `action` (action_dim values) for one policy step.

        Returns (observation, reward, terminated, truncated, info); info has "success" (the episode
        success rule), "predicate" (the task's predicate now), "env_steps" and "success_steps".
        Raises ValueError with the C++ message for a wrong shape or a non-finite entry.
        """
        return self._core.step(action)

    def expert_action(self):
        """The scripted expert's action for the current state (privileged; float64, action_dim values)."""
        return self._core.expert_action()

    def render(self, camera=None):
        """RGB image (size, size, 3) uint8 of the current state from `camera` (default: the first observation camera)."""
        return self._core.render(camera or "")

    def sim_state(self):
        """SimState::flatten() of the current state (float64; the `states` rows of a demonstration file)."""
        return self._core.sim_state()

    def episode_success(self):
        """Whether the current episode has succeeded (Task::episodeSuccess, bench run's rule)."""
        return self._core.episode_success()

    def close(self):
        """Nothing to release early: the task is freed with the object."""

    @property
    def unwrapped(self):
        return self

    def __repr__(self):
        return f"motionbench.Env({self.task_id!r}, view={self.task_info['view']!r}, mark={self.task_info['mark']}, size={self.task_info['size']})"
