#include <algorithm>

#include <teleop/core/sequence_window.hpp>

namespace teleop::core {

SequenceOrder SequenceWindow::judge(std::uint32_t sequence) noexcept {
  if (!started_) return SequenceOrder::kNewer;
  const std::int32_t d = distance(sequence);
  if (d > 0) return SequenceOrder::kNewer;
  if (d == 0) return SequenceOrder::kDuplicate;
  // Before the stream's first number, or behind the window: nothing is known of it.
  if (d <= -kWindow || static_cast<std::int32_t>(sequence - first_) < 0) return SequenceOrder::kOld;
  bool& seen = received_[slot(sequence)];
  if (seen) return SequenceOrder::kDuplicate;
  seen = true;  // counted lost when the newest passed it: it came after all
  if (lost_ > 0) --lost_;
  ++reordered_;
  return SequenceOrder::kReordered;
}

void SequenceWindow::take(std::uint32_t sequence) noexcept {
  if (!started_) {
    received_.fill(false);
    beyond_marked_ = 0;
    received_[slot(sequence)] = true;
    started_ = true;
    first_ = sequence;
    newest_ = sequence;
    return;
  }
  const std::int32_t d = distance(sequence);
  if (d <= 0) return;
  // The skipped numbers still inside the ahead half have a mark; those beyond it have none.
  const std::int32_t known = std::min(d - 1, kWindow);
  std::uint64_t skipped = static_cast<std::uint64_t>(d - 1);
  for (std::int32_t i = 1; i <= known; ++i) {
    if (received_[slot(newest_ + static_cast<std::uint32_t>(i))]) --skipped;
  }
  // Marked numbers beyond the ahead half are only counted: once the newest has passed the
  // furthest of them, none was lost.
  if (beyond_marked_ > 0 && static_cast<std::int32_t>(sequence - beyond_newest_) >= 0) {
    skipped -= std::min(skipped, beyond_marked_);
    beyond_marked_ = 0;
  }
  lost_ += skipped;
  // The slots of numbers the window never covered (those entering the ahead half, and any
  // jumped past beyond it) start unreceived: from newest + 64 down, d of them at most.
  const std::int32_t fresh = std::min(d, static_cast<std::int32_t>(kSlots));
  for (std::int32_t i = 0; i < fresh; ++i) {
    received_[slot(sequence + static_cast<std::uint32_t>(kWindow - i))] = false;
  }
  received_[slot(sequence)] = true;
  newest_ = sequence;
}

void SequenceWindow::mark(std::uint32_t sequence) noexcept {
  const std::int32_t d = distance(sequence);
  if (!started_ || d <= 0) return;
  if (d <= kWindow) {
    received_[slot(sequence)] = true;
    return;
  }
  if (beyond_marked_ == 0 || static_cast<std::int32_t>(sequence - beyond_newest_) > 0) {
    beyond_newest_ = sequence;
  }
  ++beyond_marked_;
}

}  // namespace teleop::core
