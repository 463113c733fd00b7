# Phase 1 without a teacher, for longer: plain SAC (uniform random warm-up, no cloning) on
# T1 with the wave action, 100k env steps and then resumed to 200k (12x the shipped gaits'
# budget, 5-8x the earlier from-scratch trials of README "Phase 1", which stayed at the level
# of random actions). Does SAC learn a gait here from scratch given more steps? Run by hand:
#   python3 scripts/train.py gaits --terrain T1 --config results/plain_sac_long/config.yaml --out out/train/plain_sac_long
#   python3 scripts/train.py gaits --terrain T1 --config results/plain_sac_long/config.yaml --out out/train/plain_sac_long --resume --steps 200000
# The same config from scratch on T3 and T5 for 300k steps, two at a time (T3/ and T5/ hold
# their progress, curves, manifest and weights; summarize.py prints the table and the figure):
#   python3 scripts/train.py gaits --terrain T3 --config results/plain_sac_long/config.yaml --out out/train/plain_sac_T3 --steps 300000
#   python3 scripts/train.py gaits --terrain T5 --config results/plain_sac_long/config.yaml --out out/train/plain_sac_T5 --steps 300000
env:
  id: CobraCPG-v0
  kwargs:
    tactile: false
    action: wave
    episode_time: 30.0
train:
  total_steps: 100000
  start_steps: 5000
  warmup: random
  updates_per_step: 1.0
  buffer_size: 200000
  chunk: 50
  sync_every: 50
  checkpoint_every: 10000
  log_every: 1000
  eval_episodes: 10
  eval_every: 10000
  sac:
    hidden: [256, 256]
    lr: 0.0003
    gamma: 0.95
    tau: 0.005
    batch_size: 256
    init_alpha: 0.1
