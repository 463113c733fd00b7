cell: 0.1
terrain_size: 16.0
terrains:
  T1:
    description: smooth flat ground, high friction
    friction: 1.0
    tilt_deg: 0.0
    layers:
    - amplitude: 0.01
      wavelength: 4.0
      octaves: 2
      ridged: false
  T2:
    description: low sharp ridges, 0.15 m crests 1 m apart
    friction: 0.9
    tilt_deg: 0.0
    layers:
    - amplitude: 0.08
      wavelength: 1.0
      octaves: 1
      ridged: true
  T3:
    description: steep descent, 25 degrees with bumps, the goal downhill
    friction: 0.9
    tilt_deg: 25.0
    goal: downhill
    layers:
    - amplitude: 0.1
      wavelength: 3.0
      octaves: 2
      ridged: false
  T4:
    description: fine roughness, dense small bumps
    friction: 0.9
    tilt_deg: 0.0
    layers:
    - amplitude: 0.06
      wavelength: 0.6
      octaves: 2
      ridged: false
  T5:
    description: ridges and ditches on a 20 degree descent, sharp crests 0.6 m above
      the troughs, the goal downhill
    friction: 0.9
    tilt_deg: 20.0
    goal: downhill
    layers:
    - amplitude: 0.3
      wavelength: 2.5
      octaves: 1
      ridged: true
  T6:
    description: medium-low friction (0.4), nearly flat
    friction: 0.4
    tilt_deg: 0.0
    layers:
    - amplitude: 0.03
      wavelength: 3.0
      octaves: 2
      ridged: false
  T7:
    description: 'held out: rolling hills covered in fine roughness, medium friction'
    friction: 0.6
    tilt_deg: 0.0
    layers:
    - amplitude: 0.4
      wavelength: 6.0
      octaves: 2
      ridged: false
    - amplitude: 0.05
      wavelength: 0.6
      octaves: 2
      ridged: false
  T8:
    description: 'held out: ridges on a 6 degree incline, low friction'
    friction: 0.4
    tilt_deg: 6.0
    layers:
    - amplitude: 0.15
      wavelength: 2.5
      octaves: 2
      ridged: true
adaptation_terrains:
  S1:
    description: level T1 stripes and T5 ridged descents, 4 m patches, the goal downhill
    patch: 4.0
    level:
    - T1
    descent:
    - T5
    descent_fraction: 0.5
    goal: downhill
  S2:
    description: level T1 stripes and T5 ridged descents, 2 m patches, the goal downhill
    patch: 2.0
    level:
    - T1
    descent:
    - T5
    descent_fraction: 0.5
    goal: downhill
  S3:
    description: level T4 stripes and T5 ridged descents, 4 m patches, the goal downhill
    patch: 4.0
    level:
    - T4
    descent:
    - T5
    descent_fraction: 0.5
    goal: downhill
seeds:
  terrain_train:
  - 0
  - 9999
  terrain_eval:
  - 100000
  - 100039
  cave_train:
  - 1000
  - 1999
  cave_eval:
  - 0
  - 4
cave:
  width: 155.0
  height: 102.0
  block: 4.0
  wall_fill: 0.45
  ca_iterations: 4
  min_free_fraction: 0.35
  wall_height: 1.5
  friction: 0.8
  floor:
  - amplitude: 0.3
    wavelength: 8.0
    octaves: 3
    ridged: false
  - amplitude: 0.04
    wavelength: 0.8
    octaves: 2
    ridged: false
traversability:
  resolution: 0.5
  lethal_slope_deg: 35.0
  lethal_roughness: 0.1
