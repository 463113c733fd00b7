"""What a /local_nav policy decides on (ROS-free, light: no torch), built by the node from
/odom, /waypoint, /joint_states, /imu/data and /tactile, and by the tests from the env."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from cobra_common.contract import N_TAXELS  # noqa: F401  (the contract's, re-exported)
from cobra_sim import mdp


@dataclass
class NavObservation:
    x: float
    y: float
    z: float
    yaw: float
    goal_x: float
    goal_y: float
    goal_yaw: float
    joint_pos: np.ndarray          # (11,) rad
    imu_quat: np.ndarray           # (4,) w, x, y, z
    tactile: np.ndarray            # (frames, 207) N at 50 Hz, oldest first (the last 1 s)
    taxel_xyz: np.ndarray = field(default_factory=lambda: np.zeros((0, N_TAXELS, 3), np.float32))
                                   # (frames, 207, 3) m, odom frame: the same frames' taxel positions

    def state(self) -> np.ndarray:
        return mdp.robot_state(np.asarray(self.joint_pos, float), np.asarray(self.imu_quat, float),
                               np.array([self.x, self.y, self.z]), mdp.yaw_quat(self.yaw),
                               np.array([self.goal_x, self.goal_y, self.z]), mdp.yaw_quat(self.goal_yaw))

    def within(self, horizon: float) -> "NavObservation":
        """This observation with the goal moved to at most ``horizon`` m from the robot, on the
        same bearing (the goal's heading kept). A learned policy saw goals no farther than its
        training env's goal_distance; the planner's waypoints lie up to max_waypoint_spacing
        (8 m) apart, and shown as they are, they put the policy off its training inputs."""
        dx, dy = self.goal_x - self.x, self.goal_y - self.y
        d = float(np.hypot(dx, dy))
        if not d > horizon:
            return self
        from dataclasses import replace
        return replace(self, goal_x=self.x + dx * horizon / d, goal_y=self.y + dy * horizon / d)

    def taxels(self, frames: int, every: int) -> np.ndarray:
        """The last ``frames`` frames taken every ``every``-th of the 50 Hz history (the newest
        last), padded at the front with the oldest when the history is shorter."""
        return pick_frames(np.asarray(self.tactile, np.float32).reshape(-1, N_TAXELS), frames, every)

    def link_forces(self, frames: int, every: int, link_forces) -> np.ndarray:
        """(frames, n_links, 3) the resultant contact force on each link (contact.LinkForces) of
        the frames that ``taxels`` picks, from their forces and positions; no force where the
        positions are missing (a source that gave forces alone)."""
        tac = np.asarray(self.tactile, np.float32).reshape(-1, N_TAXELS)
        xyz = np.asarray(self.taxel_xyz, np.float32).reshape(-1, N_TAXELS, 3)
        if len(xyz) != len(tac) or len(tac) == 0:
            return np.zeros((frames, link_forces.n_links, 3), np.float32)
        picked = pick_frames(np.concatenate([xyz, tac[..., None]], -1), frames, every)
        return np.stack([link_forces(f[:, :3], f[:, 3]) for f in picked]).astype(np.float32)


def pick_frames(history: np.ndarray, frames: int, every: int) -> np.ndarray:
    """The last ``frames`` of ``history`` (oldest first) taken every ``every``-th from the newest,
    padded at the front with the oldest when it is shorter."""
    if len(history) == 0:
        history = np.zeros((1, *history.shape[1:]), history.dtype)
    picked = history[::-1][::every][:frames][::-1]
    if len(picked) < frames:
        picked = np.concatenate([np.repeat(picked[:1], frames - len(picked), axis=0), picked])
    return picked
