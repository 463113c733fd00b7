# residual_T6 fine-tuned on a level terrain, anchored at its start (session 43): at 160
# held-out episodes residual_T6 (residual_T1 fine-tuned on the low-friction T6) is the best
# level gait by the mean on T1, T2, T4 and T6, and beats T4's own gait on T4 (z -2.6;
# results/library/lib160/). So a level terrain's own gait starts from it, as residual_T6
# started from residual_T1: T6_from_T1's recipe (sac.prior_weight 5 toward the starting gait's
# own action, actor step 3e-5) with residual_T6 as the warm start; the terrain is
# scripts/train.py's --terrain.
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
  total_steps: 20000            # env (policy) steps; 0.5 s of sim time each (residual_T6 took its best actor at 20k)
  start_steps: 5000             # the teacher with noise
  warmup: residual_T6           # the actor starts as residual_T6 (same base), warm-up = it + noise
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
    prior_weight: 5.0           # the anchor: residual_T6's action
