// Geometry: the course primitives' counts, bounds, normals, winding, UVs and watertightness,
// and the parsing of primitive specs.
#include "geometry/mesh.h"
#include "geometry/primitives.h"
#include "mesh_checks.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <meshoptimizer.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace orrery {
namespace {

using test::corner;
using test::edges_manifold;
using test::face_normal;
using test::indices_valid;
using test::uvs_in_unit_square;
using test::watertight;

struct GridParams {
    float length;
    int divisions;
};
struct SphereParams {
    float radius;
    int slices;
    int stacks;
};
struct ConeParams {
    float radius;
    float height;
    int slices;
    int stacks;
};

const std::vector<GridParams> kGridParams = {{1.0f, 1}, {2.0f, 2}, {3.0f, 3}, {5.5f, 10}};
const std::vector<SphereParams> kSphereParams = {
    {1.0f, 3, 2}, {1.0f, 10, 10}, {2.5f, 7, 5}, {1.0f, 32, 16}, {0.25f, 4, 3}};
const std::vector<ConeParams> kConeParams = {
    {1.0f, 2.0f, 3, 1}, {1.0f, 2.0f, 4, 3}, {0.5f, 3.0f, 10, 10}, {2.0f, 0.5f, 16, 2}};

std::string describe(const Mesh& mesh, size_t triangle) {
    return "triangle " + std::to_string(triangle) + " of " +
           std::to_string(mesh.indices.size() / 3);
}

::testing::AssertionResult normals_unit(const Mesh& mesh) {
    for (size_t i = 0; i < mesh.vertices.size(); ++i) {
        const float length = glm::length(mesh.vertices[i].normal);
        if (!(std::fabs(length - 1.0f) < 1e-5f))
            return ::testing::AssertionFailure() << "vertex " << i << " normal length " << length;
    }
    return ::testing::AssertionSuccess();
}

// No triangle has (near) zero area; `scale` is the mesh's size.
::testing::AssertionResult no_degenerate_triangles(const Mesh& mesh, float scale) {
    const float min_area2 = 1e-8f * scale * scale;
    for (size_t t = 0; t < mesh.indices.size() / 3; ++t) {
        const float area2 = glm::length(face_normal(mesh, t));
        if (!(area2 > min_area2))
            return ::testing::AssertionFailure()
                   << describe(mesh, t) << " has twice-area " << area2;
    }
    return ::testing::AssertionSuccess();
}

// Counter-clockwise from outside: the geometric normal of every triangle agrees with the
// normals of its three corners.
::testing::AssertionResult counter_clockwise(const Mesh& mesh) {
    for (size_t t = 0; t < mesh.indices.size() / 3; ++t) {
        const glm::vec3 n = glm::normalize(face_normal(mesh, t));
        for (int k = 0; k < 3; ++k) {
            const glm::vec3 vn = mesh.vertices[mesh.indices[t * 3 + k]].normal;
            if (!(glm::dot(n, vn) > 0.0f))
                return ::testing::AssertionFailure()
                       << describe(mesh, t) << " corner " << k << ": face normal (" << n.x << ", "
                       << n.y << ", " << n.z << ") against vertex normal (" << vn.x << ", " << vn.y
                       << ", " << vn.z << ")";
        }
    }
    return ::testing::AssertionSuccess();
}

// Normals point away from `centre` (for shapes that are star-shaped around it).
::testing::AssertionResult normals_outward(const Mesh& mesh, glm::vec3 centre) {
    for (size_t i = 0; i < mesh.vertices.size(); ++i) {
        const Vertex& v = mesh.vertices[i];
        if (!(glm::dot(v.normal, v.position - centre) >= 0.0f))
            return ::testing::AssertionFailure() << "vertex " << i << " normal points inwards";
    }
    return ::testing::AssertionSuccess();
}

// Welds by the positions' bytes, as meshoptimizer (and any hashing consumer) does.
::testing::AssertionResult watertight_bitwise(const Mesh& mesh) {
    std::vector<glm::vec3> positions;
    for (const Vertex& v : mesh.vertices)
        positions.push_back(v.position);
    std::vector<unsigned int> remap(positions.size());
    meshopt_generateVertexRemap(remap.data(), mesh.indices.data(), mesh.indices.size(),
                                positions.data(), positions.size(), sizeof(glm::vec3));
    std::vector<uint32_t> welded;
    for (uint32_t index : mesh.indices)
        welded.push_back(remap[index]);
    return edges_manifold(welded);
}

PrimitiveSpec parse_ok(const std::string& name, const std::vector<std::string>& args) {
    std::string error;
    std::optional<PrimitiveSpec> spec = parse_primitive(name, args, error);
    EXPECT_TRUE(spec) << error;
    return spec.value_or(PrimitiveSpec{});
}

std::string parse_error(const std::string& name, const std::vector<std::string>& args) {
    std::string error;
    std::optional<PrimitiveSpec> spec = parse_primitive(name, args, error);
    EXPECT_FALSE(spec) << name << " parsed";
    EXPECT_FALSE(error.empty());
    return error;
}

bool same_mesh(const Mesh& a, const Mesh& b) {
    return a.indices == b.indices && a.vertices.size() == b.vertices.size() &&
           std::memcmp(a.vertices.data(), b.vertices.data(), a.vertices.size() * sizeof(Vertex)) ==
               0;
}

// ---- plane ----------------------------------------------------------------------------------

TEST(Plane, Counts) {
    for (const GridParams& p : kGridParams) {
        const Mesh mesh = make_plane(p.length, p.divisions);
        const size_t d = static_cast<size_t>(p.divisions);
        EXPECT_EQ(mesh.vertices.size(), (d + 1) * (d + 1)) << "divisions " << d;
        EXPECT_EQ(mesh.indices.size() / 3, 2 * d * d) << "divisions " << d;
        EXPECT_TRUE(indices_valid(mesh));
    }
}

TEST(Plane, BoundsSpanLengthInXZ) {
    for (const GridParams& p : kGridParams) {
        const Bounds b = mesh_bounds(make_plane(p.length, p.divisions));
        const float h = p.length / 2;
        EXPECT_FLOAT_EQ(b.min.x, -h);
        EXPECT_FLOAT_EQ(b.max.x, h);
        EXPECT_FLOAT_EQ(b.min.z, -h);
        EXPECT_FLOAT_EQ(b.max.z, h);
        EXPECT_EQ(b.min.y, 0.0f);
        EXPECT_EQ(b.max.y, 0.0f);
    }
}

TEST(Plane, NormalsUpAndFacesUp) {
    for (const GridParams& p : kGridParams) {
        const Mesh mesh = make_plane(p.length, p.divisions);
        for (const Vertex& v : mesh.vertices) {
            EXPECT_EQ(v.normal, glm::vec3(0.0f, 1.0f, 0.0f));
            EXPECT_EQ(v.position.y, 0.0f);
        }
        EXPECT_TRUE(normals_unit(mesh));
        EXPECT_TRUE(counter_clockwise(mesh));
        for (size_t t = 0; t < mesh.indices.size() / 3; ++t)
            EXPECT_GT(face_normal(mesh, t).y, 0.0f) << describe(mesh, t);
    }
}

TEST(Plane, UVsAndNoDegenerates) {
    for (const GridParams& p : kGridParams) {
        const Mesh mesh = make_plane(p.length, p.divisions);
        EXPECT_TRUE(uvs_in_unit_square(mesh));
        EXPECT_TRUE(no_degenerate_triangles(mesh, p.length / p.divisions));
        // u along +X, v along −Z.
        for (const Vertex& v : mesh.vertices) {
            EXPECT_NEAR(v.uv.x, v.position.x / p.length + 0.5f, 1e-6f);
            EXPECT_NEAR(v.uv.y, 0.5f - v.position.z / p.length, 1e-6f);
        }
    }
}

// ---- box ------------------------------------------------------------------------------------

TEST(Box, Counts) {
    for (const GridParams& p : kGridParams) {
        const Mesh mesh = make_box(p.length, p.divisions);
        const size_t d = static_cast<size_t>(p.divisions);
        EXPECT_EQ(mesh.vertices.size(), 6 * (d + 1) * (d + 1)) << "divisions " << d;
        EXPECT_EQ(mesh.indices.size() / 3, 12 * d * d) << "divisions " << d;
        EXPECT_TRUE(indices_valid(mesh));
    }
}

TEST(Box, LengthTwoSpansMinusOneToOne) {
    const Bounds b = mesh_bounds(make_box(2.0f, 3));
    EXPECT_EQ(b.min, glm::vec3(-1.0f));
    EXPECT_EQ(b.max, glm::vec3(1.0f));
    for (const GridParams& p : kGridParams) {
        const Bounds bp = mesh_bounds(make_box(p.length, p.divisions));
        for (int axis = 0; axis < 3; ++axis) {
            EXPECT_FLOAT_EQ(bp.min[axis], -p.length / 2);
            EXPECT_FLOAT_EQ(bp.max[axis], p.length / 2);
        }
    }
}

TEST(Box, NormalsAreFaceAxesPointingOut) {
    for (const GridParams& p : kGridParams) {
        const Mesh mesh = make_box(p.length, p.divisions);
        EXPECT_TRUE(normals_unit(mesh));
        EXPECT_TRUE(normals_outward(mesh, glm::vec3(0.0f)));
        for (const Vertex& v : mesh.vertices) {
            // The normal is the axis of the face the vertex lies on.
            const float along = glm::dot(v.normal, v.position);
            EXPECT_FLOAT_EQ(along, p.length / 2);
            EXPECT_EQ(std::fabs(v.normal.x) + std::fabs(v.normal.y) + std::fabs(v.normal.z), 1.0f);
        }
        // Every axis direction has a face.
        for (int axis = 0; axis < 3; ++axis)
            for (float sign : {-1.0f, 1.0f}) {
                size_t count = 0;
                for (const Vertex& v : mesh.vertices)
                    count += v.normal[axis] == sign;
                EXPECT_EQ(count, static_cast<size_t>((p.divisions + 1) * (p.divisions + 1)));
            }
    }
}

TEST(Box, CounterClockwiseFromOutside) {
    for (const GridParams& p : kGridParams)
        EXPECT_TRUE(counter_clockwise(make_box(p.length, p.divisions))) << p.divisions;
}

TEST(Box, UVsAndNoDegenerates) {
    for (const GridParams& p : kGridParams) {
        const Mesh mesh = make_box(p.length, p.divisions);
        EXPECT_TRUE(uvs_in_unit_square(mesh));
        EXPECT_TRUE(no_degenerate_triangles(mesh, p.length / p.divisions));
    }
}

TEST(Box, Watertight) {
    for (const GridParams& p : kGridParams)
        EXPECT_TRUE(watertight(make_box(p.length, p.divisions))) << "divisions " << p.divisions;
}

// face_grid.h promises that faces sharing an edge produce bit-identical positions there, so a
// byte-wise weld (meshoptimizer's) must find the box closed too.
TEST(Box, SharedEdgesAreBitIdentical) {
    for (const GridParams& p : kGridParams)
        EXPECT_TRUE(watertight_bitwise(make_box(p.length, p.divisions)))
            << "divisions " << p.divisions;
}

// ---- sphere ---------------------------------------------------------------------------------

TEST(Sphere, Counts) {
    for (const SphereParams& p : kSphereParams) {
        const Mesh mesh = make_sphere(p.radius, p.slices, p.stacks);
        const size_t sl = static_cast<size_t>(p.slices), st = static_cast<size_t>(p.stacks);
        EXPECT_EQ(mesh.vertices.size(), 2 * sl + (sl + 1) * (st - 1)) << sl << "x" << st;
        EXPECT_EQ(mesh.indices.size() / 3, 2 * sl * (st - 1)) << sl << "x" << st;
        EXPECT_TRUE(indices_valid(mesh));
    }
}

TEST(Sphere, VerticesOnRadius) {
    for (const SphereParams& p : kSphereParams) {
        const Mesh mesh = make_sphere(p.radius, p.slices, p.stacks);
        for (const Vertex& v : mesh.vertices)
            EXPECT_NEAR(glm::length(v.position), p.radius, 1e-5f * p.radius);
        const Bounds b = mesh_bounds(mesh);
        EXPECT_EQ(b.min.y, -p.radius);
        EXPECT_EQ(b.max.y, p.radius);
        for (int axis : {0, 2}) {
            EXPECT_GE(b.min[axis], -p.radius * (1 + 1e-6f));
            EXPECT_LE(b.max[axis], p.radius * (1 + 1e-6f));
        }
    }
    // With a slice every quarter turn the equator reaches the radius along X and Z.
    const Bounds b = mesh_bounds(make_sphere(2.0f, 8, 4));
    EXPECT_NEAR(b.min.x, -2.0f, 1e-6f);
    EXPECT_NEAR(b.max.x, 2.0f, 1e-6f);
    EXPECT_NEAR(b.min.z, -2.0f, 1e-6f);
    EXPECT_NEAR(b.max.z, 2.0f, 1e-6f);
}

TEST(Sphere, NormalsUnitAndRadial) {
    for (const SphereParams& p : kSphereParams) {
        const Mesh mesh = make_sphere(p.radius, p.slices, p.stacks);
        EXPECT_TRUE(normals_unit(mesh));
        EXPECT_TRUE(normals_outward(mesh, glm::vec3(0.0f)));
        for (const Vertex& v : mesh.vertices) {
            const glm::vec3 radial = glm::normalize(v.position);
            EXPECT_NEAR(glm::dot(v.normal, radial), 1.0f, 1e-5f);
        }
    }
}

TEST(Sphere, CounterClockwiseFromOutside) {
    for (const SphereParams& p : kSphereParams)
        EXPECT_TRUE(counter_clockwise(make_sphere(p.radius, p.slices, p.stacks)))
            << p.slices << "x" << p.stacks;
}

TEST(Sphere, UVsAndNoDegenerates) {
    for (const SphereParams& p : kSphereParams) {
        const Mesh mesh = make_sphere(p.radius, p.slices, p.stacks);
        EXPECT_TRUE(uvs_in_unit_square(mesh));
        EXPECT_TRUE(no_degenerate_triangles(mesh, p.radius / (p.slices * p.stacks)));
        // v runs from the south pole (0) to the north pole (1).
        for (const Vertex& v : mesh.vertices) {
            if (v.position.y == -p.radius) {
                EXPECT_EQ(v.uv.y, 0.0f);
            }
            if (v.position.y == p.radius) {
                EXPECT_EQ(v.uv.y, 1.0f);
            }
        }
    }
}

TEST(Sphere, Watertight) {
    for (const SphereParams& p : kSphereParams) {
        const Mesh mesh = make_sphere(p.radius, p.slices, p.stacks);
        EXPECT_TRUE(watertight(mesh)) << p.slices << "x" << p.stacks;
        EXPECT_TRUE(watertight_bitwise(mesh)) << p.slices << "x" << p.stacks;
    }
}

// ---- cone -----------------------------------------------------------------------------------

TEST(Cone, Counts) {
    for (const ConeParams& p : kConeParams) {
        const Mesh mesh = make_cone(p.radius, p.height, p.slices, p.stacks);
        const size_t sl = static_cast<size_t>(p.slices), st = static_cast<size_t>(p.stacks);
        EXPECT_EQ(mesh.vertices.size(), 1 + sl + (sl + 1) * st + sl) << sl << "x" << st;
        EXPECT_EQ(mesh.indices.size() / 3, 2 * sl * st) << sl << "x" << st;
        EXPECT_TRUE(indices_valid(mesh));
    }
}

TEST(Cone, BaseAtZeroApexAtHeight) {
    for (const ConeParams& p : kConeParams) {
        const Mesh mesh = make_cone(p.radius, p.height, p.slices, p.stacks);
        const Bounds b = mesh_bounds(mesh);
        EXPECT_EQ(b.min.y, 0.0f);
        EXPECT_EQ(b.max.y, p.height);
        for (int axis : {0, 2}) {
            EXPECT_GE(b.min[axis], -p.radius * (1 + 1e-6f));
            EXPECT_LE(b.max[axis], p.radius * (1 + 1e-6f));
        }
        size_t apexes = 0;
        for (const Vertex& v : mesh.vertices) {
            // Every vertex lies on the cone: its distance from the axis shrinks linearly.
            const float r = std::hypot(v.position.x, v.position.z);
            EXPECT_LE(r, p.radius * (1 - v.position.y / p.height) + 1e-5f);
            apexes += v.position == glm::vec3(0.0f, p.height, 0.0f);
        }
        EXPECT_EQ(apexes, static_cast<size_t>(p.slices));
    }
}

TEST(Cone, NormalsUnitAndOutward) {
    for (const ConeParams& p : kConeParams) {
        const Mesh mesh = make_cone(p.radius, p.height, p.slices, p.stacks);
        EXPECT_TRUE(normals_unit(mesh));
        const size_t base_count = 1 + static_cast<size_t>(p.slices);
        const glm::vec3 apex(0.0f, p.height, 0.0f);
        for (size_t i = 0; i < mesh.vertices.size(); ++i) {
            const Vertex& v = mesh.vertices[i];
            if (i < base_count) {
                EXPECT_EQ(v.normal, glm::vec3(0.0f, -1.0f, 0.0f)) << "base vertex " << i;
                EXPECT_EQ(v.position.y, 0.0f) << "base vertex " << i;
                continue;
            }
            // Side normals lean outwards and upwards...
            EXPECT_GT(v.normal.y, 0.0f) << "side vertex " << i;
            const glm::vec2 radial(v.position.x, v.position.z);
            if (glm::length(radial) > 0.0f) {
                EXPECT_GT(glm::dot(glm::vec2(v.normal.x, v.normal.z), radial), 0.0f)
                    << "side vertex " << i;
                // ...and are perpendicular to the slant line through the vertex.
                const glm::vec3 slant = glm::normalize(apex - v.position);
                EXPECT_NEAR(glm::dot(v.normal, slant), 0.0f, 1e-5f) << "side vertex " << i;
            }
        }
    }
}

TEST(Cone, CounterClockwiseFromOutside) {
    for (const ConeParams& p : kConeParams)
        EXPECT_TRUE(counter_clockwise(make_cone(p.radius, p.height, p.slices, p.stacks)))
            << p.slices << "x" << p.stacks;
}

TEST(Cone, BaseFacesDown) {
    const Mesh mesh = make_cone(1.0f, 2.0f, 8, 3);
    size_t base_triangles = 0;
    for (size_t t = 0; t < mesh.indices.size() / 3; ++t) {
        const glm::vec3 n = glm::normalize(face_normal(mesh, t));
        if (corner(mesh, t, 0).y == 0.0f && corner(mesh, t, 1).y == 0.0f &&
            corner(mesh, t, 2).y == 0.0f) {
            ++base_triangles;
            EXPECT_NEAR(n.y, -1.0f, 1e-6f) << describe(mesh, t);
        } else {
            EXPECT_GT(n.y, 0.0f) << describe(mesh, t);
        }
    }
    EXPECT_EQ(base_triangles, 8u);
}

TEST(Cone, UVsAndNoDegenerates) {
    for (const ConeParams& p : kConeParams) {
        const Mesh mesh = make_cone(p.radius, p.height, p.slices, p.stacks);
        EXPECT_TRUE(uvs_in_unit_square(mesh));
        EXPECT_TRUE(no_degenerate_triangles(mesh, std::min(p.radius, p.height) /
                                                      static_cast<float>(p.slices * p.stacks)));
    }
}

TEST(Cone, Watertight) {
    for (const ConeParams& p : kConeParams) {
        const Mesh mesh = make_cone(p.radius, p.height, p.slices, p.stacks);
        EXPECT_TRUE(watertight(mesh)) << p.slices << "x" << p.stacks;
        EXPECT_TRUE(watertight_bitwise(mesh)) << p.slices << "x" << p.stacks;
    }
}

// The weld check itself must be able to fail: a box with one triangle missing has a hole, and
// one with a triangle flipped has edges run twice the same way.
TEST(Watertight, DetectsHolesAndFlips) {
    Mesh holed = make_box(1.0f, 2);
    holed.indices.resize(holed.indices.size() - 3);
    EXPECT_FALSE(watertight(holed));
    Mesh flipped = make_box(1.0f, 2);
    std::swap(flipped.indices[0], flipped.indices[1]);
    EXPECT_FALSE(watertight(flipped));
    EXPECT_FALSE(counter_clockwise(flipped));
    EXPECT_FALSE(watertight(make_plane(1.0f, 2))); // an open surface
}

// ---- primitive specs ------------------------------------------------------------------------

TEST(PrimitiveSpec, TessellateMatchesMake) {
    EXPECT_TRUE(same_mesh(tessellate(parse_ok("plane", {"2", "3"})), make_plane(2.0f, 3)));
    EXPECT_TRUE(same_mesh(tessellate(parse_ok("box", {"1.5", "2"})), make_box(1.5f, 2)));
    EXPECT_TRUE(
        same_mesh(tessellate(parse_ok("sphere", {"1", "10", "8"})), make_sphere(1.0f, 10, 8)));
    EXPECT_TRUE(
        same_mesh(tessellate(parse_ok("cone", {"1", "2", "4", "3"})), make_cone(1.0f, 2.0f, 4, 3)));
}

TEST(PrimitiveSpec, ParsesKindAndParams) {
    const PrimitiveSpec cone = parse_ok("cone", {"1", "2.5", "4", "3"});
    EXPECT_EQ(cone.kind, PrimitiveKind::Cone);
    EXPECT_EQ(cone.params, (std::vector<double>{1.0, 2.5, 4.0, 3.0}));
    EXPECT_STREQ(primitive_name(PrimitiveKind::Sphere), "sphere");
    EXPECT_EQ(primitive_usage(PrimitiveKind::Sphere), "sphere radius slices stacks");
}

TEST(PrimitiveSpec, TriangleCountMatchesTessellation) {
    const std::vector<std::pair<std::string, std::vector<std::string>>> specs = {
        {"plane", {"1", "1"}},
        {"plane", {"3", "7"}},
        {"box", {"2", "1"}},
        {"box", {"1", "4"}},
        {"sphere", {"1", "3", "2"}},
        {"sphere", {"1", "10", "10"}},
        {"sphere", {"2", "17", "9"}},
        {"cone", {"1", "2", "3", "1"}},
        {"cone", {"1", "2", "4", "3"}},
        {"cone", {"0.5", "1", "20", "7"}},
    };
    for (const auto& [name, args] : specs) {
        const PrimitiveSpec spec = parse_ok(name, args);
        EXPECT_EQ(primitive_triangle_count(spec), tessellate(spec).indices.size() / 3)
            << primitive_key(spec);
    }
}

TEST(PrimitiveSpec, KeyIgnoresNumberSpelling) {
    EXPECT_EQ(primitive_key(parse_ok("sphere", {"1", "10", "10"})), "sphere 1 10 10");
    EXPECT_EQ(primitive_key(parse_ok("sphere", {"1.0", "10", "10.0"})),
              primitive_key(parse_ok("sphere", {"1", "10", "10"})));
    EXPECT_EQ(primitive_key(parse_ok("box", {"2.50", "3"})),
              primitive_key(parse_ok("box", {"2.5", "3"})));
    EXPECT_NE(primitive_key(parse_ok("sphere", {"1", "10", "10"})),
              primitive_key(parse_ok("sphere", {"1.5", "10", "10"})));
    EXPECT_NE(primitive_key(parse_ok("plane", {"1", "2"})),
              primitive_key(parse_ok("box", {"1", "2"})));
}

TEST(PrimitiveSpec, UnknownName) {
    const std::string error = parse_error("cube", {"1", "2"});
    EXPECT_NE(error.find("unknown primitive 'cube'"), std::string::npos) << error;
    EXPECT_NE(error.find("sphere radius slices stacks"), std::string::npos) << error;
}

TEST(PrimitiveSpec, WrongParameterCount) {
    std::string error = parse_error("sphere", {"1", "10"});
    EXPECT_NE(error.find("sphere takes 3 parameters"), std::string::npos) << error;
    EXPECT_NE(error.find("not 2"), std::string::npos) << error;
    error = parse_error("cone", {"1", "2", "3", "4", "5"});
    EXPECT_NE(error.find("cone takes 4 parameters"), std::string::npos) << error;
    parse_error("plane", {});
}

TEST(PrimitiveSpec, NonNumber) {
    std::string error = parse_error("box", {"abc", "2"});
    EXPECT_NE(error.find("box length must be a number, not 'abc'"), std::string::npos) << error;
    error = parse_error("sphere", {"1", "10x", "10"});
    EXPECT_NE(error.find("slices must be a number, not '10x'"), std::string::npos) << error;
    parse_error("sphere", {"", "10", "10"});
    parse_error("sphere", {"nan", "10", "10"});
    parse_error("sphere", {"inf", "10", "10"});
    parse_error("sphere", {"1e999", "10", "10"});
}

TEST(PrimitiveSpec, SlicesBelowThree) {
    std::string error = parse_error("sphere", {"1", "2", "10"});
    EXPECT_NE(error.find("sphere slices must be a whole number from 3"), std::string::npos)
        << error;
    error = parse_error("cone", {"1", "1", "2", "1"});
    EXPECT_NE(error.find("cone slices must be a whole number from 3"), std::string::npos) << error;
    parse_ok("sphere", {"1", "3", "2"});
}

TEST(PrimitiveSpec, OtherIntegerLimits) {
    parse_error("sphere", {"1", "10", "1"});   // stacks from 2
    parse_error("sphere", {"1", "3.5", "10"}); // not whole
    parse_error("plane", {"1", "0"});          // divisions from 1
    parse_error("box", {"1", "-2"});
    parse_error("box", {"1", "100000"}); // past the upper bound
    parse_ok("cone", {"1", "1", "3", "1"});
}

TEST(PrimitiveSpec, ZeroRadius) {
    std::string error = parse_error("sphere", {"0", "10", "10"});
    EXPECT_NE(error.find("sphere radius must be greater than 0, not '0'"), std::string::npos)
        << error;
    parse_error("sphere", {"-1", "10", "10"});
    parse_error("cone", {"1", "0", "4", "3"}); // zero height
    parse_error("box", {"0.0", "1"});
}

} // namespace
} // namespace orrery
