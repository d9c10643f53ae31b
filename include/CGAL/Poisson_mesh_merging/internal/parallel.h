// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Poisson_mesh_merging contributors
//
// Independent jobs on several threads (std::thread: the jobs are a handful of large ones, the
// boundary candidates and the angles of the rotation search, so a task scheduler such as TBB
// brings nothing). Each job writes only its own result; the caller then reads the results in
// index order, so that the outcome is the sequential run's whatever the number of threads.

#ifndef CGAL_POISSON_MESH_MERGING_INTERNAL_PARALLEL_H
#define CGAL_POISSON_MESH_MERGING_INTERNAL_PARALLEL_H

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

namespace CGAL {
namespace Poisson_mesh_merging {
namespace internal {

/// the number of threads for `requested` (0: all hardware threads)
inline unsigned resolve_threads(unsigned requested)
{
  if(requested > 0) return requested;
  const unsigned n = std::thread::hardware_concurrency();
  return n > 0 ? n : 1;
}

/// runs `job(i)` once for every `i` in `[0, n)` on up to `threads` threads (the calling one
/// included) and returns, for each `i`, the exception it threw (null if none), for the caller to
/// handle in index order as a sequential loop would
template <typename Job>
std::vector<std::exception_ptr> run_jobs(std::size_t n, unsigned threads, const Job& job)
{
  std::vector<std::exception_ptr> errors(n);
  std::atomic<std::size_t> next(0);
  auto work = [&]() {
    for(std::size_t i; (i = next++) < n;) {
      try {
        job(i);
      } catch(...) {
        errors[i] = std::current_exception();
      }
    }
  };
  const std::size_t extra = (std::min)(std::size_t(resolve_threads(threads)), n) - (n > 0 ? 1 : 0);
  std::vector<std::thread> pool;
  pool.reserve(extra);
  for(std::size_t t = 0; t < extra; ++t) pool.emplace_back(work);
  work();
  for(std::thread& t : pool) t.join();
  return errors;
}

/// rethrows the first exception of `errors`, if any
inline void rethrow_first(const std::vector<std::exception_ptr>& errors)
{
  for(const std::exception_ptr& e : errors)
    if(e) std::rethrow_exception(e);
}

/// the default `progress` of `merge_meshes()`: `(step, done, total)`, ignored
struct No_progress
{
  void operator()(const char* /*step*/, std::size_t /*done*/, std::size_t /*total*/) const {}
};

/// a callable that forwards to `f` under a mutex (progress visitors called from several threads)
template <typename F>
class Serialized
{
public:
  explicit Serialized(F f) : m_f(f) {}
  template <typename... Args>
  void operator()(Args&&... args) const
  {
    std::lock_guard<std::mutex> lock(*m_mutex);
    m_f(std::forward<Args>(args)...);
  }

private:
  F m_f;
  std::shared_ptr<std::mutex> m_mutex = std::make_shared<std::mutex>();
};

} // namespace internal
} // namespace Poisson_mesh_merging
} // namespace CGAL

#endif // CGAL_POISSON_MESH_MERGING_INTERNAL_PARALLEL_H
