// Quadtree_mesher_2's driving after the quadtree: triangulate every leaf
// (assemble_mesh.h), deepen a failing leaf and start again (the safety
// net, at most Mesher_options::max_fallbacks times), then the exact check
// of the whole mesh (check_mesh.h) and the statistics (mesh_statistics.h),
// at the same time on more than one thread, each stage told to the
// visitor; the quadtree is freed before the check unless the caller keeps
// it (Mesher_options::keep_quadtree).
// The class first, outside the guard: included on its own, this file then
// comes back through Quadtree_mesher_2.h's list of definitions.
#include <nonobtuse/Quadtree_mesher_2.h>
#ifndef NONOBTUSE_INTERNAL_MESH_RUN_MESHER_H
#define NONOBTUSE_INTERNAL_MESH_RUN_MESHER_H

#include <nonobtuse/Errors.h>
#include <nonobtuse/internal/mesh/check_mesh.h>
#include <nonobtuse/internal/mesh/parallel_chunks.h>
#include <nonobtuse/internal/mesh/rounding.h>

#include <chrono>
#include <string>

namespace nonobtuse {
namespace internal {

/// Test seam (test/test_parallel.cpp): when set, called on the assembled
/// mesh before the whole-mesh check, so that a test can make the check
/// fail. Null in every program; set only while no mesher runs on another
/// thread.
inline void (*tamper_mesh_for_tests)(Exact_mesh_2&) = nullptr;

/// The whole-mesh check as the mesher runs it: without per-vertex doubles
/// (grid triangles are decided in integers), so that the check's peak is a
/// few bytes a triangle above the mesh.
inline Mesh_check_result check_without_doubles(const Exact_mesh_2& mesh,
                                               const std::vector<std::vector<Rational_point>>& rings, unsigned threads) {
  return check_mesh(mesh, rings, Vertex_doubles(), threads);
}

}  // namespace internal

template <class Traits>
void Quadtree_mesher_2<Traits>::run() {
  for (int attempt = 0;; ++attempt) {
    try {
      triangulate();
      break;
    } catch (const Leaf_failure& f) {
      if (attempt >= opt_.max_fallbacks)
        throw Error(std::string(f.what()) + " (after " + std::to_string(attempt) + " fallback deepenings)");
      ++stats_.fallbacks;
      visitor_->fallback(f.what());
      qt_->refine_leaf(f.leaf);
    }
  }
  // No stage after the leaves reads the tree (the fallbacks above were the
  // last to change it), nor the input vertices' set.
  if (opt_.quadtree_done) opt_.quadtree_done(*qt_);
  if (!opt_.keep_quadtree) {
    quadtree_statistics_ = qt_->statistics();
    qt_.reset();
    decltype(input_vertices_)().swap(input_vertices_);
    internal::release_free_memory();
  }
  const unsigned threads = internal::resolve_threads(opt_.threads);
  if (internal::tamper_mesh_for_tests) internal::tamper_mesh_for_tests(mesh_);
  const auto t = std::chrono::steady_clock::now();
  if (opt_.verify && threads > 1) {
    check_beside_statistics(threads);
  } else {
    // One thread (or no check): the check before the statistics. It needs no doubles, so
    // the writers' doubles (16 bytes a vertex, kept with the mesh) are not
    // live beside its own arrays; on p2t_debug2 that was the run's peak.
    if (opt_.verify) {
      visitor_->stage_begin(Mesher_stage::verify);
      const auto tv = std::chrono::steady_clock::now();
      const Mesh_check_result r = internal::check_without_doubles(mesh_, rings_, threads);
      stats_.verify_ms = ms_since(tv);
      visitor_->stage_end(Mesher_stage::verify, stats_.verify_ms, "mesh checked exactly");
      if (!r.ok) throw Error("mesh check failed: " + r.why);
      // Its arrays are freed now, but pages of them that the heap keeps
      // would stay resident under the statistics' peak.
      internal::release_free_memory();
    }
    visitor_->stage_begin(Mesher_stage::statistics);
    const auto ts = std::chrono::steady_clock::now();
    compute_statistics();
    stats_.statistics_ms = ms_since(ts);
    visitor_->stage_end(Mesher_stage::statistics, stats_.statistics_ms, "statistics and doubles for the writers");
  }
  stats_.verify_and_statistics_ms = ms_since(t);
}

// The check and the statistics at the same time, as the two tasks of one
// call of the task runner: their own parallel phases share its helper
// threads (parallel_chunks.h), so on 2 cores the two stages take about
// their summed CPU time over 2 instead of the sum of two poorly scaling
// walls. Neither writes what the other reads: the check reads the mesh's
// vertices and triangles and the rings, the statistics read those and
// write the writers' doubles and the statistics. A mesh that fails the
// check throws the check's error, as one thread does; what the statistics
// made of it is discarded. They only read triangles whose vertex indices
// exist (the check fails on any other, and the statistics skip such a mesh).
template <class Traits>
void Quadtree_mesher_2<Traits>::check_beside_statistics(unsigned threads) {
  visitor_->stage_begin(Mesher_stage::verify);
  visitor_->stage_begin(Mesher_stage::statistics);
  Mesh_check_result r;
  const std::size_t stopped = internal::run_tasks(
      2, 2,
      [&](std::size_t task) {
        const auto t = std::chrono::steady_clock::now();
        if (task == 0) {
          r = internal::check_without_doubles(mesh_, rings_, threads);
          stats_.verify_ms = ms_since(t);
          return r.ok;
        }
        const std::size_t nv = mesh_.vertices.size();
        for (const auto& f : mesh_.triangles)
          for (const std::uint32_t v : f)
            if (v >= nv) return false;  // the check fails too, and its error is the one thrown
        compute_statistics();
        stats_.statistics_ms = ms_since(t);
        return true;
      },
      [](std::size_t) {});
  visitor_->stage_end(Mesher_stage::verify, stats_.verify_ms, "mesh checked exactly");
  if (stopped == 0) {
    visitor_->stage_end(Mesher_stage::statistics, stats_.statistics_ms, "not used: the mesh check failed");
    throw Error("mesh check failed: " + r.why);
  }
  if (stopped == 1) throw Error("internal: a triangle names a vertex the mesh lacks, and the mesh check passed");
  visitor_->stage_end(Mesher_stage::statistics, stats_.statistics_ms, "statistics and doubles for the writers");
  internal::release_free_memory();
}

}  // namespace nonobtuse

#endif
