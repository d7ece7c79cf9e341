#pragma once
// Counts every heap allocation the process makes while counting is on: malloc, calloc, realloc, the aligned
// allocators and therefore operator new, which libstdc++ builds on malloc. Linking allocation_counter.cpp into a
// test binary interposes glibc's allocator, so nothing (Eigen, the standard library, our code) escapes the count.

#include <cstddef>

namespace leash::test {

void start_counting_allocations();
/// Stops counting and returns how many allocations happened since start_counting_allocations().
std::size_t stop_counting_allocations();

}  // namespace leash::test
