# decSAC with SAC after the clone (session 33, a lead for P5 and P6): clone_dec_reach1_B4.yaml's
# clone (each joint reads links j - 1 .. j + 2), then 2000 critic-only updates and discrete SAC
# with the centralized critic, the cloning kept in the actor loss (bc_weight 1.0), as
# ../adaptors_skin_switch/finetune_dec_joint.yaml did for the two-link clone. Keys: TrainConfig.
env:
  id: CobraAdaptive-v0
  kwargs:
    terrain: [P1, P2, P3, P4, P5, P6]   # worlds.yaml since session 33 (4 m patches; trained with COBRA_WORLDS=results/adaptors_compatible/worlds_patch4.yaml, the same P1-P6)
    phase: shared                       # one CPG phase for the body, as the teacher's 74.4 (patch4_v2)
    episode_time: 30.0
    mixing: onehot
    tactile_force: true
    library: [residual_T1, residual_T2, sidewave_T3, residual_T4, wave_T5, residual_T6]   # sidewave_T3 as M3
train:
  algo: discrete_sac
  adaptors: dec
  reach: 1                      # joint j reads links j - 1 .. j + 2, its teacher the same
  total_steps: 56000
  start_steps: 24000            # the teacher's data: ~800 episodes of 30 s
  warmup: tilt_switch
  switch: {tilted: sidewave_T3, level: residual_T6, threshold_deg: 17.0, smoothing: 0.5, source: skin_joint, reach: 1}
  warmup_noise: 0.1             # each joint's chance of a uniform other gait around the teacher's choice
  bc_updates: 3000              # cross-entropy on the teacher's choices
  critic_warmup: 2000           # then the critics learn the teacher's values
  bc_weight: 1.0                # and the cloning stays in the actor loss
  updates_per_step: 0.5
  buffer_size: 100000
  chunk: 50
  sync_every: 50
  checkpoint_every: 4000
  compact_mb: 1.0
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
