#pragma once
// Incremental master → slave mapping (dental paper, Fig. 3; as in the dVRK):
//   P′ = P′₀ + s_p·R_reg·(P − P₀),   R′ = (R_reg·ΔR_s·R_regᵀ)·R′₀,   ΔR = R·R₀ᵀ,
// ΔR_s the master's rotation since the anchor with its rotation vector scaled by s_r. The anchors
// (P₀, R₀ on the master, P′₀, R′₀ on the slave) are taken on enable, on a clutch release, on a
// change of scale and on a new sender session (MasterSample::session), so none of them makes the
// slave jump. While the master is not enabled (its
// deadman released) or clutched the target holds. Then a per-tick step limit and a
// workspace box bound the target X_s.

#include <cstdint>

#include <teleop/core/master_source.hpp>

namespace teleop::core {

struct MappingParams {
  double scale_position{1.0};  ///< s_p: slave displacement per master displacement
  double scale_rotation{1.0};  ///< s_r: slave rotation angle per master rotation angle
  /// R_reg: orientation of the master's frame in base_link.
  Eigen::Matrix3d registration{Eigen::Matrix3d::Identity()};
  double max_translation_step_m{0.002};  ///< largest target move in one tick [m]
  double max_rotation_step_rad{0.02};    ///< largest target rotation in one tick [rad]
  Eigen::Vector3d workspace_min_m{Eigen::Vector3d::Constant(-1.0)};  ///< box low corner, base [m]
  Eigen::Vector3d workspace_max_m{Eigen::Vector3d::Constant(1.0)};   ///< box high corner, base [m]
};

/// Bit flags: what the mapping did this tick (several may be set).
enum MappingFlag : std::uint8_t {
  kMappingFollowing = 1U << 0U,         ///< the target follows the master
  kMappingClutched = 1U << 1U,          ///< clutch pressed: the target holds
  kMappingReanchored = 1U << 2U,        ///< the anchors were taken this tick
  kMappingStepLimited = 1U << 3U,       ///< the step limit shortened the move
  kMappingWorkspaceLimited = 1U << 4U,  ///< the box clamped the target
  kMappingDisabled = 1U << 5U,          ///< the master's or the operator's enable is off: holds
  /// Set by the controller, not the mapping: the joints' step toward the target was shortened to
  /// what the velocity and step guards allow (the target is further than a tick away).
  kMappingJointSpeedLimited = 1U << 6U,
};

struct MappingInput {
  MasterSample master{};  ///< X_m (a valid sample)
  bool engaged{false};    ///< following; its rising edge re-anchors
};

struct MappingOutput {
  Eigen::Isometry3d base_T_target{Eigen::Isometry3d::Identity()};  ///< X_s in base_link
  std::uint8_t flags{0};                                           ///< MappingFlag bits
};

class MasterSlaveMapping {
 public:
  explicit MasterSlaveMapping(MappingParams params) noexcept;

  /// Holds the target at a slave pose (start-up, or after a hold) and re-anchors on the next
  /// engaged tick.
  void reset(const Eigen::Isometry3d& base_T_target) noexcept;
  /// Changes s_p and s_r; re-anchors on the next tick so the slave does not jump.
  void set_scale(double scale_position, double scale_rotation) noexcept;

  void update(const MappingInput& input, MappingOutput& output) noexcept;

  [[nodiscard]] const MappingParams& params() const noexcept { return params_; }
  [[nodiscard]] const Eigen::Isometry3d& target() const noexcept { return target_; }

 private:
  void anchor(const MasterSample& master) noexcept;

  MappingParams params_;
  Eigen::Isometry3d target_{Eigen::Isometry3d::Identity()};  // last X_s
  Eigen::Isometry3d master_anchor_{Eigen::Isometry3d::Identity()};
  Eigen::Isometry3d slave_anchor_{Eigen::Isometry3d::Identity()};
  bool anchored_{false};
  std::uint32_t anchored_session_{0};  // the master's session the anchors were taken in
};

}  // namespace teleop::core
