"""Closed-loop evaluation of a Python policy with the success rule of `bench run`.

`bench run` scores an evaluation episode by Task::episodeSuccess() when the episode ends
(terminated or truncated); evaluate() does the same through the Python environment, on the
evaluation seeds `bench run` uses (evaluation_seeds).
"""

DEFAULT_EVAL_SEED = 1000000  # bench run's eval_seed unless a config sets another


def evaluation_seeds(episodes, run_seed=0, eval_seed=DEFAULT_EVAL_SEED):
    """The evaluation seeds of run `run_seed` in `bench run`: eval_seed + run_seed * 100000 + i for i < episodes."""
    return [eval_seed + run_seed * 100000 + i for i in range(episodes)]


def evaluate(env, policy, seeds, on_reset=None):
    """Runs one episode per seed and returns {"seeds", "success" (0/1 per seed), "successes", "rate", "steps"}.

    `policy(obs)` returns the action for an observation dict; `on_reset(seed)` (if given) is called
    before each episode, e.g. to clear a policy's frame history. An episode ends when step() says
    terminated or truncated and succeeds if info["success"] is then true (Task::episodeSuccess).
    """
    success, steps = [], 0
    for seed in seeds:
        if on_reset is not None:
            on_reset(seed)
        obs, info = env.reset(seed=seed)
        while True:
            obs, _, terminated, truncated, info = env.step(policy(obs))
            steps += 1
            if terminated or truncated:
                break
        success.append(1 if info["success"] else 0)
    n = len(success)
    return {"seeds": list(seeds), "success": success, "successes": sum(success),
            "rate": sum(success) / n if n else 0.0, "steps": steps}
