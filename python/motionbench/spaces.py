"""Box and Dict spaces for when gymnasium is not installed.

They offer what motionbench's environments need of gymnasium.spaces.Box and gymnasium.spaces.Dict:
shape, dtype, low, high, contains (also as ``in``), seed and sample from a numpy Generator.
With gymnasium importable, motionbench uses gymnasium's own spaces instead (see env.py).
"""

import numpy as np


class Box:
    """Arrays of a fixed shape and dtype with every entry in [low, high] (bounds may be infinite)."""

    def __init__(self, low, high, shape=None, dtype=np.float32, seed=None):
        self.dtype = np.dtype(dtype)
        if shape is None:
            shape = np.shape(low)
        self.shape = tuple(int(n) for n in shape)
        self.low = np.full(self.shape, low, dtype=self.dtype)
        self.high = np.full(self.shape, high, dtype=self.dtype)
        self._np_random = None
        if seed is not None:
            self.seed(seed)

    @property
    def np_random(self):
        """The Generator sample() draws from (unseeded until seed() is called)."""
        if self._np_random is None:
            self._np_random = np.random.default_rng()
        return self._np_random

    def seed(self, seed=None):
        """Reseeds the generator of sample(); returns [seed]."""
        self._np_random = np.random.default_rng(seed)
        return [seed]

    def contains(self, x):
        """Whether `x` has this shape, a dtype that casts safely to this one and entries within the bounds."""
        if not isinstance(x, np.ndarray):
            try:
                x = np.asarray(x, dtype=self.dtype)
            except (ValueError, TypeError):
                return False
        return bool(np.can_cast(x.dtype, self.dtype) and x.shape == self.shape
                    and np.all(x >= self.low) and np.all(x <= self.high))

    def __contains__(self, x):
        return self.contains(x)

    def sample(self):
        """A random element: uniform where both bounds are finite, else normal or exponential around the finite bound."""
        rng = self.np_random
        if np.issubdtype(self.dtype, np.integer):
            return rng.integers(self.low, self.high, size=self.shape, endpoint=True, dtype=self.dtype)
        low = self.low.astype(np.float64)
        high = self.high.astype(np.float64)
        out = rng.normal(size=self.shape)
        both = np.isfinite(low) & np.isfinite(high)
        out[both] = rng.uniform(low[both], high[both])
        only_low = np.isfinite(low) & ~np.isfinite(high)
        out[only_low] = low[only_low] + rng.exponential(size=int(only_low.sum()))
        only_high = ~np.isfinite(low) & np.isfinite(high)
        out[only_high] = high[only_high] - rng.exponential(size=int(only_high.sum()))
        return out.astype(self.dtype)

    def __repr__(self):
        return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"

    def __eq__(self, other):
        return (isinstance(other, Box) and self.shape == other.shape and self.dtype == other.dtype
                and np.array_equal(self.low, other.low) and np.array_equal(self.high, other.high))


class Dict:
    """Dicts with exactly the given keys, each value in its own space."""

    def __init__(self, spaces, seed=None):
        self.spaces = dict(spaces)
        self.shape = None
        self.dtype = None
        if seed is not None:
            self.seed(seed)

    def seed(self, seed=None):
        """Seeds each subspace from one generator seeded with `seed`; returns the subspaces' seeds."""
        rng = np.random.default_rng(seed)
        return [s.seed(int(rng.integers(2**62)))[0] for s in self.spaces.values()]

    def contains(self, x):
        """Whether `x` is a dict with the same keys whose values lie in the subspaces."""
        return (isinstance(x, dict) and x.keys() == self.spaces.keys()
                and all(self.spaces[k].contains(v) for k, v in x.items()))

    def __contains__(self, x):
        return self.contains(x)

    def sample(self):
        """A dict with one sample per subspace."""
        return {k: s.sample() for k, s in self.spaces.items()}

    def __getitem__(self, key):
        return self.spaces[key]

    def keys(self):
        return self.spaces.keys()

    def items(self):
        return self.spaces.items()

    def __repr__(self):
        return "Dict(" + ", ".join(f"{k!r}: {s}" for k, s in self.spaces.items()) + ")"
