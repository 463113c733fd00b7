# The residual recipe over T5's wave (wave_T5, lateral rolling with its CMA-ES correction), with
# the residual on the two fields whose step-to-step noise costs lateral rolling nothing: omega and
# the yaw offset (docs/residual_gaits.md, session 21: the noise scan over T3_kappa). Every residual
# that also moved the amplitudes, delta or the lags fell below its rolling base (T3_nophase,
# T3_small, T5_wave_anchored). Here the wave's shape is held; the actor may only change how fast the
# Keys: cobra_local_nav.learning.trainer.TrainConfig (an unknown key is an error).
env:
  id: CobraCPG-v0
  kwargs:
    tactile: false
    action: residual
    base_gait: lateral_rolling  # T5's best scripted gait
    base_offset: [0.16378681, 0.10178447, 0.00995853, 0.01485289, 0.10511256, 0.11801187, 0.0317273]   # wave_T5's x (policies/wave_T5)
    residual_scale: [0.0, 0.0, 0.0, 0.0, 0.25, 0.0]   # lambda per field: R_yaw R_pitch kappa psi omega delta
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
