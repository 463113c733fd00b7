terrains:
  L1:
    description: "candidate: rubble, sharp small ridges 0.5 m apart (draft 3's E5)"
    friction: 0.9
    tilt_deg: 0.0
    layers:
      - {amplitude: 0.1, wavelength: 0.5, octaves: 2, ridged: true}
  L2:
    description: "candidate: ice, nearly flat at friction 0.12 (draft 3's E6)"
    friction: 0.12
    tilt_deg: 0.0
    layers:
      - {amplitude: 0.03, wavelength: 3.0, octaves: 2, ridged: false}
  L3:
    description: "candidate: dense ridges, sharp crests 0.6 m high 1.5 m apart (draft 3's E8)"
    friction: 0.9
    tilt_deg: 0.0
    layers:
      - {amplitude: 0.3, wavelength: 1.5, octaves: 1, ridged: true}
  L4:
    description: "candidate: low friction 0.2, nearly flat"
    friction: 0.2
    tilt_deg: 0.0
    layers:
      - {amplitude: 0.03, wavelength: 3.0, octaves: 2, ridged: false}
  L5:
    description: "candidate: ridges 0.25 m high 1 m apart, high friction"
    friction: 0.9
    tilt_deg: 0.0
    layers:
      - {amplitude: 0.125, wavelength: 1.0, octaves: 1, ridged: true}
  L6:
    description: "candidate: long hills (0.6 m, 5 m) at low friction 0.35"
    friction: 0.35
    tilt_deg: 0.0
    layers:
      - {amplitude: 0.6, wavelength: 5.0, octaves: 2, ridged: false}
