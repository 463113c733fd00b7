"""The per-patch oracle of phase 2 (issue 18's premise): a scripted switcher over the gait
library that knows the patch, and the library's gaits one at a time, as policies on
CobraAdaptive-v0 (the Adaptors' own env and action: one gait index per joint).

On a patchwork terrain (cobra_sim.patchwork) every patch is one curriculum terrain Ti, and
the library holds one gait per curriculum terrain (each gait's manifest names the terrain it
was trained on). The oracle reads what the Adaptors must infer by touch, the patch under the
body, and picks that terrain's gait:
- ``whole``: the patch under the robot's centre of mass, one gait for the whole body;
- ``joint``: per joint, the patch under the joint (the middle of its two links), the
  per-joint choice the Adaptors make.
It is privileged (it reads the world), so it is a yardstick, not a policy to ship: the Adaptors
are worth training where no single gait is within 10 % of it.

``TiltSwitch`` reads no map: the whole body on one gait while the body lies tilted, another
while it lies level. The tilt is what the IMU and the joint encoders give (the plane through
the link positions), so it is proprioception, not privilege: on draft 2 of the patchwork it is
level with the oracle (results/terrain_design/patchwork/adhoc/README.md), and it is the
teacher of phase 2's cloned warm start (TrainConfig.warmup ``tilt_switch``). With ``source:
skin`` it reads touch instead: the tilt of the resultant contact force of the whole skin over
the last policy step (cobra_local_nav.contact), the ground's slope as the links feel it; on
draft 2 that reading leads the body's tilt (results/adaptors_skin_switch/README.md).
"""

from __future__ import annotations

import numpy as np

from cobra_local_nav.trained import AdaptivePolicy


def kind_index(library) -> dict[str, int]:
    """{curriculum terrain: index of its gait in ``library``} (the first gait trained there)."""
    index: dict[str, int] = {}
    for i, gait in enumerate(library):
        for terrain in gait.manifest.get("terrains", []):
            index.setdefault(terrain, i)
    return index


class PatchOracle:
    """run_episodes policy on CobraAdaptive-v0 (onehot): the gait of the patch's terrain."""

    def __init__(self, library, per: str = "whole"):
        if per not in ("whole", "joint"):
            raise ValueError(f"oracle: per 'whole' or 'joint', got {per!r}")
        self.index, self.per = kind_index(library), per

    def __call__(self, env, obs) -> np.ndarray:
        return self.choose(env.unwrapped)

    def choose(self, base) -> np.ndarray:
        """(n,) per joint, the gait of its patch's terrain (``base``: a CobraTerrainEnv, or what
        has its ``world``, ``sim`` and ``terrain``)."""
        if base.world.patches is None:
            raise ValueError(f"oracle: terrain {base.terrain} is no patchwork (worlds.yaml: a 'patch' key)")
        if self.per == "whole":
            return np.full(base.sim.n_joints, self.gait_of(kind_at_com(base)), np.int64)
        return np.array([self.gait_of(k) for k in kinds_at_joints(base)], np.int64)

    def gait_of(self, kind: str) -> int:
        """The index of the library gait trained on curriculum terrain ``kind``."""
        if kind not in self.index:
            raise ValueError(f"oracle: no library gait was trained on {kind}, a patch of this terrain "
                             f"(the library covers {sorted(self.index)})")
        return self.index[kind]


class NavPatchOracle(AdaptivePolicy):
    """The per-patch oracle as a /local_nav policy (decide(NavObservation)), for the in-process
    cave runs (cobra_bringup.evaluation.caves): the shipped Adaptors ``name``, their library,
    CPG bank and goal horizon (the same gait inputs), with the choice replaced by PatchOracle's.
    ``base`` is what kind_at_com and kinds_at_joints read (``world``, ``sim``, ``terrain``),
    read live at each policy step. Privileged (it reads the world): a yardstick for the caves'
    premise, not a policy to ship."""

    def __init__(self, base, per: str = "whole", name: str = "adaptive"):
        super().__init__(name)
        self.base, self.rule, self.touch = base, PatchOracle(self.library, per), False

    def choose(self, obs, state) -> np.ndarray:
        return self.rule.choose(self.base)


def kind_at_com(base) -> str:
    """The curriculum terrain under the robot's centre of mass (``base``: a CobraTerrainEnv); on
    a plain terrain, the terrain itself."""
    patches = base.world.patches
    if patches is None:
        return base.terrain
    x, y, _, _ = base.sim.robot_frame()
    return patches.kind_at(x, y)


def kinds_at_joints(base) -> list[str]:
    """Per joint, the curriculum terrain under it (the middle of its two links, joint j between
    links j and j + 1); on a plain terrain, the terrain itself for every joint."""
    n = base.sim.n_joints
    patches = base.world.patches
    if patches is None:
        return [base.terrain] * n
    links = base.sim.data.xipos[base.sim.info.link_body_ids, :2]
    joints = (links[:-1] + links[1:]) / 2
    return [patches.kind_at(x, y) for x, y in joints]


class OneGait:
    """run_episodes policy on CobraAdaptive-v0: every joint on library gait ``i``, always."""

    def __init__(self, i: int):
        self.i = int(i)

    def __call__(self, env, obs) -> np.ndarray:
        return np.full(env.unwrapped.sim.n_joints, self.i, np.int64)


def body_tilt(points: np.ndarray) -> float:
    """Degrees: the tilt from the horizontal of the plane z = a x + b y + c fitted (least
    squares) through ``points`` (N, 3), e.g. the link positions. A straight body leaves the slope
    across it undetermined (the fit's answer there is noise): the switch of the measurements
    used it as it is, and so does the teacher."""
    a = np.c_[points[:, 0], points[:, 1], np.ones(len(points))]
    gx, gy, _ = np.linalg.lstsq(a, points[:, 2], rcond=None)[0]
    return float(np.degrees(np.arctan(np.hypot(gx, gy))))


TILT_SWITCH = {"tilted": "wave_T5", "level": "residual_T6", "threshold_deg": 15.0, "smoothing": 0.5,
               "source": "body", "hysteresis_deg": 0.0, "dwell_steps": 1, "consensus_deg": 0.0, "reach": 0,
               "rough": None, "roughness_deg": 0.0, "roughness_smoothing": 0.9}
# draft 2's switch (results/terrain_design/patchwork/adhoc/README.md): rolling on slopes, sidewinding elsewhere
SKIN_SWITCH = {**TILT_SWITCH, "threshold_deg": 11.0, "source": "skin"}
# the same gaits on the skin's slope (results/adaptors_skin_switch/README.md: threshold chosen on fields 200000..)
SKIN_JOINT_SWITCH = {**SKIN_SWITCH, "source": "skin_joint"}
# each joint on its own two links' slope: what one decSAC Adaptor can read
SOURCES = ("body", "skin", "skin_joint")


def tilt_switch(names, tilted: str, level: str, threshold_deg: float = 15.0, smoothing: float = 0.5,
                source: str = "body", hysteresis_deg: float = 0.0, dwell_steps: int = 1,
                consensus_deg: float = 0.0, reach: int = 0, rough: str | None = None,
                roughness_deg: float = 0.0, roughness_smoothing: float = 0.9) -> "TiltSwitch":
    """A TiltSwitch with its gaits (two, or three with ``rough``) given by name among the
    library's ``names`` (in order)."""
    names = list(names)
    for key, gait in (("tilted", tilted), ("level", level), ("rough", rough)):
        if gait is not None and gait not in names:
            raise ValueError(f"tilt switch: the {key} gait {gait!r} is not in the env's library {names}")
    return TiltSwitch(names.index(tilted), names.index(level), threshold_deg, smoothing, source, hysteresis_deg,
                      dwell_steps, consensus_deg, reach, None if rough is None else names.index(rough), roughness_deg,
                      roughness_smoothing)


def skin_tilt(env, per_joint: bool = False, reach: int = 0):
    """Degrees: the tilt of the whole skin's resultant contact force over the last policy step's
    frames of CobraAdaptive-v0 (None when the skin felt less than 1 N); with ``per_joint``, (K,)
    the tilt of each joint's two links' resultant (NaN where they felt less than 1 N), or with
    ``reach`` r > 0 of its links j - r .. j + 1 + r (those that exist): a wider patch of skin."""
    from cobra_local_nav.contact import tilt_deg
    frames = env.get_wrapper_attr("link_force_history")()[-env.get_wrapper_attr("frames_per_step"):]
    if per_joint:       # (K, 3): links j - reach .. j + 1 + reach, those past the ends as no force
        padded = np.pad(frames, ((0, 0), (reach, reach), (0, 0)))
        pair = np.lib.stride_tricks.sliding_window_view(padded, 2 + 2 * reach, axis=1).sum(axis=-1).sum(axis=0)
        return np.where(np.linalg.norm(pair, axis=1) >= 1.0, tilt_deg(pair), np.nan)
    total = frames.sum(axis=(0, 1))
    return float(tilt_deg(total)) if np.linalg.norm(total) >= 1.0 else None


class TiltSwitch:
    """run_episodes policy on CobraAdaptive-v0 (onehot): every joint on gait ``tilted`` while the
    tilt (smoothed over policy steps: t <- s t + (1 - s) tilt) exceeds ``threshold_deg``, else on
    gait ``level``. ``source`` says whose tilt: ``body``, body_tilt of the link positions
    (proprioception); ``skin``, skin_tilt (touch; a step that felt nothing keeps the last
    tilt); ``skin_joint``, each joint on its own two links' skin_tilt (what one decSAC Adaptor
    reads). With ``rough`` (a third gait) and ``roughness_deg`` r > 0, a joint called to
    ``tilted`` takes ``rough`` instead while its roughness exceeds r: the change of its tilt from
    one policy step to the next, |tilt - last tilt|, smoothed by ``roughness_smoothing`` (a
    smooth descent's force leans the same way step after step, a ridged one's swings; screened
    and dropped: results/adaptors_patch4/rough_screen/). With ``hysteresis_deg`` h > 0 a joint
    turns to ``tilted`` only past threshold + h and back only below threshold - h (it keeps its
    gait between). With ``dwell_steps`` n > 1 a joint changes its gait only once the other one
    has been called for n policy steps in a row (a call that flips back restarts the count).
    With ``consensus_deg`` c > 0 every joint's threshold leans by c toward the body's majority,
    threshold - c (2 f - 1), with f the fraction of joints on ``tilted`` at the last step (of the
    others' choices, what the shared CPG bank's one frequency, the mean of the joints' gaits'
    omegas, carries to each joint when the two gaits' omegas differ). With ``reach`` r > 0 (source
    ``skin_joint`` only) a joint reads links j - r .. j + 1 + r (skin_tilt): an Adaptor whose patch
    of skin is wider than its own two links. Stateful: ``reset()`` per episode."""

    def __init__(self, tilted: int, level: int, threshold_deg: float = 15.0, smoothing: float = 0.5,
                 source: str = "body", hysteresis_deg: float = 0.0, dwell_steps: int = 1,
                 consensus_deg: float = 0.0, reach: int = 0, rough: int | None = None, roughness_deg: float = 0.0,
                 roughness_smoothing: float = 0.9):
        if ((rough is None) != (roughness_deg == 0.0) or not 0.0 <= roughness_deg < 90.0
                or not 0.0 <= roughness_smoothing < 1.0):
            raise ValueError(f"tilt switch: rough (a third gait) and roughness_deg in (0, 90) come together, "
                             f"and roughness_smoothing is in [0, 1), got {rough!r}, {roughness_deg!r} and "
                             f"{roughness_smoothing!r}")
        if (not 0.0 < threshold_deg < 90.0 or not 0.0 <= smoothing < 1.0 or source not in SOURCES
                or not 0.0 <= hysteresis_deg < threshold_deg or isinstance(dwell_steps, bool)
                or not isinstance(dwell_steps, int) or dwell_steps < 1
                or not 0.0 <= consensus_deg < min(threshold_deg - hysteresis_deg, 90.0 - threshold_deg - hysteresis_deg)
                or isinstance(reach, bool) or not isinstance(reach, int) or reach < 0
                or (reach and source != "skin_joint")):
            raise ValueError(f"tilt switch: threshold_deg in (0, 90), smoothing in [0, 1), source one of "
                             f"{list(SOURCES)}, hysteresis_deg in [0, threshold_deg), dwell_steps an integer "
                             f">= 1, consensus_deg >= 0 with threshold +- (consensus + hysteresis) in (0, 90) "
                             f"and reach an integer >= 0 (> 0 with source skin_joint only), got {threshold_deg!r}, "
                             f"{smoothing!r}, {source!r}, {hysteresis_deg!r}, {dwell_steps!r}, {consensus_deg!r}, "
                             f"{reach!r}")
        self.tilted, self.level, self.threshold, self.smoothing = int(tilted), int(level), threshold_deg, smoothing
        self.source, self.hysteresis, self.dwell = source, float(hysteresis_deg), dwell_steps
        self.consensus, self.reach = float(consensus_deg), reach
        self.rough, self.roughness_deg = (None if rough is None else int(rough)), float(roughness_deg)
        self.roughness_smoothing = float(roughness_smoothing)
        self.reset()

    def reset(self) -> None:
        self.tilt = self.rolling = self.called = self.streak = None
        self.last = self.roughness = None           # the last raw tilt, the smoothed |change| (rough only)

    def __call__(self, env, obs) -> np.ndarray:
        sim = env.unwrapped.sim
        if self.source == "skin_joint":
            tilt = skin_tilt(env, per_joint=True, reach=self.reach)
        else:
            one = body_tilt(sim.link_positions()) if self.source == "body" else skin_tilt(env)
            tilt = np.full(sim.n_joints, np.nan if one is None else one)
        if self.tilt is None:
            self.tilt = np.zeros(sim.n_joints)
            first = np.isfinite(tilt)
            self.tilt[first] = tilt[first]
        else:
            felt = np.isfinite(tilt)
            self.tilt[felt] = self.smoothing * self.tilt[felt] + (1.0 - self.smoothing) * tilt[felt]
        if self.rough is not None:
            if self.roughness is None:
                self.roughness, self.last = np.zeros(sim.n_joints), np.full(sim.n_joints, np.nan)
            both = np.isfinite(tilt) & np.isfinite(self.last)
            s = self.roughness_smoothing
            self.roughness[both] = s * self.roughness[both] + (1.0 - s) * np.abs(tilt[both] - self.last[both])
            self.last = np.where(np.isfinite(tilt), tilt, self.last)
        threshold = self.threshold
        if self.consensus and self.rolling is not None:         # lean toward the body's majority
            threshold = self.threshold - self.consensus * (2.0 * self.rolling.mean() - 1.0)
        if self.called is None or not self.hysteresis:
            call = self.tilt > threshold
        else:
            call = np.where(self.called, self.tilt >= threshold - self.hysteresis,
                            self.tilt > threshold + self.hysteresis)
        self.called = call
        if self.rolling is None:                        # the first step: the call itself
            self.rolling, self.streak = call.copy(), np.zeros(len(call), np.int64)
        else:
            self.streak = np.where(call != self.rolling, self.streak + 1, 0)
            turn = self.streak >= self.dwell
            self.rolling = np.where(turn, call, self.rolling)
            self.streak[turn] = 0
        tilted = self.tilted if self.rough is None else np.where(self.roughness > self.roughness_deg, self.rough,
                                                                 self.tilted)
        return np.where(self.rolling, tilted, self.level).astype(np.int64)


class FlipErrors:
    """A diagnostic, not a policy to ship: ``policy`` (a two-gait switch, gaits ``a`` and ``b``)
    with its choices flipped to the other gait at ``rate`` per policy step, to measure what errors
    of a given kind cost. ``per``: ``joint``, each joint flipped on its own draw (errors scattered
    along the body, as one Adaptor's own reading makes them); ``body``, one draw flips every joint
    at once (errors of the whole body, coherent, as the whole skin's reading makes them). The
    draws restart from ``seed`` at each reset, so that two runs of the same episodes flip alike."""

    def __init__(self, policy, a: int, b: int, rate: float, per: str = "joint", seed: int = 0):
        if not 0.0 <= rate <= 1.0 or per not in ("joint", "body"):
            raise ValueError(f"flip errors: rate in [0, 1] and per 'joint' or 'body', got {rate!r}, {per!r}")
        self.policy, self.a, self.b, self.rate, self.per, self.seed = policy, int(a), int(b), float(rate), per, int(seed)
        self.episodes = 0
        self.rng = np.random.default_rng([self.seed, 0])       # reset() draws anew per episode

    def reset(self) -> None:
        reset = getattr(self.policy, "reset", None)
        if reset is not None:
            reset()
        self.rng = np.random.default_rng([self.seed, self.episodes])
        self.episodes += 1

    def __call__(self, env, obs) -> np.ndarray:
        choice = np.asarray(self.policy(env, obs), np.int64)
        draw = self.rng.random(len(choice) if self.per == "joint" else 1) < self.rate
        return np.where(draw, np.where(choice == self.a, self.b, self.a), choice)



class MajorityVote:
    """A diagnostic, not a policy to ship: every joint on the gait that most joints of ``policy``
    (a per-joint switch) chose at this step, ties to the first of them in joint order. The
    per-joint readings with a perfect exchange between the joints: it tells what the joints'
    disagreement costs apart from what each joint's own reading misses."""

    def __init__(self, policy):
        self.policy = policy

    def reset(self) -> None:
        reset = getattr(self.policy, "reset", None)
        if reset is not None:
            reset()

    def __call__(self, env, obs) -> np.ndarray:
        choice = np.asarray(self.policy(env, obs), np.int64)
        gaits, counts = np.unique(choice, return_counts=True)
        top = gaits[counts == counts.max()]
        return np.full_like(choice, choice[np.isin(choice, top)][0])
