# Fig. 7(a): tracking-5mm-comp with position-based impedance (Eq. 9-10), M = 0.0008258,
# D = 1, K = 1 in the paper's units (N, mm, s). The linear encoder pushes back along +z; X_f
# yields to it. Stable; the summary's compliance section reports displacement per force and the
# phase-II slope (Fig. 7(e-f)).
#   teleopd --config config/experiments/impedance-d1-k1.yaml --fast --summary-json s.json

loop:
  rate_hz: 1000
  duration_s: 63.0              # five cycles of 4π s and a little

robot:
  urdf: ../../urdf/dental_asymmetric.urdf

transmission:
  ratio: [2.0, 2.0, 2.0, 2.0, 2.0, 2.0]   # motor pulley half the joint pulley's radius

controller:
  # Every joint mid-range, the wrist tilted to a third of joint 5's upper limit: the tool above
  # the encoder, pressing down.
  home_q_rad: [0.0, 0.0, 0.0, 0.0, 0.6981317007977318, 0.0]
  max_joint_step_rad: 0.01
  # A finite normal profile, so the reversal boost can act; 2 rad/s rather than the tracking
  # runs' 0.3: at 0.3 rad/s the motors' speed limit turns the unstable D = 0.1, K = 0.1 run into
  # a slow limit cycle (22 mm peak to peak) that the oscillation detector does not catch
  # (docs/compensation.md). At 2 rad/s the boost changes these runs' figures by < 1 %.
  profile_velocity_rad_s: 2.0
  autostart: true

reference:
  waveform: sine
  amplitude_m: 0.005
  angular_frequency_rad_s: 0.5
  axis: [0.0, 0.0, -1.0]        # down into the encoder

compensation:
  mode: static
  axes:                         # Table II's axis only: X_s >= 0 is down, into the encoder
    z: {enabled: true, sign: -1}
    x: {enabled: false}
    y: {enabled: false}
  amplitude_m: 0.005

# The paper's M = 0.0008258, D and K are in N, mm and s: in SI M = 0.8258 kg (the arm's mass),
# D [N·s/m] = 1000·D_paper, K [N/m] = 1000·K_paper. Compliant along the encoder's axis only.
impedance:
  enabled: true
  axes: [0, 0, 1, 0, 0, 0]
  mass: [0.8258, 0.8258, 0.8258, 0.8258, 0.8258, 0.8258]
  damping: [1000, 1000, 1000, 1000, 1000, 1000]
  max_displacement_m: 0.02      # above d01-k01's quasi-static F/K, so the bound does not set X_f
  stiffness: [1000, 1000, 1000, 1000, 1000, 1000]

hardware:
  motors:
    driver: sim
    sim:
      time_constant_s: 0.01     # DYNAMIXEL position loop (unused: the loop below is velocity)
      max_velocity_rad_s: 4.8   # XM430-W350 at 12 V
  ft:
    driver: sim
  plant:
    max_acceleration_rad_s2: 80.0
    motor_loop:
      # Fig. 3 of the dental paper: the motors in velocity mode, velocity = gain·(γ − γ′), the
      # loop closed in Simulink over UDP. Gain and delay fitted to Fig. 7(a)-(d) together (the
      # window and the analysis: docs/plant.md, "The motor loop").
      mode: velocity
      velocity_gain_per_s: 2.0  # [1/s]
      delay_s: 0.375            # [s] read γ′, compute, write γ̇
    tendon:
      # The same cable pair on every joint, fitted with the encoder's spring to the dental
      # figures together: Fig. 6(a), (c), (d) and 7(a)-(f), the loops' shapes included (each
      # parameter's source and sensitivity: docs/plant.md, "Every parameter and its source").
      backlash_rad: [0.010, 0.010, 0.010, 0.010, 0.010, 0.010]  # with the loop's lag: Fig. 6(d)
      slope: [1.0, 1.0, 1.0, 1.0, 1.0, 1.0]
      stiffness_Nm_per_rad: [99.0, 99.0, 99.0, 99.0, 99.0, 99.0]
      load_play_rad_per_Nm: [0.129, 0.129, 0.129, 0.129, 0.129, 0.129]  # widens with |tau|
      narrow_play_share: [0.415, 0.415, 0.415, 0.415, 0.415, 0.415]  # behind the narrow play
      # Slack where neither tendon is taut: phase I's "insufficient pretension" (Sec. V-B).
      deadband_rad: [0.037, 0.037, 0.037, 0.037, 0.037, 0.037]
      friction_coefficient: [0.1, 0.1, 0.1, 0.1, 0.1, 0.1]
      reference_bend_angle_rad: [3.14159, 3.14159, 3.14159, 3.14159, 3.14159, 3.14159]
      friction_backlash_share: [0.8, 0.8, 0.8, 0.8, 0.8, 0.8]
      bend_angle_rad: [3.14159, 3.14159, 3.14159, 3.14159, 3.14159, 3.14159]
    environment:
      # KTR2-15mm: a spring-return plunger, which follows the tool back until its spring is
      # relaxed (preload / stiffness = 4 mm out from the contact zero) and stops there.
      kind: linear_encoder
      axis: [0.0, 0.0, -1.0]
      stiffness_N_per_m: 900.0  # the plunger's spring and its mount
      preload_N: 3.6            # the spring's force at the contact zero
    ft_sensor:
      seed: 1
      latency_s: 0.005          # a Net F/T's UDP stream drained to the newest record: a few ms
    tracking:
      enabled: true
      motion_threshold_m: 1.0e-5

log:
  path: ""
