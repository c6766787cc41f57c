// A heap-allocation counter for the tests: malloc, calloc and realloc of the test executable counted
// (glibc's own entry points do the work). Off under the address and thread sanitizers, which own malloc.
#pragma once

namespace ff::test_alloc {
/// Allocations so far (calls to malloc, calloc, realloc); 0 when not available.
long count();
/// False when the build replaces malloc itself (sanitizers): tests that need the count skip.
bool counting_available();
}  // namespace ff::test_alloc
