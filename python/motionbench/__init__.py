"""motionbench from Python: the benchmark's tasks as Gymnasium environments and its demonstrations as numpy arrays.

    import motionbench
    env = motionbench.make("metaworld/drawer-close", view="no-robot", mark=True, size=224)
    obs, info = env.reset(seed=1000)
    obs, reward, terminated, truncated, info = env.step(env.expert_action())
    demos = motionbench.load_demos("out/drawer.hdf5")   # the output of `bench demos`

With gymnasium installed, every task is also registered as gymnasium.make(motionbench.gym_id(task_id))
("motionbench/metaworld-drawer-close"). See docs/python.md.
"""

from . import _core
from .env import Env
from .evaluate import evaluate, evaluation_seeds

__all__ = ["Env", "make", "tasks", "load_demos", "gym_id", "evaluate", "evaluation_seeds"]


def tasks():
    """Every task id ("suite/name"), sorted, as `bench tasks` lists them."""
    return _core.tasks()


def make(task_id, view="full", mark=False, size=224, images=True, render_mode="rgb_array"):
    """The task `task_id` as an Env rendering `view` ("full" or "no-robot"), with the end-effector marker if
    `mark`, at size x size pixels (8..4096), or without images if `images` is false (state-only
    observations, nothing rendered). Raises ValueError with the C++ message for an unknown id, view or size.
    """
    return Env(task_id, view=view, mark=mark, size=size, images=images, render_mode=render_mode)


def load_demos(path, images=True):
    """A `bench demos` HDF5 file as numpy arrays, read by the C++ demonstration reader.

    Returns a dict with the file's attributes ("env": task id, "view", "marker", "env_args": JSON
    text, "total": samples) and "demos": one dict per kept episode with "seed", "obs"
    {"<camera>_image": (N, H, W, 3) uint8, "proprio": (N, P) float32, "object_state": (N, S) float32},
    "actions" (N, A) float32, "rewards" (N,) float32, "dones" (N,) uint8 and "states" (N, D) float64.
    Row t is the observation before step t and the action taken at it. images=False leaves the image
    arrays out. Raises RuntimeError naming the file and the problem.
    """
    return _core.load_demos(str(path), bool(images))


def gym_id(task_id):
    """The gymnasium id of a task: "motionbench/" + the id with "/" as "-" (gymnasium ids allow one "/")."""
    return "motionbench/" + task_id.replace("/", "-")


def _register_with_gymnasium():
    try:
        import gymnasium
    except ImportError:
        return
    for task_id in tasks():
        name = gym_id(task_id)
        if name not in gymnasium.registry:
            gymnasium.register(id=name, entry_point="motionbench.env:Env", kwargs={"task_id": task_id})


_register_with_gymnasium()
