# Phase 1 (the gait library, paper section 3.1): one SAC agent per curriculum terrain T1-T6
# on CobraCPG-v0 with the 21-D robot state (no touch), action = the 43 CPG inputs
# (cobra_local_nav/cpg_env.py gives their ranges), reward r1 + r2, a random goal each episode.
# Keys: cobra_local_nav.learning.trainer.TrainConfig (an unknown key is an error).
env:
  id: CobraCPG-v0
  kwargs:
    tactile: false
    episode_time: 30.0          # s of sim time: 60 policy steps; the goal is 2-4 m away
train:
  total_steps: 60000            # env (policy) steps; 0.5 s of sim time each
  start_steps: 2000
  updates_per_step: 1.0
  buffer_size: 200000
  chunk: 50
  sync_every: 50
  checkpoint_every: 5000
  log_every: 1000
  eval_episodes: 5
  eval_every: 10000
  sac:
    hidden: [256, 256]
    lr: 0.0003
    gamma: 0.99
    tau: 0.005
    batch_size: 256
    init_alpha: 0.2
