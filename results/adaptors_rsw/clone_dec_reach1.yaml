# decSAC as the shipped `adaptive` (../adaptors_patch4/clone_dec_reach1_B4.yaml, the same recipe to
# the number), over the library with residual_sidewave_T3 as M3 in place of sidewave_T3 (session
# 38): each joint's Adaptor reads the taxels and resultant forces of links j - 1 .. j + 2, cloned
# from the per-joint skin switch that reads the same links (a joint runs residual_sidewave_T3
# while those links' resultant force leans past 17 degrees, residual_T6 otherwise), one CPG phase
# for the body. As that switch, the teacher scored +2.9 +- 1.5 over the one with sidewave_T3 on
# P1-P6 (480 episodes; ../residual_gaits/T3_over_sidewave, "Inside the library"). Keys: TrainConfig.
env:
  id: CobraAdaptive-v0
  kwargs:
    terrain: [P1, P2, P3, P4, P5, P6]   # worlds.yaml
    phase: shared                       # one CPG phase for the body, as the teacher's 74.4 (patch4_v2)
    episode_time: 30.0
    mixing: onehot
    tactile_force: true
    library: [residual_T1, residual_T2, residual_sidewave_T3, residual_T4, wave_T5, residual_T6]
train:
  algo: discrete_sac
  adaptors: dec
  reach: 1                      # joint j reads links j - 1 .. j + 2, its teacher the same
  total_steps: 24000
  start_steps: 24000            # the teacher's data: ~800 episodes of 30 s
  warmup: tilt_switch
  switch: {tilted: residual_sidewave_T3, level: residual_T6, threshold_deg: 17.0, smoothing: 0.5, source: skin_joint, reach: 1}
  warmup_noise: 0.1             # each joint's chance of a uniform other gait around the teacher's choice
  bc_updates: 3000              # cross-entropy on the teacher's choices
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
