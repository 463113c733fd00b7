terrains:
  T4:
    description: "candidate for T4: dense ridges, sharp crests 0.6 m high 1.5 m apart (draft 3's E8)"
    friction: 0.9
    tilt_deg: 0.0
    layers:
      - {amplitude: 0.3, wavelength: 1.5, octaves: 1, ridged: true}
