wave_searches:
- terrain: T1
  base_gait: sidewinding
  generations: 12
  popsize: 8
  episodes: 10
  sigma0: 0.1
  episode_time: 30.0
  seed: 0
  stds:
  - 1.0
  - 1.0
  - 0.2
  - 0.5
  - 1.0
  - 1.0
  - 1.0
  x0: null
  over: residual_T6
