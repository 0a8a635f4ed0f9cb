// Animation: the shared Catmull-Rom and spin functions (schema/animation.h), the flattening of
// groups into static and animated nodes, and compiled scenes played back by the runtime's
// NodeAnimator. Expected values come from the formulas, not from the code under test.
#include "anim/node_animator.h"
#include "animation.h"
#include "blob/blob.h"
#include "compile.h"
#include "flatten/flatten.h"
#include "test_util.h"
#include "xml/scene_reader.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace orrery {
namespace {

using test::tmp_path;
using test::write_text;

constexpr double kPi = 3.14159265358979323846;

::testing::AssertionResult near(glm::vec3 got, glm::vec3 want, float tolerance = 1e-4f) {
    if (glm::length(got - want) <= tolerance) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure()
           << "(" << got.x << ", " << got.y << ", " << got.z << ") is not (" << want.x << ", "
           << want.y << ", " << want.z << ")";
}

::testing::AssertionResult near(const glm::mat4& got, const glm::mat4& want,
                                float tolerance = 1e-5f) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!(std::fabs(got[c][r] - want[c][r]) <= tolerance))
                return ::testing::AssertionFailure() << "element [" << c << "][" << r << "] is "
                                                     << got[c][r] << ", not " << want[c][r];
    return ::testing::AssertionSuccess();
}

bool finite(const glm::mat4& m) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isfinite(m[c][r])) return false;
    return true;
}

bool same_bits(const glm::mat4& a, const glm::mat4& b) {
    return std::memcmp(&a, &b, sizeof(glm::mat4)) == 0;
}

glm::vec3 origin_of(const glm::mat4& m) {
    return glm::vec3(m[3]);
}

// The Catmull-Rom loop written out from its definition, in double: the point at segment i,
// local t, with tension 0.5.
glm::dvec3 catmull_rom_reference(const std::vector<glm::vec3>& p, double s) {
    const size_t n = p.size();
    const double scaled = s * static_cast<double>(n);
    const size_t i = static_cast<size_t>(std::floor(scaled)) % n;
    const double t = scaled - std::floor(scaled);
    const glm::dvec3 p0 = p[(i + n - 1) % n], p1 = p[i], p2 = p[(i + 1) % n], p3 = p[(i + 2) % n];
    return 0.5 * ((2.0 * p1) + (-p0 + p2) * t + (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3) * t * t +
                  (-p0 + 3.0 * p1 - 3.0 * p2 + p3) * t * t * t);
}

const std::vector<glm::vec3> kWobbly = {{1.0f, 0.0f, 0.5f},  {0.0f, 2.0f, 1.0f},
                                        {-1.5f, 0.5f, 0.0f}, {0.2f, -1.0f, -2.0f},
                                        {3.0f, 1.0f, 0.0f},  {2.0f, -0.5f, 1.5f}};

// ---- Catmull-Rom ----------------------------------------------------------------------------

TEST(AnimCatmullRom, PassesThroughEachControlPoint) {
    for (size_t count : {4u, 5u, 6u}) {
        const std::vector<glm::vec3> points(kWobbly.begin(), kWobbly.begin() + count);
        for (size_t i = 0; i < count; ++i) {
            const double s = static_cast<double>(i) / static_cast<double>(count);
            const anim::CurveSample sample = anim::catmull_rom_loop(points.data(), count, s);
            EXPECT_TRUE(near(sample.position, points[i], 1e-5f))
                << "point " << i << " of " << count;
        }
    }
}

TEST(AnimCatmullRom, MatchesTheDefinitionBetweenPoints) {
    for (double s = 0.0; s < 1.0; s += 0.0371) {
        const glm::dvec3 want = catmull_rom_reference(kWobbly, s);
        const anim::CurveSample got = anim::catmull_rom_loop(kWobbly.data(), kWobbly.size(), s);
        EXPECT_TRUE(near(got.position, glm::vec3(want), 1e-4f)) << "s = " << s;
    }
}

TEST(AnimCatmullRom, TangentIsContinuousAcrossSegments) {
    const size_t n = kWobbly.size();
    for (size_t i = 0; i < n; ++i) {
        const double s = static_cast<double>(i) / static_cast<double>(n);
        const double h = 1e-6;
        const glm::vec3 before =
            anim::catmull_rom_loop(kWobbly.data(), n, s == 0.0 ? 1.0 - h : s - h).tangent;
        const glm::vec3 after = anim::catmull_rom_loop(kWobbly.data(), n, s + h).tangent;
        EXPECT_TRUE(near(before, after, 1e-3f * glm::length(after))) << "at point " << i;
        // At a control point, Catmull-Rom's tangent is along the chord of its neighbours.
        const glm::vec3 chord = kWobbly[(i + 1) % n] - kWobbly[(i + n - 1) % n];
        const glm::vec3 at = anim::catmull_rom_loop(kWobbly.data(), n, s).tangent;
        EXPECT_GT(glm::dot(glm::normalize(at), glm::normalize(chord)), 0.99999f)
            << "at point " << i;
    }
}

TEST(AnimCatmullRom, TangentPointsAlongTheMotion) {
    // The tangent has the direction of the position's derivative, found by finite differences.
    const size_t n = kWobbly.size();
    for (double s = 0.013; s < 1.0; s += 0.05) {
        const double h = 1e-4;
        const glm::vec3 ahead = anim::catmull_rom_loop(kWobbly.data(), n, s + h).position;
        const glm::vec3 behind = anim::catmull_rom_loop(kWobbly.data(), n, s - h).position;
        const glm::vec3 tangent = anim::catmull_rom_loop(kWobbly.data(), n, s).tangent;
        EXPECT_GT(glm::dot(glm::normalize(ahead - behind), glm::normalize(tangent)), 0.9999f)
            << "s = " << s;
    }
}

TEST(AnimCatmullRom, TangentIsTheDerivativeWithinTheSegment) {
    // animation.h: "derivative within the segment (d/dt, t ∈ [0,1))": with every segment taking
    // 1/n of the loop, dP/dt = dP/ds / n.
    const size_t n = kWobbly.size();
    for (double s : {0.1, 0.37, 0.81}) {
        const double h = 1e-4;
        const glm::dvec3 derivative =
            (catmull_rom_reference(kWobbly, s + h) - catmull_rom_reference(kWobbly, s - h)) /
            (2.0 * h);
        const glm::vec3 tangent = anim::catmull_rom_loop(kWobbly.data(), n, s).tangent;
        const double per_segment = glm::length(derivative) / static_cast<double>(n);
        EXPECT_NEAR(glm::length(tangent), per_segment, 1e-2 * per_segment)
            << "s = " << s << ": |dP/ds| is " << glm::length(derivative) << ", which is " << n
            << " times |dP/dt| within a segment";
    }
}

TEST(AnimLoopFraction, NegativeAndLargeTimes) {
    EXPECT_DOUBLE_EQ(anim::loop_fraction(0.0, 10.0), 0.0);
    EXPECT_DOUBLE_EQ(anim::loop_fraction(2.5, 10.0), 0.25);
    EXPECT_DOUBLE_EQ(anim::loop_fraction(25.0, 10.0), 0.5);
    EXPECT_DOUBLE_EQ(anim::loop_fraction(10.0, 10.0), 0.0);
    EXPECT_DOUBLE_EQ(anim::loop_fraction(-2.5, 10.0), 0.75);
    EXPECT_DOUBLE_EQ(anim::loop_fraction(-10.0, 10.0), 0.0);
    EXPECT_DOUBLE_EQ(anim::loop_fraction(-12.5, 10.0), 0.75);
    EXPECT_NEAR(anim::loop_fraction(1e9 + 2.5, 10.0), 0.25, 1e-9);
    EXPECT_NEAR(anim::loop_fraction(-1e9 - 2.5, 10.0), 0.75, 1e-9);
    EXPECT_NEAR(anim::loop_fraction(86400.0 * 365 + 1.0, 4.0), 0.25, 1e-9);
    for (double time : {-1e-12, -7.0, -1e12, 1e12, 3.999999999, 1e-300}) {
        const double f = anim::loop_fraction(time, 4.0);
        EXPECT_GE(f, 0.0) << "time " << time;
        EXPECT_LT(f, 1.0) << "time " << time;
    }
}

TEST(AnimLoopFraction, StaysBelowOneJustBeforeZero) {
    // animation.h promises [0, 1) "for any time including negative". Just below 0, fmod gives
    // a tiny negative fraction, and adding 1 to it rounds to exactly 1.
    for (double time : {-1e-300, -1e-17, -1e-16}) {
        const double f = anim::loop_fraction(time, 4.0);
        EXPECT_GE(f, 0.0) << "time " << time;
        EXPECT_LT(f, 1.0) << "time " << time << ": the fraction must stay in [0, 1)";
    }
}

// ---- spins and curves -----------------------------------------------------------------------

TEST(AnimSpin, QuarterPeriodIsNinetyDegreesAboutY) {
    const double period = 8.0;
    for (double time : {2.0, 2.0 + 8.0, 2.0 - 8.0, 2.0 + 800.0}) {
        const glm::mat4 m = anim::spin_matrix({0.0f, 1.0f, 0.0f}, period, time);
        // glRotate(90, 0, 1, 0): +X to −Z, +Z to +X, Y fixed.
        EXPECT_TRUE(near(glm::vec3(m * glm::vec4(1, 0, 0, 0)), {0, 0, -1}, 1e-5f)) << time;
        EXPECT_TRUE(near(glm::vec3(m * glm::vec4(0, 0, 1, 0)), {1, 0, 0}, 1e-5f)) << time;
        EXPECT_TRUE(near(glm::vec3(m * glm::vec4(0, 1, 0, 0)), {0, 1, 0}, 1e-5f)) << time;
        EXPECT_TRUE(near(origin_of(m), {0, 0, 0}, 0.0f));
    }
    // Half a period turns +X to −X; a whole one is the identity; an unnormalised axis is fine.
    EXPECT_TRUE(near(glm::vec3(anim::spin_matrix({0, 3, 0}, 8.0, 4.0) * glm::vec4(1, 0, 0, 0)),
                     {-1, 0, 0}, 1e-5f));
    EXPECT_TRUE(near(anim::spin_matrix({0, 1, 0}, 8.0, 8.0), glm::mat4(1.0f)));
    // Any time: a rotation by 360°·t/T.
    for (double time : {0.3, 1.7, 5.9, -3.1}) {
        const double angle = 2.0 * kPi * time / 8.0;
        const glm::mat4 m = anim::spin_matrix({0, 1, 0}, 8.0, time);
        EXPECT_TRUE(near(glm::vec3(m * glm::vec4(1, 0, 0, 0)),
                         {float(std::cos(angle)), 0.0f, float(-std::sin(angle))}, 1e-5f))
            << time;
    }
}

// The frame curve_matrix builds: X along the tangent, Y as close to world +Y as allowed.
void expect_orthonormal(const glm::mat4& m) {
    const glm::vec3 x(m[0]), y(m[1]), z(m[2]);
    EXPECT_NEAR(glm::length(x), 1.0f, 1e-5f);
    EXPECT_NEAR(glm::length(y), 1.0f, 1e-5f);
    EXPECT_NEAR(glm::length(z), 1.0f, 1e-5f);
    EXPECT_NEAR(glm::dot(x, y), 0.0f, 1e-5f);
    EXPECT_NEAR(glm::dot(y, z), 0.0f, 1e-5f);
    EXPECT_NEAR(glm::dot(z, x), 0.0f, 1e-5f);
    EXPECT_TRUE(near(glm::cross(x, y), z, 1e-5f)) << "right-handed";
}

TEST(AnimCurve, AlignTurnsXAlongTheTangent) {
    const std::vector<glm::vec3> circle = {{2, 0, 0}, {0, 0, -2}, {-2, 0, 0}, {0, 0, 2}};
    const double period = 4.0;
    for (double time = 0.0; time < 4.0; time += 0.173) {
        const glm::mat4 m = anim::curve_matrix(circle.data(), 4, period, true, time);
        const anim::CurveSample sample =
            anim::catmull_rom_loop(circle.data(), 4, anim::loop_fraction(time, period));
        EXPECT_TRUE(near(origin_of(m), sample.position, 1e-6f));
        EXPECT_TRUE(near(glm::vec3(m[0]), glm::normalize(sample.tangent), 1e-5f)) << time;
        EXPECT_TRUE(near(glm::vec3(m[1]), {0, 1, 0}, 1e-5f)) << "a level curve keeps Y up";
        expect_orthonormal(m);
        // Without align, only the translation.
        const glm::mat4 plain = anim::curve_matrix(circle.data(), 4, period, false, time);
        EXPECT_TRUE(near(plain, glm::translate(glm::mat4(1.0f), sample.position), 0.0f));
    }
    // At t = 0 the object is at the first point heading towards the second: the tangent there
    // is half the chord from the last point to the second, (0, 0, −2).
    const glm::mat4 start = anim::curve_matrix(circle.data(), 4, period, true, 0.0);
    EXPECT_TRUE(near(origin_of(start), {2, 0, 0}, 1e-6f));
    EXPECT_TRUE(near(glm::vec3(start[0]), {0, 0, -1}, 1e-6f));
}

TEST(AnimCurve, VerticalTangentIsFinite) {
    // Up the Y axis and back: at the second point the tangent is exactly +Y, at the fourth −Y,
    // and at the first and third the curve stops.
    const std::vector<glm::vec3> vertical = {{0, 0, 0}, {0, 1, 0}, {0, 2, 0}, {0, 1, 0}};
    for (double time : {1.0, 3.0}) {
        const glm::mat4 m = anim::curve_matrix(vertical.data(), 4, 4.0, true, time);
        ASSERT_TRUE(finite(m)) << "time " << time;
        EXPECT_TRUE(near(glm::vec3(m[0]), {0, time == 1.0 ? 1.0f : -1.0f, 0}, 1e-6f));
        EXPECT_TRUE(near(origin_of(m), {0, 1, 0}, 1e-6f));
        expect_orthonormal(m);
    }
    // A helix-like loop whose tangent passes near vertical, sampled densely.
    const std::vector<glm::vec3> steep = {
        {0, 0, 0}, {1e-4f, 5, 0}, {0, 10, 1e-4f}, {-1e-4f, 5, 0}, {0, 0, -1e-4f}};
    for (double time = -10.0; time < 10.0; time += 0.01) {
        const glm::mat4 m = anim::curve_matrix(steep.data(), steep.size(), 5.0, true, time);
        ASSERT_TRUE(finite(m)) << "time " << time;
        if (glm::length(glm::vec3(m[0])) > 0.5f) expect_orthonormal(m);
    }
    for (double time = 0.0; time < 4.0; time += 0.01)
        ASSERT_TRUE(finite(anim::curve_matrix(vertical.data(), 4, 4.0, true, time))) << time;
}

TEST(AnimCurve, PureFunctionOfTime) {
    const glm::mat4 first = anim::curve_matrix(kWobbly.data(), kWobbly.size(), 3.0, true, 1.234);
    for (double other : {0.0, 7.7, -2.0, 1e6})
        (void)anim::curve_matrix(kWobbly.data(), kWobbly.size(), 3.0, true, other);
    EXPECT_TRUE(
        same_bits(first, anim::curve_matrix(kWobbly.data(), kWobbly.size(), 3.0, true, 1.234)));
    const glm::mat4 spin = anim::spin_matrix({1, 1, 0}, 3.0, 1.234);
    (void)anim::spin_matrix({1, 1, 0}, 3.0, 99.0);
    EXPECT_TRUE(same_bits(spin, anim::spin_matrix({1, 1, 0}, 3.0, 1.234)));
    // One period later is the same frame.
    EXPECT_TRUE(near(
        first, anim::curve_matrix(kWobbly.data(), kWobbly.size(), 3.0, true, 1.234 + 3.0), 1e-4f));
}

// ---- flatten_groups -------------------------------------------------------------------------

TransformOp translate(glm::vec3 v) {
    TransformOp op;
    op.kind = TransformKind::Translate;
    op.vector = v;
    return op;
}
TransformOp rotate(float degrees, glm::vec3 axis) {
    TransformOp op;
    op.kind = TransformKind::Rotate;
    op.angle_degrees = degrees;
    op.vector = axis;
    return op;
}
TransformOp scale(glm::vec3 v) {
    TransformOp op;
    op.kind = TransformKind::Scale;
    op.vector = v;
    return op;
}
TransformOp spin(float period, glm::vec3 axis) {
    TransformOp op;
    op.kind = TransformKind::Spin;
    op.period = period;
    op.vector = axis;
    return op;
}
TransformOp curve(float period, bool align, std::vector<glm::vec3> points) {
    TransformOp op;
    op.kind = TransformKind::Curve;
    op.period = period;
    op.align = align;
    op.points = std::move(points);
    return op;
}
Group group(int parent, std::vector<TransformOp> transforms, int line) {
    Group g;
    g.parent = parent;
    g.transforms = std::move(transforms);
    g.line = line;
    return g;
}

glm::mat4 T(glm::vec3 v) {
    return glm::translate(glm::mat4(1.0f), v);
}
glm::mat4 R(float degrees, glm::vec3 axis) {
    return glm::rotate(glm::mat4(1.0f), glm::radians(degrees), glm::normalize(axis));
}
glm::mat4 S(glm::vec3 v) {
    return glm::scale(glm::mat4(1.0f), v);
}

TEST(AnimFlatten, StaticFirstAnimatedAfterParentFirst) {
    const std::vector<Group> groups = {
        group(-1, {translate({1, 0, 0})}, 10),     // 0 static root
        group(0, {spin(4, {0, 1, 0})}, 11),        // 1 animated
        group(1, {translate({0, 1, 0})}, 12),      // 2 static, under an animated parent
        group(0, {scale({2, 2, 2})}, 13),          // 3 static
        group(-1, {}, 14),                         // 4 static root, no transforms
        group(2, {}, 15),                          // 5 static under animated
        group(-1, {curve(2, false, kWobbly)}, 16), // 6 animated root
        group(3, {rotate(30, {0, 0, 1})}, 17),     // 7 static
    };
    const FlatScene flat = flatten_groups(groups);
    ASSERT_EQ(flat.nodes.size(), groups.size());
    ASSERT_EQ(flat.group_node.size(), groups.size());
    EXPECT_EQ(flat.first_animated, 4u) << "groups 0, 3, 4, 7 are static";
    // Static nodes in the IR's order, then the animated ones in the IR's order.
    const std::vector<int> expected_lines = {10, 13, 14, 17, 11, 12, 15, 16};
    for (size_t i = 0; i < flat.nodes.size(); ++i) {
        EXPECT_EQ(flat.nodes[i].line, expected_lines[i]) << "node " << i;
        EXPECT_LT(flat.nodes[i].parent, static_cast<int>(i)) << "parent first";
        EXPECT_EQ(flat.nodes[i].ops.empty(), i < flat.first_animated) << "node " << i;
    }
    for (size_t g = 0; g < groups.size(); ++g) {
        const int node = flat.group_node[g];
        ASSERT_GE(node, 0);
        EXPECT_EQ(flat.nodes[node].line, groups[g].line);
        const int parent = groups[g].parent;
        EXPECT_EQ(flat.nodes[node].parent, parent < 0 ? -1 : flat.group_node[parent]);
    }
}

TEST(AnimFlatten, StaticChainIsBaked) {
    const std::vector<Group> groups = {
        group(-1, {translate({1, 2, 3}), rotate(90, {0, 1, 0})}, 1),
        group(0, {scale({2, 1, 1}), translate({0, 0, 5})}, 2),
        group(1, {rotate(45, {1, 0, 0})}, 3),
    };
    const FlatScene flat = flatten_groups(groups);
    const glm::mat4 world0 = T({1, 2, 3}) * R(90, {0, 1, 0});
    const glm::mat4 world1 = world0 * S({2, 1, 1}) * T({0, 0, 5});
    const glm::mat4 world2 = world1 * R(45, {1, 0, 0});
    EXPECT_TRUE(near(flat.nodes[flat.group_node[0]].world, world0));
    EXPECT_TRUE(near(flat.nodes[flat.group_node[1]].world, world1));
    EXPECT_TRUE(near(flat.nodes[flat.group_node[2]].world, world2));
    for (const FlatNode& n : flat.nodes)
        EXPECT_TRUE(n.ops.empty());
    // The origin of the deepest group, worked by hand: T(1,2,3)·R90y·S·T(0,0,5) takes the origin
    // to (1,2,3) + R90y·(0,0,5) = (1,2,3) + (5,0,0).
    EXPECT_TRUE(near(origin_of(flat.nodes[flat.group_node[2]].world), {6, 2, 3}, 1e-5f));
    EXPECT_EQ(flat.first_animated, 3u);
}

TEST(AnimFlatten, AnimatedGroupFoldsStaticRuns) {
    const std::vector<Group> groups = {
        group(-1, {translate({1, 0, 0}), spin(8, {0, 1, 0}), translate({0, 0, 2})}, 1),
        group(-1,
              {translate({1, 0, 0}), scale({2, 2, 2}), spin(3, {1, 0, 0}), rotate(90, {0, 0, 1}),
               translate({0, 1, 0}), curve(5, true, kWobbly)},
              2),
        group(-1, {spin(2, {0, 0, 1})}, 3),
        group(-1, {translate({0, 0, 0}), spin(2, {0, 0, 1}), scale({1, 1, 1})}, 4),
    };
    const FlatScene flat = flatten_groups(groups);
    {
        const FlatNode& n = flat.nodes[flat.group_node[0]];
        ASSERT_EQ(n.ops.size(), 3u);
        EXPECT_EQ(n.ops[0].kind, AnimKind::Matrix);
        EXPECT_TRUE(near(n.ops[0].matrix, T({1, 0, 0})));
        EXPECT_EQ(n.ops[1].kind, AnimKind::Spin);
        EXPECT_EQ(n.ops[1].period, 8.0f);
        EXPECT_TRUE(near(n.ops[1].axis, {0, 1, 0}, 0.0f));
        EXPECT_EQ(n.ops[2].kind, AnimKind::Matrix);
        EXPECT_TRUE(near(n.ops[2].matrix, T({0, 0, 2})));
    }
    {
        const FlatNode& n = flat.nodes[flat.group_node[1]];
        ASSERT_EQ(n.ops.size(), 4u);
        EXPECT_EQ(n.ops[0].kind, AnimKind::Matrix);
        EXPECT_TRUE(near(n.ops[0].matrix, T({1, 0, 0}) * S({2, 2, 2})));
        EXPECT_EQ(n.ops[1].kind, AnimKind::Spin);
        EXPECT_EQ(n.ops[2].kind, AnimKind::Matrix);
        EXPECT_TRUE(near(n.ops[2].matrix, R(90, {0, 0, 1}) * T({0, 1, 0})));
        EXPECT_EQ(n.ops[3].kind, AnimKind::Curve);
        EXPECT_TRUE(n.ops[3].align);
        EXPECT_EQ(n.ops[3].period, 5.0f);
        EXPECT_EQ(n.ops[3].points, kWobbly);
    }
    {
        const FlatNode& n = flat.nodes[flat.group_node[2]];
        ASSERT_EQ(n.ops.size(), 1u);
        EXPECT_EQ(n.ops[0].kind, AnimKind::Spin);
    }
    {
        // Identity runs add no op.
        const FlatNode& n = flat.nodes[flat.group_node[3]];
        ASSERT_EQ(n.ops.size(), 1u);
        EXPECT_EQ(n.ops[0].kind, AnimKind::Spin);
    }
    // A node's world at t = 0 is the product of its ops at t = 0.
    const FlatNode& n0 = flat.nodes[flat.group_node[0]];
    EXPECT_TRUE(near(n0.world, T({1, 0, 0}) * T({0, 0, 2})));
    // And evaluate_node at T/4: translate, spin by 90° about Y, translate (0,0,2) → (1,0,0) +
    // R90y·(0,0,2) = (3, 0, 0).
    std::vector<glm::mat4> worlds(flat.nodes.size());
    for (size_t i = 0; i < flat.nodes.size(); ++i)
        worlds[i] = evaluate_node(flat.nodes[i], worlds, 2.0);
    EXPECT_TRUE(near(origin_of(worlds[flat.group_node[0]]), {3, 0, 0}, 1e-5f));
}

TEST(AnimFlatten, StaticChildOfAnimatedParentGetsOneIdentityOp) {
    const std::vector<Group> groups = {
        group(-1, {spin(4, {0, 1, 0})}, 1),
        group(0, {}, 2),
        group(1, {translate({3, 0, 0})}, 3),
    };
    const FlatScene flat = flatten_groups(groups);
    EXPECT_EQ(flat.first_animated, 0u);
    const FlatNode& empty = flat.nodes[flat.group_node[1]];
    ASSERT_EQ(empty.ops.size(), 1u);
    EXPECT_EQ(empty.ops[0].kind, AnimKind::Matrix);
    EXPECT_TRUE(near(empty.ops[0].matrix, glm::mat4(1.0f), 0.0f));
    const FlatNode& moved = flat.nodes[flat.group_node[2]];
    ASSERT_EQ(moved.ops.size(), 1u);
    EXPECT_EQ(moved.ops[0].kind, AnimKind::Matrix);
    EXPECT_TRUE(near(moved.ops[0].matrix, T({3, 0, 0})));
    // It follows its parent: at T/4 the spin takes (3,0,0) to (0,0,−3).
    std::vector<glm::mat4> worlds(flat.nodes.size());
    for (size_t i = 0; i < flat.nodes.size(); ++i)
        worlds[i] = evaluate_node(flat.nodes[i], worlds, 1.0);
    EXPECT_TRUE(near(origin_of(worlds[flat.group_node[2]]), {0, 0, -3}, 1e-5f));
}

TEST(AnimFlatten, LightsOnStaticGroupsMoveToWorldSpace) {
    const std::vector<Group> groups = {
        group(-1, {translate({0, 5, 0}), rotate(90, {0, 0, 1})}, 1), // static
        group(-1, {spin(4, {0, 1, 0})}, 2),                          // animated
        group(1, {translate({1, 0, 0})}, 3),                         // animated (by parent)
    };
    const FlatScene flat = flatten_groups(groups);
    std::vector<Light> lights(4);
    lights[0].type = LightType::Point;
    lights[0].position = {1, 0, 0};
    lights[0].group = 0;
    lights[0].line = 20;
    lights[1].type = LightType::Spot;
    lights[1].position = {0, 0, 0};
    lights[1].direction = {1, 0, 0};
    lights[1].cutoff_degrees = 30;
    lights[1].group = 0;
    lights[1].line = 21;
    lights[2].type = LightType::Directional;
    lights[2].direction = {0, 1, 0};
    lights[2].group = 2;
    lights[2].line = 22;
    lights[3].type = LightType::Point;
    lights[3].position = {7, 8, 9};
    lights[3].group = -1;
    lights[3].line = 23;
    const std::vector<FlatLight> out = flatten_lights(lights, flat);
    ASSERT_EQ(out.size(), 4u);
    // Static group: T(0,5,0)·R90z takes (1,0,0) to (0,6,0) and the direction +X to +Y.
    EXPECT_EQ(out[0].node, -1);
    EXPECT_TRUE(near(out[0].position, {0, 6, 0}, 1e-5f));
    EXPECT_EQ(out[0].line, 20);
    EXPECT_EQ(out[1].node, -1);
    EXPECT_EQ(out[1].type, LightType::Spot);
    EXPECT_TRUE(near(out[1].position, {0, 5, 0}, 1e-5f));
    EXPECT_TRUE(near(out[1].direction, {0, 1, 0}, 1e-5f));
    EXPECT_EQ(out[1].cutoff_degrees, 30.0f);
    // Animated group: keeps its node and its local position and direction.
    EXPECT_EQ(out[2].node, flat.group_node[2]);
    EXPECT_EQ(out[2].type, LightType::Directional);
    EXPECT_TRUE(near(out[2].direction, {0, 1, 0}, 0.0f));
    // The world's own light stays as written.
    EXPECT_EQ(out[3].node, -1);
    EXPECT_TRUE(near(out[3].position, {7, 8, 9}, 0.0f));
}

// ---- compiled scenes, played back -----------------------------------------------------------

int line_of(const std::string& text, const std::string& marker) {
    const size_t at = text.find(marker);
    EXPECT_NE(at, std::string::npos) << marker;
    return 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
}

// Compiles `xml`, writes the blob and maps it back through the runtime's loader.
std::optional<Blob> compile_and_load(const std::string& name, const std::string& xml) {
    const std::string scene_path = tmp_path("anim_" + name + ".xml");
    const std::string blob_path = tmp_path("anim_" + name + ".orb");
    write_text(scene_path, xml);
    Diagnostics diagnostics;
    CompileResult compiled = compile_scene(scene_path, diagnostics);
    if (diagnostics.has_errors() || compiled.blob.empty()) {
        ADD_FAILURE() << name << " does not compile:\n" << diagnostics.to_string();
        return std::nullopt;
    }
    write_text(blob_path, std::string(compiled.blob.begin(), compiled.blob.end()));
    Result<Blob> blob = load_blob(blob_path);
    if (!blob) {
        ADD_FAILURE() << name << ": " << blob.error().what;
        return std::nullopt;
    }
    return std::move(*blob);
}

// The node whose <group> is on `line`.
int node_on_line(const fb::Scene& scene, int line) {
    for (uint32_t i = 0; i < scene.nodes()->size(); ++i)
        if (static_cast<int>(scene.nodes()->Get(i)->source_line()) == line)
            return static_cast<int>(i);
    ADD_FAILURE() << "no node for line " << line;
    return 0;
}

const char* const kSphere =
    R"(<models><model primitive="sphere" radius="0.5" slices="8" stacks="6"/></models>)";

const std::string kAnimatedScene = std::string(R"(<world>
  <camera>
    <position x="20" y="20" z="20" /> <lookAt x="0" y="0" z="0" />
  </camera>
  <group> <!-- spin -->
    <transform>
      <rotate time="8" x="0" y="1" z="0" />
      <translate x="5" y="0" z="0" />
    </transform>
    )") + kSphere + R"(
  </group>
  <group> <!-- aligned -->
    <transform>
      <translate time="4" align="true">
        <point x="2" y="0" z="0" />
        <point x="0" y="0" z="-2" />
        <point x="-2" y="0" z="0" />
        <point x="0" y="0" z="2" />
      </translate>
    </transform>
    )" + kSphere + R"(
    <group> <!-- rider -->
      <transform> <translate x="1" y="0.5" z="0" /> </transform>
      )" + kSphere + R"(
    </group>
  </group>
  <group> <!-- plain -->
    <transform>
      <translate time="4">
        <point x="2" y="0" z="0" />
        <point x="0" y="0" z="-2" />
        <point x="-2" y="0" z="0" />
        <point x="0" y="0" z="2" />
      </translate>
      <translate x="1" y="0" z="0" />
    </transform>
    )" + kSphere + R"(
  </group>
  <group> <!-- still -->
    <transform> <translate x="0" y="-3" z="0" /> </transform>
    )" + kSphere + R"(
  </group>
</world>
)";

TEST(AnimCompiled, NodeAnimatorGivesTheFormulaPositions) {
    std::optional<Blob> blob = compile_and_load("positions", kAnimatedScene);
    ASSERT_TRUE(blob);
    const fb::Scene& scene = *blob->scene;
    const int spin_node = node_on_line(scene, line_of(kAnimatedScene, "<!-- spin"));
    const int aligned = node_on_line(scene, line_of(kAnimatedScene, "<!-- aligned"));
    const int rider = node_on_line(scene, line_of(kAnimatedScene, "<!-- rider"));
    const int plain = node_on_line(scene, line_of(kAnimatedScene, "<!-- plain"));
    const int still = node_on_line(scene, line_of(kAnimatedScene, "<!-- still"));

    NodeAnimator animator(scene);
    EXPECT_EQ(animator.first_animated(), 1u) << "one static group";
    EXPECT_EQ(still, 0);

    const glm::vec3 P[4] = {{2, 0, 0}, {0, 0, -2}, {-2, 0, 0}, {0, 0, 2}};
    for (int quarter = 0; quarter <= 2; ++quarter) {
        SCOPED_TRACE("quarter " + std::to_string(quarter));
        // The spin: period 8, so a quarter of it at t = 2·quarter: rotation by 90°·quarter of
        // (5, 0, 0) about +Y is (5 cos θ, 0, −5 sin θ).
        animator.evaluate(2.0 * quarter);
        const double theta = kPi / 2 * quarter;
        EXPECT_TRUE(near(origin_of(animator.worlds()[spin_node]),
                         {float(5 * std::cos(theta)), 0.0f, float(-5 * std::sin(theta))}));
        // The curves: period 4 and four points, so point `quarter` at t = quarter.
        animator.evaluate(1.0 * quarter);
        const glm::vec3 at = P[quarter];
        const glm::vec3 heading = glm::normalize(P[(quarter + 1) % 4] - P[(quarter + 3) % 4]);
        EXPECT_TRUE(near(origin_of(animator.worlds()[aligned]), at));
        EXPECT_TRUE(near(glm::vec3(animator.worlds()[aligned][0]), heading));
        // The rider sits one unit ahead along the heading and half a unit up.
        EXPECT_TRUE(
            near(origin_of(animator.worlds()[rider]), at + heading + glm::vec3(0, 0.5f, 0)));
        // Without align the offset stays along world +X.
        EXPECT_TRUE(near(origin_of(animator.worlds()[plain]), at + glm::vec3(1, 0, 0)));
        EXPECT_TRUE(near(glm::vec3(animator.worlds()[plain][0]), {1, 0, 0}));
        EXPECT_TRUE(near(origin_of(animator.worlds()[still]), {0, -3, 0}, 0.0f));
    }
    // Halfway between points the curve is where Catmull-Rom says (the reference formula).
    animator.evaluate(0.5);
    const glm::dvec3 mid = catmull_rom_reference({P[0], P[1], P[2], P[3]}, 0.125);
    EXPECT_TRUE(near(origin_of(animator.worlds()[plain]), glm::vec3(mid) + glm::vec3(1, 0, 0)));
}

TEST(AnimCompiled, BlobWorldIsTheSceneAtTimeZero) {
    std::optional<Blob> blob = compile_and_load("time_zero", kAnimatedScene);
    ASSERT_TRUE(blob);
    const fb::Scene& scene = *blob->scene;
    NodeAnimator animator(scene);
    const std::vector<glm::mat4> stored = animator.worlds();
    animator.evaluate(0.0);
    for (size_t i = 0; i < stored.size(); ++i)
        EXPECT_TRUE(near(animator.worlds()[i], stored[i])) << "node " << i;
    // Static nodes before first_animated, animated ones after.
    for (uint32_t i = 0; i < scene.nodes()->size(); ++i)
        EXPECT_EQ(scene.nodes()->Get(i)->op_count() > 0, i >= animator.first_animated());
}

TEST(AnimCompiled, EvaluateDependsOnlyOnTheTime) {
    std::optional<Blob> blob = compile_and_load("pure", kAnimatedScene);
    ASSERT_TRUE(blob);
    for (double t : {0.0, 1.0, 2.7, 13.25, -5.5}) {
        NodeAnimator fresh(*blob->scene);
        fresh.evaluate(t);
        NodeAnimator used(*blob->scene);
        for (double other : {100.0, -3.0, 0.4, 7.0})
            used.evaluate(other);
        used.evaluate(t);
        ASSERT_EQ(fresh.worlds().size(), used.worlds().size());
        for (size_t i = 0; i < fresh.worlds().size(); ++i)
            EXPECT_TRUE(same_bits(fresh.worlds()[i], used.worlds()[i]))
                << "node " << i << " at t = " << t;
    }
    // And it does move: two different times differ.
    NodeAnimator a(*blob->scene), b(*blob->scene);
    a.evaluate(0.5);
    b.evaluate(1.5);
    EXPECT_FALSE(same_bits(a.worlds().back(), b.worlds().back()));
}

TEST(AnimCompiled, CurveWithThreePointsIsAnErrorNamingTheLine) {
    const std::string xml = R"(<world>
  <group>
    <transform>
      <translate time="4">
        <point x="1" y="0" z="0" />
        <point x="0" y="0" z="1" />
        <point x="-1" y="0" z="0" />
      </translate>
    </transform>
    <models><model file="sphere_1_8_8.3d" /></models>
  </group>
</world>
)";
    Diagnostics diagnostics;
    read_scene_text(xml, "three.xml", diagnostics);
    ASSERT_TRUE(diagnostics.has_errors());
    bool found = false;
    for (const Diagnostic& d : diagnostics.items) {
        if (d.severity != Severity::Error) continue;
        EXPECT_EQ(d.line, 4) << d.message;
        EXPECT_NE(d.message.find("4"), std::string::npos) << d.message;
        EXPECT_NE(d.message.find("3"), std::string::npos) << d.message;
        found = true;
    }
    EXPECT_TRUE(found);
    EXPECT_NE(diagnostics.to_string().find("three.xml:4: error:"), std::string::npos)
        << diagnostics.to_string();
    // The compiler stops there and makes no blob.
    const std::string path = tmp_path("anim_three.xml");
    write_text(path, xml);
    Diagnostics compile_diagnostics;
    EXPECT_TRUE(compile_scene(path, compile_diagnostics).blob.empty());
    EXPECT_TRUE(compile_diagnostics.has_errors());
}

TEST(AnimCompiled, SceneBoundsAndFramingIncludeTheCurvePath) {
    // No <camera>: the compiler frames the scene, which must include the whole orbit.
    const std::string xml = R"(<world>
  <group>
    <transform>
      <translate time="10">
        <point x="10" y="0" z="0" />
        <point x="0" y="0" z="10" />
        <point x="-10" y="0" z="0" />
        <point x="0" y="0" z="-10" />
      </translate>
    </transform>
    <models><model primitive="sphere" radius="1" slices="8" stacks="6" /></models>
  </group>
</world>
)";
    std::optional<Blob> blob = compile_and_load("bounds", xml);
    ASSERT_TRUE(blob);
    const fb::Scene& scene = *blob->scene;
    const fb::Bounds& b = *scene.scene_bounds();
    // The sphere (radius 1) passes through (±10, 0, 0) and (0, 0, ±10).
    EXPECT_LE(b.min().x(), -11.0f + 1e-3f);
    EXPECT_GE(b.max().x(), 11.0f - 1e-3f);
    EXPECT_LE(b.min().z(), -11.0f + 1e-3f);
    EXPECT_GE(b.max().z(), 11.0f - 1e-3f);
    EXPECT_LE(b.min().y(), -1.0f + 1e-3f);
    EXPECT_GE(b.max().y(), 1.0f - 1e-3f);
    EXPECT_LT(b.max().x(), 13.0f) << "not much larger than the path";

    // Seen from the framed camera, the sphere stays inside the picture all the way round.
    const fb::Camera& c = *scene.camera();
    const glm::vec3 eye(c.position().x(), c.position().y(), c.position().z());
    const glm::vec3 target(c.look_at().x(), c.look_at().y(), c.look_at().z());
    const glm::vec3 up(c.up().x(), c.up().y(), c.up().z());
    EXPECT_EQ(scene.window()->width(), 800u);
    const glm::mat4 view_projection =
        glm::perspective(glm::radians(c.fov_y_degrees()), 1.0f, c.near(), c.far()) *
        glm::lookAt(eye, target, up);
    NodeAnimator animator(scene);
    const uint32_t node = scene.draws()->Get(0)->node();
    for (double t = 0.0; t < 10.0; t += 0.125) {
        animator.evaluate(t);
        const glm::vec3 centre = origin_of(animator.worlds()[node]);
        for (const glm::vec3 offset :
             {glm::vec3(1, 0, 0), glm::vec3(-1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, -1, 0),
              glm::vec3(0, 0, 1), glm::vec3(0, 0, -1)}) {
            const glm::vec4 clip = view_projection * glm::vec4(centre + offset, 1.0f);
            ASSERT_GT(clip.w, 0.0f);
            const glm::vec3 ndc = glm::vec3(clip) / clip.w;
            EXPECT_LT(std::fabs(ndc.x), 1.0f) << "t = " << t;
            EXPECT_LT(std::fabs(ndc.y), 1.0f) << "t = " << t;
            EXPECT_GT(ndc.z, -1.0f) << "t = " << t;
            EXPECT_LT(ndc.z, 1.0f) << "t = " << t;
        }
    }
}

TEST(AnimCompiled, SpinBoundsIncludeTheWholeTurn) {
    const std::string xml = R"(<world>
  <group>
    <transform>
      <rotate time="6" x="0" y="1" z="0" />
      <translate x="5" y="0" z="0" />
    </transform>
    <models><model primitive="sphere" radius="1" slices="8" stacks="6" /></models>
  </group>
</world>
)";
    std::optional<Blob> blob = compile_and_load("spin_bounds", xml);
    ASSERT_TRUE(blob);
    const fb::Bounds& b = *blob->scene->scene_bounds();
    EXPECT_LE(b.min().x(), -6.0f + 1e-2f);
    EXPECT_GE(b.max().x(), 6.0f - 1e-2f);
    EXPECT_LE(b.min().z(), -6.0f + 1e-2f);
    EXPECT_GE(b.max().z(), 6.0f - 1e-2f);
}

// Bounds of a spinning node are computed from the circles its corners run round, in one pass;
// they must hold every sampled position, and be no larger than the motion needs.
TEST(SceneBounds, ASpinUnderAStaticParentIsBoundedExactly) {
    FlatScene flat;
    FlatNode parent;
    parent.world = glm::rotate(glm::translate(glm::mat4(1.0f), {3, 1, -2}), 0.7f,
                               glm::normalize(glm::vec3(1, 2, 0.5f))) *
                   glm::scale(glm::mat4(1.0f), {2, 0.5f, 1});
    flat.nodes.push_back(parent);
    FlatNode child;
    child.parent = 0;
    AnimOp before, spin, after;
    before.matrix = glm::translate(glm::mat4(1.0f), {0.5f, 0, 0});
    spin.kind = AnimKind::Spin;
    spin.axis = {0.3f, 1, -0.2f};
    spin.period = 7;
    after.matrix = glm::translate(glm::mat4(1.0f), {4, 0.5f, 1});
    child.ops = {before, spin, after};
    flat.nodes.push_back(child);
    flat.first_animated = 1;
    const std::vector<FlatDraw> draws = {{1, 0, 0, 0}};
    const std::vector<Bounds> meshes = {{{-1, -1, -1}, {1, 2, 1}}};
    const SceneBounds exact = scene_bounds(flat, draws, meshes);
    ASSERT_TRUE(exact.valid);

    Bounds sampled{glm::vec3(1e30f), glm::vec3(-1e30f)};
    std::vector<glm::mat4> worlds(2);
    worlds[0] = flat.nodes[0].world;
    for (int s = 0; s < 20000; ++s) {
        worlds[1] = evaluate_node(flat.nodes[1], worlds, 7.0 * s / 20000);
        for (int c = 0; c < 8; ++c) {
            const glm::vec3 p(c & 1 ? 1 : -1, c & 2 ? 2 : -1, c & 4 ? 1 : -1);
            const glm::vec3 w = glm::vec3(worlds[1] * glm::vec4(p, 1.0f));
            sampled.min = glm::min(sampled.min, w);
            sampled.max = glm::max(sampled.max, w);
        }
    }
    for (int k = 0; k < 3; ++k) {
        EXPECT_LE(exact.bounds.min[k], sampled.min[k] + 1e-4f) << k;
        EXPECT_GE(exact.bounds.max[k], sampled.max[k] - 1e-4f) << k;
        EXPECT_NEAR(exact.bounds.min[k], sampled.min[k], 1e-3f) << k;
        EXPECT_NEAR(exact.bounds.max[k], sampled.max[k], 1e-3f) << k;
    }
}

TEST(SceneBounds, CurvesAndNestedSpinsAreStillSampled) {
    // A spin inside a spin has no single circle: its box comes from sampling, and holds the
    // positions at the sampled times.
    FlatScene flat;
    FlatNode outer;
    AnimOp spin;
    spin.kind = AnimKind::Spin;
    spin.axis = {0, 1, 0};
    spin.period = 4;
    AnimOp offset;
    offset.matrix = glm::translate(glm::mat4(1.0f), {5, 0, 0});
    outer.ops = {spin, offset};
    FlatNode inner;
    inner.parent = 0;
    AnimOp tilt = spin;
    tilt.axis = {1, 0, 0};
    tilt.period = 2;
    AnimOp lift;
    lift.matrix = glm::translate(glm::mat4(1.0f), {0, 1, 0});
    inner.ops = {tilt, lift};
    flat.nodes = {outer, inner};
    flat.first_animated = 0;
    const SceneBounds b = scene_bounds(flat, {{1, 0, 0, 0}}, {{{0, 0, 0}, {0, 0, 0}}});
    ASSERT_TRUE(b.valid);
    // At t = 0 the point is at (5, 1, 0); a quarter turn of the outer spin takes it to z = -5.
    EXPECT_LE(b.bounds.min.z, -4.99f);
    EXPECT_GE(b.bounds.max.x, 4.99f);
    EXPECT_GE(b.bounds.max.y, 0.99f);
}

} // namespace
} // namespace orrery
