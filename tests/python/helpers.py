"""Shared by the Python tests: the bench executable and a temporary demonstration file."""

import os
import subprocess
import tempfile

BENCH = os.environ.get("MB_BENCH_EXE", "")


def bench_demos(out, task, episodes, seed, size, extra=()):
    """Runs `bench demos` and returns its standard output; fails the test with its output if it fails."""
    if not BENCH:
        raise RuntimeError("MB_BENCH_EXE is not set (ctest sets it to build/bench/bench)")
    cmd = [BENCH, "demos", "--task", task, "--episodes", str(episodes), "--seed", str(seed), "--size", str(size),
           "--out", out, *extra]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed ({r.returncode}): {r.stdout}{r.stderr}")
    return r.stdout


class TempDir:
    """A temporary folder for one test class (removed afterwards)."""

    def __init__(self):
        self._dir = tempfile.TemporaryDirectory(prefix="mb-python-test-")
        self.path = self._dir.name

    def file(self, name):
        return os.path.join(self.path, name)

    def cleanup(self):
        self._dir.cleanup()
