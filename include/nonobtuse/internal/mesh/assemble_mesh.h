// Quadtree_mesher_2's leaf loop and assembly (paper section 5): every
// in-domain leaf triangulated in parallel chunks of consecutive leaves
// (leaf_chunk.h, parallel_chunks.h), interior leaves on the integer path,
// the others through the case dispatch; the threads merge the finished
// chunks, in order where it matters, into one mesh with shared exact
// vertices (Chunk_merger, leaf_chunk.h).
// The class first, outside the guard: included on its own, this file then
// comes back through Quadtree_mesher_2.h's list of definitions.
#include <nonobtuse/Quadtree_mesher_2.h>
#ifndef NONOBTUSE_INTERNAL_MESH_ASSEMBLE_MESH_H
#define NONOBTUSE_INTERNAL_MESH_ASSEMBLE_MESH_H

#include <nonobtuse/internal/cases/leaf_dispatch.h>
#include <nonobtuse/internal/huge_pages.h>
#include <nonobtuse/internal/mesh/leaf_chunk.h>
#include <nonobtuse/internal/mesh/parallel_chunks.h>
#include <nonobtuse/internal/mesh/rounding.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace nonobtuse {

/// Section 5 on every in-domain leaf, in parallel chunks of consecutive
/// leaves (leaf_chunk.h), each merged as soon as the chunks before it are
/// (Chunk_merger: the ordered step, then the copy). The quadtree is only
/// read here; a failing leaf stops its chunk, and the lowest failing leaf
/// (the one a sequential loop meets first) is deepened by run().
template <class Traits>
void Quadtree_mesher_2<Traits>::triangulate() {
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

  // A thread that finishes a chunk merges the finished chunks that are next
  // in order (Chunk_merger: the ordered step under a lock, the copy after
  // it, beside the other threads): a chunk's buffers are freed soon after
  // it is done, so the chunks never hold a second copy of the whole mesh.
  std::unique_ptr<std::atomic<bool>[]> ready(new std::atomic<bool>[chunks]);
  for (std::size_t i = 0; i < chunks; ++i) ready[i].store(false);
  auto merger = std::make_unique<internal::Chunk_merger>(mesh_, stats_.cases, chunks);
  std::vector<Grid_point> first_cells(chunks);
  for (std::size_t i = 0; i < chunks; ++i) {
    const Cell c = qt_->node(leaf_list[i * chunk_leaves]).cell();
    first_cells[i] = {c.xmin(), c.ymin()};
  }
  const internal::Chunk_sharing sharing(std::move(first_cells));
  // Room for more than the shared domains need (1.3-1.4 vertices, 2.4
  // triangles a leaf): a vector that outgrows its capacity holds the old
  // and the new array at once, and one shrunk at the end is copied, while
  // capacity never written to is never resident (a large block is fresh
  // mapped memory). So reserve generously and keep what was not used.
  internal::release_free_memory();
  const std::size_t reserved_vertices = leaves + leaves / 2, reserved_triangles = 3 * leaves;
  mesh_.vertices.reserve(reserved_vertices);
  mesh_.vertex_origin.reserve(reserved_vertices);
  mesh_.triangles.reserve(reserved_triangles);
  mesh_.triangle_case.reserve(reserved_triangles);
  mesh_.triangle_level.reserve(reserved_triangles);
  internal::advise_huge_pages(mesh_.vertices.grid_slots(), mesh_.vertices.capacity() * sizeof(Grid_point));
  internal::advise_huge_pages(mesh_.vertex_origin.data(), mesh_.vertex_origin.capacity() * sizeof(Vertex_origin));
  internal::advise_huge_pages(mesh_.triangles.data(), mesh_.triangles.capacity() * sizeof(mesh_.triangles[0]));
  internal::advise_huge_pages(mesh_.triangle_case.data(), mesh_.triangle_case.capacity() * sizeof(std::uint16_t));
  internal::advise_huge_pages(mesh_.triangle_level.data(), mesh_.triangle_level.capacity());
  std::mutex merge_lock;
  std::size_t resolved = 0;  // chunks merged or being copied (under merge_lock)
  bool merge_broken = false;  // a resolve threw: the mesh is lost, merge no more
  std::vector<double> merge_ms_of(chunks, 0.0);
  auto merge_ready = [&] {
    for (;;) {
      const auto t = std::chrono::steady_clock::now();
      std::size_t k = 0;
      internal::Chunk_merger::Placement place;
      {
        const std::lock_guard<std::mutex> hold(merge_lock);
        if (merge_broken || resolved == chunks || !ready[resolved].load(std::memory_order_acquire) ||
            out[resolved].failed)
          return;
        k = resolved;
        try {
          place = merger->resolve(out[k], k);
        } catch (...) {
          merge_broken = true;
          throw;
        }
        ++resolved;
      }
      merger->copy(out[k], place);
      merge_ms_of[k] = ms_since(t);
    }
  };

  visitor_->stage_begin(Mesher_stage::triangulate);
  const auto t0 = std::chrono::steady_clock::now();
  const std::size_t stopped = internal::run_tasks(
      chunks, threads,
      [&](std::size_t i) {
        const std::size_t b = i * chunk_leaves, e = std::min(leaves, b + chunk_leaves);
        const bool ok = fill_chunk(out[i], leaf_list, b, e);
        if (ok) internal::mark_sharing(out[i], i, sharing);
        ready[i].store(true, std::memory_order_release);
        // Every thread that makes a chunk ready looks for the next one
        // after it, so the last chunk made ready is merged by someone.
        if (ok) merge_ready();
        return ok;
      },
      [&](std::size_t done) { visitor_->leaves_done(std::min(leaves, done * chunk_leaves), leaves); });
  const double phase_ms = ms_since(t0);
  if (stopped < chunks) {
    stats_.triangulate_ms = phase_ms;
    visitor_->stage_end(Mesher_stage::triangulate, phase_ms, "stopped at a failing leaf");
    throw Leaf_failure(out[stopped].failure, out[stopped].failed_leaf);
  }
  merge_ready();  // none is left (each task merges after making its chunk ready): certain now
  // Triangulate: the per-leaf phase less the merging's share of it (all
  // threads' merging time over the threads); assemble: that share and what
  // follows. They add up to wall time.
  double merge_ms = 0;
  for (const double m : merge_ms_of) merge_ms += m;
  merge_ms /= threads;
  stats_.triangulate_ms = phase_ms - merge_ms;
  visitor_->stage_end(Mesher_stage::triangulate, stats_.triangulate_ms,
                      std::to_string(leaves) + " leaves on " + std::to_string(threads) + " thread(s)");

  visitor_->stage_begin(Mesher_stage::assemble);
  const auto t1 = std::chrono::steady_clock::now();
  merger.reset();
  std::vector<internal::Leaf_chunk>().swap(out);
  internal::release_free_memory();
  // Unused capacity is not resident (see the reserve above): shrink only
  // what outgrew the reserve and doubled, where half may be unused and
  // the copy is the smaller cost. A reserve larger than the mesh stays:
  // shrinking it would copy the array for nothing, and that copy was the
  // peak of the merge (p2t_debug2: 240 MB of triangles held twice).
  // (A huge page is resident whole once written: what the mesh does not
  // use of the last one goes back.)
  auto shrink = [](auto& v, auto* data, std::size_t reserved) {
    if (v.capacity() > reserved && v.capacity() > v.size() + v.size() / 2) v.shrink_to_fit();
    else internal::release_unused_capacity(data, v.size(), v.capacity());
  };
  shrink(mesh_.vertices, mesh_.vertices.grid_slots(), reserved_vertices);
  shrink(mesh_.vertex_origin, mesh_.vertex_origin.data(), reserved_vertices);
  shrink(mesh_.triangles, mesh_.triangles.data(), reserved_triangles);
  shrink(mesh_.triangle_case, mesh_.triangle_case.data(), reserved_triangles);
  shrink(mesh_.triangle_level, mesh_.triangle_level.data(), reserved_triangles);
  stats_.assemble_ms = merge_ms + ms_since(t1);
  visitor_->stage_end(Mesher_stage::assemble, stats_.assemble_ms,
                      std::to_string(mesh_.triangles.size()) + " triangles");
}

/// Leaves [b, e) of the leaf list into chunk c; false if a leaf failed.
template <class Traits>
bool Quadtree_mesher_2<Traits>::fill_chunk(internal::Leaf_chunk& c, const std::vector<std::int32_t>& leaf_list,
                                           std::size_t b, std::size_t e) const {
  internal::Leaf_chunk_builder out(c, 2 * (e - b));
  // Interior leaves: the case index of each of the 16 patterns, looked up once.
  std::array<std::uint16_t, 16> pattern_case{};
  std::array<bool, 16> pattern_seen{};
  internal::cases::Basic_leaf_triangulation<internal::cases::Point> lt;  // storage kept from leaf to leaf
  std::vector<std::pair<const internal::cases::Point*, std::uint32_t>> seen;  // a boundary leaf's points so far
  constexpr std::size_t max_seen = 16;
  seen.reserve(max_seen);
  for (std::size_t k = b; k < e; ++k) {
    const std::int32_t n = leaf_list[k];
    const Quad_node& q = qt_->node(n);
    if (!q.in_domain()) continue;
    const auto origin_of = [&](const auto& p) { return origin_in_leaf(q, p); };
    try {
      if (q.cls == Quad_class::interior) {
        // Integer path (leaf_dispatch.h): the pattern was checked once in its
        // frame; each of its distinct vertices is placed and numbered once.
        const unsigned mask = internal::cases::interior_midpoint_mask(*qt_, n);
        const internal::cases::Interior_pattern& pat = internal::cases::interior_pattern(mask);
        if (!pattern_seen[mask]) pattern_seen[mask] = true, pattern_case[mask] = out.case_of_leaf(pat.name);
        else ++c.case_leaves[pattern_case[mask]];
        const std::uint16_t ci = pattern_case[mask];
        const Cell& cell = q.cell();
        const std::int64_t h = cell.size() / 2, x0 = cell.xmin(), y0 = cell.ymin();
        std::array<std::uint32_t, 9> id{};  // corners, midpoints, centre
        for (std::size_t i = 0; i < pat.vertices.size(); ++i) {
          const auto& f = pat.vertices[i];
          const Grid_point g{x0 + f[0] * h, y0 + f[1] * h};
          id[i] = f[0] == 1 && f[1] == 1 ? out.private_vertex(g, origin_of(g), ci) : out.vertex(g, origin_of, ci);
        }
        for (const auto& t : pat.corners) out.triangle({id[t[0]], id[t[1]], id[t[2]]}, ci, cell.level);
        continue;
      }
      internal::cases::triangulate_leaf_in_frame(*qt_, n, opt_.verify, lt);
      const internal::cases::Leaf_mapper map(q.cell());
      const std::uint16_t ci = out.case_of_leaf(lt.case_name);
      // Each vertex to grid units in fixed-width integers when it fits, as
      // the chunk keeps it; otherwise through the cases' numbers (GMP).
      auto map_vertex = [&](const internal::cases::Point& p) {
        internal::Leaf_chunk::Fixed_point g;
        if (map.to_grid_fixed_width(p, g.nx, g.dx, g.ny, g.dy)) return out.vertex(g, origin_of, ci);
        return out.vertex(map.to_grid(p), origin_of, ci);
      };
      // A leaf's triangles meet at its vertices (each is in about three of
      // them): each distinct frame point is mapped and looked up once, the
      // repeats found by exact equality among the leaf's first points (a
      // Small_point compares as four integers; a longer scan would cost more
      // than the lookup it saves). The ids are those the lookups would give:
      // the same point of the same leaf has the same origin and case.
      seen.clear();
      auto vertex = [&](const internal::cases::Point& p) {
        for (const auto& s : seen)
          if (*s.first == p) return s.second;
        const std::uint32_t id = map_vertex(p);
        if (seen.size() < max_seen) seen.push_back({&p, id});
        return id;
      };
      for (const auto& t : lt.triangles) out.triangle({vertex(t.v[0]), vertex(t.v[1]), vertex(t.v[2])}, ci, q.cell().level);
    } catch (const Error& err) {
      c.failed = true;
      c.failed_leaf = n;
      c.failure = err.what();
      return false;
    }
  }
  return true;
}

}  // namespace nonobtuse

#endif
