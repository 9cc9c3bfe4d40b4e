#include <cmath>
#include <numbers>
#include <utility>

#include <teleop/core/reference_signal.hpp>

namespace teleop::core {

ReferenceSignal::ReferenceSignal(ReferenceParams params) noexcept : params_(std::move(params)) {}

double ReferenceSignal::displacement_m(double time_s) const noexcept {
  const double tau = time_s - params_.start_s;
  if (tau < 0.0) return 0.0;
  const double phase = params_.angular_frequency_rad_s * tau;
  const double a = params_.amplitude_m;
  switch (params_.waveform) {
    case Waveform::kHold:
      return 0.0;
    case Waveform::kSine:
      return a * std::sin(phase);
    case Waveform::kSquare: {
      // sin(0) = 0 would give a zero-length first step; the square starts high like the sine.
      const double s = std::sin(phase);
      return s < 0.0 ? -a : a;
    }
    case Waveform::kTriangle:
      // asin(sin(·)) is the triangle of the sine's period and phase, peaking where the sine does.
      return a * (2.0 / std::numbers::pi) * std::asin(std::sin(phase));
  }
  return 0.0;
}

}  // namespace teleop::core
