// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Process-wide settings of the solvers' own threads, for `poisson_mesh_merge` and the benchmarks:
// the merge runs its own threads (`--threads`), and the BLAS's and OpenMP's threads only compete
// with them; and of the allocator. A program that calls the library can do the same (the
// manual's "Performance").

#ifndef PMM_CLI_SOLVER_THREADS_H
#define PMM_CLI_SOLVER_THREADS_H

#include <dlfcn.h>
#include <unistd.h>
#ifdef __GLIBC__
#include <malloc.h>
#endif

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
// runs itself again with it set to 1 (Linux; where that fails, it goes on as it is). The run
// again also gets OPENBLAS_NUM_THREADS=1 unless it is set: OpenBLAS then starts no worker threads
// at all (`use_single_threaded_blas()` only stops using them; a small merge's system time 0.14 ->
// 0.05 s, its wall time unchanged). And GLIBC_TUNABLES=glibc.malloc.hugetlb=1 unless it is set:
// malloc asks for transparent huge pages (where they are given on request, as Debian's default
// "madvise" mode does), fewer page faults for the merge's large arrays: 24.8 to 22.4 s at 126K
// region vertices, 127.6 to 114.0 s at 501K, peak memory 4 to 6% higher. (The largest merges' CHOLMOD supernodes then sit at other addresses, and OpenBLAS's
// kernels round them differently: the 501K-vertex region's points move by up to 8e-7 of its
// size; the 126K one's merge is identical.)
// The second start costs about 10 ms of a small merge (horn_head of benchmark/README.md, 10 runs,
// 2026-12-24: 114 ms, against 102 to 107 ms with the three variables set by the caller; 110 to
// 116 ms without the huge pages, 130 ms without OPENBLAS_NUM_THREADS). It cannot be saved by
// setting the variables from the executable's preinit array, before the libraries' constructors
// read them: glibc's `environ` is still null there, and libc's own constructor then resets it to
// the environment the program was started with, so the variables are lost (such a build,
// starting once: 135 ms, as with none of them set); and the huge pages' tunable is read by the
// dynamic loader, before any code of the program runs. But the program can run itself again from
// there, with the variables in the environment it gives execve(): `poisson_mesh_merge` puts
// `limit_openmp_threads_before_libraries()` in its preinit array, and the first start then costs
// the loading only (`poisson_mesh_merge --help`, 20 runs: 16.8 ms against 20.8 ms, 11.9 ms with
// the variables set by the caller).
//
// The run again, from the environment `envp`: the three variables added unless set, in a static
// array (no malloc, so that it works before the libraries are initialised). Nothing is done when
// OMP_THREAD_LIMIT is set (by the caller, or in the run again) or the environment does not fit;
// if execve() fails, the program goes on with its environment unchanged.
inline void run_again_with_solver_variables(char** argv, char** envp)
{
#ifdef __linux__
  struct Setting { const char* assignment; bool present; };
  Setting settings[] = {{"OMP_THREAD_LIMIT=1", false},
                        {"OPENBLAS_NUM_THREADS=1", false},
                        {"GLIBC_TUNABLES=glibc.malloc.hugetlb=1", false}};
  // whether `entry` assigns the variable that `assignment` does (the names up to the '=')
  auto same_name = [](const char* entry, const char* assignment) {
    std::size_t i = 0;
    for(; assignment[i] != '='; ++i)
      if(entry[i] != assignment[i]) return false;
    return entry[i] == '=';
  };
  constexpr std::size_t capacity = 4096;
  static char* env[capacity];
  std::size_t n = 0;
  for(; envp && envp[n]; ++n) {
    if(n + 4 >= capacity) return;
    env[n] = envp[n];
    for(Setting& s : settings) s.present = s.present || same_name(envp[n], s.assignment);
  }
  if(settings[0].present) return;
  for(Setting& s : settings)
    if(!s.present) env[n++] = const_cast<char*>(s.assignment);
  env[n] = nullptr;
  execve("/proc/self/exe", argv, env);
#else
  (void)argv;
  (void)envp;
#endif
}

/// from main(): for a program without the preinit entry below (the benchmarks), or where it is
/// not run
inline void limit_openmp_threads(char** argv)
{
#ifdef __linux__
  run_again_with_solver_variables(argv, environ);
#else
  (void)argv;
#endif
}

/// for the executable's preinit array (glibc calls it with argc, argv and the environment, before
/// the shared libraries' constructors: OpenBLAS's, libgomp's)
inline void limit_openmp_threads_before_libraries(int, char** argv, char** envp)
{
  run_again_with_solver_variables(argv, envp);
}

// A merge allocates and frees arrays of tens of megabytes many times over (the rotation search's
// loop searches, the candidates' systems and factorisations): glibc's malloc gives each back to the
// kernel (munmap above its mmap threshold, a trim of the heap's top), and the next one is faulted
// in and zeroed page by page again (5.5 s of system time in a 27.6 s merge of a 126K-vertex
// region). Arrays up to 32 MB are taken from the heap instead, and 16 MB are kept at each heap's
// top. The padding was 256 MB (27.6 -> 24.7 s then, peak memory 1.28 -> 1.37 GB), but a worker
// thread's arena is made of heaps of at most 64 MB, and glibc shrinks or unmaps one only down to
// the padding: above 64 MB, the threads' heaps kept every page they had touched. scale_cli.sh's
// level-2 merge (126K-vertex region, 781K input vertices), runs interleaved on 2026-12-25, mean
// time and peak resident memory in 2^20 bytes: padding 256 MB 18.5 s, 1042 MB (six runs); 32 MB
// 18.9 s, 996 MB (three); 16 MB 18.9 s, 905 MB (six); 8 MB 19.2 s, 872 MB (six). Level 3: 86.7 s,
// 3571 MB with 256 MB; 85.6 s, 3570 MB with 16 MB (its large arrays are above the mmap threshold).
// Both levels' merged meshes are byte-identical with either padding, and two of peer_compare.sh's
// small pairs, horn_head and ear_sphere, take the same time within their spread (2 x 10 runs of
// each). Not done if the MALLOC_MMAP_THRESHOLD_ or MALLOC_TOP_PAD_ variable is set.
inline void keep_freed_memory()
{
#ifdef __GLIBC__
  if(std::getenv("MALLOC_MMAP_THRESHOLD_") || std::getenv("MALLOC_TOP_PAD_")) return;
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TOP_PAD, 16 << 20);
#endif
}

} // namespace pmm_cli

#endif // PMM_CLI_SOLVER_THREADS_H
