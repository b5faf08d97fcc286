// Runs numbered tasks on a few std::threads (the calling thread is one of
// them), for the mesher's per-leaf work: the quadtree is read-only then, and
// each task writes only its own chunk buffer, so the tasks need no locks.
//
// Why the standard library and not TBB (which CGAL's Parallel_tag code
// uses): the work is one flat loop over independent chunks with an ordered
// merge afterwards; an atomic counter balances it as well as a work-stealing
// scheduler would, and the package stays header-only with no new dependency.
//
// Determinism: tasks may run in any order on any thread; whoever merges
// their buffers does so in task order, so nothing of the schedule shows in
// the result. A task may stop the run (a leaf failed); the lowest stopping
// task is the one a sequential loop stops at, and only its exception, if it
// threw, is rethrown: even the error a run reports does not depend on timing.
#ifndef NONOBTUSE_INTERNAL_MESH_PARALLEL_CHUNKS_H
#define NONOBTUSE_INTERNAL_MESH_PARALLEL_CHUNKS_H

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <thread>
#include <vector>

namespace nonobtuse {
namespace internal {

/// Gives the pages of freed heap memory back to the system (glibc; a no-op
/// elsewhere). The leaf loop frees millions of small temporaries between the
/// mesh's own allocations; without this they stay resident and add to the
/// peak of the stages after it.
inline void release_free_memory() {
#if defined(__GLIBC__)
  malloc_trim(0);
#endif
}

/// 0 = one thread per hardware thread (at least 1).
inline unsigned resolve_threads(int requested) {
  if (requested > 0) return unsigned(requested);
  const unsigned h = std::thread::hardware_concurrency();
  return h == 0 ? 1u : h;
}

/// Calls work(i) once for every i in [0, tasks) on `threads` threads.
/// work(i) returns false to say "stop": tasks above i are then skipped (those
/// already running finish), tasks below i still run. After each task it
/// completes, the calling thread runs on_progress(tasks done so far).
/// After all joined: the lowest task that stopped (returned false or threw)
/// is the one a sequential loop would have stopped at; if it threw, its
/// exception is rethrown, and returned otherwise (tasks, if none stopped).
/// Every task below it completed.
template <class Work, class Progress>
std::size_t run_tasks(std::size_t tasks, unsigned threads, Work&& work, Progress&& on_progress) {
  std::atomic<std::size_t> next{0}, done{0}, stop{tasks};
  std::vector<std::exception_ptr> errors(tasks);
  auto lower_stop = [&](std::size_t i) {
    std::size_t s = stop.load();
    while (i < s && !stop.compare_exchange_weak(s, i)) {
    }
  };
  auto loop = [&](bool caller) {
    for (;;) {
      const std::size_t i = next.fetch_add(1);
      if (i >= tasks) return;
      if (i > stop.load()) continue;  // a lower task asked to stop: this one is not needed
      bool go_on = true;
      try {
        go_on = work(i);
      } catch (...) {
        errors[i] = std::current_exception();
        go_on = false;
      }
      if (!go_on) lower_stop(i);
      const std::size_t d = done.fetch_add(1) + 1;
      if (caller) on_progress(d);
    }
  };
  threads = unsigned(std::min<std::size_t>(std::max(1u, threads), std::max<std::size_t>(tasks, 1)));
  std::vector<std::thread> pool;
  pool.reserve(threads - 1);
  try {
    for (unsigned t = 1; t < threads; ++t) pool.emplace_back(loop, false);
  } catch (...) {
    // No more threads to be had: the ones started and this one do the work.
  }
  loop(true);
  for (std::thread& t : pool) t.join();
  const std::size_t s = stop.load();
  if (s < tasks && errors[s]) std::rethrow_exception(errors[s]);
  return s;
}

}  // namespace internal
}  // namespace nonobtuse

#endif
