# /cobra_sim node parameters (ranges: the ParameterDescriptors in cobra_sim/sim_node.py).
cobra_sim:
  ros__parameters:
    world: cave              # 'cave' or 'terrain'
    cave_seed: 0
    terrain: T1
    terrain_seed: 0
    start_x: .nan            # NaN: the world's default start (a free block near the centre)
    start_y: .nan
    start_yaw: 0.0
    mode: lockstep           # 'lockstep' (deterministic) or 'realtime'
    real_time_factor: 1.0    # realtime mode only
    physics_dt: 0.002        # s
    control_rate: 100.0      # Hz: /clock, /joint_states, /imu/data
    tactile_rate: 50.0       # Hz: /tactile
    odom_rate: 20.0          # Hz: /odom (a divisor of control_rate; policy steps fall on /odom ticks)
