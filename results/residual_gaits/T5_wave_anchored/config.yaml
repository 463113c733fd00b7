# The residual recipe over T5's own wave (session 23): lateral rolling with the CMA-ES wave of
# results/wave_search/cma_T5_lateral_rolling_stds_result.json as its base (1.09x steered lateral
# rolling on 80 held-out T5 episodes, z 1.4), the phase lags held and the other steps small (as
# results/residual_gaits/T3_small), and the actor anchored at its base with sac.prior_weight 5
# (the anchor that held the T6 fine-tune: results/residual_gaits/T6_from_T1). Every residual over
# rolling so far fell below its base (docs/residual_gaits.md); this asks whether the anchor
# keeps it there and lets the critics' consistent corrections through.
# Keys: cobra_local_nav.learning.trainer.TrainConfig (an unknown key is an error).
env:
  id: CobraCPG-v0
  kwargs:
    tactile: false
    action: residual
    base_gait: lateral_rolling  # T5's best scripted gait
    base_offset: [0.163787, 0.101784, 0.009959, 0.014853, 0.105113, 0.118012, 0.031727]   # T5's CMA-ES wave (results/wave_search)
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
    prior_weight: 5.0           # beta ||tanh(mu(s))||^2: the actor held near its base, the wave (action 0)
