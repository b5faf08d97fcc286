// Quadtree_mesher_2's driving after the quadtree: triangulate every leaf
// (assemble_mesh.h), deepen a failing leaf and start again (the safety
// net, at most Mesher_options::max_fallbacks times), then the exact check
// of the whole mesh (check_mesh.h) and the statistics (mesh_statistics.h),
// each stage told to the visitor; the quadtree is freed before the check
// unless the caller keeps it (Mesher_options::keep_quadtree).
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
  // The check before the statistics: it needs no doubles, so the writers'
  // doubles (16 bytes a vertex, kept with the mesh) are not live beside its
  // own arrays; on p2t_debug2 that was the run's peak.
  if (opt_.verify) {
    visitor_->stage_begin(Mesher_stage::verify);
    const auto t = std::chrono::steady_clock::now();
    // Without per-vertex doubles: grid triangles are decided in integers,
    // and the check's peak is a few bytes a triangle above the mesh.
    const Mesh_check_result r = check_mesh(mesh_, rings_, internal::Vertex_doubles(), internal::resolve_threads(opt_.threads));
    stats_.verify_ms += ms_since(t);
    visitor_->stage_end(Mesher_stage::verify, stats_.verify_ms, "mesh checked exactly");
    if (!r.ok) throw Error("mesh check failed: " + r.why);
    // Its arrays are freed now, but pages of them that the heap keeps
    // would stay resident under the statistics' peak.
    internal::release_free_memory();
  }
  {
    visitor_->stage_begin(Mesher_stage::statistics);
    const auto t = std::chrono::steady_clock::now();
    compute_statistics();
    stats_.statistics_ms = ms_since(t);
    visitor_->stage_end(Mesher_stage::statistics, stats_.statistics_ms, "statistics and doubles for the writers");
  }
}

}  // namespace nonobtuse

#endif
