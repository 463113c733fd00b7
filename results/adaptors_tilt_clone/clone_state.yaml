# The clone on the teacher's own input: networks.StateHeads (an ablation, not the paper's: K heads
# over the 21-D robot state, no skin) on clone_more_central.yaml's 24000 teacher steps and 3000
# cross-entropy updates. The centralized clone, whose skin inputs are 2070 of its 2091, copied
# the switch on 0.76-0.83 of unseen states and kept none of its lead; does the state alone do
# better? Keys: cobra_local_nav.learning.trainer.TrainConfig.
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
  total_steps: 24000
  start_steps: 24000            # the teacher's data: ~800 episodes of 30 s
  warmup: tilt_switch
  switch: {tilted: wave_T5, level: residual_T6, threshold_deg: 15.0, smoothing: 0.5}
  warmup_noise: 0.1             # each joint's chance of a uniform other gait around the teacher's choice
  bc_updates: 3000              # cross-entropy on the teacher's choices, before any SAC step
  critic_warmup: 0             # nothing follows the clone here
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
