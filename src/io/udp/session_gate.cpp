#include <algorithm>

#include <teleop/io/udp/session_gate.hpp>

namespace teleop::io::udp {

bool SessionGate::retired(std::uint32_t session) const noexcept {
  const auto end =
      retired_.begin() + static_cast<std::ptrdiff_t>(std::min(retired_count_, retired_.size()));
  return std::find(retired_.begin(), end, session) != end;
}

SessionVerdict SessionGate::judge(std::uint32_t session, double receive_s) noexcept {
  if (taken_ > 0 && session == session_) {
    heard_s_ = receive_s;
    return SessionVerdict::kInForce;
  }
  if (taken_ > 0 && retired(session)) return SessionVerdict::kRetired;
  if (taken_ > 0 && receive_s - heard_s_ < takeover_s_) return SessionVerdict::kOther;
  if (taken_ > 0) retired_[retired_count_++ % retired_.size()] = session_;
  ++taken_;
  session_ = session;
  heard_s_ = receive_s;
  return SessionVerdict::kTakeover;
}

}  // namespace teleop::io::udp
