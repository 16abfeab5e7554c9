// Counts heap allocations, per thread: malloc and friends are interposed in
// alloc_counter.cpp for the whole test executable (operator new goes through
// malloc), or, under AddressSanitizer and ThreadSanitizer, counted by the
// sanitizer's allocation hook.
#pragma once

namespace navd::test {

/// Starts counting the calling thread's allocations from zero.
void start_counting_allocations();
/// Stops counting on the calling thread; returns its allocations since
/// start_counting_allocations().
long stop_counting_allocations();

}  // namespace navd::test
