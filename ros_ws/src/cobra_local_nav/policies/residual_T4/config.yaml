# residual_T1 fine-tuned on T4, anchored at its start (session 22): the recipe that won T6's
# diagonal (results/residual_gaits/T6_from_T1: 1.14x residual_T1 on held-out T6, z 3.4), on T4,
# where sidewinding is the best scripted gait and residual_T1 leads it by 1.7x. sac.prior_weight 5
# toward residual_T1's own action; the rest is T6_from_T1's config (terrain: scripts/train.py
# --terrain T4).
# Keys: cobra_local_nav.learning.trainer.TrainConfig (an unknown key is an error).
env:
  id: CobraCPG-v0
  kwargs:
    tactile: false
    action: residual
    base_gait: sidewinding       # residual_T1's base
    residual_scale: 0.25        # lambda: a quarter of each wave field's half range
    yaw_offset: 0.1             # rad at a = 1 (BRIEF's delta bound)
    episode_time: 30.0          # s of sim time: 60 policy steps
train:
  total_steps: 200000           # env (policy) steps; 0.5 s of sim time each
  start_steps: 5000             # the teacher with noise
  warmup: residual_T1           # the actor starts as the T1 residual (same base), warm-up = it + noise
  warmup_noise: 0.3             # std of the residual action during the warm-up (as from the base)
  critic_warmup: 5000           # critic-only updates on the teacher's data before the actor moves
  updates_per_step: 2.0
  buffer_size: 300000
  chunk: 50
  sync_every: 50
  checkpoint_every: 5000
  log_every: 1000
  eval_episodes: 20             # selection episodes (seeds 10000+, training fields)
  eval_every: 5000
  sac:
    hidden: [256, 256]
    lr: 0.0003
    actor_lr: 0.00003           # the actor starts as a trained gait, its critics as new ones
    gamma: 0.95                 # a 10 s horizon: the goal is 2-4 m away
    tau: 0.005
    batch_size: 256
    init_alpha: 0.01
    layer_norm: true
    zero_mean_init: true
    init_log_std: -1.0          # a first spread of 0.37 in the residual's [-1, 1] units
    prior_weight: 5.0           # the anchor: residual_T1's action (as T6_wave_prior's 5 toward 0)
