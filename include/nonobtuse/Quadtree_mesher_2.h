// Quadtree_mesher_2: the whole pipeline of the paper on a Polygonal_domain_2:
// balanced quadtree (sections 3-4), case-by-case triangulation of every
// in-domain leaf (section 5), assembly into one conforming mesh with shared
// exact vertices, and the exact check of the result. The leaves are
// triangulated on all cores (Mesher_options::threads) with the same mesh for
// any number of threads; progress goes to an optional Mesher_visitor.
#ifndef NONOBTUSE_QUADTREE_MESHER_2_H
#define NONOBTUSE_QUADTREE_MESHER_2_H

#include <nonobtuse/Errors.h>
#include <nonobtuse/Exact_mesh_2.h>
#include <nonobtuse/Mesher_visitor.h>
#include <nonobtuse/Polygonal_domain_2.h>
#include <nonobtuse/Quadtree_2.h>
#include <nonobtuse/internal/adapt/refine_to_size.h>
#include <nonobtuse/internal/cases/leaf_dispatch.h>
#include <nonobtuse/internal/mesh/check_mesh.h>
#include <nonobtuse/internal/mesh/classify_mesh_triangle.h>
#include <nonobtuse/internal/mesh/leaf_chunk.h>
#include <nonobtuse/internal/mesh/mesh_statistics.h>
#include <nonobtuse/internal/mesh/parallel_chunks.h>
#include <nonobtuse/internal/mesh/round_to_doubles.h>
#include <nonobtuse/internal/mesh/vertex_origin_in_leaf.h>
#include <nonobtuse/internal/mesh/rounding.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <map>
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
    qt_ = std::make_unique<Quadtree_2>(domain, opt_.limits);
    if (opt_.max_size > 0) internal::refine_tree_to_level(*qt_, size_level);
    stats_.quadtree_ms = ms_since(t0);
    visitor_->stage_end(Mesher_stage::quadtree, stats_.quadtree_ms, std::to_string(qt_->statistics().leaves) + " leaves");
    run();
    visitor_ = &silent_;  // the printer dies here; the visitor is only used while constructing
  }

  const Quadtree_2& quadtree() const { return *qt_; }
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

  void run() {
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
    {
      visitor_->stage_begin(Mesher_stage::statistics);
      const auto t = std::chrono::steady_clock::now();
      compute_statistics();
      stats_.statistics_ms = ms_since(t);
      visitor_->stage_end(Mesher_stage::statistics, stats_.statistics_ms, "statistics and doubles for the writers");
    }
    if (opt_.verify) {
      visitor_->stage_begin(Mesher_stage::verify);
      const auto t = std::chrono::steady_clock::now();
      // Without per-vertex doubles: grid triangles are decided in integers,
      // and the check's peak is a few bytes a triangle above the mesh.
      const Mesh_check_result r = check_mesh(mesh_, rings_, internal::Vertex_doubles());
      stats_.verify_ms += ms_since(t);
      visitor_->stage_end(Mesher_stage::verify, stats_.verify_ms, "mesh checked exactly");
      if (!r.ok) throw Error("mesh check failed: " + r.why);
    }
  }

  struct Leaf_failure : Error {
    Leaf_failure(const std::string& w, std::int32_t n) : Error(w), leaf(n) {}
    std::int32_t leaf;
  };

  /// Leaves per chunk: large enough that a chunk's bookkeeping is noise,
  /// small enough that two threads stay balanced on 10^4 leaves.
  static constexpr std::size_t chunk_leaves = 1024;

  /// Section 5 on every in-domain leaf, in parallel chunks of consecutive
  /// leaves (leaf_chunk.h), then the ordered merge. The quadtree is only
  /// read here; a failing leaf stops its chunk, and the lowest failing leaf
  /// (the one a sequential loop meets first) is deepened by run().
  void triangulate() {
    mesh_ = Exact_mesh_2();
    // The grid frame: vertices on the 62-bit grid are stored as grid points.
    mesh_.vertices = Mesh_vertices(frame_.x0(), frame_.y0(), frame_.side_exponent() - grid_bits);
    stats_.cases.clear();
    if (input_vertices_.empty())
      for (const Grid_ring& r : qt_->domain().rings) input_vertices_.insert(r.points.begin(), r.points.end());
    const std::vector<std::int32_t> leaf_list = qt_->leaves();
    const std::size_t leaves = leaf_list.size(), chunks = (leaves + chunk_leaves - 1) / chunk_leaves;
    std::vector<internal::Leaf_chunk> out(chunks);
    const unsigned threads = internal::resolve_threads(opt_.threads);
    stats_.threads = threads;

    // The constructing thread merges finished chunks, in order, between its
    // own chunks: a chunk's buffers are freed soon after it is done, so the
    // chunks never hold a second copy of the whole mesh.
    std::unique_ptr<std::atomic<bool>[]> ready(new std::atomic<bool>[chunks]);
    for (std::size_t i = 0; i < chunks; ++i) ready[i].store(false);
    auto merger = std::make_unique<internal::Chunk_merger>(mesh_, stats_.cases, leaves);
    // Room for more than the shared domains need (1.3-1.4 vertices, 2.4
    // triangles a leaf): a vector that outgrows its capacity holds the old
    // and the new array at once, and one shrunk at the end is copied, while
    // capacity never written to is never resident (a large block is fresh
    // mapped memory). So reserve generously and keep what was not used.
    internal::release_free_memory();
    mesh_.vertices.reserve(leaves + leaves / 2);
    mesh_.vertex_origin.reserve(leaves + leaves / 2);
    mesh_.triangles.reserve(3 * leaves);
    mesh_.triangle_case.reserve(3 * leaves);
    mesh_.triangle_level.reserve(3 * leaves);
    std::size_t merged = 0;
    double merge_ms = 0;
    auto merge_ready = [&](bool all) {
      const auto t = std::chrono::steady_clock::now();
      while (merged < chunks && (all || ready[merged].load(std::memory_order_acquire)) && !out[merged].failed)
        merger->merge(out[merged++]);
      merge_ms += ms_since(t);
    };

    visitor_->stage_begin(Mesher_stage::triangulate);
    const auto t0 = std::chrono::steady_clock::now();
    const std::size_t stopped = internal::run_tasks(
        chunks, threads,
        [&](std::size_t i) {
          const std::size_t b = i * chunk_leaves, e = std::min(leaves, b + chunk_leaves);
          const bool ok = fill_chunk(out[i], leaf_list, b, e);
          ready[i].store(true, std::memory_order_release);
          return ok;
        },
        [&](std::size_t done) {
          merge_ready(false);
          visitor_->leaves_done(std::min(leaves, done * chunk_leaves), leaves);
        });
    const double phase_ms = ms_since(t0);
    if (stopped < chunks) {
      stats_.triangulate_ms = phase_ms;
      visitor_->stage_end(Mesher_stage::triangulate, phase_ms, "stopped at a failing leaf");
      throw Leaf_failure(out[stopped].failure, out[stopped].failed_leaf);
    }
    // Triangulate: the per-leaf phase less the merging the constructing
    // thread did meanwhile; assemble: all merging. They add up to wall time.
    stats_.triangulate_ms = phase_ms - merge_ms;
    visitor_->stage_end(Mesher_stage::triangulate, stats_.triangulate_ms,
                        std::to_string(leaves) + " leaves on " + std::to_string(threads) + " thread(s)");

    visitor_->stage_begin(Mesher_stage::assemble);
    merge_ready(true);
    const auto t1 = std::chrono::steady_clock::now();
    merger.reset();
    std::vector<internal::Leaf_chunk>().swap(out);
    internal::release_free_memory();
    // Unused capacity is not resident (see the reserve above): shrink only
    // what outgrew the reserve and doubled, where half may be unused and
    // the copy is the smaller cost.
    auto shrink = [](auto& v) {
      if (v.capacity() > v.size() + v.size() / 2) v.shrink_to_fit();
    };
    shrink(mesh_.vertices);
    shrink(mesh_.vertex_origin);
    shrink(mesh_.triangles);
    shrink(mesh_.triangle_case);
    shrink(mesh_.triangle_level);
    stats_.assemble_ms = merge_ms + ms_since(t1);
    visitor_->stage_end(Mesher_stage::assemble, stats_.assemble_ms,
                        std::to_string(mesh_.triangles.size()) + " triangles");
  }

  /// Leaves [b, e) of the leaf list into chunk c; false if a leaf failed.
  bool fill_chunk(internal::Leaf_chunk& c, const std::vector<std::int32_t>& leaf_list, std::size_t b,
                  std::size_t e) const {
    internal::Leaf_chunk_builder out(c, 2 * (e - b));
    // Interior leaves: the case index of each of the 16 patterns, looked up once.
    std::array<std::uint16_t, 16> pattern_case{};
    std::array<bool, 16> pattern_seen{};
    std::vector<std::array<Grid_point, 3>> grid_triangles;
    for (std::size_t k = b; k < e; ++k) {
      const std::int32_t n = leaf_list[k];
      const Quad_node& q = qt_->node(n);
      if (!q.in_domain()) continue;
      try {
        if (q.cls == Quad_class::interior) {
          // Integer path (leaf_dispatch.h): the pattern was checked once in its frame.
          grid_triangles.clear();
          const unsigned mask = internal::cases::interior_midpoint_mask(*qt_, n);
          const internal::cases::Interior_pattern& pat =
              internal::cases::triangulate_interior_leaf_on_grid(*qt_, n, mask, grid_triangles);
          if (!pattern_seen[mask]) pattern_seen[mask] = true, pattern_case[mask] = out.case_of_leaf(pat.name);
          else ++c.case_leaves[pattern_case[mask]];
          const std::uint16_t ci = pattern_case[mask];
          for (const auto& t : grid_triangles) {
            std::array<std::uint32_t, 3> f{};
            for (std::size_t i = 0; i < 3; ++i) f[i] = out.vertex(t[i], origin_in_leaf(q, t[i]), ci);
            out.triangle(f, ci, q.cell.level);
          }
          continue;
        }
        const auto lt = internal::cases::triangulate_leaf_in_case_numbers(*qt_, n, opt_.verify);
        const std::uint16_t ci = out.case_of_leaf(lt.case_name);
        for (const auto& t : lt.triangles) {
          std::array<std::uint32_t, 3> f{};
          for (std::size_t i = 0; i < 3; ++i) f[i] = out.vertex(t.v[i], origin_in_leaf(q, t.v[i]), ci);
          out.triangle(f, ci, q.cell.level);
        }
      } catch (const Error& err) {
        c.failed = true;
        c.failed_leaf = n;
        c.failure = err.what();
        return false;
      }
    }
    return true;
  }

  void compute_statistics() {
    stats_.max_depth = qt_->statistics().max_depth;
    internal::compute_mesh_statistics(mesh_, stats_);  // internal/mesh/mesh_statistics.h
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
  Exact_mesh_2 mesh_;
  Mesh_statistics stats_;
  Quadtree_size_estimate estimate_;
};

/// Class template argument deduction: Quadtree_mesher_2 m(domain).
template <class K>
Quadtree_mesher_2(const Polygonal_domain_2<K>&, const Mesher_options& = {}) -> Quadtree_mesher_2<K>;

}  // namespace nonobtuse

#endif
