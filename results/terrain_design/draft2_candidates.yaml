# Candidate terrains of draft2 (added under terrains: to a copy of worlds.yaml; measured with
# COBRA_WORLDS=<that copy> python3 scripts/evaluate.py generalization --methods scripted_sidewinding
# scripted_lateral_rolling scripted_helical_rolling scripted_tumbling --terrains <these> --episodes 20
# --workers 1 --winners; output in draft2.md)
terrains:
  D1:
    description: "candidate: a smooth 15 degree descent (goal downhill)"
    friction: 0.9
    tilt_deg: 15.0
    goal: downhill
    layers:
      - {amplitude: 0.05, wavelength: 3.0, octaves: 2, ridged: false}
  D2:
    description: "candidate: a 25 degree descent with bumps (goal downhill)"
    friction: 0.9
    tilt_deg: 25.0
    goal: downhill
    layers:
      - {amplitude: 0.10, wavelength: 3.0, octaves: 2, ridged: false}
  D3:
    description: "candidate: boulder field, large round bumps 1 m apart"
    friction: 0.9
    tilt_deg: 0.0
    layers:
      - {amplitude: 0.20, wavelength: 1.0, octaves: 1, ridged: false}
  D4:
    description: "candidate: ridges at low friction"
    friction: 0.4
    tilt_deg: 0.0
    layers:
      - {amplitude: 0.30, wavelength: 2.5, octaves: 1, ridged: true}
  D5:
    description: "candidate: a 15 degree slope at low friction"
    friction: 0.5
    tilt_deg: 15.0
    layers:
      - {amplitude: 0.05, wavelength: 3.0, octaves: 2, ridged: false}
  D6:
    description: "candidate: a 30 degree descent, smooth (goal downhill)"
    friction: 0.9
    tilt_deg: 30.0
    goal: downhill
    layers:
      - {amplitude: 0.03, wavelength: 3.0, octaves: 2, ridged: false}

