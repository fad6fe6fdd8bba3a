// The vehicle's path (arc lengths, points, tangents, projection) and the text helpers that every
// file format relies on.
#include "sim/path.h"

#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "core/text_format.h"

namespace porca::testing {
namespace {

using sim::Path;
using sim::Vec2;

TEST(Path, ArcLengthsPointsAndTangentsOfAnL) {
  const Path p({Vec2(0, 0), Vec2(3, 0), Vec2(3, 0), Vec2(3, 4)});  // the duplicate is dropped
  ASSERT_EQ(p.points().size(), 3u);
  EXPECT_DOUBLE_EQ(p.length(), 7.0);
  EXPECT_EQ(p.point_at(1.5), Vec2(1.5, 0));
  EXPECT_EQ(p.point_at(5.0), Vec2(3, 2));
  EXPECT_EQ(p.point_at(-1.0), Vec2(0, 0));  // clamped
  EXPECT_EQ(p.point_at(99.0), Vec2(3, 4));
  EXPECT_EQ(p.tangent_at(1.0), Vec2(1, 0));
  EXPECT_EQ(p.tangent_at(6.0), Vec2(0, 1));
  EXPECT_TRUE(Path({Vec2(1, 1), Vec2(1, 1)}).empty());
  EXPECT_FALSE(p.empty());
}

TEST(Path, ProjectionIsTheNearestPointsArcLength) {
  // Against brute force over a dense sampling of a zigzag, at random points.
  const Path p({Vec2(0, 0), Vec2(4, 0), Vec2(4, 3), Vec2(8, 3), Vec2(8, -2)});
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> x(-2.0, 10.0), y(-4.0, 5.0);
  for (int k = 0; k < 200; ++k) {
    const Vec2 q(x(rng), y(rng));
    double best = std::numeric_limits<double>::infinity();
    for (double s = 0.0; s <= p.length(); s += 1e-3) best = std::min(best, (p.point_at(s) - q).norm());
    EXPECT_NEAR((p.point_at(p.project(q)) - q).norm(), best, 2e-3) << q.transpose();
  }
}

TEST(Path, AWindowedProjectionDoesNotJumpToTheReturnLeg) {
  // Out along y = 0 and back along y = 0.5: near the start, the return leg is as close, but a
  // window around the vehicle's last arc length keeps it on the leg it drives.
  const Path p({Vec2(0, 0), Vec2(10, 0), Vec2(10, 0.5), Vec2(0, 0.5)});
  const Vec2 q(2.0, 0.3);
  EXPECT_GT(p.project(q), 10.0);  // globally nearest: the return leg (0.2 m away)
  EXPECT_NEAR(p.project(q, 2.0, 3.0), 2.0, 1e-12);
}

TEST(TextFormat, NumbersParseExactlyOrNotAtAll) {
  EXPECT_EQ(parse_double(" 1.25 "), 1.25);
  EXPECT_EQ(parse_double("+3"), 3.0);
  EXPECT_EQ(parse_double("-0.5e-3"), -0.5e-3);
  for (const char* bad : {"", " ", "1.2.3", "nan", "inf", "1e400", "0x10", "1,5", "--1", "1 2"}) {
    EXPECT_FALSE(parse_double(bad)) << bad;
  }
  EXPECT_EQ(parse_integer("42"), 42);
  EXPECT_EQ(parse_integer(" -7 "), -7);
  for (const char* bad : {"", "4.0", "9223372036854775808", "1e3", "x"}) EXPECT_FALSE(parse_integer(bad)) << bad;
}

TEST(TextFormat, FormattedDoublesReadBackExactlyAndShort) {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-1e6, 1e6);
  for (int k = 0; k < 2000; ++k) {
    const double v = u(rng) * std::pow(10.0, static_cast<int>(rng() % 20) - 10);
    EXPECT_EQ(parse_double(format_double(v)), v) << format_double(v);
  }
  EXPECT_EQ(format_double(0.1), "0.1");
  EXPECT_EQ(format_double(-0.0), "0");
  EXPECT_EQ(format_double(1.0 / 3.0), "0.3333333333333333");
  std::string out = "x=";
  append_double(out, 2.5);
  EXPECT_EQ(out, "x=2.5");
}

TEST(TextFormat, CsvFieldsAreSplitAndTrimmed) {
  const auto f = split_csv_line(" a , 1.5,,c \r");
  ASSERT_EQ(f.size(), 4u);
  EXPECT_EQ(f[0], "a");
  EXPECT_EQ(f[1], "1.5");
  EXPECT_EQ(f[2], "");
  EXPECT_EQ(f[3], "c");
  EXPECT_EQ(trim("\t x \n"), "x");
}

}  // namespace
}  // namespace porca::testing
