# The softmax ablation over the shipped Adaptors' library, on the 4 m patchworks (session 34):
# config/train_adaptors_softmax.yaml (the paper's recipe: SAC, the 66 logits a continuous action,
# a library warm start) with the library of the shipped `adaptive` and a fresh training field
# per episode, so that the one-hot vs softmax claim compares Adaptors over the same gaits.
env:
  id: CobraAdaptive-v0
  kwargs:
    terrain: [P1, P2, P3, P4, P5, P6]   # worlds.yaml adaptation_terrains: not T1-T8
    episode_time: 30.0
    library: [residual_T1, residual_T2, sidewave_T3, residual_T4, wave_T5, residual_T6]   # the library of the shipped adaptive (sidewave_T3 as M3)
    mixing: softmax
train:
  algo: sac
  total_steps: 16000
  start_steps: 6000             # the same warm start as the one-hot Adaptors (train_adaptors_dec.yaml)
  warmup: library               # one gait for the whole body at a time, as +-5 logits
  warmup_hold: 10
  warmup_noise: 0.1
  critic_warmup: 2000
  updates_per_step: 1.0
  buffer_size: 100000
  chunk: 50
  sync_every: 50
  checkpoint_every: 2000
  log_every: 500
  eval_episodes: 10             # selection episodes (seeds 10000..): a return's std is 30-70 over episodes
  eval_every: 2000
  sac:
    hidden: [256, 256]
    lr: 0.0003
    gamma: 0.95
    tau: 0.005
    batch_size: 256
    init_alpha: 0.2
