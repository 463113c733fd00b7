# The residual recipe (config/train_gaits_residual.yaml) on T5 over sidewave_T3, the library's
# M3: steered sidewinding with the CMA-ES wave of T3's search (policies/sidewave_T3, weights "x";
# 49.1 on held-out T5 against lateral rolling's 53.9 and wave_T5's 60.3). Over this wave the
# recipe gained 1.24x on T3 (../T3_over_sidewave); over T5's rolling wave it fell below its base
# (../T5_wave_anchored), and over plain sidewinding it stayed level at 40k steps (../T5_sw). T5 is
# T3's kind of descent with ridges across it. This asks whether the same residual learns the
# ridges. The config is T3_over_sidewave's, unchanged.
# Keys: cobra_local_nav.learning.trainer.TrainConfig (an unknown key is an error).
env:
  id: CobraCPG-v0
  kwargs:
    tactile: false
    action: residual
    base_gait: sidewinding
    base_offset: [0.23126395, -0.25576063, 0.0048546, -0.00411512, -0.58088902, 0.06310808, 0.24391549]   # sidewave_T3's wave
    residual_scale: [0.25, 0.25, 0.0, 0.0, 0.25, 0.25]   # lambda per field: R_yaw R_pitch kappa psi omega delta
    yaw_offset: 0.1             # rad at a = 1 (BRIEF's delta bound)
    episode_time: 30.0          # s of sim time: 60 policy steps
train:
  total_steps: 200000           # env (policy) steps; 0.5 s of sim time each
  start_steps: 5000             # the base with noise
  warmup: base
  warmup_noise: 0.3             # std of the residual action during the warm-up
  critic_warmup: 5000           # critic-only updates on the base's data before the actor moves
  updates_per_step: 2.0
  buffer_size: 300000
  chunk: 50
  sync_every: 50
  checkpoint_every: 5000        # (a run that may be cut off by a session's end)
  log_every: 1000
  eval_episodes: 20             # selection episodes (seeds 10000+, training fields)
  eval_every: 5000
  sac:
    hidden: [256, 256]
    lr: 0.0003
    gamma: 0.95                 # a 10 s horizon: the goal is 2-4 m away
    tau: 0.005
    batch_size: 256
    init_alpha: 0.01
    layer_norm: true
    zero_mean_init: true
    init_log_std: -1.0          # a first spread of 0.37 in the residual's [-1, 1] units
