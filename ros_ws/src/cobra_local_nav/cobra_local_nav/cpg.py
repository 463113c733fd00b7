"""Central Pattern Generator of the paper's equations 1-2 (after Bing et al. 2017).

    phi_dot = omega + A(mu) phi + B theta                  (eq. 1)
    r_ddot  = a * (a/4 * (R - r) - r_dot)
    x       = r * sin(phi) + delta

with n channels (one per joint), the coupling A(mu) = tridiagonal rows
(mu_i, -2 mu_i, mu_i) and first/last rows (-mu_1, mu_1) / (mu_n, -mu_n), and B the n x (n-1)
matrix with 1 on its diagonal and -1 below it (eq. 2).

What the equations imply, which the tests check:
- amplitude: r follows R as a critically damped second-order system (time constant 2/a);
- phase: at equilibrium A phi = -B theta (up to a common drift), which for equal mu_i gives
  phi_i - phi_{i+1} = theta_i / mu. With mu = 1 (our default) theta *is* the phase lag
  between neighbouring channels. The slowest phase mode relaxes with rate mu * lambda_1,
  lambda_1 = 2 (1 - cos(pi / n)) (0.081 for n = 11, i.e. about 12 s), so ``reset`` starts
  the oscillator at the equilibrium of its first inputs;
- frequency: with equal omega_i every channel runs at omega (rad/s).

Integration: semi-implicit Euler at the step it is really advanced by (the control tick; a
pitfall others hit is integrating with one dt and advancing with another). phi is kept
unwrapped: wrapping it mod 2 pi would break the linear coupling term A phi.
"""

from __future__ import annotations

import math

import numpy as np

from cobra_common.contract import N_JOINTS


def coupling_matrices(n: int, mu) -> tuple[np.ndarray, np.ndarray]:
    """A(mu) (n x n) and B (n x n-1) of eq. 2."""
    mu = np.broadcast_to(np.asarray(mu, float), (n,))
    A = np.zeros((n, n))
    idx = np.arange(n)
    A[idx[1:], idx[:-1]] = mu[1:]           # sub-diagonal
    A[idx[:-1], idx[1:]] = mu[:-1]          # super-diagonal
    A[idx, idx] = -A.sum(axis=1)            # rows sum to zero: -mu_1, -2 mu_i, ..., -mu_n
    B = np.zeros((n, n - 1))
    B[idx[:-1], idx[:-1]] = 1.0
    B[idx[1:], idx[:-1]] = -1.0
    return A, B


class CPG:
    """n coupled oscillators; ``step(dt)`` advances them and returns the output x (rad)."""

    def __init__(self, n: int = N_JOINTS, a: float = 20.0, mu: float = 1.0, dt: float = 0.01):
        if not (isinstance(n, int) and n >= 2):
            raise ValueError(f"n: expected an integer >= 2, got {n!r}")
        for name, value in (("a", a), ("mu", mu), ("dt", dt)):
            if not (math.isfinite(value) and value > 0):
                raise ValueError(f"{name}: expected a positive number, got {value!r}")
        # Stability of the explicit phase update needs dt * max|eig(A)| = dt * 4 mu < 2, and
        # the amplitude update needs a * dt < 1 to stay well damped.
        if dt * 4 * mu >= 2 or a * dt >= 1:
            raise ValueError(f"dt: {dt} s is too coarse for a={a}, mu={mu} "
                             "(need 4*mu*dt < 2 and a*dt < 1)")
        self.n, self.a, self.mu, self.dt = n, float(a), float(mu), float(dt)
        self.A, self.B = coupling_matrices(n, mu)
        self.R = np.zeros(n)
        self.omega = np.zeros(n)
        self.theta = np.zeros(n - 1)
        self.delta = np.zeros(n)
        self.reset()

    def set_inputs(self, R, omega, theta, delta) -> None:
        """Set the CPG inputs (R: rad, omega: rad/s, theta: rad, delta: rad)."""
        values = {"R": (R, self.n), "omega": (omega, self.n), "theta": (theta, self.n - 1),
                  "delta": (delta, self.n)}
        checked = {}
        for name, (value, size) in values.items():
            arr = np.asarray(value, dtype=float)
            if arr.shape != (size,):
                raise ValueError(f"{name}: expected {size} values, got shape {arr.shape}")
            if not np.all(np.isfinite(arr)):
                raise ValueError(f"{name}: values must be finite, got {arr.tolist()}")
            checked[name] = arr.copy()
        self.R, self.omega, self.theta, self.delta = (checked[k] for k in ("R", "omega", "theta", "delta"))

    def equilibrium_phase(self) -> np.ndarray:
        """Phases with phi_i - phi_{i+1} = theta_i / mu (channel 0 at phase 0)."""
        return -np.concatenate([[0.0], np.cumsum(self.theta / self.mu)])

    def reset(self, at_equilibrium: bool = True) -> None:
        """Zero amplitude; phases at the equilibrium of the current theta (or all zero)."""
        self.phi = self.equilibrium_phase() if at_equilibrium else np.zeros(self.n)
        self.r = np.zeros(self.n)
        self.r_dot = np.zeros(self.n)

    def step(self, dt: float | None = None) -> np.ndarray:
        dt = self.dt if dt is None else dt
        # Amplitude (second-order, critically damped toward R), semi-implicit Euler.
        self.r_dot += dt * self.a * (self.a / 4.0 * (self.R - self.r) - self.r_dot)
        self.r += dt * self.r_dot
        # Phase, eq. 1; kept unwrapped.
        self.phi += dt * (self.omega + self.A @ self.phi + self.B @ self.theta)
        return self.output()

    def output(self) -> np.ndarray:
        return self.r * np.sin(self.phi) + self.delta


PHASES = ("independent", "shared")


class CPGBank:
    """m CPGs of n channels each, integrated together (one per gait of the library), and the
    per-joint choice of Fig. 5b: joint j follows channel j of the gait ``selection[j]``.

    Same equations as ``CPG``, batched: r (m, n), inputs (m, n) and theta (m, n - 1). The
    amplitudes of all m gaits always run, so a joint that switches gait picks up an amplitude
    already in progress. The phases, ``phase``:
    - ``"independent"``: each gait integrates its own phases phi_i (m, n), eq. 1 per gait, as
      the paper's Fig. 5b draws m separate modules. The library's gaits steer by the sign and
      size of omega, so their oscillators drift apart: with the whole body on M4 on P1, the
      other gaits' channel-0 phases lay pi/2 from M4's on average (uniformly spread) over
      the second half of a minute, and a joint that takes another gait's channel breaks the
      travelling wave (results/gait_mixing/).
    - ``"shared"``: the body keeps one phase per joint, Phi (n,), and one frequency, the mean
      over the joints of the omega of the gait each follows; each joint keeps the lags of its
      own gait. With weights w (m, n) (one-hot: the choice; each column summing to 1):
          Phi_dot_j = mean_k sum_i w_ik omega_ik + sum_i w_ij (B theta_i)_j + (A(mu) Phi)_j   (eq. 1)
      Joints on different gaits stay one travelling wave, and a joint that switches keeps its
      phase. With every joint on one gait of uniform omega (the wave action's), it is that
      gait's CPG (to rounding).
    ``phi`` is (m, n) in both cases (in ``shared`` its rows are equal).
    """

    def __init__(self, m: int, n: int = N_JOINTS, a: float = 20.0, mu: float = 1.0, dt: float = 0.01,
                 phase: str = "independent"):
        if phase not in PHASES:
            raise ValueError(f"phase: expected one of {list(PHASES)}, got {phase!r}")
        self.proto = CPG(n, a, mu, dt)                  # validates n, a, mu, dt
        self.m, self.n, self.a, self.mu, self.dt = int(m), n, self.proto.a, self.proto.mu, self.proto.dt
        self.phase = phase
        self.A, self.B = self.proto.A, self.proto.B
        self.R, self.omega, self.delta = (np.zeros((m, n)) for _ in range(3))
        self.theta = np.zeros((m, n - 1))
        self.reset()

    def set_inputs(self, R, omega, theta, delta) -> None:
        """Inputs of all m gaits, each (m, n) ((m, n - 1) for theta); finite, else ValueError."""
        m, n = self.m, self.n
        new = {}
        for name, value, shape in (("R", R, (m, n)), ("omega", omega, (m, n)),
                                   ("theta", theta, (m, n - 1)), ("delta", delta, (m, n))):
            arr = np.asarray(value, dtype=float)
            if arr.shape != shape:
                raise ValueError(f"{name}: expected shape {shape}, got {arr.shape}")
            if not np.all(np.isfinite(arr)):
                raise ValueError(f"{name}: values must be finite")
            new[name] = arr.copy()
        self.R, self.omega, self.theta, self.delta = new["R"], new["omega"], new["theta"], new["delta"]

    def _weights(self, weights) -> np.ndarray:
        if weights is None:                             # every joint on gait 0
            w = np.zeros((self.m, self.n))
            w[0] = 1.0
            return w
        w = np.asarray(weights, dtype=float)
        if w.shape != (self.m, self.n):
            raise ValueError(f"weights: expected shape {(self.m, self.n)}, got {w.shape}")
        return w

    def reset(self, weights=None) -> None:
        """Zero amplitudes; phases at the equilibrium of the current lags (as CPG.reset): each
        gait's own (``independent``), or their mixture by ``weights`` (``shared``; default:
        gait 0's)."""
        self.phi = -np.concatenate([np.zeros((self.m, 1)), np.cumsum(self.theta / self.mu, axis=1)], axis=1)
        if self.phase == "shared":
            self.phi = np.broadcast_to((self._weights(weights) * self.phi).sum(axis=0), (self.m, self.n)).copy()
        self.r = np.zeros((self.m, self.n))
        self.r_dot = np.zeros((self.m, self.n))

    def step(self, dt: float | None = None, weights=None) -> np.ndarray:
        """Advance all m gaits; their outputs x, (m, n). ``weights`` (m, n): how much of each
        gait drives joint j's phase (``shared`` only; default: every joint on gait 0)."""
        dt = self.dt if dt is None else dt
        self.r_dot += dt * self.a * (self.a / 4.0 * (self.R - self.r) - self.r_dot)
        self.r += dt * self.r_dot
        if self.phase == "independent":                 # eq. 1, per gait
            self.phi += dt * (self.omega + self.phi @ self.A.T + self.theta @ self.B.T)
        else:                                           # rows of phi equal: one phase per joint
            w = self._weights(weights)
            omega = (w * self.omega).sum(axis=0).mean()
            lags = (w * (self.theta @ self.B.T)).sum(axis=0)
            self.phi[:] = self.phi[0] + dt * (omega + self.phi[0] @ self.A.T + lags)
        return self.r * np.sin(self.phi) + self.delta

    @staticmethod
    def select(x: np.ndarray, selection: np.ndarray) -> np.ndarray:
        """Joint j's target: channel j of gait selection[j] (x: (m, n) outputs)."""
        return x[np.asarray(selection), np.arange(x.shape[1])]

    @staticmethod
    def one_hot(selection: np.ndarray, m: int) -> np.ndarray:
        """(m, n) weights of the per-joint choice ``selection`` (n,)."""
        sel = np.asarray(selection, dtype=np.int64)
        w = np.zeros((m, len(sel)))
        w[sel, np.arange(len(sel))] = 1.0
        return w


def action_bounds(n: int = N_JOINTS) -> tuple[np.ndarray, np.ndarray]:
    """The box of the CPG inputs as one vector [R (n), omega (n), theta (n - 1), delta (n)]:
    the full action of CobraCPG-v0 and what a gait actor's [-1, 1] output is scaled onto."""
    low = np.concatenate([np.zeros(n), np.full(n, -5.0), np.full(n - 1, -np.pi), np.full(n, -0.1)])
    high = np.concatenate([np.full(n, 1.5), np.full(n, 5.0), np.full(n - 1, np.pi), np.full(n, 0.1)])
    return low, high


def split_action(action: np.ndarray, n: int = N_JOINTS):
    """[R, omega, theta, delta] from one action vector."""
    action = np.asarray(action, dtype=float)
    if action.shape != (4 * n - 1,):
        raise ValueError(f"action: expected {4 * n - 1} values, got shape {action.shape}")
    return action[:n], action[n:2 * n], action[2 * n:3 * n - 1], action[3 * n - 1:]
