# Phase 1 as config/train_gaits.yaml, but with CobraCPG-v0's travelling-wave action (6
# parameters expanded to the 43 CPG inputs; not the paper's action: README "Learning").
# Keys: cobra_local_nav.learning.trainer.TrainConfig (an unknown key is an error).
env:
  id: CobraCPG-v0
  kwargs:
    tactile: false
    action: wave              # the 6 travelling-wave parameters (cpg_env.py), not the paper's 43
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
