# T3 over lateral rolling, the phase lags held and every other step smaller (session 21): the
# residual moves the amplitudes and omega by a tenth of their half range, delta by a twentieth,
# the yaw offset as before, kappa and psi not at all; otherwise results/residual_gaits/T3_nophase.
# The noise scan over rolling (results/residual_gaits/T3_kappa/noise_scan.csv) found no one
# breaking field but a cost of about 5 on each amplitude, 9 on delta and none on omega and the
# yaw offset, at a step of a quarter: T3_nophase, with the lags held at that quarter, scored
# 0.88x its base at 10k.
# Phase 1, the residual recipe (README "Phase 1"): each Mi is a correction of the steered
# scripted gait that scores best on Ti (base_gait: auto, measured on the selection episodes):
# action = base(s) + lambda * a on the 6 wave parameters, plus a yaw-only offset, all in the
# direction of travel (cobra_local_nav.residual). The actor's mean layer starts at zero, so
# the run starts exactly at the base, which is the step-0 selection candidate: a run never
# ships below its base on the selection episodes. The warm-up is the base with noise (warmup:
# base), the critics learn its values first (critic_warmup), then SAC with LayerNorm critics
# and two updates per env step. Training fields: a fresh heightfield per episode from
# worlds.yaml seeds.terrain_train (scripts/train.py's default).
# config/train_gaits.yaml (cloning the teacher) and results/plain_sac_long/config.yaml (SAC
# from scratch, the paper's recipe) stay runnable beside it.
# Keys: cobra_local_nav.learning.trainer.TrainConfig (an unknown key is an error).
env:
  id: CobraCPG-v0
  kwargs:
    tactile: false
    action: residual
    base_gait: lateral_rolling  # T3's best scripted gait (the session-19 run's auto pick)
    residual_scale: [0.1, 0.1, 0.0, 0.0, 0.1, 0.05]   # lambda per field: R_yaw R_pitch kappa psi omega delta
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
  eval_every: 10000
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
