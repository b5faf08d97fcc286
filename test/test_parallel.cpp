// Issue 9: leaves triangulated on several threads give the same mesh, byte
// for byte, as one thread; the task runner stops where a sequential loop
// would; the 128-bit fast path of the triangle predicates agrees with exact
// rationals; the visitor sees every stage in order; concurrent calls of the
// runner share its helper threads; a mesh that fails the whole-mesh check
// throws the check's message on any number of threads.
#include "support/domain_table.h"

#include <nonobtuse/Mesher_visitor.h>
#include <nonobtuse/Quadtree_mesher_2.h>
#include <nonobtuse/internal/mesh/check_mesh.h>
#include <nonobtuse/internal/geometry/integer_triangle.h>
#include <nonobtuse/internal/mesh/parallel_chunks.h>

#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <numeric>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

using namespace nonobtuse;

namespace {

Polygonal_domain_2<> shared(const std::string& file, int precision) {
  Domain_options o;
  if (precision > 0) o.precision = precision;
  return Polygonal_domain_2<>(read_domain_file(test::domain_path(file)), o);
}

void require_same(const Exact_mesh_2& a, const Exact_mesh_2& b) {
  REQUIRE(a.vertices.size() == b.vertices.size());
  for (std::size_t i = 0; i < a.vertices.size(); ++i) REQUIRE(a.vertices[i] == b.vertices[i]);
  REQUIRE(a.triangles == b.triangles);
  REQUIRE(a.triangle_case == b.triangle_case);
  REQUIRE(a.triangle_level == b.triangle_level);
  REQUIRE(a.case_names == b.case_names);
  REQUIRE(a.rounded_vertices == b.rounded_vertices);
  REQUIRE(a.vertex_origin.size() == b.vertex_origin.size());
  for (std::size_t i = 0; i < a.vertex_origin.size(); ++i) {
    REQUIRE(a.vertex_origin[i].kind == b.vertex_origin[i].kind);
    REQUIRE(a.vertex_origin[i].case_index == b.vertex_origin[i].case_index);
  }
}

struct Recorder : Mesher_visitor {
  std::thread::id owner = std::this_thread::get_id();
  bool other_thread = false;
  std::vector<std::string> events;
  std::size_t progress_calls = 0, last_done = 0, total = 0;
  void stage_begin(Mesher_stage s) override {
    other_thread = other_thread || std::this_thread::get_id() != owner;
    events.push_back(std::string("begin ") + to_string(s));
  }
  void stage_end(Mesher_stage s, double ms, const std::string&) override {
    events.push_back(std::string("end ") + to_string(s));
    if (ms < 0) events.push_back("negative time");
  }
  void leaves_done(std::size_t done, std::size_t all) override {
    other_thread = other_thread || std::this_thread::get_id() != owner;
    ++progress_calls;
    if (done < last_done) events.push_back("progress went back");
    last_done = done;
    total = all;
  }
};

}  // namespace

TEST_CASE("issue 9: 1, 2 and 3 threads give the same mesh, checked exactly", "[parallel][mesh]") {
  // Several chunks of 1024 leaves each, interior and boundary leaves, rational
  // crossings; burkardt_double_hex has more vertices and triangles a leaf
  // than the mesher reserves (1.77 and 3.24), so its arrays grow while
  // chunks are merged on the other threads.
  for (const auto& [file, precision] : std::vector<std::pair<std::string, int>>{
           {"triangle_A.poly", 16},
           {"burkardt_p08_pie_notch.poly", 16},
           {"cgshop_simple_polygon_250.poly", 0},
           {"burkardt_double_hex.poly", 16}}) {
    INFO(file);
    const Polygonal_domain_2<> d = shared(file, precision);
    Mesher_options one;
    one.threads = 1;
    const Quadtree_mesher_2 m1(d, one);
    const Mesh_check_result r = check_mesh(m1.mesh(), m1.rings());
    INFO(r.why);
    REQUIRE(r.ok);
    REQUIRE(m1.statistics().threads == 1);
    REQUIRE(m1.quadtree().statistics().leaves > 2 * 1024);  // more than two chunks: the merge is exercised
    for (int t : {2, 3}) {
      Mesher_options many;
      many.threads = t;
      const Quadtree_mesher_2 mt(d, many);
      REQUIRE(mt.statistics().threads == unsigned(t));
      require_same(m1.mesh(), mt.mesh());
      REQUIRE(mt.statistics().cases == m1.statistics().cases);
      // The statistics and the check ran on t threads: every number the same, doubles exactly.
      const Mesh_statistics &s1 = m1.statistics(), &st = mt.statistics();
      REQUIRE(st.right_triangles == s1.right_triangles);
      REQUIRE(st.min_angle == s1.min_angle);
      REQUIRE(st.max_angle == s1.max_angle);
      REQUIRE(st.non_double_vertices == s1.non_double_vertices);
      REQUIRE(st.obtuse_after_rounding == s1.obtuse_after_rounding);
      REQUIRE(st.obtuse_after_nearest_rounding == s1.obtuse_after_nearest_rounding);
      const Mesh_check_result rt = check_mesh(mt.mesh(), mt.rings(), unsigned(t));
      REQUIRE(rt.ok);
      REQUIRE(rt.triangles == r.triangles);
      REQUIRE(rt.right_angles == r.right_angles);
    }
  }
}

namespace {

/// cgshop_simple_polygon_250 meshed without the whole-mesh check, built once
/// for the checker tests below (which tamper with copies of its mesh).
const Quadtree_mesher_2<>& unchecked_mesh_of_simple_polygon_250() {
  static const Polygonal_domain_2<> d = shared("cgshop_simple_polygon_250.poly", 0);
  static const Quadtree_mesher_2<> mesher(d, [] {
    Mesher_options o;
    o.verify = false;
    return o;
  }());
  return mesher;
}

/// The vertices by a plain comparison sort in the check's order (ties by index).
std::vector<std::uint32_t> reference_order(const Mesh_vertices& V,
                                           const internal::check_mesh_detail::Vertex_order& order_of) {
  std::vector<std::uint32_t> reference(V.size());
  std::iota(reference.begin(), reference.end(), std::uint32_t(0));
  std::sort(reference.begin(), reference.end(), [&](std::uint32_t a, std::uint32_t b) {
    const int c = order_of.compare(a, b);
    return c != 0 ? c < 0 : a < b;
  });
  return reference;
}

}  // namespace

TEST_CASE("issue 9: the check reports the same first defect on 1, 2 and 3 threads", "[parallel][checker]") {
  // Over three chunks of triangles and three edge passes, so that a later
  // chunk or pass can find its defect first.
  const auto& mesher = unchecked_mesh_of_simple_polygon_250();
  const Exact_mesh_2& good = mesher.mesh();
  const std::size_t nt = good.triangles.size();
  REQUIRE(nt > 2 * internal::check_mesh_detail::triangles_per_task);
  REQUIRE(3 * nt > 2 * (std::size_t(1) << 16));  // edges: more than two passes of at most 2^16 (or 3 nt / 4)
  auto same_on_threads = [&](const Exact_mesh_2& m) {
    const Mesh_check_result r1 = check_mesh(m, mesher.rings(), internal::Vertex_doubles(), 1);
    for (unsigned t : {2u, 3u}) {
      const Mesh_check_result rt = check_mesh(m, mesher.rings(), internal::Vertex_doubles(), t);
      REQUIRE(rt.ok == r1.ok);
      REQUIRE(rt.why == r1.why);
      REQUIRE(rt.right_angles == r1.right_angles);
    }
    return r1;
  };
  REQUIRE(same_on_threads(good).ok);
  SECTION("two clockwise triangles: the lower is named") {
    Exact_mesh_2 m = good;
    const std::size_t late = nt - 10, early = nt / 2 - 3;
    std::swap(m.triangles[late][1], m.triangles[late][2]);
    std::swap(m.triangles[early][1], m.triangles[early][2]);
    const Mesh_check_result r = same_on_threads(m);
    REQUIRE_FALSE(r.ok);
    CHECK_THAT(r.why, Catch::StartsWith("triangle " + std::to_string(early) + " ") &&
                          Catch::Contains("counter-clockwise"));
  }
  SECTION("a triangle repeated: an overlap, the same edge named") {
    Exact_mesh_2 m = good;
    m.triangles.push_back(m.triangles[nt / 3]);
    m.triangles.push_back(m.triangles[10]);
    const Mesh_check_result r = same_on_threads(m);
    REQUIRE_FALSE(r.ok);
    CHECK_THAT(r.why, Catch::Contains("used twice in the same direction"));
  }
  SECTION("a triangle removed: a gap") {
    Exact_mesh_2 m = good;
    m.triangles.erase(m.triangles.begin() + std::ptrdiff_t(nt / 2));
    const Mesh_check_result r = same_on_threads(m);
    REQUIRE_FALSE(r.ok);
    CHECK_THAT(r.why, Catch::Contains("do not tile"));
  }
  SECTION("a vertex doubled: coincident vertices") {
    Exact_mesh_2 m = good;
    const std::uint32_t v = m.triangles[nt / 2][0];
    m.vertices.push_back(m.vertices[v]);
    m.triangles[nt / 2][0] = std::uint32_t(m.vertices.size() - 1);
    const Mesh_check_result r = same_on_threads(m);
    REQUIRE_FALSE(r.ok);
    CHECK_THAT(r.why, Catch::StartsWith("vertices " + std::to_string(v) + " and " +
                                        std::to_string(m.vertices.size() - 1) + " coincide"));
  }
}

TEST_CASE("issue 9: the check's vertex order is the exact order, with floors first for non-grid vertices", "[parallel][checker]") {
  const auto& mesher = unchecked_mesh_of_simple_polygon_250();
  const Exact_mesh_2& good = mesher.mesh();
  const Mesh_vertices& V = good.vertices;
  REQUIRE(V.number_of_gmp_points() == 0);
  std::vector<std::uint32_t> non_grid;
  for (std::uint32_t i = 0; i < V.size(); ++i)
    if (!V.is_grid(i)) non_grid.push_back(i);
  REQUIRE(non_grid.size() > 1000);
  const internal::Vertex_doubles none;
  const internal::check_mesh_detail::Vertex_order order_of(V, none);
  const std::vector<std::uint32_t> reference = reference_order(V, order_of);
  for (unsigned t : {1u, 2u, 3u})
    REQUIRE(internal::check_mesh_detail::sorted_vertices(V, order_of, false, t) == reference);
  // A copy of a non-grid vertex (crossings share a grid line, so their floors
  // tie there) is found next to it, whichever vertex it copies.
  for (std::size_t j = 0; j < non_grid.size(); j += non_grid.size() / 40) {
    Exact_mesh_2 m = good;
    const std::uint32_t v = non_grid[j];
    m.vertices.push_back(m.vertices[v]);
    for (unsigned t : {1u, 2u}) {
      const Mesh_check_result r = check_mesh(m, mesher.rings(), none, t);
      REQUIRE_FALSE(r.ok);
      CHECK_THAT(r.why, Catch::StartsWith("vertices " + std::to_string(v) + " and " +
                                          std::to_string(m.vertices.size() - 1) + " coincide"));
    }
  }
}

TEST_CASE("issue 9: the check's vertex order by packed grid keys, and by comparisons where they do not fit", "[parallel][checker]") {
  // Grid vertices whose coordinates share their low bits (the packed keys
  // drop them) or span the whole 62 bits (x, y and index beyond 128 bits:
  // the comparison sort), with coincident ones, and fractions among them
  // (on a grid line, at a grid vertex's x, and off the lines); shape 3: a
  // GMP point among them (the comparison sorts by Vertex_order).
  std::mt19937_64 rng(99);
  for (int shape = 0; shape < 4; ++shape) {
    INFO(shape);
    Mesh_vertices V;
    for (int i = 0; i < 3000; ++i) {
      const std::uint64_t range = shape == 2 ? std::uint64_t(1) << 62 : std::uint64_t(1) << 20;
      const int shift = shape == 1 ? 30 : 0;
      const Grid_point g{std::int64_t((rng() % range) << shift) - (shape == 2 ? std::int64_t(1) << 61 : 0),
                         std::int64_t((rng() % range) << shift)};
      V.push_grid(g);
      if (i % 500 == 7) V.push_grid(g);                   // coincident
      if (i % 3 == 0) V.push_grid_units({Rational(long(g.x)), Rational(long(g.y)) + ratio(1, 3)});
      if (i % 5 == 0) V.push_grid_units({Rational(long(g.x)) + ratio(2, 7), Rational(long(g.y))});
      if (shape == 3 && i % 1000 == 0) V.push_grid_units({internal::power_of_two(130) / 3, Rational(long(g.y))});
    }
    REQUIRE(V.number_of_gmp_points() == (shape == 3 ? 3u : 0u));
    REQUIRE(V.number_of_compact_points() > 1000);
    const internal::Vertex_doubles none;
    const internal::check_mesh_detail::Vertex_order order_of(V, none);
    const std::vector<std::uint32_t> reference = reference_order(V, order_of);
    std::size_t reference_tie = V.size();
    for (std::size_t i = 1; i < V.size() && reference_tie == V.size(); ++i)
      if (order_of.compare(reference[i - 1], reference[i]) == 0) reference_tie = i;
    REQUIRE(reference_tie < V.size());
    for (unsigned t : {1u, 2u}) {
      std::size_t tie = 0;
      REQUIRE(internal::check_mesh_detail::sorted_vertices(V, order_of, false, t, &tie) == reference);
      REQUIRE(tie == reference_tie);
    }
  }
}

TEST_CASE("issue 9: the task runner stops at the lowest stopping task, whatever the threads", "[parallel]") {
  for (unsigned threads : {1u, 2u, 4u}) {
    INFO(threads);
    std::vector<int> ran(40, 0);
    const std::size_t stopped = internal::run_tasks(
        40, threads,
        [&](std::size_t i) {
          ran[i] = 1;
          return i != 23 && i != 31;  // two failing tasks: 23 is the one a loop meets first
        },
        [](std::size_t) {});
    REQUIRE(stopped == 23);
    for (std::size_t i = 0; i < 23; ++i) REQUIRE(ran[i] == 1);  // every task below it completed
    // An exception of the lowest stopping task is rethrown; a higher one's is not.
    REQUIRE_THROWS_WITH(internal::run_tasks(
                            40, threads,
                            [&](std::size_t i) {
                              if (i == 7) throw std::runtime_error("task 7");
                              if (i == 30) throw std::runtime_error("task 30");
                              return true;
                            },
                            [](std::size_t) {}),
                        "task 7");
    REQUIRE(internal::run_tasks(
                40, threads, [&](std::size_t i) { return i != 5; }, [](std::size_t) {}) == 5);
    REQUIRE(internal::run_tasks(40, threads, [](std::size_t) { return true; }, [](std::size_t) {}) == 40);
  }
}

TEST_CASE("issue 9: the task runner's shared helper threads serve nested and concurrent calls", "[parallel]") {
  // Each call's result is its own: every task of every call runs exactly
  // once, whether the pool's helpers, a call's own threads (the pool is
  // busy) or the calling thread ran it. (Catch's assertions stay on this
  // thread: the calls report, the test asserts.)
  struct Call {
    std::size_t sum = 0;  // of the squares of the tasks' numbers, each counted as often as it ran
    bool helped = false;  // a task ran on another thread than the caller
    std::size_t last_progress = 0;
  };
  auto sum_of_squares = [](std::size_t tasks, unsigned threads) {
    std::vector<std::thread::id> by(tasks);
    std::atomic<std::size_t> sum{0};
    Call c;
    const std::size_t stopped = internal::run_tasks(
        tasks, threads,
        [&](std::size_t i) {
          sum += i * i;
          by[i] = std::this_thread::get_id();
          std::this_thread::sleep_for(std::chrono::microseconds(200));  // (so that a helper gets tasks too)
          return true;
        },
        [&](std::size_t done) { c.last_progress = done; });
    c.sum = stopped == tasks ? sum.load() : 0;
    c.helped = std::count(by.begin(), by.end(), std::this_thread::get_id()) < std::ptrdiff_t(tasks);
    return c;
  };
  auto expected = [](std::size_t tasks) {
    std::size_t s = 0;
    for (std::size_t i = 0; i < tasks; ++i) s += i * i;
    return s;
  };
  bool helped = false;
  for (int round = 0; round < 20; ++round) {  // the same helpers, call after call
    const Call c = sum_of_squares(40, 2);
    REQUIRE(c.sum == expected(40));
    REQUIRE(c.last_progress == 40);  // the last progress report counts every task, whoever ran it
    helped |= c.helped;
  }
  REQUIRE(helped);
  // Calls from inside a task (the outer call holds the pool).
  std::vector<std::size_t> inner(8, 0);
  REQUIRE(internal::run_tasks(
              8, 2,
              [&](std::size_t i) {
                inner[i] = sum_of_squares(10 + i, 2).sum;
                return true;
              },
              [](std::size_t) {}) == 8);
  for (std::size_t i = 0; i < 8; ++i) REQUIRE(inner[i] == expected(10 + i));
  // Calls from two threads at once (each finds the pool busy or free).
  std::size_t a = 0, b = 0;
  std::thread other([&] {
    for (int k = 0; k < 10; ++k) a += sum_of_squares(30, 3).sum;
  });
  for (int k = 0; k < 10; ++k) b += sum_of_squares(30, 2).sum;
  other.join();
  REQUIRE(a == 10 * expected(30));
  REQUIRE(b == 10 * expected(30));
}

TEST_CASE("issue 9: concurrent calls share the pool's helpers, each task once, each call's own lowest error",
          "[parallel]") {
  // Two threads call the runner at the same time, over and over (as the
  // mesher's check and statistics do): every task of every call runs
  // exactly once, a call's result and exception are its own, and the
  // tasks run on the two callers and the pool's helpers only (no call
  // starts threads of its own when the pool is serving another).
  using internal::parallel_chunks_detail::Helper_pool;
  struct Outcome {
    bool every_task_once = true;
    std::size_t stopped = 0;
    std::string error;
    std::vector<std::thread::id> ran_on;
  };
  // tasks 0..39; `fail` (if below 40) throws, and so does fail + 7: only the lower one's exception comes back.
  auto call = [](std::size_t fail) {
    std::vector<std::atomic<int>> runs(40);
    for (auto& r : runs) r = 0;
    std::vector<std::thread::id> by(40);
    Outcome o;
    try {
      o.stopped = internal::run_tasks(
          40, 2,
          [&](std::size_t i) {
            ++runs[i];
            by[i] = std::this_thread::get_id();
            std::this_thread::sleep_for(std::chrono::microseconds(100));
            if (i == fail || i == fail + 7) throw std::runtime_error("task " + std::to_string(i));
            return true;
          },
          [](std::size_t) {});
    } catch (const std::runtime_error& e) {
      o.error = e.what();
    }
    for (std::size_t i = 0; i < 40; ++i) {
      // Below the failing task every one ran once; above it at most once.
      if (runs[i] > 1 || (i <= fail && runs[i] != 1)) o.every_task_once = false;
      if (runs[i] == 1) o.ran_on.push_back(by[i]);
    }
    return o;
  };
  std::vector<Outcome> a, b;
  const std::thread::id main_id = std::this_thread::get_id();
  std::thread::id other_id;
  std::thread other([&] {
    other_id = std::this_thread::get_id();
    for (std::size_t k = 0; k < 30; ++k) a.push_back(call(k % 3 == 0 ? 40 : 10 + k % 20));
  });
  for (std::size_t k = 0; k < 30; ++k) b.push_back(call(k % 2 == 0 ? 40 : 3 + k % 25));
  other.join();
  std::vector<std::thread::id> helpers;
  for (const auto* side : {&a, &b})
    for (std::size_t k = 0; k < 30; ++k) {
      const Outcome& o = (*side)[k];
      const std::size_t fail = side == &a ? (k % 3 == 0 ? 40 : 10 + k % 20) : (k % 2 == 0 ? 40 : 3 + k % 25);
      INFO((side == &a ? "other thread, call " : "main thread, call ") << k);
      REQUIRE(o.every_task_once);
      if (fail < 40) REQUIRE(o.error == "task " + std::to_string(fail));  // (the runner threw: no count)
      else REQUIRE((o.error.empty() && o.stopped == 40));
      for (const std::thread::id t : o.ran_on)
        if (t != main_id && t != other_id && std::find(helpers.begin(), helpers.end(), t) == helpers.end())
          helpers.push_back(t);
    }
  // 60 calls, each wanting one helper, half of them at the same time as
  // another: served by the pool's threads alone.
  REQUIRE(helpers.size() <= Helper_pool::instance().threads_started());
}

TEST_CASE("issue 9: two calls inside one call of 2 threads run on 2 threads, not 4", "[parallel]") {
  // The mesher's check and statistics: an outer call of 2 tasks, each
  // making calls of 2 threads. In a forked child, whose pool is fresh (the
  // parent's has grown to the most threads any test asked for): the child
  // exits with the most tasks that ran at once, or 100 if a task ran twice
  // or was lost.
  std::cout.flush();
  std::cerr.flush();
  const pid_t pid = fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    std::atomic<int> running{0}, most{0};
    std::vector<std::atomic<int>> runs(2 * 3 * 30);
    for (auto& r : runs) r = 0;
    std::atomic<bool> lost{false};
    auto inner = [&](std::size_t outer_task, std::size_t k) {
      const std::size_t stopped = internal::run_tasks(
          30, 2,
          [&](std::size_t i) {
            const int now = ++running;
            int m = most.load();
            while (now > m && !most.compare_exchange_weak(m, now)) {
            }
            ++runs[(outer_task * 3 + k) * 30 + i];
            std::this_thread::sleep_for(std::chrono::microseconds(300));
            --running;
            return true;
          },
          [](std::size_t) {});
      if (stopped != 30) lost = true;
    };
    internal::run_tasks(
        2, 2,
        [&](std::size_t t) {
          for (std::size_t k = 0; k < 3; ++k) inner(t, k);  // sequential phases, as a stage has
          return true;
        },
        [](std::size_t) {});
    for (auto& r : runs)
      if (r != 1) lost = true;
    _exit(lost ? 100 : most.load());
  }
  int status = 0;
  REQUIRE(waitpid(pid, &status, 0) == pid);
  REQUIRE(WIFEXITED(status));
  const int most = WEXITSTATUS(status);
  REQUIRE(most != 100);
  REQUIRE(most >= 1);
  REQUIRE(most <= 2);
}

TEST_CASE("issue 9: 128-bit triangle classes agree with exact rationals", "[parallel][exact]") {
  std::mt19937_64 rng(9);
  auto rational = [&](int den_bits) {
    const long n = long(rng() % 2001) - 1000;
    const long d = 1L << (rng() % std::uint64_t(den_bits + 1));
    return ratio(n, rng() % 4 == 0 ? 3 * d : d);
  };
  std::size_t fast = 0, rights = 0;
  for (int k = 0; k < 20000; ++k) {
    Rational_point a{rational(20), rational(20)}, b{rational(20), rational(20)}, c{rational(20), rational(20)};
    if (k % 3 == 0) c = {a.x - (b.y - a.y), a.y + (b.x - a.x)};  // a right angle at a, on purpose
    internal::Integer_triangle t;
    if (!internal::to_integer_triangle(a, b, c, t)) continue;
    ++fast;
    const internal::Integer_triangle_classes k1 = internal::classes_of(t);
    REQUIRE(k1.orientation == internal::sign(internal::cross(a, b, c)));
    REQUIRE(k1.angle[0] == internal::angle_kind(a, b, c));
    REQUIRE(k1.angle[1] == internal::angle_kind(b, c, a));
    REQUIRE(k1.angle[2] == internal::angle_kind(c, a, b));
    rights += k1.angle[0] == 0;
    // The same points as doubles, where they are doubles (all of them here: dyadic, small).
    const std::array<double, 6> d{CGAL::to_double(a.x), CGAL::to_double(a.y), CGAL::to_double(b.x),
                                  CGAL::to_double(b.y), CGAL::to_double(c.x), CGAL::to_double(c.y)};
    bool all_doubles = true;
    const std::array<const Rational*, 6> r{&a.x, &a.y, &b.x, &b.y, &c.x, &c.y};
    for (std::size_t i = 0; i < 6; ++i) all_doubles = all_doubles && Rational(d[i]) == *r[i];
    internal::Integer_triangle td;
    if (all_doubles && internal::to_integer_triangle(d, td)) {
      const internal::Integer_triangle_classes k2 = internal::classes_of(td);
      REQUIRE(k2.orientation == k1.orientation);
      REQUIRE(k2.angle == k1.angle);
    }
  }
  REQUIRE(fast > 10000);   // the fast path applies to most small rationals
  REQUIRE(rights > 3000);  // and decides the right angles
  // Too far apart for 61 bits: refused, never rounded.
  internal::Integer_triangle t;
  REQUIRE_FALSE(internal::to_integer_triangle(std::array<double, 6>{1e300, 0, 1e-300, 0, 0, 1}, t));
  // Four primes near 2^20: no common denominator below 2^61.
  REQUIRE_FALSE(internal::to_integer_triangle(Rational_point{ratio(1, 1000003), ratio(1, 1000033)},
                                              Rational_point{ratio(1, 999983), ratio(1, 1000037)},
                                              Rational_point{Rational(0), Rational(1)}, t));
}

TEST_CASE("issue 9: without keeping the quadtree, the same mesh, and the hook sees the final tree once", "[parallel][mesh]") {
  // cgal_lettre_A_2: three chunks, and two-edge leaves, which the hook reads from the tree.
  const Polygonal_domain_2<> d = shared("cgal_lettre_A_2.poly", 16);
  Mesher_options keep;
  keep.threads = 2;
  const Quadtree_mesher_2 kept(d, keep);
  std::size_t calls = 0, two_edge_leaves = 0;
  Mesher_options drop = keep;
  drop.keep_quadtree = false;
  drop.quadtree_done = [&](const Quadtree_2& qt) {
    ++calls;
    REQUIRE(qt.statistics().leaves == kept.quadtree().statistics().leaves);
    for (const std::int32_t n : qt.leaves())
      two_edge_leaves += qt.node(n).in_domain() && qt.node(n).kind == Boundary_kind::two_edge_case;
  };
  const Quadtree_mesher_2 freed(d, drop);
  REQUIRE(calls == 1);
  REQUIRE(two_edge_leaves > 0);
  REQUIRE(two_edge_leaves == kept.quadtree().statistics().two_edge);
  const Mesh_check_result r = check_mesh(freed.mesh(), freed.rings());
  INFO(r.why);
  REQUIRE(r.ok);
  require_same(kept.mesh(), freed.mesh());
  REQUIRE(freed.statistics().cases == kept.statistics().cases);
  REQUIRE(freed.statistics().max_depth == kept.statistics().max_depth);
  const Quadtree_statistics &a = kept.quadtree_statistics(), &b = freed.quadtree_statistics();
  REQUIRE(&a == &kept.quadtree().statistics());
  REQUIRE(b.leaves == a.leaves);
  REQUIRE(b.leaves_per_level == a.leaves_per_level);
  REQUIRE(b.max_depth == a.max_depth);
  REQUIRE(b.two_edge == a.two_edge);
  REQUIRE_THROWS_AS(freed.quadtree(), Error);
}

TEST_CASE("issue 9: the visitor sees every stage in order, from the constructing thread", "[parallel][mesh]") {
  const Polygonal_domain_2<> d = shared("triangle_A.poly", 16);
  Recorder rec;
  Mesher_options o;
  o.threads = 2;
  o.visitor = &rec;
  const Quadtree_mesher_2 m(d, o);
  REQUIRE(check_mesh(m.mesh(), m.rings()).ok);
  // On 2 threads the check and the statistics run at the same time: both
  // begin, then both end (from this thread all the same).
  const std::vector<std::string> expected = {"begin quadtree",   "end quadtree", "begin triangulate",
                                             "end triangulate",  "begin assemble", "end assemble",
                                             "begin verify",     "begin statistics", "end verify",
                                             "end statistics"};
  REQUIRE(rec.events == expected);
  REQUIRE(rec.progress_calls > 0);
  REQUIRE_FALSE(rec.other_thread);
  REQUIRE(rec.total == m.quadtree().statistics().leaves);
  // Each stage's own wall time lies within their wall time together.
  const Mesh_statistics& s = m.statistics();
  REQUIRE(s.verify_and_statistics_ms >= std::max(s.verify_ms, s.statistics_ms));
  // One thread: the check first, then the statistics.
  Recorder one_rec;
  o.threads = 1;
  o.visitor = &one_rec;
  const Quadtree_mesher_2 m1(d, o);
  const std::vector<std::string> sequential = {"begin quadtree",   "end quadtree", "begin triangulate",
                                               "end triangulate",  "begin assemble", "end assemble",
                                               "begin verify",     "end verify",   "begin statistics",
                                               "end statistics"};
  REQUIRE(one_rec.events == sequential);
  REQUIRE(m1.statistics().verify_and_statistics_ms >= m1.statistics().verify_ms + m1.statistics().statistics_ms);
}

TEST_CASE("issue 9: the progress printer says which stages ran at the same time", "[parallel][mesh]") {
  std::ostringstream os;
  Progress_printer p(os);
  p.stage_begin(Mesher_stage::verify);
  p.stage_begin(Mesher_stage::statistics);
  p.stage_end(Mesher_stage::verify, 1500, "mesh checked exactly");
  p.stage_end(Mesher_stage::statistics, 1200, "statistics and doubles for the writers");
  p.stage_begin(Mesher_stage::verify);  // alone now
  p.stage_end(Mesher_stage::verify, 1000, "mesh checked exactly");
  REQUIRE(os.str() ==
          "nonobtuse: verify: mesh checked exactly in 1.5 s, beside statistics\n"
          "nonobtuse: statistics: statistics and doubles for the writers in 1.2 s, beside verify\n"
          "nonobtuse: verify: mesh checked exactly in 1.0 s\n");
}

TEST_CASE("issue 9: a mesh that fails the whole-mesh check throws the check's message on any number of threads",
          "[parallel][mesh]") {
  // The seam spoils the assembled mesh before the check (the leaf checks
  // passed): on 2 and 3 threads the statistics run beside the check, on
  // the spoiled mesh too, and what they made of it is discarded.
  const Polygonal_domain_2<> d = shared("triangle_A.poly", 16);
  struct Seam {
    explicit Seam(void (*f)(Exact_mesh_2&)) { internal::tamper_mesh_for_tests = f; }
    ~Seam() { internal::tamper_mesh_for_tests = nullptr; }
  };
  auto message = [&](void (*spoil)(Exact_mesh_2&), int threads) {
    const Seam seam(spoil);
    Mesher_options o;
    o.threads = threads;
    try {
      const Quadtree_mesher_2 m(d, o);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  using Spoil = void (*)(Exact_mesh_2&);
  const std::vector<std::pair<Spoil, std::string>> spoils = {
      // A triangle turned clockwise.
      {[](Exact_mesh_2& m) { std::swap(m.triangles[m.triangles.size() / 2][1], m.triangles[m.triangles.size() / 2][2]); },
       "triangle"},
      // A triangle naming a vertex the mesh lacks (the statistics must not read it).
      {[](Exact_mesh_2& m) { m.triangles[m.triangles.size() / 3][0] = std::uint32_t(m.vertices.size() + 7); },
       "triangle"},
      // A vertex given twice (every triangle still names existing vertices).
      {[](Exact_mesh_2& m) {
         m.vertices.push_back(m.vertices[5]);
         m.vertex_origin.push_back(m.vertex_origin[5]);
       },
       "vertices 5 and "}};
  for (const auto& [spoil, start] : spoils) {
    const std::string one = message(spoil, 1);
    INFO(one);
    REQUIRE_THAT(one, Catch::StartsWith("mesh check failed: " + start));
    REQUIRE(message(spoil, 2) == one);
    REQUIRE(message(spoil, 3) == one);
  }
  // Without the seam the same domain passes.
  REQUIRE(message(nullptr, 2) == "no error");
}
