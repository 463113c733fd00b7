# Scripted gaits of the paper's Fig. 2 as CPG inputs (cobra_local_nav.gaits).
# Channel j drives joint_{j+1}; even channels are yaw joints, odd ones pitch joints.
# A gait is a travelling wave: channel phase Phi_j = -j * kappa (+ psi on pitch channels), so
# the CPG phase lags are theta_j = Phi_j - Phi_{j+1} = kappa - psi (yaw -> pitch) or
# kappa + psi (pitch -> yaw). R_yaw / R_pitch: amplitudes (rad); omega: rad/s (the sign
# sets the direction of travel); delta: offset (rad).
# Parameters were picked by a sweep on flat ground T1 (speeds: README "Joint control and gaits").
cpg:
  a: 20.0     # 1/s, amplitude convergence gain of eq. 1 (time constant 2/a = 0.1 s)
  mu: 1.0     # coupling of eq. 2; with mu = 1 the phase lag between channels equals theta
gaits:
  sidewinding:
    description: yaw wave with a quarter-period pitch wave; the body lifts and sets down in place, moving sideways
    R_yaw: 0.9
    R_pitch: 0.4
    kappa: 0.5
    psi: 1.5708
    omega: 5.0
    delta: 0.0
  lateral_rolling:
    description: the body holds a C arc that rotates about its own axis, rolling sideways
    R_yaw: 0.2
    R_pitch: 0.2
    kappa: 0.0
    psi: 1.5708
    omega: 5.0
    delta: 0.0
  helical_rolling:
    description: a rotating helix along the body, rolling sideways like a screw
    R_yaw: 0.5
    R_pitch: 0.5
    kappa: 0.35
    psi: 1.5708
    omega: 5.0
    delta: 0.0
  tumbling:
    description: neighbouring pitch joints nearly in phase (2 kappa = 6 rad), so the body arches into a hump that flips over, with a small yaw sway
    R_yaw: 0.15
    R_pitch: 0.9
    kappa: 3.0
    psi: 0.0
    omega: 5.0
    delta: 0.0
    travel: axial       # it moves along the body axis, not sideways (policy_registry.SteeredPreset)
