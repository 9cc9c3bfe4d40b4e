// The global operator new of a test binary that uses allocation_probe.hpp.
#include "allocation_probe.hpp"

#include <cstdlib>
#include <new>

void* operator new(std::size_t size) {
  if (teleop::test::t_allocation_probe_armed) {
    teleop::test::g_armed_allocations.fetch_add(1, std::memory_order_relaxed);
  }
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) {
  return operator new(size);
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}
