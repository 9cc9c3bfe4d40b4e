#pragma once
// Which sender session the UDP master listens to. The first session heard is in force; a
// datagram of another one is refused (other_session) while the session in force has been heard
// within takeover_s, so two senders at once never take turns: the first keeps the arm. Once the
// session in force has been silent that long (a sender that restarted picks a new id) the next
// new session takes over, and the one before is retired: its datagrams, late or from a sender
// still running, are refused (old_session) from then on, so a session never comes back.
// takeover_s is at least the master watchdog's timeout, so the arm already holds (master_stale)
// when a new session takes over, and the mapping re-anchors on its first sample (MasterSample::
// session), as after a clutch press: a new sender never moves the slave by where it starts.

#include <array>
#include <cstdint>

namespace teleop::io::udp {

enum class SessionVerdict : std::uint8_t {
  kInForce,   ///< the session in force
  kTakeover,  ///< a new session, now in force (the first one, or after takeover_s of silence)
  kOther,     ///< another session while the one in force is live: refused
  kRetired,   ///< a session that was in force before: refused
};

class SessionGate {
 public:
  /// Retired sessions remembered (a sender restarted this often in one run is refused anyway
  /// while it overlaps, and its oldest ids are forgotten).
  static constexpr std::size_t kRetiredKept = 16;

  explicit SessionGate(double takeover_s) noexcept : takeover_s_(takeover_s) {}

  /// Judges a well-formed datagram of session received at receive_s; a datagram of the session
  /// in force (or of one taking over) counts as hearing it.
  SessionVerdict judge(std::uint32_t session, double receive_s) noexcept;

  [[nodiscard]] std::uint64_t sessions() const noexcept { return taken_; }  ///< taken so far
  [[nodiscard]] std::uint32_t in_force() const noexcept { return session_; }

 private:
  [[nodiscard]] bool retired(std::uint32_t session) const noexcept;

  double takeover_s_;
  std::uint64_t taken_{0};
  std::uint32_t session_{0};
  double heard_s_{0.0};
  std::array<std::uint32_t, kRetiredKept> retired_{};
  std::size_t retired_count_{0};
};

}  // namespace teleop::io::udp
