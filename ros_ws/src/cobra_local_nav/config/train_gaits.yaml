# Phase 1 (the gait library, paper section 3.1): one SAC agent per curriculum terrain T1-T6
# on CobraCPG-v0 with the 21-D robot state (no touch) and reward r1 + r2, a random goal
# 2-4 m away each episode. The action is the 6 parameters of a travelling wave, expanded into
# the 43 CPG inputs (learning/cpg_env.py; README "Learning" says why not the 43 inputs themselves:
# config/train_gaits_full.yaml is that variant). SAC starts from the scripted gait that scores
# best on the terrain (warmup: auto): its steered episodes fill the warm-up, the actor clones
# them (squared error of its deterministic action), the critics learn their values, and the
# cloning term stays in the actor loss, unfiltered: with the teacher's noisy actions the
# Q-filter rated the clone above them almost everywhere, switched the cloning off, and the
# first 50 actor updates took T1's selection return from 85 to 21 (README "Learning").
# The clone right after the warm start is a selection candidate.
# Keys: cobra_local_nav.learning.trainer.TrainConfig (an unknown key is an error).
env:
  id: CobraCPG-v0
  kwargs:
    tactile: false
    action: wave
    episode_time: 30.0          # s of sim time: 60 policy steps
train:
  total_steps: 16000            # env (policy) steps; 0.5 s of sim time each
  start_steps: 3000             # the teacher's steps
  warmup: auto                  # the best scripted gait on the terrain (scripts/train.py measures it)
  warmup_noise: 0.1
  bc_updates: 2000
  critic_warmup: 2000
  bc_weight: 10.0
  bc_filter: false
  updates_per_step: 1.0
  buffer_size: 200000           # > total_steps: the warm-up data stay for the cloning term
  chunk: 50
  sync_every: 50
  checkpoint_every: 2000
  log_every: 500
  eval_episodes: 20             # selection episodes (seeds 10000+); the best actor ships (at 5
                                # the choice was noise: one episode's std is ~60 % of the mean)
  eval_every: 2000
  sac:
    hidden: [256, 256]
    lr: 0.0003
    gamma: 0.95                 # a 10 s horizon: the goal is 2-4 m away, a gait moves ~0.5 m/s
    tau: 0.005
    batch_size: 256
    init_alpha: 0.01
    bc_loss: mse
