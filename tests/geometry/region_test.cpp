// SPDX-License-Identifier: MIT
// Regions: closed primitives, half-ball sides, the DNF algebra of `Region`, typed
// compositions, predicates, and every ValidationError of the factories with its field().
#include <sabpi/geometry/region.hpp>

#include <doctest/doctest.h>

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

namespace {

using sabpi::ball;
using sabpi::box;
using sabpi::half_ball;
using sabpi::halfspace;
using sabpi::Region;
using sabpi::ValidationError;
using V2 = Eigen::Vector2d;
using V5 = Eigen::Matrix<double, 5, 1>;

constexpr double not_a_number = std::numeric_limits<double>::quiet_NaN();
constexpr double infinity = std::numeric_limits<double>::infinity();

V2 p(double x, double y) {
  return V2(x, y);
}

/// Runs `make` and returns the field() of the ValidationError it throws ("" if none).
template <class F>
std::string field_of(F make) {
  try {
    make();
  } catch (const ValidationError& e) {
    return e.field();
  }
  return "";
}

template <class F>
std::string what_of(F make) {
  try {
    make();
  } catch (const ValidationError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

static_assert(sabpi::RegionOver<sabpi::Box, V2>);
static_assert(sabpi::RegionOver<Region, V5>);
static_assert(!sabpi::RegionOver<int, V2>);

TEST_SUITE("geometry") {
  TEST_CASE("box is closed: its faces and corners belong to it") {
    const auto b = box({0, 1}, {0.0, -1.0}, {1.0, 2.0});
    SUBCASE("corners and faces") {
      for (const V2& x : {p(0, -1), p(1, -1), p(0, 2), p(1, 2), p(0.5, -1), p(1, 0.5), p(0, 0)})
        CHECK(b.contains(x));
    }
    SUBCASE("just outside each face") {
      const double eps = 1e-12;
      for (const V2& x : {p(-eps, 0), p(1 + eps, 0), p(0.5, -1 - eps), p(0.5, 2 + eps)})
        CHECK_FALSE(b.contains(x));
    }
    SUBCASE("only the chosen axes are read") {
      // box on axis 1 of a 5-D state: x[1] in [2, 3], every other coordinate free.
      const auto slab = box({1}, {2.0}, {3.0});
      V5 x = V5::Constant(1e6);
      x[1] = 3.0;
      CHECK(slab.contains(x));
      x[1] = 3.5;
      CHECK_FALSE(slab.contains(x));
    }
  }

  TEST_CASE("ball is closed and reads its axes") {
    const auto b = ball({0, 1}, {1.0, 1.0}, 1.0);
    // |(2,1) - (1,1)| = 1 exactly, on the sphere; (1.6, 1.8): 0.36 + 0.64 = 1 up to rounding,
    // so use representable points only.
    CHECK(b.contains(p(2, 1)));
    CHECK(b.contains(p(1, 0)));
    CHECK(b.contains(p(1, 1)));
    CHECK(b.contains(p(1.5, 1.5)));          // 0.25 + 0.25 = 0.5 <= 1
    CHECK_FALSE(b.contains(p(1.75, 1.75)));  // 0.5625 * 2 = 1.125 > 1
    CHECK_FALSE(b.contains(p(2 + 1e-9, 1)));
    SUBCASE("radius 0 is the centre alone") {
      const auto point = ball({0, 1}, {1.0, 1.0}, 0.0);
      CHECK(point.contains(p(1, 1)));
      CHECK_FALSE(point.contains(p(1, 1 + 1e-12)));
    }
    SUBCASE("axes {2, 0} of a 5-D state") {
      const auto b3 = ball({2, 0}, {4.0, -1.0}, 2.0);
      V5 x = V5::Zero();  // (x[2], x[0]) = (0, 0): distance sqrt(16 + 1) > 2
      CHECK_FALSE(b3.contains(x));
      x[2] = 4.0;
      x[0] = 1.0;  // (4, 1): distance 2, on the sphere
      CHECK(b3.contains(x));
    }
  }

  TEST_CASE("half_ball keeps one side of its cutting plane and the plane itself") {
    // Unit ball at the origin, cut by the plane y = 0 (cut = 1, the second axis).
    SUBCASE("upper side, y >= 0") {
      const auto h = half_ball({0, 1}, {0.0, 0.0}, 1.0, 1, true);
      CHECK(h.contains(p(0, 0.5)));
      CHECK(h.contains(p(0, 1)));
      CHECK(h.contains(p(1, 0)));  // on the plane and on the sphere
      CHECK(h.contains(p(0, 0)));  // the centre lies on the plane
      CHECK_FALSE(h.contains(p(0, -0.5)));
      CHECK_FALSE(h.contains(p(0, 1.5)));  // the right side, but outside the ball
    }
    SUBCASE("lower side, y <= 0") {
      const auto h = half_ball({0, 1}, {0.0, 0.0}, 1.0, 1, false);
      CHECK(h.contains(p(0, -0.5)));
      CHECK(h.contains(p(-1, 0)));
      CHECK_FALSE(h.contains(p(0, 0.5)));
    }
    SUBCASE("cut on the first axis, x >= 2") {
      const auto h = half_ball({0, 1}, {2.0, 0.0}, 1.0, 0, true);
      CHECK(h.contains(p(2.5, 0)));
      CHECK(h.contains(p(2, 0.9)));
      CHECK_FALSE(h.contains(p(1.5, 0)));
    }
  }

  TEST_CASE("halfspace: closed above or below") {
    const auto up = halfspace(4, 0.0);
    const auto down = halfspace(4, 0.0, false);
    V5 x = V5::Zero();
    CHECK(up.contains(x));  // x[4] = 0 on the boundary
    CHECK(down.contains(x));
    x[4] = -1e-15;
    CHECK_FALSE(up.contains(x));
    CHECK(down.contains(x));
    x[4] = 2;
    CHECK(up.contains(x));
    CHECK_FALSE(down.contains(x));
  }

  TEST_CASE("Region: | concatenates clauses and & is the cross product of clauses") {
    // Four unit boxes on a line at x in [0,1], [2,3], [4,5], [6,7] (y in [0, 1]), and a slab
    // y in [0.5, 1] that cuts each of them in half.
    const Region a = box({0, 1}, {0.0, 0.0}, {1.0, 1.0});
    const Region b = box({0, 1}, {2.0, 0.0}, {3.0, 1.0});
    const Region c = box({0, 1}, {0.0, 0.5}, {7.0, 1.0});  // slab over all boxes
    const Region d = box({0}, {2.5}, {10.0});              // x >= 2.5

    SUBCASE("union") {
      const Region u = a | b;
      CHECK(u.clauses.size() == 2);
      CHECK(u.clauses[0].size() == 1);
      CHECK(u.contains(p(0.5, 0.5)));
      CHECK(u.contains(p(2.5, 0.5)));
      CHECK_FALSE(u.contains(p(1.5, 0.5)));
      const Region u3 = u | a;
      CHECK(u3.clauses.size() == 3);
    }
    SUBCASE("(a | b) & (c | d) has 2 x 2 clauses of 2 primitives") {
      const Region r = (a | b) & (c | d);
      REQUIRE(r.clauses.size() == 4);
      for (const auto& clause : r.clauses) CHECK(clause.size() == 2);
      // By hand: a&c = [0,1]x[0.5,1], a&d = empty, b&c = [2,3]x[0.5,1], b&d = [2.5,3]x[0,1].
      CHECK(r.contains(p(0.5, 0.75)));        // a & c
      CHECK_FALSE(r.contains(p(0.5, 0.25)));  // a only
      CHECK(r.contains(p(2.2, 0.75)));        // b & c
      CHECK_FALSE(r.contains(p(2.2, 0.25)));  // b, not c, not d
      CHECK(r.contains(p(2.7, 0.25)));        // b & d
      CHECK_FALSE(r.contains(p(5, 0.75)));    // c & d but neither a nor b
    }
    SUBCASE("membership equals the boolean formula on a grid") {
      // A second method: the same formula on the primitives' own answers, at 40 x 12 points.
      const Region r = ((a | b) & (c | d)) | (a & d);
      for (int i = -2; i < 38; ++i)
        for (int j = -1; j < 11; ++j) {
          const V2 x = p(0.25 * i, 0.125 * j);
          const bool in_a = a.contains(x), in_b = b.contains(x), in_c = c.contains(x),
                     in_d = d.contains(x);
          const bool expected = ((in_a || in_b) && (in_c || in_d)) || (in_a && in_d);
          CHECK(r.contains(x) == expected);
        }
    }
    SUBCASE("the empty Region contains nothing") {
      const Region empty;
      CHECK_FALSE(empty.contains(p(0, 0)));
      CHECK(empty.max_axis() == -1);
      CHECK((empty & a).clauses.empty());  // cross product with no clause
      CHECK((empty | a).clauses.size() == 1);
    }
    SUBCASE("max_axis over every primitive kind") {
      const Region r = Region(box({0, 1}, {0.0, 0.0}, {1.0, 1.0})) |
                       (Region(ball({2}, {0.0}, 1.0)) & Region(halfspace(4, 0.0)));
      CHECK(r.max_axis() == 4);
      CHECK(Region(half_ball({3, 1}, {0.0, 0.0}, 1.0, 0)).max_axis() == 3);
    }
  }

  TEST_CASE("typed compositions & | ! and their types") {
    const auto a = box({0, 1}, {0.0, 0.0}, {2.0, 2.0});
    const auto b = ball({0, 1}, {2.0, 2.0}, 1.0);
    const auto right = sabpi::predicate([](const auto& x) { return x[0] > 1.0; });
    using Right = std::remove_cvref_t<decltype(right)>;

    // Two Region-convertible primitives compose into the runtime Region; anything else into
    // a typed tree.
    static_assert(std::is_same_v<decltype(a & b), Region>);
    static_assert(std::is_same_v<decltype(a | b), Region>);
    static_assert(std::is_same_v<decltype(a & right), sabpi::Intersection<sabpi::Box, Right>>);
    static_assert(std::is_same_v<decltype(right | b), sabpi::Union<Right, sabpi::Ball>>);
    static_assert(std::is_same_v<decltype(!a), sabpi::Complement<sabpi::Box>>);
    static_assert(std::is_same_v<decltype(!(a & b)), sabpi::Complement<Region>>);

    const auto inter = a & right;              // x in (1, 2], y in [0, 2]
    const auto uni = right | b;                // x > 1, or within 1 of (2, 2)
    const auto outside = !a;                   // not in the box
    const auto lens_minus = (a & b) & !right;  // a and b, with x <= 1
    CHECK(inter.contains(p(1.5, 1)));
    CHECK(inter.contains(p(2, 2)));
    CHECK_FALSE(inter.contains(p(1, 1)));  // predicate is strict
    CHECK_FALSE(inter.contains(p(1.5, 2.5)));
    CHECK(uni.contains(p(5, -5)));
    CHECK(uni.contains(p(1, 2)));  // on b's sphere, x = 1 not > 1
    CHECK_FALSE(uni.contains(p(0.5, 0.5)));
    CHECK(outside.contains(p(-0.1, 1)));
    CHECK_FALSE(outside.contains(p(0, 0)));  // the box is closed, so its complement is open
    CHECK_FALSE(outside.contains(p(2, 2)));
    // a & b is the lens around (1.5..2, 1.5..2) plus the point (1, 2): b reaches x = 1 at y = 2.
    CHECK(lens_minus.contains(p(1, 2)));
    CHECK_FALSE(lens_minus.contains(p(1.5, 1.5)));  // in a and b, but x > 1
    CHECK((!(!a)).contains(p(1, 1)) == a.contains(p(1, 1)));
  }

  TEST_CASE("predicate fuel > 0 on a 5-D state") {
    // State (x, y, theta, v, fuel): fuel is x[4].
    const auto fuel_left = sabpi::predicate([](const V5& x) { return x[4] > 0; });
    static_assert(sabpi::RegionOver<decltype(fuel_left), V5>);
    V5 x;
    x << 1, 2, 3, 4, 0.5;
    CHECK(fuel_left.contains(x));
    x[4] = 0;
    CHECK_FALSE(fuel_left.contains(x));  // strictly positive
    x[4] = std::numeric_limits<double>::denorm_min();
    CHECK(fuel_left.contains(x));
    x[4] = -1;
    CHECK_FALSE(fuel_left.contains(x));
    SUBCASE("combined with a box on the position") {
      const auto goal = box({0, 1}, {0.0, 0.0}, {1.0, 1.0}) & fuel_left;
      V5 y;
      y << 0.5, 0.5, 0, 0, 1;
      CHECK(goal.contains(y));
      y[4] = 0;
      CHECK_FALSE(goal.contains(y));
      y[4] = 1;
      y[0] = 1.5;
      CHECK_FALSE(goal.contains(y));
    }
  }

  TEST_CASE("every ValidationError of the factories names its field") {
    SUBCASE("box") {
      CHECK(field_of([] { box({}, {}, {}); }) == "box.axes");
      CHECK(field_of([] { box({0, 1, 2, 3}, {0, 0, 0, 0}, {1, 1, 1, 1}); }) == "box.axes");
      CHECK(field_of([] { box({0, -1}, {0, 0}, {1, 1}); }) == "box.axes");
      CHECK(field_of([] { box({0, 1}, {0.0}, {1.0, 1.0}); }) == "box.lo");
      CHECK(field_of([] { box({0, 1}, {0.0, 0.0}, {1.0, 1.0, 1.0}); }) == "box.hi");
      CHECK(field_of([] { box({0, 1}, {0.0, not_a_number}, {1.0, 1.0}); }) == "box.lo[1]");
      CHECK(field_of([] { box({0, 1}, {0.0, 0.0}, {not_a_number, 1.0}); }) == "box.hi[0]");
      CHECK(field_of([] { box({0, 1}, {0.0, 1.0}, {1.0, 1.0}); }) == "box.hi[1]");  // lo == hi
      CHECK(field_of([] { box({0}, {2.0}, {1.0}); }) == "box.hi[0]");               // lo > hi
      CHECK(what_of([] { box({0}, {2.0}, {1.0}); }) ==
            "box.hi[0] = 1: the box is empty: hi must exceed lo = 2");
      CHECK(what_of([] {
              box({0, -1}, {0, 0}, {1, 1});
            }) == "box.axes = -1: a state coordinate is >= 0");
      CHECK_NOTHROW(box({0}, {1.0}, {1.0 + 1e-12}));
    }
    SUBCASE("ball") {
      CHECK(field_of([] { ball({0, 1}, {0.0, 0.0}, -1.0); }) == "ball.radius");
      CHECK(what_of([] {
              ball({0, 1}, {0.0, 0.0}, -1.0);
            }) == "ball.radius = -1: must be finite and >= 0");
      CHECK(field_of([] { ball({0, 1}, {0.0, 0.0}, not_a_number); }) == "ball.radius");
      CHECK(field_of([] { ball({0, 1}, {0.0, 0.0}, infinity); }) == "ball.radius");
      CHECK(field_of([] { ball({0, 1}, {not_a_number, 0.0}, 1.0); }) == "ball.center[0]");
      CHECK(field_of([] { ball({0, 1}, {0.0}, 1.0); }) == "ball.center");
      CHECK(field_of([] { ball({}, {}, 1.0); }) == "ball.axes");
      CHECK(field_of([] { ball({-2}, {0.0}, 1.0); }) == "ball.axes");
    }
    SUBCASE("half_ball") {
      CHECK(field_of([] { half_ball({0, 1}, {0.0, 0.0}, 1.0, 2); }) == "half_ball.cut");
      CHECK(field_of([] { half_ball({0, 1}, {0.0, 0.0}, 1.0, -1); }) == "half_ball.cut");
      CHECK(field_of([] { half_ball({0, 1}, {0.0, 0.0}, -0.5, 0); }) == "ball.radius");
      CHECK_NOTHROW(half_ball({0, 1, 2}, {0.0, 0.0, 0.0}, 1.0, 2));
    }
    SUBCASE("halfspace") {
      CHECK(field_of([] { halfspace(-1, 0.0); }) == "halfspace.axis");
      CHECK(field_of([] { halfspace(0, not_a_number); }) == "halfspace.value");
      CHECK(what_of([] { halfspace(0, not_a_number); }).rfind("halfspace.value = ", 0) == 0);
      CHECK_NOTHROW(halfspace(0, -infinity));  // x >= -infinity: every state
    }
    SUBCASE("ValidationError is an invalid_argument with value() text") {
      try {
        box({0}, {3.0}, {0.5});
        FAIL("box did not throw");
      } catch (const std::invalid_argument& e) {
        const auto* v = dynamic_cast<const ValidationError*>(&e);
        REQUIRE(v != nullptr);
        CHECK(v->value() == "0.5");
      }
    }
  }
}
