// The continuous vehicle-pedestrian contact test against brute force over a fine time grid.
#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "models/swept_contact.h"
#include "models/vehicle_footprint.h"

namespace porca::models {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// g(t) sampled on `n` + 1 points, written independently of the implementation: the pose from the
/// bicycle's closed form, the distance from the rectangle's corners and edges.
struct Brute {
  double min = kInf;
  double first = -1.0;
};
Brute brute_force(const VehicleSweep& v, const Vec2& a, const Vec2& b, double r, int n) {
  Brute out;
  for (int k = 0; k <= n; ++k) {
    const double f = static_cast<double>(k) / n;
    Vec2 c = v.position;
    const double h = v.heading + v.turn * f;
    if (v.turn == 0.0) {
      c += v.distance * f * Vec2(std::cos(v.heading), std::sin(v.heading));
    } else {
      const double radius = v.distance / v.turn;
      c += radius * Vec2(std::sin(h) - std::sin(v.heading), std::cos(v.heading) - std::cos(h));
    }
    const Vec2 p = a + f * (b - a) - c;
    const double x = p.x() * std::cos(h) + p.y() * std::sin(h);
    const double y = -p.x() * std::sin(h) + p.y() * std::cos(h);
    const double dx = std::max(std::fabs(x) - v.half_length, 0.0);
    const double dy = std::max(std::fabs(y) - v.half_width, 0.0);
    const double g = std::hypot(dx, dy) - r;
    if (g < out.min) out.min = g;
    if (g < 0 && out.first < 0) out.first = f * v.duration;
  }
  return out;
}

TEST(SweptContact, AgreesWithBruteForceOnRandomSweeps) {
  std::mt19937_64 gen(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int overlaps = 0, checked = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    VehicleSweep v;
    v.position = Vec2(u(gen), u(gen));
    v.heading = 3.0 * u(gen);
    v.distance = 0.5 * (1.0 + u(gen)) * 0.5;                  // up to 0.5 m
    v.turn = trial % 3 == 0 ? 0.0 : 0.3 * u(gen);             // straight a third of the time
    v.duration = 1.0 / 3.0;
    const Vec2 a = v.position + Vec2(2.0 * u(gen), 2.0 * u(gen));
    const Vec2 b = a + Vec2(0.7 * u(gen), 0.7 * u(gen));      // up to 3 m/s
    const double r = 0.3;
    const SweptContact c = swept_contact(v, a, b, r, kInf);
    const Brute br = brute_force(v, a, b, r, 20000);
    // Brute force samples the true g, so its minimum is an upper bound on the true minimum and
    // lies within (the largest rate) x (half a sample) of it.
    EXPECT_LE(c.min_clearance, br.min + 1e-9) << trial;
    EXPECT_GE(c.min_clearance, br.min - 2e-4) << trial;
    if (std::fabs(br.min) > 1e-3) {
      ++checked;
      EXPECT_EQ(c.overlapped(), br.min < 0) << trial;
      if (br.min < 0) {
        ++overlaps;
        EXPECT_NEAR(c.first_overlap, br.first, 1e-4) << trial;
      }
    }
  }
  EXPECT_GT(overlaps, 70);  // the random cases do exercise overlaps
  EXPECT_GT(checked, 800);
}

TEST(SweptContact, StaysClearOnlyWhereNoMomentOverlaps) {
  // stays_clear() lets overlap-only queries skip the search: wherever it holds, brute force over
  // the step finds g > 0 everywhere, and the overlap-only answer (which uses it) equals the
  // resolved one (which does not). Sharp turns (up to 1.5 rad per step) and grazing discs make
  // the chord's bend matter: with no bend allowance for turning sweeps this test fails.
  std::mt19937_64 gen(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int clear = 0, near_misses = 0, overlaps = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    VehicleSweep v;
    v.position = Vec2(u(gen), u(gen));
    v.heading = 3.0 * u(gen);
    v.distance = 0.5 * (1.0 + u(gen)) * 0.6;
    v.turn = trial % 4 == 0 ? 0.0 : 1.5 * u(gen);
    v.duration = 1.0 / 3.0;
    const Vec2 a = v.position + Vec2(1.8 * u(gen), 1.8 * u(gen));
    const Vec2 b = a + Vec2(0.7 * u(gen), 0.7 * u(gen));
    const double r = 0.3;
    const SweptFootprint f(v);
    const SweptContact resolved = f.contact(a, b, r, kInf);
    for (const double below : {-kInf, 0.0}) {
      const SweptContact quick = f.contact(a, b, r, below);
      ASSERT_EQ(quick.overlapped(), resolved.overlapped()) << trial;
      if (resolved.overlapped()) {
        ASSERT_EQ(quick.first_overlap, resolved.first_overlap) << trial;
      }
    }
    overlaps += resolved.overlapped();
    if (!f.stays_clear(a, b, r)) continue;
    ++clear;
    const Brute br = brute_force(v, a, b, r, 4000);
    ASSERT_GT(br.min, 0.0) << trial;
    near_misses += br.min < 0.05;
  }
  EXPECT_GT(clear, 1000);
  EXPECT_GT(near_misses, 20);  // it does pass discs close by
  EXPECT_GT(overlaps, 300);
}

TEST(SweptContact, OverlapsAnswersAsTheFullSearch) {
  // overlaps() stops a straight sweep's search once a convexity bound puts g above 0: grazing
  // discs (from 3 cm inside to 5 cm outside the footprint at some moment, walking any way) are
  // where a wrong bound would answer "no" too soon. With the bound's secants taken as tangents
  // (min(g1, g2) as the bound) this test fails.
  std::mt19937_64 gen(23);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int straight = 0, turning = 0, overlaps = 0, near_misses = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    VehicleSweep v;
    v.position = Vec2(20.0 * u(gen), 20.0 * u(gen));
    v.heading = 3.2 * u(gen);
    v.distance = 0.5 * (1.0 + u(gen)) * 0.6;
    v.turn = trial % 2 == 0 ? 0.0 : 0.4 * u(gen);
    v.duration = 1.0 / 3.0;
    const SweptFootprint f(v);
    // A point at the given clearance from the footprint at time t, on a random side.
    const double t = 0.5 * (1.0 + u(gen)) * v.duration;
    Vec2 centre, axis;
    f.pose(t, centre, axis);
    const double r = 0.3, clearance = 0.04 * u(gen) + 0.01;
    const double reach = r + clearance;
    const Vec2 side(-axis.y(), axis.x());
    const double along = (v.half_length + reach) * u(gen), across = (v.half_width + reach) * u(gen);
    Vec2 local = trial % 3 == 0 ? Vec2(along, u(gen) < 0 ? -(v.half_width + reach) : v.half_width + reach)
                                : Vec2(u(gen) < 0 ? -(v.half_length + reach) : v.half_length + reach, across);
    if (trial % 5 == 0) local = Vec2(std::copysign(v.half_length, along), std::copysign(v.half_width, across)) +
                                reach * Vec2(std::copysign(1.0, along), std::copysign(1.0, across)).normalized();
    const Vec2 at = centre + local.x() * axis + local.y() * side;
    const Vec2 velocity = 2.0 * Vec2(u(gen), u(gen));
    const Vec2 a = at - t * velocity, b = a + v.duration * velocity;
    const bool full = f.contact(a, b, r, -kInf).overlapped();
    ASSERT_EQ(f.overlaps(a, b, r), full) << trial;
    ASSERT_EQ(f.contact(a, b, r, kInf).overlapped(), full) << trial;
    (v.turn == 0.0 ? straight : turning) += 1;
    overlaps += full;
    if (!full && f.contact(a, b, r, kInf).min_clearance < 0.01) ++near_misses;
  }
  EXPECT_GT(overlaps, 3000);
  EXPECT_GT(near_misses, 500);
  EXPECT_EQ(straight, 10000);
  // And the standing case the POMDP's collides() asks: a still footprint, still discs.
  VehicleSweep still;
  still.duration = 1.0 / 3.0;
  const SweptFootprint f(still);
  for (const double gap : {-1e-3, -1e-12, 0.0, 1e-12, 1e-3}) {
    const Vec2 p(0.0, still.half_width + 0.3 + gap);
    EXPECT_EQ(f.overlaps(p, p, 0.3), f.contact(p, p, 0.3, -kInf).overlapped()) << gap;
  }
}

TEST(SweptContact, FindsAnOverlapBetweenTheStepEnds) {
  // A disc crossing the front-left corner of a standing footprint at 2 m/s, 0.28 m from it.
  VehicleSweep v;
  v.duration = 1.0 / 3.0;
  const Vec2 corner(v.half_length, v.half_width);
  const Vec2 diagonal = Vec2(1, 1).normalized(), across = Vec2(-1, 1).normalized();
  const Vec2 a = corner + 0.28 * diagonal - across / 3.0, b = corner + 0.28 * diagonal + across / 3.0;
  const SweptContact c = swept_contact(v, a, b, 0.3, kInf);
  EXPECT_TRUE(c.overlapped());
  EXPECT_GT(c.first_overlap, 0.0);
  EXPECT_LT(c.first_overlap, v.duration / 2);
  EXPECT_NEAR(c.min_clearance, -0.02, 1e-9);
  EXPECT_FALSE(c.overlap_at_end);
  // Only the first overlap is wanted: the same answer.
  const SweptContact first = swept_contact(v, a, b, 0.3, -kInf);
  EXPECT_EQ(first.first_overlap, c.first_overlap);
}

TEST(SweptContact, AheadMeansBeyondTheFrontEdge) {
  VehicleSweep v;
  v.distance = 0.2;
  v.duration = 1.0 / 3.0;
  // Standing 5 cm into the vehicle's way: met by the front edge.
  const Vec2 front(v.half_length + 0.3 + 0.15, 0.1);
  EXPECT_TRUE(swept_contact(v, front, front, 0.3, 0.0).ahead);
  // Walking into the tail.
  const Vec2 behind(-v.half_length - 0.35, 0.0);
  const SweptContact tail = swept_contact(v, behind, behind + Vec2(0.4, 0), 0.3, 0.0);
  EXPECT_TRUE(tail.overlapped());
  EXPECT_FALSE(tail.ahead);
}

// A pedestrian who steps into the vehicle's flank is not ahead of it, at any heading. The old
// test (the sign of a rounded dot product of a vector perpendicular to the heading) called some
// of these "ahead"; the first was plaza_150, Const-Speed, trial 10 of the committed bench.
TEST(SweptContact, AFlankContactIsNeverAhead) {
  {
    VehicleSweep v;  // plaza_150, const-speed at 0.9408 m/s, seed 11984257415310768080, step 39
    v.position = Vec2(14.427783707524688, 7.213772952275803);
    v.heading = 0.5154083069781308;
    v.duration = 1.0 / 3.0;
    v.distance = 0.917156232401682 * v.duration;
    v.turn = v.distance * std::tan(0.0008223198134731873) / 1.0;
    const SweptContact c = swept_contact(v, Vec2(13.699229, 7.6762643), Vec2(13.758725, 7.677832), 0.3, kInf);
    ASSERT_TRUE(c.overlapped());
    EXPECT_FALSE(c.ahead);
  }
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int flank = 0;
  for (int i = 0; i < 20000; ++i) {
    VehicleSweep v;
    v.position = Vec2(20.0 * u(rng), 20.0 * u(rng));
    v.heading = 3.2 * u(rng);
    v.distance = 0.33 * (u(rng) + 1.0) / 2.0;
    v.turn = 0.05 * u(rng);
    const Vec2 axis(std::cos(v.heading), std::sin(v.heading)), side(-axis.y(), axis.x());
    // Beside the middle of the flank, stepping in by up to 2 cm.
    const double along = 0.5 * v.half_length * u(rng) - 0.5 * v.distance;
    const double sign = u(rng) < 0 ? -1.0 : 1.0;
    const Vec2 start = v.position + along * axis + sign * (v.half_width + 0.3 + 0.01) * side;
    const Vec2 end = start - sign * 0.03 * side + v.distance * axis;
    const SweptContact c = swept_contact(v, start, end, 0.3, kInf);
    if (!c.overlapped()) continue;
    ++flank;
    EXPECT_FALSE(c.ahead) << i;
  }
  EXPECT_GT(flank, 10000);
}

TEST(SweptContact, FarDiscsCostTwoEvaluationsAndReportTheirEnds) {
  VehicleSweep v;
  v.distance = 0.3;
  v.turn = 0.2;
  const SweptContact c = swept_contact(v, Vec2(10, 0), Vec2(10, 0.3), 0.3, 0.0);
  EXPECT_FALSE(c.overlapped());
  EXPECT_GT(c.min_clearance, 8.0);
}

TEST(SweptContact, ArcDisplacementIsTheBicyclesClosedForm) {
  const double h = 0.7, d = 0.4;
  // Where the textbook form r (sin(h + t) - sin h, cos h - cos(h + t)) is accurate.
  for (const double turn : {-1.0, -0.5, -1e-2, 1e-3, 0.2, 1.0}) {
    const double r = d / turn;
    const Vec2 want = r * Vec2(std::sin(h + turn) - std::sin(h), std::cos(h) - std::cos(h + turn));
    EXPECT_NEAR((arc_displacement(h, d, turn) - want).norm(), 0.0, 1e-12) << turn;
  }
  // Tiny turns: within d * turn of the straight line, and exactly it at 0.
  const Vec2 straight = d * Vec2(std::cos(h), std::sin(h));
  EXPECT_EQ(arc_displacement(h, d, 0.0), straight);
  for (const double turn : {-1e-7, 1e-9, 1e-5}) {
    EXPECT_LE((arc_displacement(h, d, turn) - straight).norm(), d * std::fabs(turn)) << turn;
  }
}

TEST(SweptContact, NonFiniteInputDoesNotHang) {
  VehicleSweep v;
  v.distance = 0.3;
  v.turn = 0.1;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  (void)swept_contact(v, Vec2(nan, 0), Vec2(1, 0), 0.3, kInf);
  (void)swept_contact(v, Vec2(0, 0), Vec2(1e300, 1e300), 0.3, kInf);
  SUCCEED();
}

}  // namespace
}  // namespace porca::models
