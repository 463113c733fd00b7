wave_searches:
- x0:
  - 0.26298062833843144
  - 0.06458537913927684
  - 0.002168221422614954
  - -0.0027936962972250415
  - -0.4129967282819764
  - 0.14625922089806637
  - 0.29407651858243616
  terrain: P3
  base_gait: sidewinding
  generations: 12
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
