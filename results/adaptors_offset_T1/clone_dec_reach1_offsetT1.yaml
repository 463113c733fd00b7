# Session 44 trial: dec_reach1_B4's clone (the shipped adaptive) over the library with
# residual_T6_offset_T1 as M1 and as the switch's level gait. Keys: TrainConfig.
env:
  id: CobraAdaptive-v0
  kwargs:
    terrain:
    - P1
    - P2
    - P3
    - P4
    - P5
    - P6
    phase: shared
    episode_time: 30.0
    mixing: onehot
    tactile_force: true
    library:
    - residual_T6_offset_T1
    - residual_T2
    - sidewave_T3
    - residual_T4
    - wave_T5
    - residual_T6
train:
  algo: discrete_sac
  adaptors: dec
  reach: 1
  total_steps: 24000
  start_steps: 24000
  warmup: tilt_switch
  switch:
    tilted: sidewave_T3
    level: residual_T6_offset_T1
    threshold_deg: 17.0
    smoothing: 0.5
    source: skin_joint
    reach: 1
  warmup_noise: 0.1
  bc_updates: 3000
  critic_warmup: 0
  bc_weight: 0.0
  updates_per_step: 0.5
  buffer_size: 100000
  chunk: 50
  sync_every: 50
  checkpoint_every: 24000
  log_every: 1000
  eval_episodes: 10
  eval_every: 4000
  discrete:
    lr: 0.0003
    gamma: 0.95
    tau: 0.005
    batch_size: 128
    init_alpha: 0.001
    target_entropy_fraction: 0.3
