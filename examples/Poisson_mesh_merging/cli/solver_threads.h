// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Process-wide settings of the solvers' own threads, for `poisson_mesh_merge` and the benchmarks:
// the merge runs its own threads (`--threads`), and the BLAS's and OpenMP's threads only compete
// with them. A program that calls the library can do the same (the manual's "Performance").

#ifndef PMM_CLI_SOLVER_THREADS_H
#define PMM_CLI_SOLVER_THREADS_H

#include <dlfcn.h>
#include <unistd.h>

#include <cstdlib>

namespace pmm_cli {

// OpenBLAS's worker threads spin (sched_yield) between calls, while the merge runs its own
// threads (`--threads`) and CHOLMOD's supernodes here are small: the BLAS threads only take the
// cores from them (benchmark/README.md: 5 to 17% of a small merge, 70 to 60 s at 126K region
// vertices). So unless OPENBLAS_NUM_THREADS is set, the BLAS runs on the calling thread. Looked
// up with dlsym: without OpenBLAS (another BLAS, or no SuiteSparse) nothing is done.
inline void use_single_threaded_blas()
{
  if(std::getenv("OPENBLAS_NUM_THREADS")) return;
  using Set_num_threads = void (*)(int);
  if(void* f = dlsym(RTLD_DEFAULT, "openblas_set_num_threads")) reinterpret_cast<Set_num_threads>(f)(1);
}

// CHOLMOD (SuiteSparse 5) runs parts of its supernodal factorisation and solves in OpenMP
// regions of a fixed number of threads, while the merge already keeps both cores busy with its
// own: the extra threads only oversubscribe them (126K-vertex region: 41.4 s, 40.0 s with one
// OpenMP thread, the merged mesh identical). Only the OMP_THREAD_LIMIT variable bounds such
// regions, and libgomp reads it when it is loaded, before main: so unless it is set, the program
// runs itself again with it set to 1 (Linux; where that fails, it goes on as it is).
inline void limit_openmp_threads(char** argv)
{
#ifdef __linux__
  if(std::getenv("OMP_THREAD_LIMIT") || setenv("OMP_THREAD_LIMIT", "1", 1) != 0) return;
  execv("/proc/self/exe", argv);
  unsetenv("OMP_THREAD_LIMIT"); // exec failed: as before
#else
  (void)argv;
#endif
}

} // namespace pmm_cli

#endif // PMM_CLI_SOLVER_THREADS_H
