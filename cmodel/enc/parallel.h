// Deterministic fork-join parallelism for the encoder: the work items are independent and each
// writes only its own results, so the output does not depend on the number of threads or on the
// order in which the items run.
#pragma once

#include <cstdint>
#include <functional>

namespace famc {

// The number of threads to use for `requested`: itself, or for 0 every hardware thread (at least 1).
uint32_t resolve_threads(uint32_t requested);

// Runs body(i) once for every i in [0, count), on up to `threads` threads (std::thread; the calling
// thread is one of them), and returns when all have finished. Items are handed out in increasing
// order. If some body throws, no further item is started and the exception of the smallest failing
// i is rethrown (every smaller item has run by then: it is the exception a sequential loop throws). Precondition: body(i) and body(j) touch disjoint data for i != j.
void parallel_for(uint32_t count, uint32_t threads, const std::function<void(uint32_t)>& body);

}  // namespace famc
