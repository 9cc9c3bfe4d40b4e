#pragma once
// The config sections of the control pipeline (master, mapping, compensation, wrench,
// impedance). Where a core parameter struct fits the YAML one to one it is visited directly, so
// its member initialisers stay the only defaults.

#include <array>
#include <string>
#include <vector>

#include <teleop/app/config/config_compensation.hpp>
#include <teleop/app/config/config_visitor.hpp>
#include <teleop/app/config/tick_options.hpp>
#include <teleop/core/controller.hpp>
#include <teleop/core/master_sample_check.hpp>
#include <teleop/io/udp/master_datagram.hpp>

namespace teleop::app {

enum class MasterSourceKind : std::uint8_t { kReference, kReplay, kUdp, kDds };

/// master: where X_m comes from, and what it drives.
struct MasterConfig {
  MasterSourceKind source{MasterSourceKind::kReference};  ///< reference | replay | udp | dds
  std::string replay_path;  ///< replay: CSV of timestamped master poses and buttons
  double max_age_s{core::MasterCheckParams{}.max_age_s};   ///< later than this is stale [s]
  std::string udp_address{"127.0.0.1"};                    ///< udp: IPv4 address to bind
  std::uint16_t udp_port{io::udp::kDefaultMasterPort};     ///< udp: UDP port
  core::MasterSpace space{core::MasterSpace::kCartesian};  ///< cartesian | joint
  int joint{1};  ///< joint space: the driven joint, 1 … 6 (the reference's value in rad)
  /// The slave follows only while the master's enable (deadman) button is pressed.
  bool require_enable{TickOptions{}.require_master_enable};
};

/// compensation: Eq. 8 per base axis with its own coefficient table, and the reversal boost.
struct CompensationConfig {
  core::CompensationMode mode{core::CompensationMode::kNone};  ///< none | static | adaptive | both
  core::StaticCompensationParams params;  ///< Eq. 8 (its axes are filled from `axes`)
  /// compensation.axes.x, .y, .z: each compensated or not, its sign and its table.
  std::array<CompensatedAxisConfig, core::kCompensatedAxes> axes{default_compensated_axes()};
  core::ReversalBoostParams reversal{.enabled = true};  ///< the hysteresis measure
  /// compensation.adaptive: the law. Its gain is not the paper's 15 but one that settles on the
  /// DYNAMIXELs as configured (10 ms, 80 rad/s²; core::adaptive_stability() and
  /// docs/servo-identification.md); the paper's experiments set k: 15 for the paper's motors.
  core::AdaptiveBacklashParams adaptive{.k = 2.0};
  /// The joints the law runs on (compensation.adaptive.joints).
  std::array<bool, kJointCount> adaptive_joints{true, true, true, true, true, true};
};

/// impedance: Eq. 9.
struct ImpedanceConfig {
  bool enabled{false};           ///< X_f from the wrench (else zero)
  core::ImpedanceParams params;  ///< M, D, K, bounds
};

void visit_master(ConfigVisitor& v, MasterConfig& c);
void visit_mapping(ConfigVisitor& v, core::MappingParams& c);
void visit_compensation(ConfigVisitor& v, CompensationConfig& c);
void visit_wrench(ConfigVisitor& v, core::WrenchFilterParams& c);
void visit_impedance(ConfigVisitor& v, ImpedanceConfig& c);

inline constexpr std::array<std::pair<const char*, MasterSourceKind>, 4> kMasterSourceNames{
    {{"reference", MasterSourceKind::kReference},
     {"replay", MasterSourceKind::kReplay},
     {"udp", MasterSourceKind::kUdp},
     {"dds", MasterSourceKind::kDds}}};
inline constexpr std::array<std::pair<const char*, core::MasterSpace>, 2> kMasterSpaceNames{
    {{"cartesian", core::MasterSpace::kCartesian}, {"joint", core::MasterSpace::kJoint}}};
inline constexpr std::array<std::pair<const char*, core::CompensationMode>, 4>
    kCompensationModeNames{{{"none", core::CompensationMode::kNone},
                            {"static", core::CompensationMode::kStatic},
                            {"adaptive", core::CompensationMode::kAdaptive},
                            {"both", core::CompensationMode::kBoth}}};
inline constexpr std::array<std::pair<const char*, core::AmplitudeSource>, 2> kAmplitudeSourceNames{
    {{"configured", core::AmplitudeSource::kConfigured},
     {"estimated", core::AmplitudeSource::kEstimated}}};

}  // namespace teleop::app
