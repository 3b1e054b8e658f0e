"""Steps per second of the Python environment, measured as `bench perf sim` measures the C++ task.

    LP_NUM_THREADS=1 PYTHONPATH=build/python python3 python/examples/perf_sim.py --task metaworld/drawer-close

Drives the task with its expert for at least --steps env steps (resets with seeds 0, 1, ... when an
episode ends, resets included in the time), without rendering and with the observation images at
--size, on one thread; then --threads environments stepped side by side in as many Python threads
(the GIL is released while they step and render). Prints a Markdown table like `bench perf sim`.
"""

import argparse
import threading
import time

import motionbench


def measure(env, env_steps):
    """(env steps/s, policy steps/s, env steps done) of the expert over at least `env_steps` env steps."""
    repeat, horizon = env.task_info["action_repeat"], env.task_info["horizon"]
    env_count = policy_count = seed = 0
    start = time.perf_counter()
    while env_count < env_steps:
        env.reset(seed=seed)
        seed += 1
        k, done = 0, False
        while not done and env_count + k * repeat < env_steps:
            _, _, terminated, truncated, _ = env.step(env.expert_action())
            k += 1
            done = terminated or truncated
        env_count += min(k * repeat, horizon) if done else k * repeat
        policy_count += k
    seconds = time.perf_counter() - start
    return env_count / seconds, policy_count / seconds, env_count


def measure_threads(envs, env_steps):
    """(summed env steps/s, process CPU time / wall time) of `envs`, each driven by `measure` in its own thread.

    A CPU-to-wall ratio above 1 shows the threads running the C++ side at the same time.
    """
    done = [0] * len(envs)

    def run(i):
        done[i] = measure(envs[i], env_steps)[2]

    threads = [threading.Thread(target=run, args=(i,)) for i in range(len(envs))]
    start, cpu = time.perf_counter(), time.process_time()
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    seconds = time.perf_counter() - start
    # All env steps over the wall time of the slowest thread.
    return sum(done) / seconds, (time.process_time() - cpu) / seconds


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--task", default="metaworld/drawer-close")
    p.add_argument("--steps", type=int, default=1000, help="env steps per measurement")
    p.add_argument("--size", type=int, default=224, help="rendered image size (square)")
    p.add_argument("--threads", type=int, default=2, help="environments stepped in parallel threads")
    a = p.parse_args()

    off = measure(motionbench.make(a.task, images=False), a.steps)
    env = motionbench.make(a.task, size=a.size)
    env.reset(seed=0)  # creates the renderer outside the timed part
    on = measure(env, a.steps)
    print("| Python env | env steps/s, no render | env steps/s, render | policy steps/s, render |")
    print("|---|---:|---:|---:|")
    print(f"| {a.task} | {off[0]:.0f} | {on[0]:.0f} | {on[1]:.0f} |")
    if a.threads > 1:
        for images in (False, True):
            envs = [motionbench.make(a.task, size=a.size, images=images) for _ in range(a.threads)]
            for e in envs:
                e.reset(seed=0)
            total, ratio = measure_threads(envs, a.steps)
            what = f"render {a.size}" if images else "no render"
            print(f"\n{a.threads} envs in {a.threads} threads, {what}: {total:.0f} env steps/s in all, "
                  f"CPU time / wall time {ratio:.2f}")


if __name__ == "__main__":
    main()
