#pragma once
// Allocation probe for test binaries that link allocation_probe.cpp (it replaces the global
// operator new): counts the allocations made on a thread while that thread has armed the probe.
// Other threads and unarmed code are not counted, so gtest's own allocations do not interfere.

#include <atomic>
#include <cstdint>

namespace teleop::test {

inline std::atomic<std::uint64_t> g_armed_allocations{0};   ///< allocations seen while armed
inline thread_local bool t_allocation_probe_armed = false;  ///< armed on the calling thread

/// Arms the probe on the calling thread for its lifetime and counts from zero.
class ScopedAllocationProbe {
 public:
  ScopedAllocationProbe() noexcept { t_allocation_probe_armed = true; }
  ~ScopedAllocationProbe() { t_allocation_probe_armed = false; }
  ScopedAllocationProbe(const ScopedAllocationProbe&) = delete;
  ScopedAllocationProbe& operator=(const ScopedAllocationProbe&) = delete;
  ScopedAllocationProbe(ScopedAllocationProbe&&) = delete;
  ScopedAllocationProbe& operator=(ScopedAllocationProbe&&) = delete;
};

}  // namespace teleop::test
