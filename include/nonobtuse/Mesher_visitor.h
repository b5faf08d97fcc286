// Mesher_visitor: what Quadtree_mesher_2 tells an observer while it runs
// (stages begun and ended, leaves triangulated, fallback deepenings). The
// core never prints; like CGAL's Mesh_2 visitors this is the one place where
// a caller hooks timing or progress output. Mesher_options::progress installs
// Progress_printer, which prints what nonobtuse-mesh shows on stderr.
#ifndef NONOBTUSE_MESHER_VISITOR_H
#define NONOBTUSE_MESHER_VISITOR_H

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <iomanip>
#include <ostream>
#include <sstream>
#include <string>

namespace nonobtuse {

/// The stages of Quadtree_mesher_2. `triangulate` is the per-leaf work (on
/// all threads: leaf cases, per-leaf exact checks, chunk-local vertex
/// sharing); `assemble` merges the chunks into one mesh in leaf order;
/// `verify` is the whole-mesh exact check; `statistics` classifies the
/// triangles and chooses the writers' doubles. They run in the order
/// quadtree, triangulate, assemble, verify, statistics, except that with
/// verify on and more than one thread verify and statistics run at the
/// same time: both begin, then both end, each with its own wall time
/// (Mesh_statistics::verify_and_statistics_ms is their wall time
/// together). On one thread the check runs first: it needs no doubles, so
/// running it first keeps them out of its peak. The enumerators keep
/// their older order, which callers may index by.
enum class Mesher_stage { quadtree, triangulate, assemble, statistics, verify };

inline const char* to_string(Mesher_stage s) {
  switch (s) {
    case Mesher_stage::quadtree: return "quadtree";
    case Mesher_stage::triangulate: return "triangulate";
    case Mesher_stage::assemble: return "assemble";
    case Mesher_stage::statistics: return "statistics";
    default: return "verify";
  }
}

/// Every callback is made from the thread that constructs the mesher, never
/// from a worker, so an implementation needs no locking. Defaults do nothing.
class Mesher_visitor {
 public:
  virtual ~Mesher_visitor() = default;
  virtual void stage_begin(Mesher_stage) {}
  /// `ms`: wall time of the stage; `what`: a short count ("335536 leaves").
  virtual void stage_end(Mesher_stage, double /*ms*/, const std::string& /*what*/) {}
  /// Leaves triangulated so far (every few thousand leaves).
  virtual void leaves_done(std::size_t /*done*/, std::size_t /*total*/) {}
  /// A leaf failed its case and is deepened; the triangulation restarts.
  virtual void fallback(const std::string& /*why*/) {}
};

/// Prints a line per stage that took a second or more and the leaves
/// triangulated every five seconds: nothing for small domains. A stage that
/// ran beside another says so ("verify: mesh checked exactly in 15.9 s,
/// beside statistics"), so that its time is not read as its own share.
class Progress_printer : public Mesher_visitor {
 public:
  explicit Progress_printer(std::ostream& os) : os_(os) {}
  void stage_begin(Mesher_stage s) override {
    if (s == Mesher_stage::triangulate) last_ = start_ = std::chrono::steady_clock::now();
    beside_[int(s)] = -1;
    for (int o = 0; o < stages; ++o)
      if (open_[o]) beside_[o] = int(s), beside_[int(s)] = o;
    open_[int(s)] = true;
  }
  void stage_end(Mesher_stage s, double ms, const std::string& what) override {
    open_[int(s)] = false;
    if (ms < 1000) return;
    os_ << "nonobtuse: " << to_string(s) << ": " << what << (what.empty() ? "" : " in ") << seconds(ms);
    if (beside_[int(s)] >= 0) os_ << ", beside " << to_string(Mesher_stage(beside_[int(s)]));
    os_ << std::endl;
  }
  void leaves_done(std::size_t done, std::size_t total) override {
    const auto now = std::chrono::steady_clock::now();
    if (now - last_ < std::chrono::seconds(5)) return;
    last_ = now;
    os_ << "nonobtuse: triangulated " << done << " of " << total << " leaves, "
        << seconds(std::chrono::duration<double, std::milli>(now - start_).count()) << std::endl;
  }
  void fallback(const std::string& why) override { os_ << "nonobtuse: fallback: " << why << std::endl; }

 private:
  static std::string seconds(double ms) {
    std::ostringstream os;
    os << std::fixed << std::setprecision(1) << ms / 1000 << " s";
    return os.str();
  }
  static constexpr int stages = 5;
  std::ostream& os_;
  std::chrono::steady_clock::time_point start_{}, last_{};
  bool open_[stages] = {};                      // begun and not ended
  int beside_[stages] = {-1, -1, -1, -1, -1};  // a stage that ran at the same time, or -1
};

}  // namespace nonobtuse

#endif
