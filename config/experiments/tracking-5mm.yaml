# The dental paper's motion-tracking test (Sec. V-A, Fig. 6(a)): a 5 mm sine at 0.5 rad/s along
# the axis pressing the spring-loaded linear encoder, zero at first contact, no compensation and
# no impedance, on the simulated tendon-sheath plant. Five cycles (4π s each) then stop:
#   teleopd --config config/experiments/tracking-5mm.yaml --fast --summary-json s.json
# The summary's "tracking" section should read peak_error_m ≈ 4.18e-3 and
# reversal_dead_input_m ≈ 2.04e-3 (the paper's uncompensated figures). SI units throughout.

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
  profile_velocity_rad_s: 0.0   # the motors' highest; no hysteresis compensation either way
  autostart: true

reference:
  waveform: sine
  amplitude_m: 0.005
  angular_frequency_rad_s: 0.5
  axis: [0.0, 0.0, -1.0]        # down into the encoder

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
