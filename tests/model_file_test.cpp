// The .3d model file: format_3d and parse_3d round trips and parse errors with their lines.
#include "model_files/model_file.h"
#include "tessellate/primitives.h"

#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

namespace orrery {
namespace {

// A .3d vertex line: x y z nx ny nz u v.
const char* kVertex = "0 0 0 0 1 0 0 0\n";

struct ParseResult {
    std::optional<Mesh> mesh;
    int line = -1;
    std::string error;
};

ParseResult parse(const std::string& text) {
    ParseResult r;
    Result<Mesh> mesh = parse_3d(text);
    if (mesh) {
        r.mesh = std::move(mesh).value();
    } else {
        r.line = mesh.error().line;
        r.error = mesh.error().what;
    }
    return r;
}

// A well-formed one-triangle file; the triangle is on line 7.
std::string triangle_file() {
    return "3d 1\n"
           "vertices 3\n"
           "0 0 0 0 0 1 0 0\n"
           "1 0 0 0 0 1 1 0\n"
           "0 1 0 0 0 1 0 1\n"
           "triangles 1\n"
           "0 1 2\n";
}

::testing::AssertionResult bit_identical(const Mesh& a, const Mesh& b) {
    if (a.vertices.size() != b.vertices.size())
        return ::testing::AssertionFailure()
               << a.vertices.size() << " vertices against " << b.vertices.size();
    for (size_t i = 0; i < a.vertices.size(); ++i)
        if (std::memcmp(&a.vertices[i], &b.vertices[i], sizeof(Vertex)) != 0) {
            const Vertex &x = a.vertices[i], &y = b.vertices[i];
            return ::testing::AssertionFailure()
                   << "vertex " << i << " differs: normal (" << x.normal.x << ", " << x.normal.y
                   << ", " << x.normal.z << ") against (" << y.normal.x << ", " << y.normal.y
                   << ", " << y.normal.z << ")";
        }
    if (a.indices != b.indices) return ::testing::AssertionFailure() << "indices differ";
    return ::testing::AssertionSuccess();
}

void expect_round_trip(const Mesh& mesh, const std::string& what) {
    const std::string text = format_3d(mesh, what);
    ParseResult r = parse(text);
    ASSERT_TRUE(r.mesh) << what << ": line " << r.line << ": " << r.error;
    EXPECT_TRUE(bit_identical(mesh, *r.mesh)) << what;
    // Formatting what was parsed gives the same text again.
    EXPECT_TRUE(format_3d(*r.mesh, what) == text) << what << ": the text changed";
}

TEST(ModelFileRoundTrip, Plane) {
    expect_round_trip(make_plane(1.0f, 1), "plane 1 1");
    expect_round_trip(make_plane(3.7f, 5), "plane 3.7 5");
}

TEST(ModelFileRoundTrip, Box) {
    expect_round_trip(make_box(2.0f, 3), "box 2 3");
    expect_round_trip(make_box(0.3f, 4), "box 0.3 4");
}

TEST(ModelFileRoundTrip, Sphere) {
    expect_round_trip(make_sphere(1.0f, 10, 10), "sphere 1 10 10");
    expect_round_trip(make_sphere(2.5f, 17, 9), "sphere 2.5 17 9");
}

TEST(ModelFileRoundTrip, Cone) {
    expect_round_trip(make_cone(1.0f, 2.0f, 4, 3), "cone 1 2 4 3");
    expect_round_trip(make_cone(0.7f, 3.3f, 13, 6), "cone 0.7 3.3 13 6");
}

TEST(ModelFileRoundTrip, ExtremeFloats) {
    Mesh mesh;
    mesh.vertices.push_back({{1e-30f, -3.4e38f, 0.1f}, {0.0f, 0.0f, 1.0f}, {1.0f / 3, 0.0f}});
    mesh.vertices.push_back({{-0.0f, 123456.789f, 1e-7f}, {1.0f, 0.0f, 0.0f}, {0.5f, 1.0f}});
    mesh.vertices.push_back({{7.0f, 8.0f, 9.0f}, {0.0f, -1.0f, 0.0f}, {0.25f, 0.75f}});
    mesh.indices = {0, 1, 2, 2, 1, 0};
    expect_round_trip(mesh, "");
}

// format_3d writes a subnormal coordinate as e.g. 1.40129846e-45; parse_3d must read back what
// format_3d writes.
TEST(ModelFileRoundTrip, SubnormalCoordinate) {
    Mesh mesh;
    mesh.vertices.push_back({{1e-45f, 0.0f, 0.0f}, {0.0f, 0.0f, 1.0f}, {0.0f, 0.0f}});
    expect_round_trip(mesh, "");
}

TEST(ModelFileFormat, Layout) {
    const std::string text = format_3d(make_plane(2.0f, 1), "generator plane 2 1");
    EXPECT_EQ(text.rfind("# generator plane 2 1\n3d 1\nvertices 4\n", 0), 0u) << text;
    EXPECT_NE(text.find("\ntriangles 2\n"), std::string::npos) << text;
    // Without a comment the header comes first.
    EXPECT_EQ(format_3d(make_plane(2.0f, 1), "").rfind("3d 1\n", 0), 0u);
}

TEST(ModelFileParse, ReadsValues) {
    ParseResult r = parse(triangle_file());
    ASSERT_TRUE(r.mesh) << r.error;
    ASSERT_EQ(r.mesh->vertices.size(), 3u);
    EXPECT_EQ(r.mesh->vertices[1].position, glm::vec3(1.0f, 0.0f, 0.0f));
    EXPECT_EQ(r.mesh->vertices[2].uv, glm::vec2(0.0f, 1.0f));
    EXPECT_EQ(r.mesh->indices, (std::vector<uint32_t>{0, 1, 2}));
}

TEST(ModelFileParse, NormalsAreRenormalised) {
    ParseResult r = parse("3d 1\nvertices 1\n0 0 0 0 2 0 0 0\ntriangles 0\n");
    ASSERT_TRUE(r.mesh) << r.error;
    EXPECT_EQ(r.mesh->vertices[0].normal, glm::vec3(0.0f, 1.0f, 0.0f));
}

TEST(ModelFileParse, CommentsBlankLinesAndCrlf) {
    const std::string text = "# made by hand\r\n"
                             "\r\n"
                             "3d 1\r\n"
                             "   # indented comment\r\n"
                             "vertices 3\r\n"
                             "\t0 0 0 0 0 1 0 0  \r\n"
                             "\r\n"
                             "1 0 0 0 0 1 1 0\r\n"
                             "# between vertices\r\n"
                             "0 1 0 0 0 1 0 1\r\n"
                             "triangles 1\r\n"
                             "0 1 2\r\n"
                             "\r\n"
                             "# trailing comment\r\n";
    ParseResult r = parse(text);
    ASSERT_TRUE(r.mesh) << "line " << r.line << ": " << r.error;
    EXPECT_EQ(r.mesh->vertices.size(), 3u);
    EXPECT_EQ(r.mesh->vertices[1].position, glm::vec3(1.0f, 0.0f, 0.0f));
    EXPECT_EQ(r.mesh->indices, (std::vector<uint32_t>{0, 1, 2}));

    // The same file with plain LF and no final newline reads the same.
    ParseResult lf = parse(triangle_file().substr(0, triangle_file().size() - 1));
    ASSERT_TRUE(lf.mesh) << lf.error;
    EXPECT_EQ(lf.mesh->indices, r.mesh->indices);
}

TEST(ModelFileParse, CrlfRoundTrip) {
    const Mesh mesh = make_sphere(1.0f, 6, 4);
    std::string crlf;
    for (char c : format_3d(mesh, "crlf")) {
        if (c == '\n') crlf += '\r';
        crlf += c;
    }
    ParseResult r = parse(crlf);
    ASSERT_TRUE(r.mesh) << "line " << r.line << ": " << r.error;
    EXPECT_EQ(r.mesh->vertices.size(), mesh.vertices.size());
    EXPECT_EQ(r.mesh->indices, mesh.indices);
}

TEST(ModelFileError, WrongHeader) {
    ParseResult r = parse("3d 2\nvertices 0\ntriangles 0\n");
    EXPECT_FALSE(r.mesh);
    EXPECT_EQ(r.line, 1);
    EXPECT_NE(r.error.find("not an Orrery .3d file"), std::string::npos) << r.error;

    r = parse("# a comment\n\nOFF\n");
    EXPECT_FALSE(r.mesh);
    EXPECT_EQ(r.line, 3);

    // The course's old format (a bare vertex count) is not this one.
    r = parse("3\n0 0 0\n1 0 0\n0 1 0\n");
    EXPECT_FALSE(r.mesh);
    EXPECT_EQ(r.line, 1);
}

TEST(ModelFileError, MissingVertexCount) {
    ParseResult r = parse("3d 1\n" + std::string(kVertex));
    EXPECT_FALSE(r.mesh);
    EXPECT_EQ(r.line, 2);
    EXPECT_NE(r.error.find("expected 'vertices N'"), std::string::npos) << r.error;

    for (const char* bad : {"vertices\n", "vertices 3x\n", "vertices 1 2\n", "vert 3\n"}) {
        r = parse(std::string("3d 1\n") + bad);
        EXPECT_FALSE(r.mesh) << bad;
        EXPECT_EQ(r.line, 2) << bad;
        EXPECT_NE(r.error.find("expected 'vertices N'"), std::string::npos) << r.error;
    }
}

// A negative count is a malformed count, not a huge one (strtoull would wrap it around).
TEST(ModelFileError, NegativeCount) {
    ParseResult r = parse("3d 1\nvertices -1\n");
    EXPECT_FALSE(r.mesh);
    EXPECT_EQ(r.line, 2);
    EXPECT_NE(r.error.find("expected 'vertices N'"), std::string::npos) << r.error;

    r = parse("3d 1\nvertices -0\ntriangles 0\n");
    EXPECT_FALSE(r.mesh) << "'vertices -0' accepted";
    EXPECT_EQ(r.line, 2);
}

TEST(ModelFileError, MissingTriangleCount) {
    ParseResult r = parse("3d 1\nvertices 1\n" + std::string(kVertex) + "0 0 0\n");
    EXPECT_FALSE(r.mesh);
    EXPECT_EQ(r.line, 4);
    EXPECT_NE(r.error.find("expected 'triangles N'"), std::string::npos) << r.error;
}

TEST(ModelFileError, VertexWithSevenNumbers) {
    ParseResult r = parse("3d 1\nvertices 3\n" + std::string(kVertex) + "1 0 0 0 0 1 1\n" +
                          kVertex + "triangles 0\n");
    EXPECT_FALSE(r.mesh);
    EXPECT_EQ(r.line, 4);
    EXPECT_NE(r.error.find("needs 8 numbers"), std::string::npos) << r.error;

    // Nine numbers and a non-number are just as wrong.
    r = parse("3d 1\nvertices 1\n0 0 0 0 1 0 0 0 0\ntriangles 0\n");
    EXPECT_FALSE(r.mesh);
    EXPECT_EQ(r.line, 3);
    r = parse("3d 1\nvertices 1\n0 0 zero 0 1 0 0 0\ntriangles 0\n");
    EXPECT_FALSE(r.mesh);
    EXPECT_EQ(r.line, 3);
    r = parse("3d 1\nvertices 1\n0 0 nan 0 1 0 0 0\ntriangles 0\n");
    EXPECT_FALSE(r.mesh);
    EXPECT_EQ(r.line, 3);
}

TEST(ModelFileError, ZeroNormal) {
    ParseResult r = parse("3d 1\nvertices 1\n0 0 0 0 0 0 0 0\ntriangles 0\n");
    EXPECT_FALSE(r.mesh);
    EXPECT_EQ(r.line, 3);
    EXPECT_NE(r.error.find("normal is zero"), std::string::npos) << r.error;
}

TEST(ModelFileError, IndexPastVertexCount) {
    std::string text = triangle_file();
    text.replace(text.find("0 1 2\n"), 6, "0 1 3\n");
    ParseResult r = parse(text);
    EXPECT_FALSE(r.mesh);
    EXPECT_EQ(r.line, 7);
    EXPECT_NE(r.error.find("past the 3 given"), std::string::npos) << r.error;

    // A negative index is not a wrapped-around large one.
    text.replace(text.find("0 1 3\n"), 6, "0 -1 2\n");
    r = parse(text);
    EXPECT_FALSE(r.mesh);
    EXPECT_EQ(r.line, 7);

    r = parse("3d 1\nvertices 3\n" + std::string(kVertex) + kVertex + kVertex +
              "triangles 2\n0 1 2\n0 1\n");
    EXPECT_FALSE(r.mesh);
    EXPECT_EQ(r.line, 8);
    EXPECT_NE(r.error.find("needs 3 vertex indices"), std::string::npos) << r.error;
}

TEST(ModelFileError, CountsFarPastTheFileAreFoundShortWithoutAllocatingThem) {
    // tests/fuzz/regressions/model3d/huge_vertex_count_short_file.3d: a 40-byte file claiming
    // 40 million vertices (or triangles) once made arrays of that size before reading a line;
    // now they grow as lines are read, and the file is found short at its end, as any other.
    ParseResult r = parse("3d 1\nvertices 40000000\n" + std::string(kVertex));
    EXPECT_FALSE(r.mesh);
    EXPECT_EQ(r.line, 3);
    EXPECT_NE(r.error.find("ends before all 40000000 vertices"), std::string::npos) << r.error;
    r = parse("3d 1\nvertices 1\n" + std::string(kVertex) + "triangles 200000000\n0 0 0\n");
    EXPECT_FALSE(r.mesh);
    EXPECT_EQ(r.line, 5);
    EXPECT_NE(r.error.find("ends before all 200000000 triangles"), std::string::npos) << r.error;
}

TEST(ModelFileError, TruncatedFile) {
    // Two of three vertices: the error names the last line there is.
    ParseResult r = parse("3d 1\nvertices 3\n" + std::string(kVertex) + kVertex);
    EXPECT_FALSE(r.mesh);
    EXPECT_EQ(r.line, 4);
    EXPECT_NE(r.error.find("ends before all 3 vertices"), std::string::npos) << r.error;

    // The triangle list cut short.
    const std::string full = triangle_file();
    r = parse(full.substr(0, full.find("0 1 2\n")));
    EXPECT_FALSE(r.mesh);
    EXPECT_EQ(r.line, 6);
    EXPECT_NE(r.error.find("ends before all 1 triangles"), std::string::npos) << r.error;

    // No triangle count at all.
    r = parse(full.substr(0, full.find("triangles")));
    EXPECT_FALSE(r.mesh);
    EXPECT_EQ(r.line, 5);
    EXPECT_NE(r.error.find("expected 'triangles N'"), std::string::npos) << r.error;

    // Cut anywhere before its last line, a real model never parses and never crashes.
    const std::string text = format_3d(make_cone(1.0f, 1.0f, 5, 2), "");
    const size_t last_line = text.rfind('\n', text.size() - 2) + 1;
    for (size_t cut = 0; cut < last_line; cut += 3) {
        r = parse(text.substr(0, cut));
        EXPECT_FALSE(r.mesh) << "cut at " << cut;
        EXPECT_FALSE(r.error.empty()) << "cut at " << cut;
    }
}

TEST(ModelFileError, EmptyFile) {
    ParseResult r = parse("");
    EXPECT_FALSE(r.mesh);
    EXPECT_NE(r.error.find("not an Orrery .3d file"), std::string::npos) << r.error;
}

TEST(ModelFileError, TrailingJunk) {
    ParseResult r = parse(triangle_file() + "\n# fine\n0 1 2\n");
    EXPECT_FALSE(r.mesh);
    EXPECT_EQ(r.line, 10);
    EXPECT_NE(r.error.find("unexpected text after the last triangle"), std::string::npos)
        << r.error;

    std::string text = triangle_file();
    text.replace(text.find("0 1 2\n"), 6, "0 1 2 extra\n");
    r = parse(text);
    EXPECT_FALSE(r.mesh);
    EXPECT_EQ(r.line, 7);
}

TEST(ModelFileError, HugeCountsRefused) {
    ParseResult r = parse("3d 1\nvertices 999999999999\n");
    EXPECT_FALSE(r.mesh);
    EXPECT_EQ(r.line, 2);
    EXPECT_NE(r.error.find("vertices 999999999999 is more than the 268435456 orreryc allows"),
              std::string::npos)
        << r.error;

    r = parse("3d 1\nvertices 1\n" + std::string(kVertex) + "triangles 99999999999\n");
    EXPECT_FALSE(r.mesh);
    EXPECT_EQ(r.line, 4);
    EXPECT_NE(r.error.find("is more than the 268435456 orreryc allows"), std::string::npos)
        << r.error;
}

} // namespace
} // namespace orrery
