"""The learner's central replay buffer: a numpy ring, sampled uniformly, saved with the
checkpoint (``state``/``from_state``) so a resumed run carries on with the same data."""

from __future__ import annotations

import numpy as np
import torch


class ReplayBuffer:
    FIELDS = ("obs", "act", "rew", "next_obs", "done")

    def __init__(self, obs_dim: int, act_dim: int, capacity: int, seed: int = 0):
        self.capacity, self.size, self.pos = int(capacity), 0, 0
        self.data = {"obs": np.zeros((capacity, obs_dim), np.float32), "act": np.zeros((capacity, act_dim), np.float32),
                     "rew": np.zeros(capacity, np.float32), "next_obs": np.zeros((capacity, obs_dim), np.float32),
                     "done": np.zeros(capacity, np.float32)}
        self.rng = np.random.default_rng(seed)
        self.added = 0                                    # transitions ever added

    def add_batch(self, batch: dict) -> None:
        """Append transitions (arrays with a leading batch axis), overwriting the oldest."""
        n = len(batch["rew"])
        idx = (self.pos + np.arange(n)) % self.capacity
        for k in self.FIELDS:
            self.data[k][idx] = batch[k]
        self.pos = int((self.pos + n) % self.capacity)
        self.size = int(min(self.size + n, self.capacity))
        self.added += n

    def sample(self, batch_size: int, first: int | None = None) -> dict:
        """A uniform batch; ``first``: from the first ``first`` transitions ever added only
        (the warm-up's), which the ring keeps until it wraps (``wrapped``)."""
        high = self.size if first is None else min(first, self.size)
        idx = self.rng.integers(0, high, size=batch_size)
        return {k: torch.from_numpy(self.data[k][idx]) for k in self.FIELDS}

    @property
    def wrapped(self) -> bool:
        return self.added > self.capacity

    def state(self) -> dict:
        return {"data": {k: v[:self.size] for k, v in self.data.items()}, "pos": self.pos, "size": self.size,
                "added": self.added, "capacity": self.capacity, "rng": self.rng.bit_generator.state}

    @classmethod
    def from_state(cls, state: dict) -> "ReplayBuffer":
        data = state["data"]
        buf = cls(data["obs"].shape[1], data["act"].shape[1], state["capacity"])
        for k in cls.FIELDS:
            buf.data[k][:state["size"]] = data[k]
        buf.pos, buf.size, buf.added = int(state["pos"]), int(state["size"]), int(state["added"])
        buf.rng.bit_generator.state = state["rng"]
        return buf
