# Baseline RJ: SAC whose action is the 11 joint targets directly (CobraJoint-v0, held for
# 0.1 s), with the 21-D state; T1-T6 drawn per episode. Same number of env steps as the
# others (so 1/5 of their sim time: a 0.1 s step), no teacher.
# Keys: cobra_local_nav.learning.trainer.TrainConfig (an unknown key is an error).
env:
  id: CobraJoint-v0
  kwargs:
    policy_dt: 0.1
    terrain: [T1, T2, T3, T4, T5, T6]
    episode_time: 30.0
train:
  total_steps: 16000            # env (policy) steps; 0.1 s of sim time each
  start_steps: 3000
  warmup: random                # no scripted teacher exists in joint space
  updates_per_step: 1.0
  buffer_size: 200000
  chunk: 50
  sync_every: 50
  checkpoint_every: 2000
  log_every: 500
  eval_episodes: 5              # selection episodes (seeds 10000+); the best actor ships
  eval_every: 2000
  sac:
    hidden: [256, 256]
    lr: 0.0003
    gamma: 0.99                 # a 10 s horizon at 0.1 s steps, as the others' 0.95 at 0.5 s
    tau: 0.005
    batch_size: 256
    init_alpha: 0.2
