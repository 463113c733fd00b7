# Baseline Tac: the CPG baseline with the raw tactile added to its state (flattened into the
# MLP's input). The paper reports that this fails; we measure it. Same warm start and budget.
# Keys: cobra_local_nav.learning.trainer.TrainConfig (an unknown key is an error).
env:
  id: CobraCPG-v0
  kwargs:
    tactile: true
    history_time: 0.2          # the last 10 taxel frames (50 Hz) join the state: 21 + 2070 inputs
    action: wave
    terrain: [T1, T2, T3, T4, T5, T6]
    episode_time: 30.0
train:
  total_steps: 16000            # env (policy) steps; 0.5 s of sim time each
  start_steps: 3000             # the teacher's steps
  warmup: auto                  # the best scripted gait on the terrain (scripts/train.py measures it)
  warmup_noise: 0.1
  bc_updates: 2000
  critic_warmup: 2000
  bc_weight: 10.0
  bc_filter: true
  updates_per_step: 1.0
  buffer_size: 200000           # > total_steps: the warm-up data stay for the cloning term
  chunk: 50
  sync_every: 50
  checkpoint_every: 2000
  log_every: 500
  eval_episodes: 5              # selection episodes (seeds 10000+); the best actor ships
  eval_every: 2000
  sac:
    hidden: [256, 256]
    lr: 0.0003
    gamma: 0.95                 # a 10 s horizon: the goal is 2-4 m away, a gait moves ~0.5 m/s
    tau: 0.005
    batch_size: 256
    init_alpha: 0.01
