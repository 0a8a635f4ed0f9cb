// Model files read by content (model_files/model_formats.h): detection, each format's reader, the
// computed normals (model_files/vertex_normals.h) and every reader's errors with their lines. All
// the files are small ones written here for these tests.
#include "mesh_checks.h"
#include "model_files/model_file.h"
#include "model_files/model_formats.h"
#include "model_files/vertex_normals.h"
#include "model_read_checks.h"
#include "tessellate/primitives.h"
#include "test_util.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace orrery {
namespace {

using test::contains;
using test::face_normal;
using test::indices_valid;

glm::vec3 position_of(const Mesh& mesh, size_t triangle, int k) {
    return mesh.vertices[mesh.indices[triangle * 3 + k]].position;
}

// Each triangle's winding agrees with its corners' normals (counter-clockwise seen from where
// they point).
::testing::AssertionResult winding_agrees(const Mesh& mesh) {
    for (size_t t = 0; t < mesh.indices.size() / 3; ++t) {
        const glm::vec3 f = face_normal(mesh, t);
        for (int k = 0; k < 3; ++k)
            if (!(glm::dot(f, mesh.vertices[mesh.indices[3 * t + k]].normal) > 0.0f))
                return ::testing::AssertionFailure() << "triangle " << t << " corner " << k;
    }
    return ::testing::AssertionSuccess();
}

// The mesh as a triangle soup, one "x y z" line per corner (what a first-phase generator writes).
std::string soup_of(const Mesh& mesh) {
    std::string out;
    char line[128];
    for (uint32_t i : mesh.indices) {
        const glm::vec3 p = mesh.vertices[i].position;
        std::snprintf(line, sizeof line, "%.9g %.9g %.9g\n", p.x, p.y, p.z);
        out += line;
    }
    return out;
}

// ---- detection --------------------------------------------------------------------------------

TEST(ModelFormatDetect, EachFormatByItsFirstLines) {
    struct Case {
        const char* text;
        ModelFormat format;
    };
    const Case cases[] = {
        {"3d 1\nvertices 0\ntriangles 0\n", ModelFormat::Orrery3d},
        {"# made by generator\n\n3d 1\n", ModelFormat::Orrery3d},
        {"v 0 0 0\n", ModelFormat::Obj},
        {"# Blender 3.6\nmtllib cube.mtl\no Cube\n", ModelFormat::Obj},
        {"o thing\n", ModelFormat::Obj},
        {"g group\n", ModelFormat::Obj},
        {"0 0 0\n", ModelFormat::TriangleSoup},
        {"3\n0 0 0\n", ModelFormat::TriangleSoup},
        {"1.0, 2.0, 3.0\n", ModelFormat::TriangleSoup},
        {"# Vertexes\nv 0 0 0 0 1 0 0 0\n", ModelFormat::VertexesFaces},
        {"# header\n#vertices:\n# more\nv 0 0 0 0 1 0 0 0\n", ModelFormat::VertexesFaces},
        {"Vertices: 3\n", ModelFormat::SectionedIndexed},
        {"indices: 3\n", ModelFormat::SectionedIndexed},
        {"# comment\nNormals: 0\n", ModelFormat::SectionedIndexed},
    };
    for (const Case& c : cases) {
        const std::optional<ModelFormat> format = detect_model_format(c.text);
        ASSERT_TRUE(format) << c.text;
        EXPECT_EQ(*format, c.format) << c.text;
    }
    // A byte order mark (Windows editors write one) is no part of the first line.
    EXPECT_EQ(detect_model_format("\xEF\xBB\xBF"
                                  "3d 1\n"),
              ModelFormat::Orrery3d);
    EXPECT_TRUE(read("\xEF\xBB\xBF"
                     "0 0 0\n1 0 0\n0 1 0\n")
                    .mesh);
    // '# Vertices' as an OBJ writer's comment, above OBJ vertices of 3 numbers, is OBJ.
    EXPECT_EQ(detect_model_format("# Vertices\nv 0 0 0\nv 1 0 0\n"), ModelFormat::Obj);
    EXPECT_FALSE(detect_model_format("ply\nformat ascii 1.0\n"));
    EXPECT_FALSE(detect_model_format(""));
}

TEST(ModelFormatDetect, UnknownFileNamesEveryFormatAndQuotesItsFirstLine) {
    const ReadOutcome r = read("# a comment\n\nsolid my_mesh\n  facet normal 0 0 1\n");
    EXPECT_FALSE(r.mesh);
    EXPECT_FALSE(r.recognised);
    EXPECT_EQ(r.error_line, 3);
    EXPECT_TRUE(contains(r.error, "'solid my_mesh'")) << r.error;
    for (ModelFormat f : {ModelFormat::Orrery3d, ModelFormat::Obj, ModelFormat::TriangleSoup,
                          ModelFormat::VertexesFaces, ModelFormat::SectionedIndexed,
                          ModelFormat::IndexLine, ModelFormat::CommaTriples, ModelFormat::XmlModel,
                          ModelFormat::FloatDump, ModelFormat::VertexRecords})
        EXPECT_TRUE(contains(r.error, model_format_name(f))) << r.error;

    // A long first line is cut to about 60 characters; unprintable bytes show as '?'.
    const ReadOutcome long_line = read(std::string(100, 'x') + "\n");
    EXPECT_TRUE(contains(long_line.error, "'" + std::string(60, 'x') + "...'")) << long_line.error;
    EXPECT_FALSE(contains(long_line.error, std::string(61, 'x')));
    const ReadOutcome binary = read(std::string("\x89PNG\r\n\x1a\n", 8));
    EXPECT_TRUE(contains(binary.error, "'?PNG'")) << binary.error;

    // A file of nothing but comments names the formats too, for the file as a whole.
    const ReadOutcome empty = read("# nothing\n\n   \n");
    EXPECT_FALSE(empty.recognised);
    EXPECT_EQ(empty.error_line, 0);
    EXPECT_TRUE(contains(empty.error, "blank lines and comments")) << empty.error;
    EXPECT_TRUE(contains(empty.error, model_format_name(ModelFormat::Obj))) << empty.error;
}

// read_model_text never sees a name; files of any name with one content read the same.
TEST(ModelFormatDetect, ByContentWhateverTheName) {
    const std::string obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    const Mesh expected = read_ok(obj, ModelFormat::Obj);
    for (const char* name : {"tri.obj", "tri.3d", "tri.txt", "tri", "tri.patch"}) {
        const std::string path = test::tmp_path(std::string("model_formats_") + name);
        test::write_text(path, obj);
        const Mesh mesh = read_ok(test::read_text(path), ModelFormat::Obj);
        EXPECT_EQ(mesh.indices, expected.indices) << name;
        ASSERT_EQ(mesh.vertices.size(), expected.vertices.size()) << name;
        for (size_t i = 0; i < mesh.vertices.size(); ++i)
            EXPECT_EQ(mesh.vertices[i].position, expected.vertices[i].position) << name;
    }
}

// ---- Orrery .3d -------------------------------------------------------------------------------

TEST(ModelFormat3d, ReadsAsParse3dDoes) {
    const Mesh sphere = make_sphere(1.0f, 8, 5);
    const ReadOutcome r = read(format_3d(sphere, "generator sphere 1 8 5"));
    ASSERT_TRUE(r.mesh) << r.error;
    EXPECT_EQ(r.format, ModelFormat::Orrery3d);
    EXPECT_TRUE(r.note.empty()) << r.note;
    EXPECT_EQ(r.mesh->indices, sphere.indices);
    ASSERT_EQ(r.mesh->vertices.size(), sphere.vertices.size());
    EXPECT_EQ(r.mesh->vertices[7].position, sphere.vertices[7].position);
    EXPECT_EQ(r.mesh->vertices[7].normal, sphere.vertices[7].normal);

    expect_error("3d 1\nvertices 1\n0 0 0 0 0 0 0 0\ntriangles 0\n", ModelFormat::Orrery3d, 3,
                 "normal is zero");
    expect_error("3d 2\n", ModelFormat::Orrery3d, 1, "'3d 1'");
}

// ---- Wavefront OBJ ----------------------------------------------------------------------------

// A unit cube [0,1]³ as OBJ quads, counter-clockwise from outside, each face with its own normal
// and the four corners of the texture. With `relative`, every index counts back from the end.
std::string obj_cube(bool relative) {
    std::string text = "# a cube\nmtllib cube.mtl\no Cube\n"
                       "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
                       "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
                       "vn 0 0 -1\nvn 0 0 1\nvn 0 -1 0\nvn 0 1 0\nvn -1 0 0\nvn 1 0 0\n"
                       "usemtl Material\ns off\n";
    const int faces[6][4] = {{1, 4, 3, 2}, {5, 6, 7, 8}, {1, 2, 6, 5},
                             {4, 8, 7, 3}, {1, 5, 8, 4}, {2, 3, 7, 6}};
    for (int f = 0; f < 6; ++f) {
        text += "f";
        for (int k = 0; k < 4; ++k) {
            const int v = faces[f][k], t = k + 1, n = f + 1;
            text += relative ? " " + std::to_string(v - 9) + "/" + std::to_string(t - 5) + "/" +
                                   std::to_string(n - 7)
                             : " " + std::to_string(v) + "/" + std::to_string(t) + "/" +
                                   std::to_string(n);
        }
        text += "\n";
    }
    return text;
}

TEST(ModelFormatObj, CubeOfQuadsIsWeldedAndTriangulated) {
    const ReadOutcome r = read(obj_cube(false));
    ASSERT_TRUE(r.mesh) << r.error_line << ": " << r.error;
    const Mesh& mesh = *r.mesh;
    EXPECT_TRUE(valid_mesh(mesh));
    EXPECT_EQ(mesh.indices.size(), 36u);  // 6 quads, 2 triangles each
    EXPECT_EQ(mesh.vertices.size(), 24u); // 4 distinct (v, vt, vn) per face
    EXPECT_TRUE(winding_agrees(mesh));
    EXPECT_TRUE(r.note.empty()) << r.note; // normals and UVs were all given
    // The given normals, exactly; UVs as written (OBJ's v = 0 is at the bottom, as ours).
    std::set<std::array<float, 3>> normals;
    for (const Vertex& v : mesh.vertices)
        normals.insert({v.normal.x, v.normal.y, v.normal.z});
    EXPECT_EQ(normals.size(), 6u);
    EXPECT_TRUE(normals.count({0.0f, 0.0f, -1.0f}));
    for (const Vertex& v : mesh.vertices) {
        if (v.position == glm::vec3(1, 1, 1) && v.normal == glm::vec3(0, 0, 1)) {
            EXPECT_EQ(v.uv, glm::vec2(1.0f, 1.0f));
        }
    }
}

TEST(ModelFormatObj, NegativeIndicesCountBack) {
    const Mesh absolute = read_ok(obj_cube(false), ModelFormat::Obj);
    const Mesh relative = read_ok(obj_cube(true), ModelFormat::Obj);
    EXPECT_EQ(relative.indices, absolute.indices);
    ASSERT_EQ(relative.vertices.size(), absolute.vertices.size());
    for (size_t i = 0; i < absolute.vertices.size(); ++i) {
        EXPECT_EQ(relative.vertices[i].position, absolute.vertices[i].position);
        EXPECT_EQ(relative.vertices[i].normal, absolute.vertices[i].normal);
        EXPECT_EQ(relative.vertices[i].uv, absolute.vertices[i].uv);
    }
    // Relative to the vertices defined so far, as generators write them triangle by triangle.
    const Mesh streamed = read_ok("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\n"
                                  "v 5 0 0\nv 6 0 0\nv 5 1 0\nf -3 -2 -1\n",
                                  ModelFormat::Obj);
    ASSERT_EQ(streamed.indices.size(), 6u);
    EXPECT_EQ(position_of(streamed, 1, 0), glm::vec3(5, 0, 0));
    EXPECT_EQ(position_of(streamed, 1, 2), glm::vec3(5, 1, 0));
}

TEST(ModelFormatObj, EachFaceForm) {
    const std::string v = "v 0 0 0\nv 2 0 0\nv 0 3 0\n";
    const std::string vt = "vt 0 0\nvt 1 0\nvt 0.25 0.75\n";
    const std::string vn = "vn 0 0 2\n"; // renormalised
    const Mesh plain = read_ok(v + "f 1 2 3\n", ModelFormat::Obj);
    const Mesh with_uv = read_ok(v + vt + "f 1/1 2/2 3/3\n", ModelFormat::Obj);
    const Mesh with_normal = read_ok(v + vn + "f 1//1 2//1 3//1\n", ModelFormat::Obj);
    const Mesh both = read_ok(v + vt + vn + "f 1/1/1 2/2/1 3/3/1\n", ModelFormat::Obj);
    for (const Mesh* m : {&plain, &with_uv, &with_normal, &both}) {
        ASSERT_EQ(m->vertices.size(), 3u);
        ASSERT_EQ(m->indices.size(), 3u);
        EXPECT_EQ(position_of(*m, 0, 0), glm::vec3(0, 0, 0));
        EXPECT_EQ(position_of(*m, 0, 1), glm::vec3(2, 0, 0));
        EXPECT_EQ(position_of(*m, 0, 2), glm::vec3(0, 3, 0));
        // Computed or given, the normal is +Z: the triangle is counter-clockwise seen from +Z.
        for (const Vertex& x : m->vertices)
            EXPECT_EQ(x.normal, glm::vec3(0, 0, 1));
    }
    EXPECT_EQ(with_uv.vertices[2].uv, glm::vec2(0.25f, 0.75f));
    EXPECT_EQ(both.vertices[2].uv, glm::vec2(0.25f, 0.75f));
    EXPECT_EQ(plain.vertices[2].uv, glm::vec2(0.0f));
    EXPECT_EQ(with_normal.vertices[1].uv, glm::vec2(0.0f));

    const ReadOutcome r = read(v + "f 1 2 3\n");
    EXPECT_TRUE(contains(r.note, "normals computed, smooth within 60 degrees")) << r.note;
    EXPECT_TRUE(contains(r.note, "texture coordinates absent, set to 0")) << r.note;
}

TEST(ModelFormatObj, PolygonsBecomeFansOfTheirWinding) {
    for (int n : {4, 5, 6, 9, 16}) {
        SCOPED_TRACE(n);
        std::string text;
        for (int i = 0; i < n; ++i) {
            const double a = 2 * 3.14159265358979 * i / n;
            text += "v " + std::to_string(10 + std::cos(a)) + " " + std::to_string(std::sin(a)) +
                    " 3\n";
        }
        text += "f";
        for (int i = 1; i <= n; ++i)
            text += " " + std::to_string(i);
        text += "\n";
        const Mesh mesh = read_ok(text, ModelFormat::Obj);
        EXPECT_EQ(mesh.indices.size(), 3u * (n - 2));
        for (size_t t = 0; t < mesh.indices.size() / 3; ++t)
            EXPECT_GT(face_normal(mesh, t).z, 0.0f) << "triangle " << t << " turned over";
    }
}

TEST(ModelFormatObj, IgnoredStatementsAndAMissingMtl) {
    const std::string core = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n";
    const Mesh bare = read_ok(core, ModelFormat::Obj);
    const Mesh dressed = read_ok("# exported\nmtllib nowhere.mtl\no Quad\ng side\ns 1\n"
                                 "usemtl Missing\n" +
                                     core + "l 1 2\n",
                                 ModelFormat::Obj);
    EXPECT_EQ(dressed.indices, bare.indices);
    EXPECT_EQ(dressed.vertices.size(), bare.vertices.size());
    // CRLF and tabs.
    const Mesh crlf =
        read_ok("v\t0 0 0\r\nv 1 0 0\r\nv 1 1 0\r\nv 0 1 0\r\nf 1 2 3 4\r\n", ModelFormat::Obj);
    EXPECT_EQ(crlf.indices, bare.indices);
}

TEST(ModelFormatObj, SharedCornersAreWelded) {
    // Two triangles of a quad sharing two (v, vt, vn) triples: 4 vertices, not 6. A corner
    // with the same position but another UV is a vertex of its own.
    const std::string head = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
                             "vt 0.5 0.5\nvn 0 0 1\n";
    const Mesh quad =
        read_ok(head + "f 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\n", ModelFormat::Obj);
    EXPECT_EQ(quad.vertices.size(), 4u);
    EXPECT_EQ(quad.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));
    const Mesh seam =
        read_ok(head + "f 1/1/1 2/2/1 3/3/1\nf 1/5/1 3/3/1 4/4/1\n", ModelFormat::Obj);
    EXPECT_EQ(seam.vertices.size(), 5u);
}

TEST(ModelFormatObj, CubeWithoutNormalsKeepsItsEdgesSharp) {
    const Mesh mesh = read_ok("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\n"
                              "v 0 1 1\nf 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 4 8 7 3\nf 1 5 8 4\n"
                              "f 2 3 7 6\n",
                              ModelFormat::Obj);
    EXPECT_EQ(mesh.indices.size(), 36u);
    EXPECT_EQ(mesh.vertices.size(), 24u); // each corner once per face meeting there
    EXPECT_TRUE(winding_agrees(mesh));
    for (size_t t = 0; t < mesh.indices.size() / 3; ++t)
        for (int k = 0; k < 3; ++k)
            EXPECT_EQ(mesh.vertices[mesh.indices[3 * t + k]].normal,
                      glm::normalize(face_normal(mesh, t)));
}

TEST(ModelFormatObj, Errors) {
    const ModelFormat obj = ModelFormat::Obj;
    const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    expect_error(tri + "f 1 2 0\n", obj, 4, "index 0");
    expect_error(tri + "f 1 2 4\n", obj, 4, "refers to vertex 4, but only 3 come before");
    expect_error(tri + "f 1 2 -4\n", obj, 4, "refers to vertex -4");
    expect_error(tri + "f 1/1 2/1 3/1\n", obj, 4, "texture coordinate 1, but only 0");
    expect_error(tri + "vn 0 0 1\nf 1//2 2//1 3//1\n", obj, 5, "normal 2, but only 1");
    expect_error(tri + "f 1 2\n", obj, 4, "at least 3 corners");
    std::string huge_face = "f";
    for (int i = 0; i < 20000; ++i)
        huge_face += " " + std::to_string(i % 3 + 1);
    expect_error(tri + huge_face + "\n", obj, 4, "more than the 16384 orreryc allows");
    expect_error(tri + "f 1 2 3/1/1/1\n", obj, 4, "is not v, v/vt, v//vn or v/vt/vn");
    expect_error(tri + "f 1 2 x\n", obj, 4, "not a whole number");
    expect_error("v 0 0 0\nv 1 zero 0\n", obj, 2, "'zero' is not a finite number");
    expect_error("v 0 0 nan\n", obj, 1, "'nan' is not a finite number");
    expect_error("v 0 0 1e999\n", obj, 1, "'1e999' is not a finite number");
    expect_error("v 0 0\n", obj, 1, "needs x y z");
    expect_error("v 0 0 0 0 1 0 0 0\n", obj, 1, "'# Vertexes' format");
    expect_error(tri + "vn 0 0 0\n", obj, 4, "normal ('vn') is zero");
    expect_error(tri + "vt\n", obj, 4, "u [v [w]]");
    expect_error(tri, obj, 0, "no faces");
    // tinyobjloader's own errors are quoted, with their line.
    expect_error(tri + "f 1 2 3\nl 1 0\n", obj, 5, "tinyobjloader: ");
    // The format is named, since it was judged from the content.
    EXPECT_TRUE(contains(read(tri).error, "(read as Wavefront OBJ)")) << read(tri).error;
}

// ---- triangle soup ----------------------------------------------------------------------------

TEST(ModelFormatSoup, ThreeLinesATriangle) {
    const ReadOutcome r = read("0 0 0\n1 0 0\n0 1 0\n2 0 0\n3 0 0\n2 1 0\n");
    ASSERT_TRUE(r.mesh) << r.error;
    const Mesh& mesh = *r.mesh;
    EXPECT_EQ(r.format, ModelFormat::TriangleSoup);
    EXPECT_TRUE(valid_mesh(mesh));
    ASSERT_EQ(mesh.indices.size(), 6u);
    EXPECT_EQ(mesh.vertices.size(), 6u);
    EXPECT_EQ(position_of(mesh, 0, 1), glm::vec3(1, 0, 0));
    EXPECT_EQ(position_of(mesh, 1, 0), glm::vec3(2, 0, 0));
    EXPECT_EQ(position_of(mesh, 1, 2), glm::vec3(2, 1, 0));
    for (const Vertex& v : mesh.vertices) {
        EXPECT_EQ(v.normal, glm::vec3(0, 0, 1));
        EXPECT_EQ(v.uv, glm::vec2(0.0f));
    }
    EXPECT_TRUE(contains(r.note, "normals computed")) << r.note;
    EXPECT_TRUE(contains(r.note, "texture coordinates absent")) << r.note;
}

TEST(ModelFormatSoup, CountFirstOfVerticesOrTriangles) {
    const std::string body = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n1 0 1\n0 1 1\n";
    const ReadOutcome vertices = read("6\n" + body);
    ASSERT_TRUE(vertices.mesh) << vertices.error;
    EXPECT_TRUE(contains(vertices.note, "number of vertices")) << vertices.note;
    const ReadOutcome triangles = read("2\n" + body);
    ASSERT_TRUE(triangles.mesh) << triangles.error;
    EXPECT_TRUE(contains(triangles.note, "number of triangles")) << triangles.note;
    EXPECT_EQ(vertices.mesh->indices, triangles.mesh->indices);
    expect_error("5\n" + body, ModelFormat::TriangleSoup, 1,
                 "the first line says 5, but 6 vertex lines follow");
    expect_error("-6\n" + body, ModelFormat::TriangleSoup, 1, "whole number");
    expect_error("999999999999\n" + body, ModelFormat::TriangleSoup, 1,
                 "is more than the 268435456 orreryc allows");
}

TEST(ModelFormatSoup, CommasAndMoreNumbersPerLine) {
    const Mesh commas =
        read_ok("1.0, 2.0, 3.0\n4.0,5.0,6.0\n7.0 ,8.0, 9.5\n", ModelFormat::TriangleSoup);
    ASSERT_EQ(commas.indices.size(), 3u);
    EXPECT_EQ(position_of(commas, 0, 0), glm::vec3(1, 2, 3));
    EXPECT_EQ(position_of(commas, 0, 2), glm::vec3(7, 8, 9.5f));

    // x y z nx ny nz: normals given (renormalised), not computed.
    const ReadOutcome six = read("0 0 0 0 2 0\n1 0 0 0 2 0\n0 1 0 0 2 0\n");
    ASSERT_TRUE(six.mesh) << six.error;
    for (const Vertex& v : six.mesh->vertices)
        EXPECT_EQ(v.normal, glm::vec3(0, 1, 0));
    EXPECT_FALSE(contains(six.note, "normals computed")) << six.note;
    // x y z nx ny nz u v: and UVs; identical corners are stored once.
    const Mesh eight = read_ok("0 0 0 0 0 1 0 0\n1 0 0 0 0 1 1 0\n1 1 0 0 0 1 1 1\n"
                               "0 0 0 0 0 1 0 0\n1 1 0 0 0 1 1 1\n0 1 0 0 0 1 0 1\n",
                               ModelFormat::TriangleSoup);
    EXPECT_EQ(eight.vertices.size(), 4u);
    EXPECT_EQ(eight.indices.size(), 6u);
    EXPECT_EQ(eight.vertices[eight.indices[2]].uv, glm::vec2(1, 1));
}

TEST(ModelFormatSoup, CubeKeepsItsCreases) {
    const Mesh box = make_box(2.0f, 1); // 12 triangles
    const Mesh mesh = read_ok(soup_of(box), ModelFormat::TriangleSoup);
    EXPECT_EQ(mesh.indices.size(), 36u);
    EXPECT_EQ(mesh.vertices.size(), 24u); // 8 corners, one vertex for each of their 3 faces
    // Every corner has its face's own normal: nothing is smoothed across the 90-degree edges.
    for (size_t t = 0; t < 12; ++t) {
        const glm::vec3 f = glm::normalize(face_normal(mesh, t));
        for (int k = 0; k < 3; ++k)
            EXPECT_GT(glm::dot(mesh.vertices[mesh.indices[3 * t + k]].normal, f), 0.99999f);
        EXPECT_NEAR(std::fabs(f.x) + std::fabs(f.y) + std::fabs(f.z), 1.0f, 1e-6f);
    }
}

TEST(ModelFormatSoup, FineSphereIsSmooth) {
    const Mesh sphere = make_sphere(1.0f, 32, 16);
    const Mesh mesh = read_ok(soup_of(sphere), ModelFormat::TriangleSoup);
    EXPECT_EQ(mesh.indices.size(), sphere.indices.size());
    EXPECT_TRUE(winding_agrees(mesh));
    // One vertex per distinct position: smooth everywhere, seam and poles included.
    std::set<std::array<float, 3>> positions;
    for (const Vertex& v : mesh.vertices)
        positions.insert({v.position.x + 0.0f, v.position.y + 0.0f, v.position.z + 0.0f});
    EXPECT_EQ(mesh.vertices.size(), positions.size());
    for (const Vertex& v : mesh.vertices)
        EXPECT_GT(glm::dot(v.normal, glm::normalize(v.position)), 0.995f)
            << v.position.x << " " << v.position.y << " " << v.position.z;
}

TEST(ModelFormatSoup, CylinderSmoothSidesFlatCaps) {
    const Mesh cylinder = make_cylinder(1.0f, 2.0f, 16, 1); // facets 22.5 degrees apart
    const Mesh mesh = read_ok(soup_of(cylinder), ModelFormat::TriangleSoup);
    for (size_t t = 0; t < mesh.indices.size() / 3; ++t) {
        const glm::vec3 f = glm::normalize(face_normal(mesh, t));
        for (int k = 0; k < 3; ++k) {
            const Vertex& v = mesh.vertices[mesh.indices[3 * t + k]];
            if (std::fabs(f.y) > 0.999f) { // a cap: flat
                EXPECT_EQ(v.normal, glm::vec3(0, f.y > 0 ? 1.0f : -1.0f, 0));
            } else { // the side: smooth, pointing out from the axis
                const glm::vec3 out = glm::normalize(glm::vec3(v.position.x, 0, v.position.z));
                EXPECT_NEAR(v.normal.y, 0.0f, 1e-5f);
                EXPECT_GT(glm::dot(v.normal, out), 0.9999f);
            }
        }
    }
}

TEST(ModelFormatSoup, Errors) {
    const ModelFormat soup = ModelFormat::TriangleSoup;
    expect_error("0 0 0\n1 0 0\n0 1 0 5\n", soup, 3, "this line has 4 numbers");
    expect_error("0 0 0 1\n", soup, 1, "needs 3 numbers (x y z), 6");
    expect_error("0 0 0\n1 0 0\n0 1 0\n1 1 1\n", soup, 4, "do not make whole triangles");
    expect_error("0 0 0\n1 0 abc\n0 1 0\n", soup, 2, "'abc' is not a finite number");
    expect_error("0 0 0\n1 0 1e39\n0 1 0\n", soup, 2, "'1e39' is not a finite number");
    expect_error("0 0 0 0 0 0\n", soup, 1, "normal is zero");
    expect_error("0\n", soup, 1, "nothing to draw");
}

TEST(ModelFormatSoup, DegenerateTrianglesGetUnitNormals) {
    // All three corners at one point, and a sliver of three collinear points, beside a proper
    // triangle facing -Y: every normal finite and unit. The sliver's corners take the normal of
    // the face they meet; where they meet none, and at the point, +Y.
    const Mesh mesh = read_ok("5 5 5\n5 5 5\n5 5 5\n0 0 0\n1 0 0\n2 0 0\n0 0 0\n0 0 -1\n1 0 0\n",
                              ModelFormat::TriangleSoup);
    ASSERT_EQ(mesh.indices.size(), 9u);
    EXPECT_EQ(mesh.vertices[mesh.indices[0]].normal, glm::vec3(0, 1, 0));
    EXPECT_EQ(mesh.vertices[mesh.indices[6]].normal, glm::vec3(0, -1, 0));
    EXPECT_EQ(mesh.vertices[mesh.indices[3]].normal, glm::vec3(0, -1, 0));
    EXPECT_EQ(mesh.vertices[mesh.indices[4]].normal, glm::vec3(0, -1, 0));
    EXPECT_EQ(mesh.vertices[mesh.indices[5]].normal, glm::vec3(0, 1, 0));
}

// ---- '# Vertexes' / '# Faces' -----------------------------------------------------------------

const char* const kVertexesHead = "# Vertexes\n"
                                  "v 0 0 0 0 0 1 0 0\n"
                                  "v 1 0 0 0 0 1 1 0\n"
                                  "v 1 1 0 0 0 1 1 1\n"
                                  "v 0 1 0 0 0 2 0 1\n"
                                  "# Faces\n";

TEST(ModelFormatVertexesFaces, ZeroBasedFaces) {
    const ReadOutcome r = read(std::string(kVertexesHead) + "f 0 1 2\nf 0 2 3\n");
    ASSERT_TRUE(r.mesh) << r.error_line << ": " << r.error;
    EXPECT_EQ(r.format, ModelFormat::VertexesFaces);
    const Mesh& mesh = *r.mesh;
    EXPECT_EQ(mesh.vertices.size(), 4u);
    EXPECT_EQ(mesh.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));
    EXPECT_EQ(mesh.vertices[2].position, glm::vec3(1, 1, 0));
    EXPECT_EQ(mesh.vertices[2].uv, glm::vec2(1, 1));
    EXPECT_EQ(mesh.vertices[3].normal, glm::vec3(0, 0, 1)); // renormalised
    EXPECT_TRUE(r.note.empty()) << r.note;
}

TEST(ModelFormatVertexesFaces, OneBasedWhenTheLargestIsTheCount) {
    const ReadOutcome r = read(std::string(kVertexesHead) + "f 1 2 3\nf 1 3 4\n");
    ASSERT_TRUE(r.mesh) << r.error;
    EXPECT_EQ(r.mesh->indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));
    EXPECT_TRUE(contains(r.note, "counted from 1")) << r.note;
    // No 0 and the largest below the count: 0-based, as the format says.
    const ReadOutcome zero_based = read(std::string(kVertexesHead) + "f 1 2 3\n");
    ASSERT_TRUE(zero_based.mesh) << zero_based.error;
    EXPECT_EQ(zero_based.mesh->indices, (std::vector<uint32_t>{1, 2, 3}));
    // A quad line becomes a fan.
    const ReadOutcome quad = read(std::string(kVertexesHead) + "f 0 1 2 3\n");
    ASSERT_TRUE(quad.mesh) << quad.error;
    EXPECT_EQ(quad.mesh->indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));
}

TEST(ModelFormatVertexesFaces, Errors) {
    const ModelFormat f = ModelFormat::VertexesFaces;
    const std::string head = kVertexesHead; // its lines 1 to 6
    expect_error(head + "f 0 1 2\nf 0 1 5\n", f, 8, "refers to vertex 5, but there are only 4");
    expect_error(head + "f 0 1 4\n", f, 7, "refers to vertex 4"); // 0 and 4: neither base fits
    expect_error(head + "f 0 1\n", f, 7, "needs 3 vertex indices");
    expect_error(head + "f 0 1 -2\n", f, 7, "'-2' is not a vertex index");
    expect_error(head + "f 0 1 2\nv 0 0 0 0 1 0 0\n", f, 8, "needs 8 numbers");
    expect_error(head + "f 0 1 2\nv 0 0 0 0 0 0 0 0\n", f, 8, "normal is zero");
    expect_error(head + "f 0 1 2\nvt 0 0\n", f, 8, "expected a vertex");
    expect_error(head, f, 0, "no faces");
}

// ---- sectioned indexed text -------------------------------------------------------------------

TEST(ModelFormatSectioned, PositionsAndIndicesOnly) {
    const ReadOutcome r = read("Vertices: 4\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n"
                               "Indices: 6\n0 1 2\n0 2 3\n");
    ASSERT_TRUE(r.mesh) << r.error_line << ": " << r.error;
    EXPECT_EQ(r.format, ModelFormat::SectionedIndexed);
    EXPECT_TRUE(valid_mesh(*r.mesh));
    EXPECT_EQ(r.mesh->vertices.size(), 4u); // a flat quad: one normal at each corner
    EXPECT_EQ(r.mesh->indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));
    for (const Vertex& v : r.mesh->vertices) {
        EXPECT_EQ(v.normal, glm::vec3(0, 0, 1));
        EXPECT_EQ(v.uv, glm::vec2(0.0f));
    }
    EXPECT_TRUE(contains(r.note, "normals computed")) << r.note;
    EXPECT_TRUE(contains(r.note, "texture coordinates absent")) << r.note;
}

TEST(ModelFormatSectioned, AllSectionsInAnyOrder) {
    const std::string text = "# generated\n"
                             "Indices: 6\n0 1 2 0 2 3\n"
                             "TexCoords: 4\n0 0\n1 0\n1 1\n0 1\n"
                             "normals: 4\n0 0 1\n0 0 1\n0 0 1\n0 0 3\n"
                             "Vertices: 4\n0, 0, 0\n2, 0, 0\n2, 2, 0\n0, 2, 0\n";
    const ReadOutcome r = read(text);
    ASSERT_TRUE(r.mesh) << r.error_line << ": " << r.error;
    EXPECT_TRUE(r.note.empty()) << r.note;
    const Mesh& mesh = *r.mesh;
    EXPECT_EQ(mesh.vertices.size(), 4u);
    EXPECT_EQ(mesh.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));
    EXPECT_EQ(mesh.vertices[2].position, glm::vec3(2, 2, 0));
    EXPECT_EQ(mesh.vertices[3].normal, glm::vec3(0, 0, 1));
    EXPECT_EQ(mesh.vertices[1].uv, glm::vec2(1, 0));

    // "Indices: 2" counting triangles is accepted too.
    const ReadOutcome triangles =
        read("Vertices: 4\n0 0 0\n1 0 0\n1 1 0\n0 1 0\nIndices: 2\n0 1 2\n0 2 3\n");
    ASSERT_TRUE(triangles.mesh) << triangles.error;
    EXPECT_TRUE(contains(triangles.note, "number of triangles")) << triangles.note;
}

TEST(ModelFormatSectioned, Errors) {
    const ModelFormat s = ModelFormat::SectionedIndexed;
    const std::string vertices = "Vertices: 3\n0 0 0\n1 0 0\n0 1 0\n"; // lines 1 to 4
    expect_error(vertices + "Indices: 3\n0 1 3\n", s, 6, "index 3 is past the 3 vertices");
    expect_error(vertices + "Indices: 4\n0 1 2\n", s, 5, "announces 4, but 3 follow");
    expect_error("Vertices: 4\n0 0 0\n1 0 0\n0 1 0\nIndices: 3\n0 1 2\n", s, 1,
                 "announces 4, but 3 follow");
    expect_error(vertices + "Normals: 2\n0 0 1\n0 0 1\nIndices: 3\n0 1 2\n", s, 5,
                 "gives 2 for 3 vertices");
    expect_error(vertices + "Normals: 3\n0 0 1\n0 0 0\n0 0 1\nIndices: 3\n0 1 2\n", s, 7,
                 "normal is zero");
    expect_error(vertices + "Indices: 3\n0 1 2.5\n", s, 6, "whole number");
    expect_error(vertices + "Indices: 3\n0 1 two\n", s, 6, "'two' is not a finite number");
    expect_error(vertices + "Vertices: 3\n", s, 5, "a second 'Vertices:' section");
    expect_error(vertices + "Indices: three\n", s, 5, "expected 'Indices: N'");
    expect_error(vertices, s, 0, "no 'Indices:' section");
    expect_error("Indices: 3\n0 1 2\n", s, 0, "no 'Vertices:' section");
    expect_error("Vertices: 2\n0 0\n0 0\nIndices: 0\n", s, 1, "not 3 for each item");
    expect_error("Vertices: 999999999999\n", s, 1, "is more than the 268435456 orreryc allows");
    expect_error(vertices + "Indices: 4\n0 1 2 0\n", s, 5, "do not make whole triangles");
}

// ---- vertex normals ---------------------------------------------------------------------------

// Two triangles sharing the edge (0,0,0)-(1,0,0), the second folded down by `degrees`.
Mesh hinge(float degrees) {
    const float a = degrees * 3.14159265f / 180.0f;
    const std::vector<glm::vec3> positions = {
        {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 0}, {1, 0, 0}, {0, -std::cos(a), -std::sin(a)}};
    return compute_vertex_normals(positions, {}, {0, 1, 2, 4, 3, 5});
}

TEST(VertexNormals, SmoothBelowTheCreaseAngleSharpAbove) {
    const Mesh gentle = hinge(50.0f);
    EXPECT_TRUE(valid_mesh(gentle));
    EXPECT_EQ(gentle.vertices.size(), 4u); // the shared edge's two corners are shared
    const Mesh sharp = hinge(70.0f);
    EXPECT_TRUE(valid_mesh(sharp));
    EXPECT_EQ(sharp.vertices.size(), 6u);
    // Order kept: the triangles' corners are the input's, in the input's order.
    EXPECT_EQ(position_of(sharp, 1, 0), glm::vec3(1, 0, 0));
    EXPECT_EQ(position_of(sharp, 1, 1), glm::vec3(0, 0, 0));
    EXPECT_TRUE(winding_agrees(sharp));
    EXPECT_TRUE(winding_agrees(gentle));
}

TEST(VertexNormals, DegenerateAndHugeInputStaysFinite) {
    // Everything at one point: no face has a direction; +Y.
    const Mesh point = compute_vertex_normals({{1, 2, 3}, {1, 2, 3}, {1, 2, 3}}, {}, {0, 1, 2});
    ASSERT_EQ(point.vertices.size(), 1u);
    EXPECT_EQ(point.vertices[0].normal, glm::vec3(0, 1, 0));
    // Coordinates whose cross product overflows a float.
    const Mesh huge =
        compute_vertex_normals({{0, 0, 0}, {3e38f, 0, 0}, {0, 3e38f, 0}}, {}, {0, 1, 2});
    EXPECT_TRUE(valid_mesh(huge));
    EXPECT_EQ(huge.vertices[0].normal, glm::vec3(0, 0, 1));
    // And ones whose cross product underflows it.
    const Mesh tiny =
        compute_vertex_normals({{0, 0, 0}, {1e-30f, 0, 0}, {0, 1e-30f, 0}}, {}, {0, 1, 2});
    EXPECT_TRUE(valid_mesh(tiny));
    EXPECT_EQ(tiny.vertices[0].normal, glm::vec3(0, 0, 1));
    // A UV seam splits vertices but not the smoothing.
    const Mesh seam = compute_vertex_normals(
        {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 0}, {1, 0, 0}, {0.5f, -1, -0.2f}},
        {{0, 0}, {1, 0}, {0, 1}, {0.5f, 0}, {1, 0}, {0, 1}}, {0, 1, 2, 4, 3, 5});
    EXPECT_EQ(seam.vertices.size(), 5u); // (0,0,0) twice: two UVs
    EXPECT_EQ(seam.vertices[seam.indices[0]].normal, seam.vertices[seam.indices[4]].normal);
}

// ---- robustness -------------------------------------------------------------------------------

// Every format's sample, cut short anywhere or with any one byte replaced: a valid mesh or an
// error with a message, never a crash, an exception or an invalid mesh.
TEST(ModelFormatRobust, CutOrGarbledFilesNeverCrash) {
    const std::vector<std::string> samples = {
        obj_cube(false),
        obj_cube(true),
        soup_of(make_box(1.0f, 1)),
        "2\n0, 0, 0\n1, 0, 0\n0, 1, 0\n0 0 0\n0 1 0\n0 0 1\n",
        std::string(kVertexesHead) + "f 0 1 2\nf 0 2 3\n",
        "Vertices: 4\n0 0 0\n1 0 0\n1 1 0\n0 1 0\nNormals: 4\n0 0 1\n0 0 1\n0 0 1\n0 0 1\n"
        "TexCoords: 4\n0 0\n1 0\n1 1\n0 1\nIndices: 6\n0 1 2 0 2 3\n",
        format_3d(make_plane(1.0f, 1), ""),
    };
    expect_cut_or_garbled_never_crash(samples);
}

} // namespace
} // namespace orrery
