// Counts heap allocations of the whole test executable (malloc and friends
// are interposed in alloc_counter.cpp; operator new goes through malloc).
#pragma once

namespace navd::test {

/// Starts counting from zero.
void start_counting_allocations();
/// Stops counting; returns the allocations since start_counting_allocations().
long stop_counting_allocations();

}  // namespace navd::test
