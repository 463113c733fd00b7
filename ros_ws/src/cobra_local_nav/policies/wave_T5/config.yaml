wave_searches:
- x0: null
  terrain: T5
  base_gait: lateral_rolling
  generations: 20
  popsize: 10
  episodes: 8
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
