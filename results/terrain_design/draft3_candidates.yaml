# Candidate terrains of draft3 (added under terrains: to a copy of worlds.yaml by draft.py;
# measured with COBRA_WORLDS=<that copy> python3 scripts/evaluate.py generalization --methods
# scripted_sidewinding scripted_lateral_rolling scripted_helical_rolling scripted_tumbling
# --terrains E1 .. E12 --episodes 20 --workers 1 --winners; output in draft3.md).
# draft2 found lateral rolling ahead on a bumpy 25 degree descent (D2) and helical and lateral
# rolling level elsewhere; this round looks for a feature that separates the two rollers
# (helical rolling lifts the body 2.5x higher: R 0.5 against 0.2) and for tumbling's descent.
terrains:
  E1:
    description: "candidate: a 20 degree descent at high friction, smooth (goal downhill)"
    friction: 1.2
    tilt_deg: 20.0
    goal: downhill
    layers:
      - {amplitude: 0.03, wavelength: 3.0, octaves: 2, ridged: false}
  E2:
    description: "candidate: a 20 degree descent through boulders (goal downhill)"
    friction: 0.9
    tilt_deg: 20.0
    goal: downhill
    layers:
      - {amplitude: 0.20, wavelength: 1.0, octaves: 1, ridged: false}
  E3:
    description: "candidate: big boulders, 0.35 m round bumps 1.5 m apart"
    friction: 0.9
    tilt_deg: 0.0
    layers:
      - {amplitude: 0.35, wavelength: 1.5, octaves: 1, ridged: false}
  E4:
    description: "candidate: deep ditches, sharp crests 1 m above the troughs, 3 m apart"
    friction: 0.9
    tilt_deg: 0.0
    layers:
      - {amplitude: 0.50, wavelength: 3.0, octaves: 1, ridged: true}
  E5:
    description: "candidate: rubble, sharp small ridges 0.5 m apart"
    friction: 0.9
    tilt_deg: 0.0
    layers:
      - {amplitude: 0.10, wavelength: 0.5, octaves: 2, ridged: true}
  E6:
    description: "candidate: ice, nearly flat at friction 0.12"
    friction: 0.12
    tilt_deg: 0.0
    layers:
      - {amplitude: 0.03, wavelength: 3.0, octaves: 2, ridged: false}
  E7:
    description: "candidate: a 20 degree hillside with small bumps (goal anywhere)"
    friction: 0.9
    tilt_deg: 20.0
    layers:
      - {amplitude: 0.05, wavelength: 3.0, octaves: 2, ridged: false}
  E8:
    description: "candidate: dense ridges, sharp crests 0.6 m high 1.5 m apart"
    friction: 0.9
    tilt_deg: 0.0
    layers:
      - {amplitude: 0.30, wavelength: 1.5, octaves: 1, ridged: true}
  E9:
    description: "candidate: a 35 degree descent with bumps (goal downhill)"
    friction: 0.9
    tilt_deg: 35.0
    goal: downhill
    layers:
      - {amplitude: 0.10, wavelength: 3.0, octaves: 2, ridged: false}
  E10:
    description: "candidate: draft2's D2 again, a 25 degree descent with bumps (goal downhill)"
    friction: 0.9
    tilt_deg: 25.0
    goal: downhill
    layers:
      - {amplitude: 0.10, wavelength: 3.0, octaves: 2, ridged: false}
  E11:
    description: "candidate: boulders at low friction, 0.25 m bumps 0.8 m apart, friction 0.5"
    friction: 0.5
    tilt_deg: 0.0
    layers:
      - {amplitude: 0.25, wavelength: 0.8, octaves: 1, ridged: false}
  E12:
    description: "candidate: a 10 degree descent over ridges (goal downhill)"
    friction: 0.9
    tilt_deg: 10.0
    goal: downhill
    layers:
      - {amplitude: 0.30, wavelength: 2.5, octaves: 1, ridged: true}
