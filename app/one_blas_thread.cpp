// Sets OpenBLAS to one thread and stops its idle workers as a featherfold program starts (core/blas_threads.hpp).
//
// OpenBLAS starts one worker thread per further core when it loads, and an idle worker spins in sched_yield for
// about 0.1 s of CPU before it sleeps: in every process, whether or not it solves anything with LAPACK
// (docs/VALIDATION.md, "One BLAS thread from the start"). An executable's own static initialisers run after those
// of its shared libraries (OpenBLAS's included), so this one finds the workers started and stops them at once,
// rather than at the first LAPACK solve. Linked into the programs only (featherfold_program in CMakeLists.txt);
// the library and the Python module call it at their first LAPACK solve.
#include "core/blas_threads.hpp"

namespace {

[[maybe_unused]] const bool one_blas_thread = (ff::use_one_blas_thread(), true);

}  // namespace
