#pragma once
// The run the live and safety e2e tests share: the tool rests against the simulated linear
// encoder, pushed by its preload from the first tick; no tare, so that push (about 0.5 N) is the
// force and X_f ≈ F/K along z.

#include <string>

namespace teleop::e2e {

/// The config at loop rate `rate` [Hz] and stiffness `k` [N/m] on every axis.
inline std::string encoder_contact_yaml(const std::string& rate, const std::string& k) {
  return "loop:\n  rate_hz: " + rate +
         "\n  realtime: off\n"
         "robot:\n  urdf: " TELEOP_SOURCE_DIR
         "/urdf/dental_asymmetric.urdf\n"
         "controller:\n  home_q_rad: [0.0, 0.0, 0.0, 0.0, 0.6981317007977318, 0.0]\n"
         "reference:\n  waveform: hold\n  axis: [0.0, 0.0, -1.0]\n"
         "wrench:\n  tare_samples: 0\n"
         "impedance:\n  enabled: true\n  axes: [0, 0, 1, 0, 0, 0]\n"
         "  damping: [100, 100, 100, 100, 100, 100]\n  stiffness: [" +
         k + ", " + k + ", " + k + ", " + k + ", " + k + ", " + k +
         "]\n"
         "hardware:\n  motors:\n    driver: sim\n  ft:\n    driver: sim\n"
         "  plant:\n    environment:\n      kind: linear_encoder\n      axis: [0.0, 0.0, -1.0]\n"
         "      stiffness_N_per_m: 100.0\n      preload_N: 1.5\n";
}

}  // namespace teleop::e2e
