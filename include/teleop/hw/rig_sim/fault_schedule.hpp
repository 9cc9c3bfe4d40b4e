#pragma once
// Faults rig-sim injects, from the command line: `KIND[:key=value,...]`, each active from
// `at` for `for` seconds (or `count` times). Set-up parses (throws std::invalid_argument with
// the spec); the event loop only queries.

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace teleop::hw::rigsim {

enum class FaultKind : std::uint8_t {
  kDropReply,        ///< a motor does not answer
  kCorruptCrc,       ///< a motor's reply has a wrong CRC
  kLateReply,        ///< a motor answers `delay` seconds late
  kSilent,           ///< a motor (or all) answers nothing at all
  kHardwareError,    ///< a motor raises hardware error `bits` (and loses torque)
  kWrongModel,       ///< a motor answers ping with model `model`
  kDropRecord,       ///< an F/T record is not sent
  kDuplicateRecord,  ///< an F/T record is sent twice
  kReorderRecords,   ///< two F/T records are sent in swapped order
  kStatusBits,       ///< F/T records carry status `bits`
  kStopStreaming,    ///< the F/T box stops sending (and ignores start requests)
  kHandMove,         ///< a hand turns a torque-off motor's joint by `angle` over `for` seconds
  kFtReboot,         ///< the F/T box reboots: deaf and silent, then counts from 1, not streaming
  kSkipSequence,     ///< one F/T record carries a sequence 1,000,000 ahead
  kTorqueOff,        ///< a motor's Torque Enable is cleared behind the host's back
  kPowerCycle,       ///< a motor loses power and boots again (RAM at its defaults)
};

struct Fault {
  FaultKind kind{FaultKind::kDropReply};                    ///< what
  double at_s{0.0};                                         ///< from (rig time) [s]
  double until_s{std::numeric_limits<double>::infinity()};  ///< to [s]
  long remaining{1};                                        ///< times left to apply; < 0 unlimited
  int id{0};                                                ///< motor ID, 0 = every motor
  std::uint32_t bits{0};                                    ///< hardware error or status bits
  int model{0};                                             ///< wrong model number
  double delay_s{0.005};                                    ///< extra reply delay [s]
  double angle_rad{0.0};                                    ///< hand move, joint angle [rad]
  std::uint64_t applied{0};                                 ///< times it took effect
  std::string spec;                                         ///< as given
};

class FaultSchedule {
 public:
  /// Adds one `KIND[:key=value,...]`; throws std::invalid_argument naming what is wrong.
  void add(const std::string& spec);
  /// The fault of kind for motor id active at now_s, consuming one use; nullptr when none.
  Fault* take(FaultKind kind, int id, double now_s) noexcept;
  /// Whether one is active, without consuming it.
  [[nodiscard]] const Fault* peek(FaultKind kind, int id, double now_s) const noexcept;
  [[nodiscard]] const std::vector<Fault>& faults() const noexcept { return faults_; }

 private:
  std::vector<Fault> faults_;
};

[[nodiscard]] const char* to_string(FaultKind kind) noexcept;
/// The kinds and keys, for --help.
[[nodiscard]] const char* fault_help() noexcept;

}  // namespace teleop::hw::rigsim
