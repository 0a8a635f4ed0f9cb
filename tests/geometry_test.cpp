// Geometry: the course primitives' counts, bounds, normals, winding, UVs and watertightness,
// the parsing of primitive specs, and the order they are emitted in.
#include "compile.h"
#include "ir/mesh.h"
#include "mesh_checks.h"
#include "model_files/model_formats.h"
#include "tessellate/grid_strips.h"
#include "tessellate/primitives.h"
#include "tessellate/vertex_cache.h"
#include "test_util.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <meshoptimizer.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace orrery {
namespace {

using test::corner;
using test::edges_manifold;
using test::face_normal;
using test::indices_valid;
using test::triangle_set_digest;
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
    Result<PrimitiveSpec> spec = parse_primitive(name, args);
    EXPECT_TRUE(spec) << spec.error().what;
    return spec ? *spec : PrimitiveSpec{};
}

std::string parse_error(const std::string& name, const std::vector<std::string>& args) {
    Result<PrimitiveSpec> spec = parse_primitive(name, args);
    EXPECT_FALSE(spec) << name << " parsed";
    if (spec) return {};
    EXPECT_FALSE(spec.error().what.empty());
    EXPECT_EQ(spec.error().line, 0);
    return spec.error().what;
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

// ---- the emitted order (dense geometry) -------------------------------------------------------
// Primitives come out of tessellation in the vertex cache's order (tessellate/grid_strips.h),
// written straight into the blob, and are not reordered by meshoptimizer any more. The order may
// change; the triangles (their corners and winding: which diagonal splits each quad), the cache's
// efficiency and the model files' optimisation may not.

PrimitiveSpec spec_of(const std::string& text) {
    std::vector<std::string> words;
    std::string word;
    for (std::istringstream in(text); in >> word;)
        words.push_back(word);
    return parse_ok(words[0], std::vector<std::string>(words.begin() + 1, words.end()));
}

struct Before {
    const char* spec;
    size_t vertices, triangles;
    uint64_t digest;
};

// Recorded from the tessellation before the order changed (rows one after another, then
// meshoptimizer's reordering, which keeps the set): same counts, same triangles.
constexpr Before kBefore[] = {
    {"plane 2 1", 4, 2, 0xbe38631f4893d873ull},
    {"plane 2 7", 64, 98, 0x5d3e69753bc06097ull},
    {"plane 3 64", 4225, 8192, 0xb294f616501a341full},
    {"box 2 1", 24, 12, 0xc71d0b7b0e5aac63ull},
    {"box 2 5", 216, 300, 0xf5794f441f64ebe7ull},
    {"box 1 33", 6936, 13068, 0xbfb06e7154f1a373ull},
    {"sphere 1 3 2", 10, 6, 0xc9f36979705b892aull},
    {"sphere 1 10 10", 119, 180, 0x81fcd1b855eeee33ull},
    {"sphere 1 64 32", 2143, 3968, 0x161d61c48f283477ull},
    {"sphere 2 100 77", 7876, 15200, 0x90210f687c388742ull},
    {"cone 1 2 8 1", 26, 16, 0xa1c4abd1879c2ad7ull},
    {"cone 1 2 33 9", 373, 594, 0x441f9ea43248cb9cull},
    {"torus 2 0.5 12 6", 91, 144, 0x8d954aa918a36fbbull},
    {"torus 3 1 40 17", 738, 1360, 0x1c19f6e2c895a1baull},
    {"cylinder 1 2 8 1", 36, 32, 0x1823e89a72509fd2ull},
    {"cylinder 1 2 33 9", 408, 660, 0x1b05f8b3a74b46b7ull},
    {"ring 0.5 1 16", 68, 64, 0x51824215c129ce3full},
    {"disc 1 16", 68, 32, 0x1b9d2c66c45a99d3ull},
};

TEST(EmittedOrder, SameTrianglesAsBefore) {
    for (const Before& before : kBefore) {
        const Mesh mesh = tessellate(spec_of(before.spec));
        EXPECT_EQ(mesh.vertices.size(), before.vertices) << before.spec;
        EXPECT_EQ(mesh.indices.size(), 3 * before.triangles) << before.spec;
        EXPECT_EQ(triangle_set_digest(mesh), before.digest) << before.spec;
    }
}

TEST(EmittedOrder, DigestSeesWindingAndDiagonals) {
    const Mesh mesh = make_plane(2.0f, 3);
    Mesh reordered = mesh; // the same triangles, last first, each turned once
    const size_t n = mesh.indices.size() / 3;
    for (size_t t = 0; t < n; ++t)
        for (int k = 0; k < 3; ++k)
            reordered.indices[3 * t + k] = mesh.indices[3 * (n - 1 - t) + (k + 1) % 3];
    EXPECT_EQ(triangle_set_digest(reordered), triangle_set_digest(mesh));
    Mesh flipped = mesh;
    std::swap(flipped.indices[0], flipped.indices[1]);
    EXPECT_NE(triangle_set_digest(flipped), triangle_set_digest(mesh));
    // The plane's first cell is a b d, b c d (split b–d); split a–c instead.
    const uint32_t a = mesh.indices[0], b = mesh.indices[1], d = mesh.indices[2],
                   c = mesh.indices[4];
    ASSERT_EQ(mesh.indices[3], b);
    ASSERT_EQ(mesh.indices[5], d);
    Mesh other_diagonal = mesh;
    const std::array<uint32_t, 6> split = {a, b, c, a, c, d};
    std::copy(split.begin(), split.end(), other_diagonal.indices.begin());
    EXPECT_NE(triangle_set_digest(other_diagonal), triangle_set_digest(mesh));
}

float cache_acmr(const std::vector<uint32_t>& indices, size_t vertex_count) {
    return meshopt_analyzeVertexCache(indices.data(), indices.size(), vertex_count, 16, 0, 0).acmr;
}

// ACMR (a FIFO cache of 16) of the emitted order, and of meshopt_optimizeVertexCache's order of
// the same mesh.
std::pair<float, float> emitted_and_optimised_acmr(const Mesh& mesh) {
    std::vector<uint32_t> optimised(mesh.indices.size());
    meshopt_optimizeVertexCache(optimised.data(), mesh.indices.data(), mesh.indices.size(),
                                mesh.vertices.size());
    return {cache_acmr(mesh.indices, mesh.vertices.size()),
            cache_acmr(optimised, mesh.vertices.size())};
}

TEST(EmittedOrder, VertexCacheWithinFivePercentOfMeshoptimizer) {
    // Small and large, square and long in both directions (a grid's strips run down its columns
    // or along its rows), with and without caps.
    const char* const specs[] = {"plane 2 1",         "plane 2 2",
                                 "plane 2 3",         "plane 2 6",
                                 "plane 2 7",         "plane 2 16",
                                 "plane 2 33",        "plane 2 200",
                                 "box 2 1",           "box 2 3",
                                 "box 2 7",           "box 2 40",
                                 "sphere 1 3 2",      "sphere 1 4 3",
                                 "sphere 1 6 4",      "sphere 1 9 2",
                                 "sphere 1 10 10",    "sphere 1 16 8",
                                 "sphere 1 64 2",     "sphere 1 64 32",
                                 "sphere 1 100 20",   "sphere 1 33 97",
                                 "sphere 1 256 256",  "cone 1 2 3 1",
                                 "cone 1 2 4 3",      "cone 1 2 8 1",
                                 "cone 1 2 16 4",     "cone 1 2 64 16",
                                 "cone 1 2 100 100",  "torus 2 0.5 3 3",
                                 "torus 2 0.5 8 7",   "torus 2 0.5 12 6",
                                 "torus 2 0.5 40 17", "torus 2 0.5 256 64",
                                 "cylinder 1 2 3 1",  "cylinder 1 2 8 1",
                                 "cylinder 1 2 16 4", "cylinder 1 2 64 64",
                                 "ring 0.5 1 3",      "ring 0.5 1 16",
                                 "ring 0.5 1 200",    "disc 1 16",
                                 "disc 1 200"};
    for (const char* text : specs) {
        const auto [emitted, optimised] = emitted_and_optimised_acmr(tessellate(spec_of(text)));
        EXPECT_LE(emitted, 1.05f * optimised)
            << text << ": " << emitted << " against " << optimised;
    }
}

TEST(EmittedOrder, PlanAndInPlaceTessellationMatchTessellate) {
    for (const Before& before : kBefore) {
        const PrimitiveSpec spec = spec_of(before.spec);
        const Mesh mesh = tessellate(spec);
        const TessellationPlan plan = plan_tessellation(spec);
        ASSERT_EQ(plan.vertices, mesh.vertices.size()) << before.spec;
        ASSERT_EQ(3 * plan.triangles, mesh.indices.size()) << before.spec;
        const Bounds bounds = mesh_bounds(mesh);
        EXPECT_EQ(std::memcmp(&plan.bounds, &bounds, sizeof bounds), 0) << before.spec;
        std::vector<Vertex> vertices(mesh.vertices.size());
        std::vector<uint32_t> indices(mesh.indices.size());
        tessellate_into(spec, vertices.data(), indices.data());
        EXPECT_EQ(
            std::memcmp(vertices.data(), mesh.vertices.data(), vertices.size() * sizeof(Vertex)), 0)
            << before.spec;
        EXPECT_EQ(indices, mesh.indices) << before.spec;
    }
}

TEST(EmittedOrder, StripGridsNumberEveryVertexOnceAndVisitEveryCellOnce) {
    for (const auto& [columns, rows] : std::vector<std::pair<uint32_t, uint32_t>>{
             {1, 1}, {1, 2}, {5, 1}, {6, 7}, {7, 7}, {13, 4}, {16, 5}, {64, 31}, {3, 40}}) {
        const StripGrid grid = strip_grid(columns, rows);
        const std::string name = std::to_string(columns) + "x" + std::to_string(rows) +
                                 (grid.along_rows ? " along rows" : " down columns");
        // Numbered in the order visited, each index once.
        uint32_t next = 0;
        for_each_strip_vertex(grid, [&](uint32_t column, uint32_t row) {
            EXPECT_EQ(grid_vertex(grid, column, row), next++) << name;
        });
        EXPECT_EQ(next, grid.vertex_count()) << name;
        // Every cell once, its corners where grid_vertex says; each cap once per column.
        std::vector<int> cells(columns * (rows - 1)), south(columns), north(columns);
        for_each_strip_cell(
            grid,
            [&](uint32_t column, uint32_t row, uint32_t a, uint32_t b, uint32_t c, uint32_t d) {
                ++cells[row * columns + column];
                EXPECT_EQ(a, grid_vertex(grid, column, row)) << name;
                EXPECT_EQ(b, grid_vertex(grid, column + 1, row)) << name;
                EXPECT_EQ(c, grid_vertex(grid, column + 1, row + 1)) << name;
                EXPECT_EQ(d, grid_vertex(grid, column, row + 1)) << name;
            },
            [&](uint32_t column, uint32_t a, uint32_t b) {
                ++south[column];
                EXPECT_EQ(a, grid_vertex(grid, column, 0)) << name;
                EXPECT_EQ(b, grid_vertex(grid, column + 1, 0)) << name;
            },
            [&](uint32_t column, uint32_t d, uint32_t c) {
                ++north[column];
                EXPECT_EQ(d, grid_vertex(grid, column, rows - 1)) << name;
                EXPECT_EQ(c, grid_vertex(grid, column + 1, rows - 1)) << name;
            });
        EXPECT_TRUE(std::all_of(cells.begin(), cells.end(), [](int n) { return n == 1; })) << name;
        EXPECT_TRUE(std::all_of(south.begin(), south.end(), [](int n) { return n == 1; })) << name;
        EXPECT_TRUE(std::all_of(north.begin(), north.end(), [](int n) { return n == 1; })) << name;
    }
}

// A 24 x 24 grid of quads as OBJ, its triangles in a shuffled order: far from any cache order.
std::string shuffled_grid_obj() {
    std::string text;
    for (int j = 0; j <= 24; ++j)
        for (int i = 0; i <= 24; ++i)
            text += "v " + std::to_string(i) + " 0 " + std::to_string(-j) + "\n";
    std::vector<std::array<int, 3>> faces;
    for (int j = 0; j < 24; ++j)
        for (int i = 0; i < 24; ++i) {
            const int a = 1 + j * 25 + i, b = a + 1, d = a + 25, c = d + 1;
            faces.push_back({a, b, c});
            faces.push_back({a, c, d});
        }
    uint32_t seed = 9;
    for (size_t k = faces.size() - 1; k > 0; --k) {
        seed = seed * 1664525u + 1013904223u;
        std::swap(faces[k], faces[seed % (k + 1)]);
    }
    for (const auto& f : faces)
        text += "f " + std::to_string(f[0]) + " " + std::to_string(f[1]) + " " +
                std::to_string(f[2]) + "\n";
    return text;
}

TEST(EmittedOrder, BlobHoldsTheEmittedPrimitiveAndTheOptimisedModelFile) {
    const std::string obj = shuffled_grid_obj();
    test::write_text(test::tmp_path("order_grid.obj"), obj);
    const std::string scene = test::tmp_path("order_scene.xml");
    test::write_text(scene, "<world><group><models><model file=\"sphere_1_40_20.3d\"/>"
                            "<model file=\"order_grid.obj\"/></models></group></world>");
    Diagnostics diagnostics;
    const CompileResult result = compile_scene(scene, diagnostics);
    ASSERT_FALSE(diagnostics.has_errors()) << diagnostics.to_string();
    const PackedGeometry& g = result.scene.geometry;
    ASSERT_EQ(g.meshes.size(), 2u);
    ASSERT_EQ(g.float_meshes.size(), 2u);
    auto vertices_of = [&](size_t m) { return drawn_mesh(g.float_meshes[m]).vertices; };
    auto indices_of = [&](size_t m) { return drawn_mesh(g.float_meshes[m]).indices; };
    // The sphere as tessellate writes it, not reordered.
    const Mesh sphere = make_sphere(1.0f, 40, 20);
    const std::vector<Vertex> sphere_vertices = vertices_of(0);
    ASSERT_EQ(sphere_vertices.size(), sphere.vertices.size());
    EXPECT_EQ(std::memcmp(sphere_vertices.data(), sphere.vertices.data(),
                          sphere.vertices.size() * sizeof(Vertex)),
              0);
    EXPECT_EQ(indices_of(0), sphere.indices);
    // The model file as meshoptimizer orders it (optimize_vertex_order: cache, then fetch).
    Result<ModelFile> read = read_model_text(obj);
    ASSERT_TRUE(read) << read.error().what;
    Mesh expected = read->mesh;
    optimize_vertex_order(expected);
    const std::vector<Vertex> grid_vertices = vertices_of(1);
    ASSERT_EQ(grid_vertices.size(), expected.vertices.size());
    EXPECT_EQ(std::memcmp(grid_vertices.data(), expected.vertices.data(),
                          expected.vertices.size() * sizeof(Vertex)),
              0);
    EXPECT_EQ(indices_of(1), expected.indices);
    EXPECT_LT(cache_acmr(indices_of(1), expected.vertices.size()),
              0.8f * cache_acmr(read->mesh.indices, read->mesh.vertices.size()))
        << "the shuffled file was reordered";
    // Written straight into the blob, deterministically.
    Diagnostics again;
    EXPECT_EQ(compile_scene(scene, again).blob, result.blob);
}

} // namespace
} // namespace orrery
