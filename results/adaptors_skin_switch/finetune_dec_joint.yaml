# decSAC, the paper's method, from the per-joint skin switch's clone (clone_dec_joint.yaml: each
# joint's Adaptor reads its two links' taxels and resultant contact forces), then 2000
# critic-only updates and discrete SAC with the centralized critic (which reads every link's
# force and the state) and the cloning kept in the actor loss (bc_weight 1.0). Can the critic
# teach the joints to agree where their own links disagree? Keys: TrainConfig.
env:
  id: CobraAdaptive-v0
  kwargs:
    terrain: [P1, P2, P3, P4, P5, P6]   # COBRA_WORLDS=results/terrain_design/patchwork/worlds_draft.yaml
    episode_time: 30.0
    mixing: onehot
    tactile_force: true
    library: [residual_T1, residual_T2, wave_T3, residual_T4, wave_T5, residual_T6]   # the new library
train:
  algo: discrete_sac
  adaptors: dec
  total_steps: 56000
  start_steps: 24000            # the teacher's data: ~800 episodes of 30 s
  warmup: tilt_switch
  switch: {tilted: wave_T5, level: residual_T6, threshold_deg: 11.0, smoothing: 0.5, source: skin_joint}
  warmup_noise: 0.1             # each joint's chance of a uniform other gait around the teacher's choice
  bc_updates: 3000              # cross-entropy on the teacher's choices, before any SAC step
  critic_warmup: 2000           # then the critics learn the teacher's values
  bc_weight: 1.0                # and the cloning stays in the actor loss while the replay holds that data
  updates_per_step: 0.5
  buffer_size: 100000
  chunk: 50
  sync_every: 50
  checkpoint_every: 4000
  compact_mb: 1.0               # the networks are most of a compact checkpoint here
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
