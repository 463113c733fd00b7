# Phase 1, a next round of the curriculum: as config/train_gaits.yaml (which made the shipped
# M1-M6), but each Mi starts from the shipped library gait that scores best on Ti (warmup:
# auto_library): the actor starts as a copy of it (no cloning), its episodes fill the warm-up,
# the critics learn their values, and the copy itself is the step-0 selection candidate, so
# the round never ships a gait that scores below its start on the selection episodes.
# 20 selection episodes (not 5): one episode's return has a std of ~60 % of the mean.
# Measured (README "Learning"): at 12k steps 3 of 5 runs kept their starting gait.
# Keys: cobra_local_nav.learning.trainer.TrainConfig (an unknown key is an error).
env:
  id: CobraCPG-v0
  kwargs:
    tactile: false
    action: wave
    episode_time: 30.0          # s of sim time: 60 policy steps
train:
  total_steps: 12000            # env (policy) steps; 0.5 s of sim time each
  start_steps: 2000             # the teacher's steps
  warmup: auto_library          # the best shipped library gait on the terrain (scripts/train.py measures it)
  warmup_noise: 0.1
  bc_updates: 0                 # the actor starts as the teacher: nothing to clone
  critic_warmup: 2000
  bc_weight: 10.0
  bc_filter: true
  updates_per_step: 1.0
  buffer_size: 200000           # > total_steps: the warm-up data stay for the cloning term
  chunk: 50
  sync_every: 50
  checkpoint_every: 2000
  log_every: 500
  eval_episodes: 20             # selection episodes (seeds 10000+) of the teacher and of the
                                # actor; the best actor ships (at 5 the choice was noise: the
                                # per-episode std is ~60 % of the mean)
  eval_every: 2000
  sac:
    hidden: [256, 256]
    lr: 0.0003
    gamma: 0.95                 # a 10 s horizon: the goal is 2-4 m away, a gait moves ~0.5 m/s
    tau: 0.005
    batch_size: 256
    init_alpha: 0.01
