#include <cmath>
#include <limits>

#include <teleop/core/sender_clock.hpp>

namespace teleop::core {

std::int64_t SenderClock::index_of(double receive_s) const noexcept {
  return static_cast<std::int64_t>(std::floor(receive_s / bucket_s_));
}

double SenderClock::to_receiver(double sender_stamp_s, double receive_s) const noexcept {
  if (!std::isfinite(sender_stamp_s) || !std::isfinite(receive_s)) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  const std::int64_t now = index_of(receive_s);
  double offset_s = receive_s - sender_stamp_s;  // nothing seen: the sample defines it
  bool any = false;
  for (const Bucket& b : buckets_) {
    if (!b.used || b.index > now || now - b.index >= static_cast<std::int64_t>(kBuckets)) continue;
    offset_s = any ? std::min(offset_s, b.fastest_s) : b.fastest_s;
    any = true;
  }
  return sender_stamp_s + offset_s;
}

void SenderClock::observe(double sender_stamp_s, double receive_s) noexcept {
  if (!std::isfinite(sender_stamp_s) || !std::isfinite(receive_s)) return;
  future_run_ = 0;
  const std::int64_t now = index_of(receive_s);
  Bucket& b = buckets_[static_cast<std::size_t>(now % static_cast<std::int64_t>(kBuckets))];
  const double delivery_s = receive_s - sender_stamp_s;
  if (!b.used || b.index != now) {
    b = Bucket{now, delivery_s, true};
  } else {
    b.fastest_s = std::min(b.fastest_s, delivery_s);
  }
}

bool SenderClock::refused_future(double sender_stamp_s, double receive_s) noexcept {
  if (++future_run_ < kRebaseRun) return false;
  reset();
  observe(sender_stamp_s, receive_s);
  return true;
}

void SenderClock::reset() noexcept {
  buckets_.fill(Bucket{});
  future_run_ = 0;
}

}  // namespace teleop::core
