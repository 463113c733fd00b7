# COBRA robot parameters: the one place the model is described.
# cobra_sim.model builds the MuJoCo model from this file with mujoco.MjSpec, and
# scripts/export_model.py writes it as MJCF. Units are SI (REP-103): m, kg, s, rad, N·m.
#
# Sources, and the assumptions we added (the paper is the only authority; see README "Assumptions"):
#  [P]  paper, section 2.3: 11 actuated 1-DoF joints, head module with IMU, tail payload
#       module, 207 virtual normal-pressure taxels spread evenly over the body.
#  [B]  project brief §2 (public COBRA facts): 12 links, 11 joints alternating yaw/pitch
#       (6 yaw, 5 pitch), about 1.7 m long, servos of the Dynamixel XH540-W270 class.
#  [D]  ROBOTIS XH540-W270 datasheet: 165 g, 33.5 x 58.5 x 34 mm, stall torque 10.6 N·m
#       and no-load speed 46 rev/min (4.8 rad/s) at 12 V, gear ratio 272.5:1.
#  [A]  our assumption, argued in the comment beside it.
robot:
  n_links: 12                  # [B]
  length: 1.70                 # [B] m, head tip to tail tip
  link_radius: 0.050           # [A] m: a 10 cm tube holds the 34 x 58.5 mm servo [D] with a battery beside it
  # Link masses [A]: each joint module is one servo (0.165 kg [D]) + a battery pack (~0.15 kg)
  # + shell and bearings (~0.185 kg) = 0.5 kg. The head adds the computer, radio and IMU,
  # the tail the neutron-spectrometer payload [P]. Total 6.8 kg.
  head_mass: 0.8               # kg
  module_mass: 0.5             # kg, links 2..11
  tail_mass: 1.0               # kg
  # Inertias are those of a uniform-density capsule of the link's mass (MuJoCo's
  # inertiafromgeom): the servo and battery sit on the link axis, so a solid cylinder is
  # the defensible first-order model.
  first_joint_axis: yaw        # [B] joint_1 (head side) is a yaw joint; axes then alternate
  joint_range: 1.5708          # [A] rad, +/- 90 deg: the module geometry of a perpendicular-joint chain
  torque_limit: 10.0           # [B][D] N·m, stall torque, XH540-W270 class
  no_load_speed: 4.8           # [D] rad/s at 12 V; the torque-speed line runs from stall to here
  joint_damping: 0.10          # [A] N·m·s/rad, viscous gearbox loss
  joint_frictionloss: 0.05     # [A] N·m, gearbox Coulomb friction (about 0.5 % of stall)
  armature: 0.0074             # [A] kg·m², reflected rotor inertia: ~1e-7 kg·m² coreless rotor x 272.5² [D]
  shell_friction: 0.8          # [A] sliding friction of the shell; the world's friction wins where it is set
  # IMU in the head module [P], at the link centre.
  imu_site: [0.0, 0.0, 0.0]    # m, in the head link frame

tactile:
  # 207 taxels [P] in rings around the links. Rings are spaced evenly along the
  # body's arc length, so every link carries one or two rings.
  n_taxels: 207                # [P]
  taxels_per_ring: 9           # [A] 23 rings x 9 = 207: 40 deg between taxels, about 3.5 cm of shell
  spread_sigma: 0.030          # [A] m, width of the Gaussian that spreads a contact force over nearby taxels

simulation:
  physics_dt: 0.002            # s, BRIEF §3 default
  control_rate: 100.0          # Hz, PID and CPG tick (BRIEF §3)
  tactile_rate: 50.0           # Hz (BRIEF §3)
  max_qacc: 1.0e+5             # rad/s² or m/s²: beyond this the simulation counts as diverged
