#pragma once
// URDF → the closed-form kinematic model, with the check that the robot has the structure the
// analytic IK needs (dental paper Sec. III-B): joint 1 vertical through the base origin,
// joints 2 and 3 parallel and perpendicular to it, the arm plane holding every offset, and the
// wrist axes 4–6 meeting in one point O6 (4 along the forearm, 5 across it, 6 along 4 at zero).
// Every length comes from the file. urdfdom stays inside teleop_model.

#include <string>

#include <teleop/core/kinematic_model.hpp>
#include <teleop/model/urdf_error.hpp>

namespace teleop::model {

inline constexpr const char* kBaseLink = "base_link";    ///< chain root
inline constexpr const char* kToolLink = "tool0";        ///< drill tip
inline constexpr const char* kSensorLink = "ft_sensor";  ///< ATI mini45 frame
/// Straightness/intersection tolerance of the structure check [m, and unitless for directions].
inline constexpr double kStructureTolerance = 1e-9;

/// Loads and checks the URDF. Throws UrdfError naming the file, the joint and the property.
[[nodiscard]] core::KinematicModel load_urdf(const std::string& path);

}  // namespace teleop::model
