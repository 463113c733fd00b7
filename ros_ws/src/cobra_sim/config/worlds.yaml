# Worlds for cobra_sim.worlds: curriculum terrains T1-T8 and the cave generator.
#
# A terrain is a seeded 16 m x 16 m heightfield: the sum of its layers plus an optional
# tilt. Each layer is fBm Perlin noise (cobra_sim.noise.fbm): amplitude (m, half the
# peak-to-peak), wavelength (m) of its first octave, octaves, and ridged (crests from
# 1 - |noise|); optional: threshold t (keep the noise above t of its [0, 1] range, on flat
# ground: isolated stones or mounds up to amplitude) and step (m: the layer rounded to
# terraces with risers that high). friction is the ground's sliding friction (it wins over
# the shell's).
# T1-T6 train the gait library (one gait each); T7 and T8 are held out for evaluation:
# patchworks of T1-T6 in combinations no training terrain has (below).
# Each curriculum terrain's measured winner among the scripted gaits is noted beside it, with
# its paired lead over the runner-up on the held-out fields (40 episodes). T2, T3, T5 and T6
# were redesigned so that the six have three different best gaits, each ahead by at least 2
# standard errors (results/terrain_design/README.md; the terrains before:
# results/terrain_design/worlds_before_redesign.yaml).
cell: 0.10          # m; twice the link radius, see README "Assumptions" (finer cells destabilise capsules)
terrain_size: 16.0  # m
terrains:
  T1:  # measured (held-out fields, 40 episodes): sidewinding leads tumbling by 2.8 paired standard errors
    description: smooth flat ground, high friction
    friction: 1.0
    tilt_deg: 0.0
    layers:
      - {amplitude: 0.01, wavelength: 4.0, octaves: 2, ridged: false}
  T2:  # measured: sidewinding leads tumbling by 3.4 standard errors (79.3 against 44.5)
    # Low sharp ridges, a hand high. Why, as we read it (not measured): sidewinding's lifted,
    # travelling contacts step over them, while the rolling body and the tumbling hump catch on
    # each crest. Before the redesign T2
    # was long rolling hills, where sidewinding and tumbling were level (z 0.9).
    description: low sharp ridges, 0.15 m crests 1 m apart
    friction: 0.9
    tilt_deg: 0.0
    layers:
      - {amplitude: 0.08, wavelength: 1.0, octaves: 1, ridged: true}
  T3:  # measured: lateral rolling leads helical rolling by 4.6 standard errors (39.0 against 27.0)
    # A descent: the rolling gaits roll the body down it; sidewinding (11.9) and tumbling
    # (11.2) make little progress toward a goal downhill.
    # Before the redesign T3 was a 12 degree incline with bumps (no clear winner: z 1.6);
    # results/terrain_design/worlds_before_redesign.yaml keeps it.
    description: steep descent, 25 degrees with bumps, the goal downhill
    friction: 0.9
    tilt_deg: 25.0
    goal: downhill
    layers:
      - {amplitude: 0.10, wavelength: 3.0, octaves: 2, ridged: false}
  T4:  # measured: sidewinding leads tumbling by 3.1 standard errors
    description: fine roughness, dense small bumps
    friction: 0.9
    tilt_deg: 0.0
    layers:
      - {amplitude: 0.06, wavelength: 0.6, octaves: 2, ridged: false}
  T5:  # measured: lateral rolling leads helical rolling by 2.9 standard errors (53.9 against 40.5; sidewinding 25.6)
    # Ridges and ditches on a 20 degree descent: the rolling body is carried over the crests
    # downhill, and sidewinding stalls on them. Before the redesign T5 was the same ridges on
    # level ground, where helical and lateral rolling were level (z 0.2); on a 10 degree
    # descent lateral rolling and sidewinding were level (z 0.6).
    description: ridges and ditches on a 20 degree descent, sharp crests 0.6 m above the troughs, the goal downhill
    friction: 0.9
    tilt_deg: 20.0
    goal: downhill
    layers:
      - {amplitude: 0.30, wavelength: 2.5, octaves: 1, ridged: true}
  T6:  # measured: tumbling leads sidewinding by 5.0 standard errors (89.7 against 55.4)
    # Medium-low friction. Why, as we read it (not measured): sidewinding pushes against static
    # contacts and slips, while the tumbling hump sets down and lifts off the ground with little
    # sliding. Tumbling leads from
    # friction 0.33 to 0.5 (results/terrain_design/README.md); at 0.25 (T6 before the
    # redesign) and 0.12 the two were level.
    description: medium-low friction (0.4), nearly flat
    friction: 0.4
    tilt_deg: 0.0
    layers:
      - {amplitude: 0.03, wavelength: 3.0, octaves: 2, ridged: false}
  # T7 and T8 are held out, as in the paper ("two entirely new test environments beyond the two
  # training phases"): patchworks (cobra_sim.patchwork) of the curriculum terrains in combinations
  # that neither phase trains on, so that, as on P1-P6, the best gait changes along an episode and
  # touch can pay. Until session 36 they were uniform mixtures (rolling hills with fine roughness;
  # ridges on a 6 degree incline, low friction: results/terrain_design/worlds_before_t7t8_patchwork.yaml),
  # where no single gait's lead could change along the way, and the Adaptors were level with the
  # best single gait of the library (0.98 and 0.96x). Chosen by the premise alone (no single gait
  # of the library within 10 % of the per-patch oracle), on diagnostic fields 200000-200039 among
  # four drafts (results/terrain_design/t7t8_patchwork/); with 3.2 m patches, or level T2 and T6
  # between T3 and T5 descents, one gait came within 10 % of the oracle.
  T7:
    description: "held out: patchwork of 4 m patches, smooth ground (T1) and fine roughness (T4) on the level, T3 descents, the goal downhill"
    patch: 4.0
    level: [T1, T4]
    descent: [T3]
    descent_fraction: 0.5
    goal: downhill
  T8:
    description: "held out: patchwork of 8 m patches, fine roughness (T4) and low friction (T6) on the level, T3 and T5 descents, the goal downhill"
    patch: 8.0
    level: [T4, T6]
    descent: [T3, T5]
    descent_fraction: 0.5
    goal: downhill

# Phase 2 (the tactile Adaptors) trains on these (paper section 3.3: "multiple new terrains not
# in the curriculum"): patchworks of the curriculum terrains (cobra_sim.patchwork), 4 m patches,
# so that along an episode the best gait changes, with the goal downhill across stripes of level
# ground and descents. One is drawn per episode (CobraTerrainEnv with a list of terrains). Why
# these (results/adaptors_patch4/README.md): the library's gaits split between the descents,
# where sidewave_T3 (on T5, wave_T5) leads, and the level patches, where the residual
# sidewinders lead, so no single gait of the library is the per-patch oracle (measured, 80 held-out episodes
# a P: the best single gait at 0.75-0.85x the oracle on P1-P4 and P6, and 0.84x on P5 since
# session 35, each lead beyond 2 paired standard errors; P5's descents on 0.6 of the stripes, as
# before session 35, left sidewave_T3 at 0.93x, z 1.3: results/adaptors_patch4/p5_040/); with 2 m patches (draft 2,
# results/terrain_design/patchwork/worlds_draft.yaml) a body 1.7 m long straddles too many
# borders and one tuned wave did what the best switch did. Until session 33 P1-P6 were uniform
# mixtures of features (results/terrain_design/worlds_before_patchwork.yaml).
adaptation_terrains:
  P1:
    description: "patchwork: level T1 stripes and T3 descents, the goal downhill"
    patch: 4.0
    level: [T1]
    descent: [T3]
    descent_fraction: 0.5
    goal: downhill
  P2:
    description: "patchwork: level T6 (low friction) stripes and T3 descents, the goal downhill"
    patch: 4.0
    level: [T6]
    descent: [T3]
    descent_fraction: 0.5
    goal: downhill
  P3:
    description: "patchwork: level T2 ridges and T3 descents, the goal downhill"
    patch: 4.0
    level: [T2]
    descent: [T3]
    descent_fraction: 0.5
    goal: downhill
  P4:
    description: "patchwork: level T4 roughness and T3 descents, the goal downhill"
    patch: 4.0
    level: [T4]
    descent: [T3]
    descent_fraction: 0.4
    goal: downhill
  P5:
    description: "patchwork: T1 and T6 patches on the level, T3 descents, the goal downhill"
    patch: 4.0
    level: [T1, T6]
    descent: [T3]
    descent_fraction: 0.4        # 0.6 until session 35: sidewave_T3 came to 0.93x the oracle there (0.5: 0.90)
    goal: downhill
  P6:
    description: "patchwork: T2 and T4 on the level, T3 and T5 descents, the goal downhill"
    patch: 4.0
    level: [T2, T4]
    descent: [T3, T5]
    descent_fraction: 0.5
    goal: downhill

# Seeds of the heightfields and caves, as inclusive ranges [first, last], disjoint.
# - terrain_train: training draws a fresh heightfield from here at every episode
#   (CobraTerrainEnv terrain_seeds; scripts/train.py's default). The policies shipped before
#   this protocol trained on seed 0 alone, which lies in this range.
# - terrain_eval: the held-out fields no policy trains on. scripts/evaluate.py
#   generalization's default (--terrain-seeds): episode k of a cell runs on field
#   first + (k mod count) with reset seed --seeds + k, so that every method meets the same
#   (terrain seed, reset seed) episodes and is compared with paired differences.
# - cave_train: for training on cave floors; nothing trains there yet.
# - cave_eval: the caves of scripts/evaluate.py caves (--cave-seeds) and of the report.
seeds:
  terrain_train: [0, 9999]
  terrain_eval: [100000, 100039]
  cave_train: [1000, 1999]
  cave_eval: [0, 4]

cave:
  width: 155.0          # m (x), paper section 4
  height: 102.0         # m (y)
  block: 4.0            # m, the planner's grid (paper section 4)
  wall_fill: 0.45       # initial wall probability of the cellular automaton
  ca_iterations: 4      # smoothing passes: a block becomes wall with >= 5 walls in its 3x3
  min_free_fraction: 0.35  # a layout with less free area after the flood fill is redrawn
  wall_height: 1.5      # m above the local floor: far higher than the 0.1 m body can climb
  friction: 0.8
  floor:
    - {amplitude: 0.30, wavelength: 8.0, octaves: 3, ridged: false}
    - {amplitude: 0.04, wavelength: 0.8, octaves: 2, ridged: false}

# The traversability grid /cobra_sim publishes as /map (cobra_sim.traversability).
traversability:
  resolution: 0.5         # m per cell: 8 cells per 4 m block; ~63k cells on a cave
  # A cell is lethal at this plane tilt. A design choice (the paper gives no limit): about
  # three times the steepest tilt the gaits are trained on (T3, 12 deg), so the hills of the
  # cave floor are costed, not forbidden (README "Planner" lists the floor's slopes).
  lethal_slope_deg: 35.0
  # RMS height about the cell's plane at which a cell is lethal: the module diameter
  # (2 x 0.05 m link radius, config/robot.yaml), the bump a link cannot ride over.
  lethal_roughness: 0.10
