# Candidate terrains of draft4: after tumbling was steered along its axis (docs/joint_control_and_gaits.md
# "Steering a scripted gait") it runs second to sidewinding on the flat-ish terrains and ahead
# of it on T6's low friction (z 0.8); this round looks for the feature that separates the two.
# Measured with COBRA_WORLDS=<draft.py output> python3 scripts/evaluate.py generalization
# --methods scripted_sidewinding scripted_tumbling --terrains F1 .. F6 --episodes 20 --workers 1 --json
terrains:
  F1:
    description: "candidate: T2's rolling hills at T6's low friction (0.25)"
    friction: 0.25
    tilt_deg: 0.0
    layers:
      - {amplitude: 0.60, wavelength: 8.0, octaves: 2, ridged: false}
  F2:
    description: "candidate: steep hills, 1 m waves 6 m long"
    friction: 0.9
    tilt_deg: 0.0
    layers:
      - {amplitude: 1.00, wavelength: 6.0, octaves: 2, ridged: false}
  F3:
    description: "candidate: low sharp ridges, 0.15 m crests 1 m apart"
    friction: 0.9
    tilt_deg: 0.0
    layers:
      - {amplitude: 0.08, wavelength: 1.0, octaves: 1, ridged: true}
  F4:
    description: "candidate: nearly flat at friction 0.4"
    friction: 0.4
    tilt_deg: 0.0
    layers:
      - {amplitude: 0.03, wavelength: 3.0, octaves: 2, ridged: false}
  F5:
    description: "candidate: low friction (0.25) with small bumps 0.1 m, 1.5 m apart"
    friction: 0.25
    tilt_deg: 0.0
    layers:
      - {amplitude: 0.10, wavelength: 1.5, octaves: 2, ridged: false}
  F6:
    description: "candidate: a 5 degree descent at low friction (0.25), goal downhill"
    friction: 0.25
    tilt_deg: 5.0
    goal: downhill
    layers:
      - {amplitude: 0.03, wavelength: 3.0, octaves: 2, ridged: false}
  F7:
    description: "candidate: nearly flat at friction 0.5"
    friction: 0.5
    tilt_deg: 0.0
    layers:
      - {amplitude: 0.03, wavelength: 3.0, octaves: 2, ridged: false}
  F8:
    description: "candidate: nearly flat at friction 0.33"
    friction: 0.33
    tilt_deg: 0.0
    layers:
      - {amplitude: 0.03, wavelength: 3.0, octaves: 2, ridged: false}
