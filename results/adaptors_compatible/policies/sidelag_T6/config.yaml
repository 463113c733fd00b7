wave_searches:
- x0: null
  terrain: T6
  base_gait: sidewinding
  generations: 16
  popsize: 10
  episodes: 8
  sigma0: 0.15
  episode_time: 30.0
  seed: 0
  stds:
  - 1.0
  - 1.0
  - 0.01
  - 0.01
  - 1.0
  - 1.0
  - 1.0
