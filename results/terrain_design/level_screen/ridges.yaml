terrains:
  R1:
    description: "candidate: ridges 0.8 m high 2 m apart"
    friction: 0.9
    tilt_deg: 0.0
    layers:
      - {amplitude: 0.4, wavelength: 2.0, octaves: 1, ridged: true}
  R2:
    description: "candidate: ridges 0.6 m high 1 m apart"
    friction: 0.9
    tilt_deg: 0.0
    layers:
      - {amplitude: 0.3, wavelength: 1.0, octaves: 1, ridged: true}
  R3:
    description: "candidate: ridges 0.6 m high 2 m apart"
    friction: 0.9
    tilt_deg: 0.0
    layers:
      - {amplitude: 0.3, wavelength: 2.0, octaves: 1, ridged: true}
  R4:
    description: "candidate: ridges 0.45 m high 1.5 m apart"
    friction: 0.9
    tilt_deg: 0.0
    layers:
      - {amplitude: 0.225, wavelength: 1.5, octaves: 1, ridged: true}
  R5:
    description: "candidate: smooth bumps 0.6 m high 1.5 m apart"
    friction: 0.9
    tilt_deg: 0.0
    layers:
      - {amplitude: 0.3, wavelength: 1.5, octaves: 1, ridged: false}
  R6:
    description: "candidate: ridges 0.6 m high 1.5 m apart at friction 0.5"
    friction: 0.5
    tilt_deg: 0.0
    layers:
      - {amplitude: 0.3, wavelength: 1.5, octaves: 1, ridged: true}
