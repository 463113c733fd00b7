# A variant of ../config.yaml (T5 over sidewave_T3): the phase lags kappa and psi move too, by a
# fiftieth of their half range (0.05 against 0.25 on the other fields). With them at 0.25 the run
# on T3 stayed below its base (../../T3_over_sidewave/free_lags); kappa is the one sharp field of
# the waves (results/wave_search, the scan). The ridges of T5 may want a body wave of another
# length, which only the lags can give. Everything else as ../config.yaml.
# Keys: cobra_local_nav.learning.trainer.TrainConfig (an unknown key is an error).
env:
  id: CobraCPG-v0
  kwargs:
    tactile: false
    action: residual
    base_gait: sidewinding
    base_offset: [0.23126395, -0.25576063, 0.0048546, -0.00411512, -0.58088902, 0.06310808, 0.24391549]   # sidewave_T3's wave
    residual_scale: [0.25, 0.25, 0.05, 0.05, 0.25, 0.25]   # lambda per field: R_yaw R_pitch kappa psi omega delta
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
