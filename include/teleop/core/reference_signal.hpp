#pragma once
// The built-in reference generator (dental paper, Sec. IV: sine, square, zigzag): a displacement
// along one axis of base_link, added to the home pose of the tool.

#include <teleop/core/types.hpp>

namespace teleop::core {

enum class Waveform {
  kHold,      ///< no motion: the home pose
  kSine,      ///< A·sin(ω·t)
  kSquare,    ///< A·sgn(sin(ω·t))
  kTriangle,  ///< the paper's zigzag: the same period as the sine, linear ramps
};

struct ReferenceParams {
  Waveform waveform{Waveform::kHold};                   ///< shape of the signal
  double amplitude_m{0.0};                              ///< peak displacement [m]
  double angular_frequency_rad_s{0.5};                  ///< ω [rad/s]
  double start_s{0.0};                                  ///< time the signal starts [s]
  Eigen::Vector3d base_axis{Eigen::Vector3d::UnitX()};  ///< unit direction in base_link
};

class ReferenceSignal {
 public:
  explicit ReferenceSignal(ReferenceParams params) noexcept;

  /// Displacement along the axis at time t [m]; zero before start_s.
  [[nodiscard]] double displacement_m(double time_s) const noexcept;
  [[nodiscard]] const ReferenceParams& params() const noexcept { return params_; }

 private:
  ReferenceParams params_;
};

}  // namespace teleop::core
