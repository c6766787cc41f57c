// OpenBLAS's threads: one, with its idle workers stopped (featherfold's parallelism is its own thread pool).
#pragma once

namespace ff {

/// Sets OpenBLAS to one thread and stops its idle worker threads, once per process, unless OPENBLAS_NUM_THREADS,
/// GOTO_NUM_THREADS or OMP_NUM_THREADS is set (the user's choice is kept). The first LAPACK solve calls it;
/// programs call it at start-up (app/one_blas_thread.cpp), since OpenBLAS starts its workers when it loads and an
/// idle worker spins in sched_yield for about 0.1 s of CPU before it sleeps. Does nothing without LAPACK.
void use_one_blas_thread();

}  // namespace ff
