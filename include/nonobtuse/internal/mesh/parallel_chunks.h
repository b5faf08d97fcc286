// Runs numbered tasks on a few std::threads (the calling thread is one of
// them), for the mesher's per-leaf work: the quadtree is read-only then, and
// each task writes only its own chunk buffer, so the tasks need no locks.
//
// Why the standard library and not TBB (which CGAL's Parallel_tag code
// uses): the work is one flat loop over independent chunks with an ordered
// merge afterwards; an atomic counter balances it as well as a work-stealing
// scheduler would, and the package stays header-only with no new dependency.
//
// Threads: the helpers are kept in one pool for the whole process (started
// on first use, grown to the largest number asked for) instead of started
// and joined per call: a run calls the runner a dozen times and more (every
// sweep of the rounding, every stage of the check), and a thread start and
// join costs about 0.3 ms on an idle VM, more under load. A call that
// finds the pool busy (another thread's run) starts its own threads, as
// before. A helper joins a call only while tasks are left; once the calling
// thread has run out of tasks it waits only for the helpers that joined,
// not for one that has not been scheduled yet.
//
// Determinism: tasks may run in any order on any thread; whoever merges
// their buffers does so in task order, so nothing of the schedule shows in
// the result. A task may stop the run (a leaf failed); the lowest stopping
// task is the one a sequential loop stops at, and only its exception, if it
// threw, is rethrown: even the error a run reports does not depend on timing.
#ifndef NONOBTUSE_INTERNAL_MESH_PARALLEL_CHUNKS_H
#define NONOBTUSE_INTERNAL_MESH_PARALLEL_CHUNKS_H

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

// (after a standard header: they define __GLIBC__)
#if defined(__GLIBC__)
#include <malloc.h>
#endif
#if defined(__unix__)
#include <unistd.h>
#endif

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

namespace parallel_chunks_detail {

/// The helper threads run_tasks shares (see the top of this file). One job
/// at a time: `job` is the loop of the call that holds the pool, open to
/// helpers until that call has run out of tasks.
class Helper_pool {
 public:
  /// The process's pool. Never destroyed: helpers sleep on a condition
  /// variable until the process ends (joining them from a static
  /// destructor would hang in a forked child, which has none of them; a
  /// child gets a pool of its own instead).
  static Helper_pool& instance() {
    static std::mutex guard;
    static Helper_pool* pool = nullptr;
    std::lock_guard<std::mutex> lock(guard);
    if (pool == nullptr || pool->owner_ != process_id()) pool = new Helper_pool;
    return *pool;
  }

  /// Makes `job` available to up to `helpers` pool threads; false if the
  /// pool is running another call's job (the caller then starts threads).
  bool open(const std::function<void()>* job, unsigned helpers) {
    std::unique_lock<std::mutex> lock(m_);
    if (job_ != nullptr || busy_ != 0) return false;
    while (started_ < helpers) {
      try {
        std::thread([this] { serve(); }).detach();
        ++started_;
      } catch (...) {
        break;  // no more threads to be had: the ones there and the caller do the work
      }
    }
    job_ = job;
    wanted_ = helpers;
    lock.unlock();
    wake_.notify_all();
    return true;
  }

  /// No helper joins the job any more; returns once those that joined have left it.
  void close() {
    std::unique_lock<std::mutex> lock(m_);
    job_ = nullptr;
    left_.wait(lock, [&] { return busy_ == 0; });
  }

 private:
  static long process_id() {
#if defined(__unix__)
    return long(getpid());
#else
    return 0;
#endif
  }

  void serve() {
    std::unique_lock<std::mutex> lock(m_);
    for (;;) {
      wake_.wait(lock, [&] { return job_ != nullptr && wanted_ > 0; });
      const std::function<void()>* job = job_;
      --wanted_, ++busy_;
      lock.unlock();
      (*job)();  // (the loop catches the tasks' exceptions)
      lock.lock();
      if (--busy_ == 0) left_.notify_all();
    }
  }

  std::mutex m_;
  std::condition_variable wake_, left_;
  unsigned started_ = 0;                         // helpers started (detached)
  const std::function<void()>* job_ = nullptr;  // the open job, or none
  unsigned wanted_ = 0;                          // helpers the open job may still take
  unsigned busy_ = 0;                            // helpers inside a job
  long owner_ = process_id();
};

}  // namespace parallel_chunks_detail

/// Calls work(i) once for every i in [0, tasks) on `threads` threads.
/// work(i) returns false to say "stop": tasks above i are then skipped (those
/// already running finish), tasks below i still run. After each task it
/// completes, the calling thread runs on_progress(tasks done so far), and
/// once more when all are done if its last call did not count them all (the
/// helpers ran the last tasks, or every task): the last call counts every
/// completed task. After all completed: the lowest task that stopped
/// (returned false or threw) is the one a sequential loop would have
/// stopped at; if it threw, its exception is rethrown, and returned
/// otherwise (tasks, if none stopped).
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
  std::size_t reported = 0;  // the count of the caller's last on_progress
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
      if (caller) {
        on_progress(d);
        reported = d;
      }
    }
  };
  threads = unsigned(std::min<std::size_t>(std::max(1u, threads), std::max<std::size_t>(tasks, 1)));
  if (threads > 1) {
    const std::function<void()> helper_loop = [&] { loop(false); };
    parallel_chunks_detail::Helper_pool& pool = parallel_chunks_detail::Helper_pool::instance();
    if (pool.open(&helper_loop, threads - 1)) {
      struct Close {  // (also when on_progress throws: the helpers use this frame)
        parallel_chunks_detail::Helper_pool& pool;
        ~Close() { pool.close(); }
      } close{pool};
      loop(true);
    } else {
      std::vector<std::thread> own;
      own.reserve(threads - 1);
      try {
        for (unsigned t = 1; t < threads; ++t) own.emplace_back(loop, false);
      } catch (...) {
        // No more threads to be had: the ones started and this one do the work.
      }
      loop(true);
      for (std::thread& t : own) t.join();
    }
  } else {
    loop(true);
  }
  if (done.load() != reported) on_progress(done.load());
  const std::size_t s = stop.load();
  if (s < tasks && errors[s]) std::rethrow_exception(errors[s]);
  return s;
}

}  // namespace internal
}  // namespace nonobtuse

#endif
