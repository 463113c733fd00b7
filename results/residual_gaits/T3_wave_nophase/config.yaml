# The residual recipe over T3's own wave (wave_T3, shipped), the phase lags held (session 25): the
# base is steered lateral rolling plus the CMA-ES correction that ships as wave_T3 (base_offset, its
# x); the residual moves the amplitudes, omega, delta and the yaw offset (lambda 0.1 of each half
# range) but not kappa and psi, as results/residual_gaits/T6_wave's nophase run over T6's wave
# (1.38x steered tumbling there). Over plain lateral rolling the residual recipe started below its
# base (residual_T3nophase); this asks whether a correction of the CMA wave adds the 2-8 % that
# wave_T3 lacks for 1.15x lateral rolling on T3.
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
    base_gait: lateral_rolling
    base_offset: [0.191306, 0.170366, -0.035744, 0.004638, -0.330792, -0.191656, -0.175198]   # wave_T3's x
    residual_scale: [0.1, 0.1, 0.0, 0.0, 0.1, 0.1]   # lambda per field: R_yaw R_pitch kappa psi omega delta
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
  checkpoint_every: 10000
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
