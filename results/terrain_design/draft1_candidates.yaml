# Candidate terrains of draft1 (added under terrains: to a copy of worlds.yaml; measured with
# COBRA_WORLDS=<that copy> python3 scripts/evaluate.py generalization --methods scripted_sidewinding
# scripted_lateral_rolling scripted_helical_rolling scripted_tumbling --terrains <these> --episodes 20
# --workers 1 --winners; output in draft1.md)
terrains:
  C1:
    description: "candidate: smooth 15 degree incline"
    friction: 0.9
    tilt_deg: 15.0
    layers:
      - {amplitude: 0.05, wavelength: 3.0, octaves: 2, ridged: false}
  C2:
    description: "candidate: 20 degree incline with bumps"
    friction: 0.9
    tilt_deg: 20.0
    layers:
      - {amplitude: 0.15, wavelength: 3.0, octaves: 3, ridged: false}
  C3:
    description: "candidate: close high ridges"
    friction: 0.9
    tilt_deg: 0.0
    layers:
      - {amplitude: 0.25, wavelength: 1.5, octaves: 1, ridged: true}
  C4:
    description: "candidate: rubble, dense sharp crests"
    friction: 0.9
    tilt_deg: 0.0
    layers:
      - {amplitude: 0.10, wavelength: 0.8, octaves: 2, ridged: true}
  C5:
    description: "candidate: ice, nearly flat"
    friction: 0.12
    tilt_deg: 0.0
    layers:
      - {amplitude: 0.03, wavelength: 3.0, octaves: 2, ridged: false}
  C6:
    description: "candidate: very high ridges"
    friction: 0.9
    tilt_deg: 0.0
    layers:
      - {amplitude: 0.45, wavelength: 2.5, octaves: 1, ridged: true}

