# SAC after the state-only clone: networks.StateHeads (an ablation: heads over the 21-D robot
# state, no skin) cloned from the tilt switch on 24000 teacher steps (clone_state.yaml, which
# copied it level on all six P), then 2000 critic-only updates and SAC with the cloning kept
# in the actor loss (bc_weight 1.0). Can SAC improve on the switch once the clone is good?
# Keys: cobra_local_nav.learning.trainer.TrainConfig.
env:
  id: CobraAdaptive-v0
  kwargs:
    terrain: [P1, P2, P3, P4, P5, P6]   # COBRA_WORLDS=results/terrain_design/patchwork/worlds_draft.yaml
    episode_time: 30.0
    mixing: onehot
    library: [residual_T1, residual_T2, wave_T3, residual_T4, wave_T5, residual_T6]   # the new library
train:
  algo: discrete_sac
  adaptors: state
  total_steps: 80000
  start_steps: 24000            # the teacher's data: ~800 episodes of 30 s
  warmup: tilt_switch
  switch: {tilted: wave_T5, level: residual_T6, threshold_deg: 15.0, smoothing: 0.5}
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
