"""ROS-free simulation core: one COBRA robot on one world, advanced a control tick at a time.

The /cobra_sim node, the Gymnasium env and the benchmark all drive this class.

Robot frame (``base_link``), defined here and used everywhere:
- origin: the whole robot's centre of mass;
- heading: the horizontal direction of the body's principal axis (least-squares line through
  the 12 link centres), signed to point from the tail half toward the head half. It is stable
  while the robot rolls about its own axis, which a head-fixed frame is not;
- z: world up; the frame only yaws (roll and pitch of the body are in the IMU reading).
Its velocity is that of the centre of mass; its yaw rate is the derivative of the heading,
taken between two reads.

Actuators: the commanded effort is clamped to the servo's torque-speed line,
|tau| <= tau_stall * (1 - |qd| / qd_no_load) in the driving direction (braking is allowed up
to tau_stall), then held for the control tick.
"""

from __future__ import annotations

import logging

import mujoco
import numpy as np

from cobra_sim.kernels import bad_state_count, body_frame, clamp_to_servo, peak_and_bad_states
from cobra_sim.model import build_model
from cobra_sim.params import RobotParams, load_robot_params
from cobra_sim.tactile import TactileSkin, TaxelLayout
from cobra_sim.worlds import World

log = logging.getLogger(__name__)


class SimulationDiverged(RuntimeError):
    """The physics produced NaN or huge accelerations; the sim has been reset."""


class CobraSim:
    def __init__(self, world: World, params: RobotParams | None = None,
                 touch_reference: bool = False):
        self.params = params or load_robot_params()
        self.world = world
        self.model, self.info, self.spec = build_model(self.params, world, touch_reference)
        self.data = mujoco.MjData(self.model)
        self.layout = TaxelLayout.from_params(self.params)
        self.skin = TactileSkin(self.model, self.info.link_geom_ids, self.info.link_body_ids,
                                self.layout, self.params.tactile["spread_sigma"])
        self.n_joints = self.params.n_joints
        self.substeps = self.params.substeps
        self.control_dt = self.params.control_dt
        self.tactile_every = self.ticks_per(self.params.simulation["tactile_rate"])   # /tactile's cadence
        r = self.params.robot
        self.torque_limit = r["torque_limit"]
        self._max_qacc = float(self.params.simulation["max_qacc"])
        self.no_load_speed = r["no_load_speed"]
        self.link_masses = self.model.body_mass[self.info.link_body_ids].copy()
        sensor = {self.model.sensor(i).name: i for i in range(self.model.nsensor)}
        adr = self.model.sensor_adr
        self._imu_slices = {k: slice(adr[sensor[k]], adr[sensor[k]] + self.model.sensor_dim[sensor[k]])
                            for k in ("imu_orientation", "imu_gyro", "imu_accel")}
        self._qadr = self.info.joint_qpos_adr
        self._dadr = self.info.joint_dof_adr
        # The hinges follow the free joint, so their qpos/qvel entries are contiguous: slices
        # give views, cheaper than fancy indexing on the per-tick path.
        assert np.all(np.diff(self._qadr) == 1) and np.all(np.diff(self._dadr) == 1)
        self._qslice = slice(int(self._qadr[0]), int(self._qadr[-1]) + 1)
        self._dslice = slice(int(self._dadr[0]), int(self._dadr[-1]) + 1)
        half = self.params.robot["n_links"] // 2
        self._head_minus_tail = np.concatenate([np.ones(half), np.zeros(self.params.robot["n_links"] - 2 * half),
                                                -np.ones(half)])
        self._ctrl = self.data.ctrl[:self.n_joints]      # a view: the kernel writes into MjData
        self._warning_counts = self.data.warning.number  # a view as well
        # Views of MjData (its buffers live as long as it does: mj_resetData keeps them), for the
        # per-tick readers that must not copy: the joints' qpos and qvel, the IMU's orientation.
        self.q_view = self.data.qpos[self._qslice]
        self.qd_view = self.data.qvel[self._dslice]
        self.imu_quat_view = self.data.sensordata[self._imu_slices["imu_orientation"]]
        self.divergences = 0
        self._reset_state: tuple | None = None
        self._safe: tuple | None = None      # (time, qpos, act) of the last healthy second
        self._ticks_since_safe = 0
        self._prev_heading: float | None = None
        self._prev_heading_time = 0.0
        self.reset()

    # ------------------------------------------------------------------ reset
    def reset(self, x: float | None = None, y: float | None = None, yaw: float = 0.0,
              joint_positions: np.ndarray | None = None) -> None:
        """Put the robot straight (or in ``joint_positions``), CoM at (x, y), heading ``yaw``, at rest.

        The robot is lowered so that its lowest link clears the ground by 2 cm.
        """
        start = self.world.default_start()
        x = start[0] if x is None else float(x)
        y = start[1] if y is None else float(y)
        q = np.zeros(self.n_joints) if joint_positions is None else np.asarray(joint_positions, float)
        if q.shape != (self.n_joints,) or not np.all(np.isfinite(q)):
            raise ValueError(f"joint_positions: expected {self.n_joints} finite values")
        self._reset_state = (x, y, float(yaw), q.copy())
        d, m = self.data, self.model
        mujoco.mj_resetData(m, d)
        # Straight chain: the head centre sits ahead of the CoM by sum(m_i s_i) / M, with
        # s_i = i * L the distance of link i's centre behind the head's.
        s_i = np.arange(len(self.link_masses)) * self.params.link_length
        offset = float(self.link_masses @ s_i / self.link_masses.sum())
        d.qpos[0:3] = [x + offset * np.cos(yaw), y + offset * np.sin(yaw), 0.0]
        d.qpos[3:7] = [np.cos(yaw / 2), 0, 0, np.sin(yaw / 2)]
        d.qpos[self._qadr] = q
        mujoco.mj_kinematics(m, d)
        pts = d.xpos[self.info.link_body_ids]
        ground = self.world.height_at(pts[:, 0], pts[:, 1])
        rad = self.params.robot["link_radius"]
        d.qpos[2] = float(np.max(ground - pts[:, 2])) + rad + 0.02
        mujoco.mj_forward(m, d)
        self._prev_heading = None
        self._save_safe()

    def _save_safe(self) -> None:
        d = self.data
        self._safe = (d.time, d.qpos.copy(), d.act.copy())
        self._ticks_since_safe = 0

    def ticks_per(self, rate: float) -> int:
        """Control ticks between two messages at ``rate`` (Hz), at least 1."""
        return max(1, int(round(self.params.simulation["control_rate"] / rate)))

    # ------------------------------------------------------------------ stepping
    def clamp_effort(self, effort: np.ndarray) -> np.ndarray:
        """Efforts clamped to the servo's torque-speed envelope (see the module docstring)."""
        out = np.empty(self.n_joints)
        return clamp_to_servo(np.asarray(effort, float), self.data.qvel, self._dadr,
                              self.torque_limit, self.no_load_speed, out)

    def step(self, effort: np.ndarray) -> None:
        """Advance one control tick (``substeps`` physics steps) with ``effort`` held (N·m).

        A non-finite effort is applied as 0. On divergence (NaN, or |qacc| above
        simulation.max_qacc) it puts the robot back in the last safe state, at rest, counts it
        in ``divergences`` and raises SimulationDiverged; the clock goes on from where it was.
        The safe state is the state at the end of the last whole second of healthy ticks.
        """
        effort = np.asarray(effort, float)
        if effort.shape != (self.n_joints,):
            raise ValueError(f"effort: expected {self.n_joints} values, got shape {effort.shape}")
        clamp_to_servo(effort, self.data.qvel, self._dadr, self.torque_limit, self.no_load_speed, self._ctrl)
        self.step_ctrl()

    def step_ctrl(self) -> None:
        """``step`` with the efforts already in MjData.ctrl, clamped to the servo's line: for a
        compiled caller that wrote them there itself (cobra_sim.tick_kernel, the env's tick).
        The divergence check, the safe state and SimulationDiverged are step's."""
        d = self.data
        self._last_time = d.time
        before = bad_state_count(self._warning_counts, self._BAD)
        mujoco.mj_step(self.model, d, nstep=self.substeps)
        peak, bad = peak_and_bad_states(d.qacc, self._warning_counts, self._BAD)
        # MuJoCo resets the data itself on NaN or huge qpos/qvel/qacc, and counts a warning.
        if bad != before or not peak <= self._max_qacc:
            self._diverged(peak)                                     # (the <= also catches NaN)
        self._ticks_since_safe += 1
        if self._ticks_since_safe * self.control_dt >= 1.0:
            self._save_safe()

    # the warnings MuJoCo counts when it resets a bad state itself (indices into warning.number)
    _BAD = np.array([mujoco.mjtWarning.mjWARN_BADQPOS, mujoco.mjtWarning.mjWARN_BADQVEL,
                     mujoco.mjtWarning.mjWARN_BADQACC], np.int64)

    def _diverged(self, peak: float) -> None:
        self.divergences += 1
        counts = self.data.warning.number
        bad = {mujoco.mjtWarning(int(k)).name.removeprefix("mjWARN_"): int(counts[k]) for k in self._BAD if counts[k]}
        reason = (f"simulation diverged near t={self._last_time:.3f} s (max |qacc| = {peak:.3g}, "
                  f"MuJoCo bad-state warnings so far: {bad or 'none'}); robot put back at rest in its "
                  f"state of t={self._safe[0]:.2f} s (divergence {self.divergences})")
        log.error(reason)
        self.restore_safe()
        raise SimulationDiverged(reason)

    def restore_safe(self) -> None:
        """The last safe state, at rest, with the clock where it was (it never runs back)."""
        d, (_, qpos, act) = self.data, self._safe
        now = max(d.time, self._last_time)
        mujoco.mj_resetData(self.model, d)
        d.qpos[:], d.act[:] = qpos, act
        d.time = now
        mujoco.mj_forward(self.model, d)
        self._prev_heading = None
        self._save_safe()

    # ------------------------------------------------------------------ readings
    @property
    def time(self) -> float:
        return float(self.data.time)

    def joint_positions(self) -> np.ndarray:
        return self.data.qpos[self._qslice].copy()

    def joint_velocities(self) -> np.ndarray:
        return self.data.qvel[self._dslice].copy()

    def joint_efforts(self) -> np.ndarray:
        return self.data.actuator_force[:self.n_joints].copy()

    def imu(self) -> dict[str, np.ndarray]:
        """Head IMU: orientation (w, x, y, z), angular velocity (rad/s), linear accel (m/s²), head frame."""
        s = self.data.sensordata
        return {k.removeprefix("imu_"): s[v].copy() for k, v in self._imu_slices.items()}

    def link_positions(self) -> np.ndarray:
        return self.data.xipos[self.info.link_body_ids].copy()

    def com(self) -> np.ndarray:
        return np.array(self.robot_frame()[:3])

    def heading(self) -> float:
        """Yaw of the robot frame: the body's principal axis, pointing toward the head."""
        return self.robot_frame()[3]

    def robot_frame(self) -> tuple[float, float, float, float]:
        """(CoM x, y, z, heading) in one pass over the links (see the module docstring)."""
        return body_frame(self.data.xipos, self.info.link_body_ids, self.link_masses,
                          self._head_minus_tail)

    def robot_pose(self) -> tuple[np.ndarray, float]:
        """(position of the robot frame origin (3,), yaw) in the world/odom frame."""
        x, y, z, yaw = self.robot_frame()
        return np.array([x, y, z]), yaw

    def robot_velocity(self) -> tuple[np.ndarray, float]:
        """(CoM linear velocity (3,), yaw rate) in the world frame."""
        mujoco.mj_subtreeVel(self.model, self.data)
        lin = self.data.subtree_linvel[self.info.link_body_ids[0]].copy()
        yaw, t = self.heading(), self.time
        rate = 0.0
        if self._prev_heading is not None and t > self._prev_heading_time:
            rate = float(np.angle(np.exp(1j * (yaw - self._prev_heading)))) / (t - self._prev_heading_time)
        self._prev_heading, self._prev_heading_time = yaw, t
        return lin, rate

    def tactile(self) -> np.ndarray:
        """Taxel normal forces (N), computed now from the current contacts."""
        return self.skin.read(self.data)

    def taxel_positions(self) -> np.ndarray:
        return self.skin.positions(self.data)

    def touch_readings(self) -> np.ndarray:
        """The <touch> reference sensors (only when built with touch_reference=True)."""
        start = self._imu_slices["imu_accel"].stop
        return self.data.sensordata[start:start + self.info.n_touch].copy()
