# decSAC by the paper's recipe (config/train_adaptors_dec.yaml) over the shipped adaptive's library, a fresh field per episode (session 34; to resume: --resume)
env:
  id: CobraAdaptive-v0
  kwargs:
    terrain: [P1, P2, P3, P4, P5, P6]   # worlds.yaml adaptation_terrains: not T1-T8
    episode_time: 30.0
    library: [residual_T1, residual_T2, sidewave_T3, residual_T4, wave_T5, residual_T6]
    mixing: onehot
train:
  algo: discrete_sac
  adaptors: dec
  total_steps: 16000
  start_steps: 6000             # env steps are cheap (~80/s per core), updates are not
  warmup: library               # the whole body on one gait at a time (uniform choices per joint walk nowhere)
  warmup_hold: 10               # 5 s per gait
  warmup_noise: 0.1             # each joint's chance of another gait: the deviations from agreement
  critic_warmup: 2000           # the critics learn the gaits' values before the actor follows them
  updates_per_step: 0.5           # the CNN critics cost ~40 ms an update on one core
  buffer_size: 100000
  chunk: 50
  sync_every: 50
  checkpoint_every: 2000
  log_every: 500
  eval_episodes: 10             # selection episodes (seeds 10000..): a return's std is 30-70 over episodes
  eval_every: 2000
  discrete:
    lr: 0.0003
    gamma: 0.95
    tau: 0.005
    batch_size: 128
    init_alpha: 0.001              # README "Learning": at 0.005 runs ended either collapsed on one gait (test 68) or with 0.5+ nats per head (24-34)
    target_entropy_fraction: 0.3   # README "Learning": the sweep that chose it
