// Quadtree_mesher_2: the whole pipeline of the paper on a Polygonal_domain_2:
// balanced quadtree (sections 3-4), case-by-case triangulation of every
// in-domain leaf (section 5), assembly into one conforming mesh with shared
// exact vertices, and the exact check of the result. The leaves are
// triangulated on all cores (Mesher_options::threads) with the same mesh for
// any number of threads; progress goes to an optional Mesher_visitor.
//
// This header is the interface: the options, the constructor (which builds
// the quadtree and runs the pipeline) and the accessors. The machinery is in
// internal/mesh/: run_mesher.h (leaves, fallbacks, statistics, check),
// assemble_mesh.h (the leaf loop and chunk assembly), mesh_statistics.h.
#ifndef NONOBTUSE_QUADTREE_MESHER_2_H
#define NONOBTUSE_QUADTREE_MESHER_2_H

#include <nonobtuse/Errors.h>
#include <nonobtuse/Exact_mesh_2.h>
#include <nonobtuse/Mesher_visitor.h>
#include <nonobtuse/Polygonal_domain_2.h>
#include <nonobtuse/Quadtree_2.h>
#include <nonobtuse/internal/adapt/refine_to_size.h>
#include <nonobtuse/internal/mesh/leaf_chunk.h>
#include <nonobtuse/internal/mesh/mesh_statistics.h>
#include <nonobtuse/internal/mesh/vertex_origin_in_leaf.h>

#include <algorithm>
#include <chrono>
#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <unordered_set>
#include <vector>

namespace nonobtuse {

struct Mesher_options {
  /// Check every leaf's triangles as they are emitted and the whole mesh at the end.
  bool verify = true;
  /// Safety net: a leaf whose construction fails the check is deepened and the
  /// mesh rebuilt, at most this many times; then the run fails naming the leaf.
  int max_fallbacks = 8;
  /// Size bound on top of the base level (nonobtuse-mesh --max-size): when
  /// positive, every in-domain leaf is split until its side is at most this
  /// (world units), balance restored (internal/adapt/refine_to_size.h).
  Rational max_size = 0;
  /// Threads for the per-leaf work; 0 = one per hardware thread. The mesh is
  /// the same, byte for byte, for every value.
  int threads = 0;
  /// Told of stages, progress and fallbacks (Mesher_visitor.h); not owned.
  Mesher_visitor* visitor = nullptr;
  /// How large a quadtree the run may build (leaves, memory budget); refused
  /// before building from the estimate, and during the build and the size
  /// refinement by a leaf count (Leaf_limit_error). Default: half of physical memory.
  Resource_limits limits;
  /// Convenience: when set and `visitor` is not, a Progress_printer on this
  /// stream (a line per stage of a second or more, leaves every few seconds;
  /// nothing for small domains). nonobtuse-mesh passes std::cerr.
  std::ostream* progress = nullptr;
  /// Keep the quadtree once the mesh is built, for quadtree(). When false it
  /// is freed as soon as the leaves are triangulated (the last stage that
  /// reads it), so the whole-mesh check and the statistics peak without it:
  /// on p2t_debug2 the tree is 675 MB of a 2 GB peak. quadtree() must not be
  /// called then; quadtree_statistics() still answers. nonobtuse-mesh turns
  /// it off unless it draws the leaves (--svg).
  bool keep_quadtree = true;
  /// When set, called once with the final quadtree (after the leaves are
  /// triangulated, before it is freed when keep_quadtree is false), from the
  /// constructing thread: what a caller reads of the tree besides its
  /// statistics (nonobtuse-mesh's two-edge leaves for --stats).
  std::function<void(const Quadtree_2&)> quadtree_done;
};

/// `Traits` is a model of QuadtreeMeshTraits_2 (doc/concepts.md): any CGAL
/// kernel with exact constructions. The algorithm itself works on the integer
/// grid and exact rationals; the traits give the point type of the domain it
/// reads and of the triangulations it fills.
template <class Traits = CGAL::Epeck>
class Quadtree_mesher_2 {
 public:
  using Geom_traits = Traits;

  /// The domain must outlive the mesher.
  explicit Quadtree_mesher_2(const Polygonal_domain_2<Traits>& domain, const Mesher_options& opt = {})
      : frame_(domain.frame()), rings_(domain.rational_rings()), opt_(opt) {
    internal::assert_exact_kernel<Traits>();
    std::unique_ptr<Progress_printer> printer;
    if (!opt_.visitor && opt_.progress) printer = std::make_unique<Progress_printer>(*opt_.progress);
    visitor_ = opt_.visitor ? opt_.visitor : printer ? printer.get() : &silent_;
    visitor_->stage_begin(Mesher_stage::quadtree);
    const auto t0 = std::chrono::steady_clock::now();
    // The size bound's level enters the estimate: refuse before building anything.
    const int size_level = opt_.max_size > 0 ? internal::level_for_size(frame_, opt_.max_size) : 0;
    internal::check_size_level(size_level, domain.options().max_depth);  // a size no depth reaches: say so first
    estimate_ = internal::estimate_quadtree_size(domain.grid(), std::min(size_level, max_supported_depth));
    internal::refuse_if_above_limit(estimate_, opt_.limits);
    qt_ = std::make_unique<Quadtree_2>(domain, opt_.limits, opt_.threads);
    if (opt_.max_size > 0) internal::refine_tree_to_level(*qt_, size_level);
    stats_.quadtree_ms = ms_since(t0);
    visitor_->stage_end(Mesher_stage::quadtree, stats_.quadtree_ms,
                        std::to_string(qt_->statistics().leaves) + " leaves");
    run();
    visitor_ = &silent_;  // the printer dies here; the visitor is only used while constructing
  }

  /// The balanced quadtree the mesh was built from; only with Mesher_options::keep_quadtree.
  const Quadtree_2& quadtree() const {
    if (!qt_) throw Error("Quadtree_mesher_2::quadtree(): the tree was freed (Mesher_options::keep_quadtree is false)");
    return *qt_;
  }
  /// The quadtree's statistics, also when the tree itself was freed.
  const Quadtree_statistics& quadtree_statistics() const { return qt_ ? qt_->statistics() : quadtree_statistics_; }
  const Exact_mesh_2& mesh() const { return mesh_; }
  const Mesh_statistics& statistics() const { return stats_; }
  /// The quadtree's size as estimated before building (size bound included).
  const Quadtree_size_estimate& size_estimate() const { return estimate_; }
  /// The domain's rings in exact world coordinates (outer CCW, holes CW).
  const std::vector<std::vector<Rational_point>>& rings() const { return rings_; }

 private:
  static double ms_since(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
  }

  // The pipeline after the quadtree: leaves, fallbacks, statistics, check
  // (internal/mesh/run_mesher.h).
  void run();
  // The check and the statistics at the same time (threads > 1, verify on).
  void check_beside_statistics(unsigned threads);

  struct Leaf_failure : Error {
    Leaf_failure(const std::string& w, std::int32_t n) : Error(w), leaf(n) {}
    std::int32_t leaf;
  };

  /// Leaves per chunk: large enough that a chunk's bookkeeping is noise,
  /// small enough that two threads stay balanced on 10^4 leaves.
  static constexpr std::size_t chunk_leaves = 1024;

  // Section 5 on every in-domain leaf, in parallel chunks, and the ordered
  // merge (internal/mesh/assemble_mesh.h).
  void triangulate();
  bool fill_chunk(internal::Leaf_chunk& c, const std::vector<std::int32_t>& leaf_list, std::size_t b,
                  std::size_t e) const;
  // The statistics of the finished mesh: the writers' doubles, angle classes
  // decided exactly, the angle range (internal/mesh/mesh_statistics.h).
  void compute_statistics() {
    stats_.max_depth = quadtree_statistics().max_depth;
    internal::compute_mesh_statistics(mesh_, stats_, internal::resolve_threads(opt_.threads));
  }

  /// Origin of a vertex emitted by leaf q, before priorities (internal/mesh/vertex_origin_in_leaf.h).
  template <class P>
  Vertex_origin::Kind origin_in_leaf(const Quad_node& q, const P& p) const {
    return internal::origin_in_leaf(*qt_, input_vertices_, q, p);
  }

  Grid_frame frame_;
  std::vector<std::vector<Rational_point>> rings_;
  std::unordered_set<Grid_point, Grid_point_hash> input_vertices_;
  Mesher_options opt_;
  Mesher_visitor silent_;
  Mesher_visitor* visitor_ = &silent_;
  std::unique_ptr<Quadtree_2> qt_;
  Quadtree_statistics quadtree_statistics_;  ///< kept when the tree is freed (keep_quadtree false)
  Exact_mesh_2 mesh_;
  Mesh_statistics stats_;
  Quadtree_size_estimate estimate_;
};

/// Class template argument deduction: Quadtree_mesher_2 m(domain).
template <class K>
Quadtree_mesher_2(const Polygonal_domain_2<K>&, const Mesher_options& = {}) -> Quadtree_mesher_2<K>;

}  // namespace nonobtuse

// The member functions' definitions: machinery, one file per idea.
#include <nonobtuse/internal/mesh/assemble_mesh.h>
#include <nonobtuse/internal/mesh/run_mesher.h>

#endif
