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
// join costs about 0.3 ms on an idle VM, more under load. Calls made at the
// same time (the mesher's check and statistics, or two meshers) share the
// pool: each open call is a job in a queue, and an idle helper joins the
// oldest one that still has tasks and room (at most `threads` - 1 helpers a
// call): the mesher's check and statistics, two calls of 2 threads made
// from the two tasks of one such call, run on 2 threads, not 4 (two calls
// from two outside threads: those 2 and 1 helper). (A pool grown by an
// earlier call of more threads lends each call up to its own number, so
// calls inside calls may then run on more threads than asked.) A
// helper joins a call only while tasks are left; once the calling thread
// has run out of tasks it waits only for the helpers that joined, not for
// one that has not been scheduled yet, and while it waits it runs tasks of
// the calls those helpers' tasks opened (its call cannot end before them):
// so the thread that finished its half of two concurrent calls helps with
// the other half's parallel phases instead of sleeping. It runs no task of
// an unrelated call, so a call never waits behind another caller's work.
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

/// One call of run_tasks as the pool sees it, in the calling thread's frame
/// (it outlives every helper that joined: close() waits for them).
struct Job {
  const std::function<void()>* loop = nullptr;  // runs the call's tasks until none is left
  const Job* parent = nullptr;  // the call whose task opened this one (none: called from outside a task)
  unsigned wanted = 0;          // helpers that may still join
  unsigned busy = 0;            // helpers (and waiting callers) inside it
};

/// The helper threads run_tasks shares (see the top of this file): the
/// open calls in a queue, oldest first.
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

  /// The job whose tasks this thread is running (null outside any): the
  /// parent of the calls those tasks make.
  static const Job*& current() {
    static thread_local const Job* job = nullptr;
    return job;
  }

  /// Queues `job` for up to job.wanted helpers, starting pool threads up
  /// to that many.
  void open(Job& job) {
    std::unique_lock<std::mutex> lock(m_);
    while (started_ < job.wanted) {
      try {
        std::thread([this] { serve(); }).detach();
        ++started_;
      } catch (...) {
        break;  // no more threads to be had: the ones there and the callers do the work
      }
    }
    job.parent = current();
    open_.push_back(&job);
    lock.unlock();
    changed_.notify_all();
  }

  /// No helper joins `job` any more; returns once those that joined have
  /// left it, running meanwhile the open calls that their tasks opened.
  void close(Job& job) {
    std::unique_lock<std::mutex> lock(m_);
    open_.erase(std::find(open_.begin(), open_.end(), &job));
    while (job.busy != 0) {
      if (Job* j = first_open([&](const Job* o) { return descends_from(o, &job); })) run(*j, lock);
      else changed_.wait(lock);
    }
  }

  /// Pool threads started so far (they are never stopped).
  unsigned threads_started() {
    const std::lock_guard<std::mutex> lock(m_);
    return started_;
  }

 private:
  static long process_id() {
#if defined(__unix__)
    return long(getpid());
#else
    return 0;
#endif
  }

  static bool descends_from(const Job* j, const Job* ancestor) {
    for (j = j->parent; j != nullptr; j = j->parent)
      if (j == ancestor) return true;
    return false;
  }

  /// The oldest open job with room that `eligible` accepts (under m_).
  template <class Eligible>
  Job* first_open(Eligible&& eligible) const {
    for (Job* j : open_)
      if (j->wanted > 0 && eligible(j)) return j;
    return nullptr;
  }

  /// Runs `j`'s loop on this thread (m_ held on entry and on return).
  void run(Job& j, std::unique_lock<std::mutex>& lock) {
    --j.wanted, ++j.busy;
    lock.unlock();
    const Job* const outer = current();
    current() = &j;
    (*j.loop)();  // (the loop catches the tasks' exceptions)
    current() = outer;
    lock.lock();
    j.wanted = 0;  // its tasks have run out: nobody else need join
    if (--j.busy == 0) changed_.notify_all();
  }

  void serve() {
    std::unique_lock<std::mutex> lock(m_);
    for (;;) {
      Job* j = nullptr;
      changed_.wait(lock, [&] { return (j = first_open([](const Job*) { return true; })) != nullptr; });
      run(*j, lock);
    }
  }

  std::mutex m_;
  std::condition_variable changed_;  // a job opened, or the last helper left one
  unsigned started_ = 0;             // helpers started (detached)
  std::vector<Job*> open_;           // the open jobs, oldest first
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
    parallel_chunks_detail::Job job;
    job.loop = &helper_loop;
    job.wanted = threads - 1;
    pool.open(job);
    struct Close {  // (also when on_progress throws: the helpers use this frame)
      parallel_chunks_detail::Helper_pool& pool;
      parallel_chunks_detail::Job& job;
      const parallel_chunks_detail::Job* outer = parallel_chunks_detail::Helper_pool::current();
      ~Close() {
        parallel_chunks_detail::Helper_pool::current() = outer;
        pool.close(job);
      }
    } close{pool, job};
    parallel_chunks_detail::Helper_pool::current() = &job;  // calls from these tasks are the job's children
    loop(true);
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
