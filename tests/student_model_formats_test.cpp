// The model formats of students' own generators (docs/3d-format.md, "Other model files the
// compiler reads"): the index line format, comma triples, XML model files, the two raw float
// dumps, and OBJ files with NaN normals. Each is written here as the generator writes it, read
// to the expected triangles, and cut short or broken for its error; the binary dumps are also
// checked never to claim other binary files.
#include "model_read_checks.h"

#include <dirent.h>

#include <cstring>

namespace orrery {
namespace {

using test::contains;

// The one triangle every sample below holds: positions (0,0,0), (0,0,1), (1,0,0), normal +Y at
// each corner (counter-clockwise seen from +Y), UVs (0,0), (0,1), (1,0).
const glm::vec3 kPositions[3] = {{0, 0, 0}, {0, 0, 1}, {1, 0, 0}};
const glm::vec2 kUvs[3] = {{0, 0}, {0, 1}, {1, 0}};

// One triangle, its corners in the file's order, with `uvs` or all-zero UVs; the normal is +Y
// whether the file gave it or it was computed.
::testing::AssertionResult is_reference_triangle(const Mesh& mesh, bool uvs = true) {
    if (mesh.indices.size() != 3 || mesh.vertices.size() != 3)
        return ::testing::AssertionFailure()
               << mesh.indices.size() / 3 << " triangles, " << mesh.vertices.size() << " vertices";
    for (int k = 0; k < 3; ++k) {
        const Vertex& v = mesh.vertices[mesh.indices[k]];
        if (v.position != kPositions[k])
            return ::testing::AssertionFailure() << "corner " << k << " position";
        if (glm::length(v.normal - glm::vec3(0, 1, 0)) > 1e-6f)
            return ::testing::AssertionFailure() << "corner " << k << " normal";
        if (v.uv != (uvs ? kUvs[k] : glm::vec2(0.0f)))
            return ::testing::AssertionFailure() << "corner " << k << " uv";
    }
    return ::testing::AssertionSuccess();
}

// ---- index line, then counted sections --------------------------------------------------------

// As the generator writes it: a comma after every index, a space after every number, CRLF.
const char* kIndexLine = "0,1,2,\r\n3\r\n0 0 0 \r\n0 0 1 \r\n1 0 0 \r\n3\r\n0 1 0 \r\n0 1 0 \r\n"
                         "0 1 0 \r\n3\r\n0 0 \r\n0 1 \r\n1 0 \r\n";

TEST(StudentFormatIndexLine, ReadsTheTriangle) {
    const Mesh mesh = read_ok(kIndexLine, ModelFormat::IndexLine);
    EXPECT_TRUE(is_reference_triangle(mesh));
    // C++'s default stream format: "-0" and "-4.37114e-08"; two triangles sharing an edge.
    const Mesh quad = read_ok("0,1,2,0,2,3,\n4\n-0 0 0 \n0 0 1 \n1 -4.37114e-08 1 \n1 0 0 \n",
                              ModelFormat::IndexLine);
    EXPECT_EQ(quad.indices.size(), 6u);
    EXPECT_EQ(quad.vertices.size(), 4u);
    EXPECT_NEAR(quad.vertices[2].position.y, -4.37114e-08f, 1e-12f);
    EXPECT_TRUE(contains(read("0,1,2,\n3\n0 0 0\n0 0 1\n1 0 0\n").note, "normals computed"));
}

TEST(StudentFormatIndexLine, Errors) {
    const std::string text = kIndexLine;
    // Cut inside the normals: the line where the file ends, the count's line named.
    expect_error(text.substr(0, text.find("0 1 0 \r\n0 1 0")), ModelFormat::IndexLine, 6,
                 "the file ends after 0 of the 3 normals counted on line 6");
    expect_error("0,1,3,\n3\n0 0 0\n0 0 1\n1 0 0\n", ModelFormat::IndexLine, 1,
                 "index 3 is past the 3 positions");
    expect_error("0,1,2,\n3\n0 0 0\n0 0 1\n1 0 0\n2\n0 1 0\n0 1 0\n", ModelFormat::IndexLine, 6,
                 "2 normals for 3 positions");
    expect_error("0,1,2,\n3\n0 0 0\n0 0\n1 0 0\n", ModelFormat::IndexLine, 4,
                 "a line of positions needs 3 numbers");
    expect_error("0,1,\n3\n0 0 0\n0 0 1\n1 0 0\n", ModelFormat::IndexLine, 1,
                 "2 indices do not make whole triangles");
    // Counts past the limit are refused before anything is allocated for them.
    expect_error("0,1,2,\n300000000\n0 0 0\n", ModelFormat::IndexLine, 2,
                 "the count 300000000 is more than the 268435456 orreryc allows");
    // An index line needs a count after it; "0,1,2," alone is a soup's line.
    EXPECT_EQ(detect_model_format("0,1,2,\n0,1,2,\n"), ModelFormat::TriangleSoup);
}

// ---- comma triples ----------------------------------------------------------------------------

TEST(StudentFormatCommaTriples, EveryOrderOfPrefixes) {
    EXPECT_TRUE(
        is_reference_triangle(read_ok("0,0,0 0,0,1 1,0,0\n", ModelFormat::CommaTriples), false));
    const char* orders[] = {
        "t: 0,0,0 0,0,1 1,0,0\nn: 0,1,0 0,1,0 0,1,0\nv: 0,0 0,1 1,0\n",
        "n: 0,1,0 0,1,0 0,1,0\nt: 0,0,0 0,0,1 1,0,0\nv: 0,0 0,1 1,0\n",
        "v: 0,0 0,1 1,0\nt: 0,0,0 0,0,1 1,0,0\nn: 0,1,0 0,1,0 0,1,0\n",
    };
    for (const char* text : orders) {
        SCOPED_TRACE(text);
        EXPECT_TRUE(is_reference_triangle(read_ok(text, ModelFormat::CommaTriples)));
    }
    // t t n n v v: each prefix's own list, paired by order.
    const Mesh two = read_ok("t: 0,0,0 0,0,1 1,0,0\nt: 0,0,0 1,0,0 0,-1,0\n"
                             "n: 0,1,0 0,1,0 0,1,0\nn: 0,0,1 0,0,1 0,0,1\n"
                             "v: 0,0 0,1 1,0\nv: 0,0 1,0 0,1\n",
                             ModelFormat::CommaTriples);
    ASSERT_EQ(two.indices.size(), 6u);
    EXPECT_EQ(two.vertices[two.indices[4]].position, glm::vec3(1, 0, 0));
    EXPECT_EQ(two.vertices[two.indices[4]].normal, glm::vec3(0, 0, 1));
    EXPECT_EQ(two.vertices[two.indices[4]].uv, glm::vec2(1, 0));
    // One normal a line, one a triangle, and no UVs.
    const ReadOutcome flat = read("t: 0,0,0 0,0,1 1,0,0\nn: 0,1,0\n");
    ASSERT_TRUE(flat.mesh) << flat.error;
    EXPECT_TRUE(is_reference_triangle(*flat.mesh, false));
    EXPECT_TRUE(contains(flat.note, "one normal a triangle")) << flat.note;
    // A 'v:' line is not OBJ's 'v'.
    EXPECT_EQ(detect_model_format("v: 0,0 0,1 1,0\nt: 0,0,0 0,0,1 1,0,0\n"),
              ModelFormat::CommaTriples);
}

TEST(StudentFormatCommaTriples, Errors) {
    expect_error("0,0,0 0,0,1 1,0,0\n0,0,0 0,0 1,0,0\n", ModelFormat::CommaTriples, 2,
                 "'0,0' is not x,y,z");
    expect_error("t: 0,0,0 0,0,1 1,0,0\nn: 0,1,0 0,1,0\n", ModelFormat::CommaTriples, 2,
                 "2 normals ('n:') for 3 corners");
    expect_error("t: 0,0,0 0,0,1 1,0,0\nt: 0,0,0\n", ModelFormat::CommaTriples, 1,
                 "4 corners do not make whole triangles");
    expect_error("t: 0,0,0 0,0,1 1,0,0\nv: 0,0 0,x 1,0\n", ModelFormat::CommaTriples, 2,
                 "'x' is not a finite number");
    expect_error("t: 0,0,0 0,0,1 1,0,0\nn: 0,1,0 0,0,0 0,1,0\n", ModelFormat::CommaTriples, 2,
                 "a normal is zero");
}

// ---- XML model files --------------------------------------------------------------------------

const char* kXmlModel = R"(<model type="4" size="3">
    <point x="0" y="0" z="0"/>
    <point x="0" y="0" z="1"/>
    <point x="1" y="0" z="0"/>
    <normals>
        <point x="0" y="1" z="0"/>
        <point x="0" y="1" z="0"/>
        <point x="0" y="1" z="0"/>
    </normals>
    <texture>
        <point x="0" y="0"/>
        <point x="0" y="1"/>
        <point x="1" y="0"/>
    </texture>
</model>
)";

TEST(StudentFormatXml, ReadsTheTriangle) {
    EXPECT_TRUE(is_reference_triangle(read_ok(kXmlModel, ModelFormat::XmlModel)));
    // The older form, points only, and one with empty lists: normals computed, UVs zero.
    const std::string points =
        "<model type=\"4\" size=\"3\">\n<point x=\"0\" y=\"0\" z=\"0\"/>\n"
        "<point x=\"0\" y=\"0\" z=\"1\"/>\n<point x=\"1\" y=\"0\" z=\"0\"/>\n";
    EXPECT_TRUE(
        is_reference_triangle(read_ok(points + "</model>\n", ModelFormat::XmlModel), false));
    const ReadOutcome empty = read(points + "<normals/>\n<texture/>\n</model>\n");
    ASSERT_TRUE(empty.mesh) << empty.error;
    EXPECT_TRUE(is_reference_triangle(*empty.mesh, false));
    EXPECT_TRUE(contains(empty.note, "normals computed")) << empty.note;
}

TEST(StudentFormatXml, Errors) {
    const std::string text = kXmlModel;
    // Cut short inside <texture>: tinyxml2's error, at the line where it gave up.
    const ReadOutcome cut = read(text.substr(0, text.find("<point x=\"0\" y=\"1\"/>")));
    EXPECT_EQ(cut.format, ModelFormat::XmlModel);
    EXPECT_FALSE(cut.mesh);
    EXPECT_GT(cut.error_line, 0) << cut.error;
    EXPECT_TRUE(contains(cut.error, "the XML is not well formed")) << cut.error;
    std::string wrong_size = text;
    wrong_size.replace(wrong_size.find("size=\"3\""), 8, "size=\"6\"");
    expect_error(wrong_size, ModelFormat::XmlModel, 1, "size=\"6\" but 3 <point> elements follow");
    std::string huge = text;
    huge.replace(huge.find("size=\"3\""), 8, "size=\"300000000\"");
    expect_error(huge, ModelFormat::XmlModel, 1, "is not a number of points up to 268435456");
    std::string lines = text;
    lines.replace(lines.find("type=\"4\""), 8, "type=\"5\"");
    expect_error(lines, ModelFormat::XmlModel, 1, "is not 4 (GL_TRIANGLES)");
    std::string bad_point = text;
    bad_point.replace(bad_point.find("z=\"1\""), 5, "z=\"one\"");
    expect_error(bad_point, ModelFormat::XmlModel, 3, "a <point> needs z=, a finite number");
    std::string zero = text;
    zero.replace(zero.find("<point x=\"0\" y=\"1\" z=\"0\"/>"), 26,
                 "<point x=\"0\" y=\"0\" z=\"0\"/>");
    expect_error(zero, ModelFormat::XmlModel, 6, "a normal is zero");
    std::string short_normals = text;
    short_normals.erase(short_normals.find("        <point x=\"0\" y=\"1\" z=\"0\"/>\n"), 35);
    expect_error(short_normals, ModelFormat::XmlModel, 5, "<normals> has 2 points for 3");
}

// ---- raw float dumps --------------------------------------------------------------------------

void put_u32(std::string& out, uint32_t value) {
    for (int k = 0; k < 4; ++k)
        out += static_cast<char>((value >> (8 * k)) & 0xFF);
}

void put_f32(std::string& out, float value) {
    uint32_t bits;
    std::memcpy(&bits, &value, sizeof bits);
    put_u32(out, bits);
}

// The count header form: int32 N, N positions, then (with `full`) N normals and N UVs.
std::string counted_dump(bool full) {
    std::string out;
    put_u32(out, 3);
    for (const glm::vec3& p : kPositions)
        for (int k = 0; k < 3; ++k)
            put_f32(out, p[k]);
    if (!full) return out;
    for (int i = 0; i < 3; ++i)
        for (float f : {0.0f, 1.0f, 0.0f})
            put_f32(out, f);
    for (const glm::vec2& uv : kUvs) {
        put_f32(out, uv.x);
        put_f32(out, uv.y);
    }
    return out;
}

// The headerless form: per vertex x y z w=1, nx ny nz, u v, int32 id 0.
std::string vertex_records() {
    std::string out;
    for (int i = 0; i < 3; ++i) {
        for (float f : {kPositions[i].x, kPositions[i].y, kPositions[i].z, 1.0f, 0.0f, 1.0f, 0.0f,
                        kUvs[i].x, kUvs[i].y})
            put_f32(out, f);
        put_u32(out, 0);
    }
    return out;
}

TEST(StudentFormatFloatDump, ReadsTheTriangle) {
    ASSERT_EQ(counted_dump(true).size(), 100u);
    EXPECT_TRUE(is_reference_triangle(read_ok(counted_dump(true), ModelFormat::FloatDump)));
    ASSERT_EQ(counted_dump(false).size(), 40u);
    EXPECT_TRUE(is_reference_triangle(read_ok(counted_dump(false), ModelFormat::FloatDump), false));
    ASSERT_EQ(vertex_records().size(), 120u);
    EXPECT_TRUE(is_reference_triangle(read_ok(vertex_records(), ModelFormat::VertexRecords)));
}

TEST(StudentFormatFloatDump, CutShortIsNotRecognisedButSaysWhy) {
    const std::string counted = counted_dump(true);
    const ReadOutcome cut = read(counted.substr(0, 96));
    EXPECT_FALSE(cut.recognised);
    EXPECT_EQ(cut.error_line, 0);
    EXPECT_TRUE(contains(cut.error, "count 3 vertices, which take 100 bytes (positions, normals, "
                                    "UVs) or 40 (positions), but the file has 96: cut short?"))
        << cut.error;
    const ReadOutcome records = read(vertex_records().substr(0, 100));
    EXPECT_FALSE(records.recognised);
    EXPECT_TRUE(contains(records.error, "starts like 40-byte vertex records")) << records.error;
    // One byte more is no dump either.
    EXPECT_FALSE(detect_model_format(counted + '\0'));
    // A record whose w is not 1.0 makes the file none.
    std::string not_w = vertex_records();
    put_f32(not_w, 0.0f);
    not_w.replace(40 + 12, 4, not_w.substr(not_w.size() - 4));
    not_w.resize(120);
    EXPECT_FALSE(detect_model_format(not_w));
}

TEST(StudentFormatFloatDump, Errors) {
    std::string nan = counted_dump(true);
    nan.replace(4 + 12 + 8, 4, "\x00\x00\xC0\x7F", 4); // vertex 1's z
    const ReadOutcome r = read(nan);
    EXPECT_EQ(r.format, ModelFormat::FloatDump);
    EXPECT_FALSE(r.mesh);
    EXPECT_TRUE(contains(r.error, "the float at byte 24 (vertex 1's position) is not finite"))
        << r.error;
    EXPECT_TRUE(contains(r.error, "(read as float dump with a count header)")) << r.error;
    std::string four;
    put_u32(four, 4);
    four += std::string(4 * 32, '\0');
    expect_error(four, ModelFormat::FloatDump, 0, "counts 4 vertices, which do not make whole");
}

// Files listed in `folder`, with their bytes.
std::vector<std::pair<std::string, std::string>> files_in(const std::string& folder) {
    std::vector<std::pair<std::string, std::string>> out;
    DIR* dir = opendir(folder.c_str());
    if (!dir) return out;
    while (const dirent* entry = readdir(dir))
        if (entry->d_name[0] != '.')
            out.push_back({entry->d_name, test::read_text(folder + "/" + entry->d_name)});
    closedir(dir);
    return out;
}

// No other file the project keeps (blobs, images, every other model format's seeds) is taken
// for a student format, and the seeds of those formats are.
TEST(StudentFormatDetect, NoOtherFileIsTakenForOne) {
    const std::string corpus = std::string(ORRERY_SOURCE_DIR) + "/tests/fuzz/corpus/";
    const std::vector<std::pair<const char*, ModelFormat>> seeds = {
        {"index_line.txt", ModelFormat::IndexLine},
        {"comma_triples.txt", ModelFormat::CommaTriples},
        {"comma_triples_early.txt", ModelFormat::CommaTriples},
        {"xml_model.xml", ModelFormat::XmlModel},
        {"float_dump.bin", ModelFormat::FloatDump},
        {"vertex_records.bin", ModelFormat::VertexRecords},
    };
    const ModelFormat student[] = {ModelFormat::IndexLine, ModelFormat::CommaTriples,
                                   ModelFormat::XmlModel, ModelFormat::FloatDump,
                                   ModelFormat::VertexRecords};
    size_t checked = 0;
    for (const char* folder : {"model3d", "blob", "image", "patch", "xml"})
        for (const auto& [name, bytes] : files_in(corpus + folder)) {
            SCOPED_TRACE(std::string(folder) + "/" + name);
            const std::optional<ModelFormat> format = detect_model_format(bytes);
            ++checked;
            const auto seed = std::find_if(seeds.begin(), seeds.end(),
                                           [&](const auto& s) { return name == s.first; });
            if (std::string(folder) == "model3d" && seed != seeds.end()) {
                EXPECT_EQ(format, seed->second);
                EXPECT_TRUE(read_model_text(bytes));
                continue;
            }
            for (ModelFormat f : student)
                EXPECT_NE(format, f) << model_format_name(f);
        }
    EXPECT_GT(checked, 50u);
    // Noise of every dump-like size: 4 + 32 N and multiples of 120, headers that do not agree.
    for (size_t size : {40u, 100u, 120u, 132u, 240u, 1028u})
        for (unsigned seed = 1; seed < 50; ++seed) {
            std::string noise(size, '\0');
            for (size_t i = 0; i < size; ++i)
                noise[i] = static_cast<char>((seed * 2654435761u * (i + 1)) >> 13);
            const std::optional<ModelFormat> format = detect_model_format(noise);
            EXPECT_NE(format, ModelFormat::FloatDump) << size << " " << seed;
            EXPECT_NE(format, ModelFormat::VertexRecords) << size << " " << seed;
        }
}

// ---- OBJ with normals that are not finite -----------------------------------------------------

TEST(StudentFormatObjNanNormals, NormalsComputedWithAWarning) {
    for (const char* nan :
         {"-nan -nan -nan", "nan nan nan", "-1.#IND -1.#IND -1.#IND", "0 -nan(ind) 0", "inf 0 0"}) {
        SCOPED_TRACE(nan);
        const std::string text = std::string("v 0 0 0\nv 0 0 1\nv 1 0 0\nvt 0 0\nvt 0 1\nvt 1 0\n"
                                             "vn ") +
                                 nan + "\nf 1/1/1 2/2/1 3/3/1\n";
        const ReadOutcome r = read(text);
        ASSERT_TRUE(r.mesh) << r.error;
        EXPECT_EQ(r.format, ModelFormat::Obj);
        EXPECT_TRUE(is_reference_triangle(*r.mesh));
        ASSERT_EQ(r.warnings.size(), 1u);
        EXPECT_EQ(r.warnings[0].line, 7);
        EXPECT_TRUE(contains(r.warnings[0].what, "1 of the 1 normals ('vn') are not finite"))
            << r.warnings[0].what;
        EXPECT_TRUE(contains(r.note, "normals computed")) << r.note;
    }
    // A word that is no number at all is still an error, with its line.
    expect_error("v 0 0 0\nv 0 0 1\nv 1 0 0\nvn 0 x 0\nf 1//1 2//1 3//1\n", ModelFormat::Obj, 4,
                 "'x' is not a finite number");
}

// orreryc reports the repair as `file:line: warning:` and still compiles the scene.
TEST(StudentFormatObjNanNormals, OrrerycWarnsAtTheLine) {
    const std::string obj = test::tmp_path("student_nan_normals.obj");
    test::write_text(obj, "v 0 0 0\nv 0 0 1\nv 1 0 0\nvn -nan -nan -nan\nf 1//1 2//1 3//1\n");
    const std::string scene = test::tmp_path("student_nan_normals.xml");
    test::write_text(scene, "<world>\n<group>\n<models><model file=\"student_nan_normals.obj\"/>"
                            "</models>\n</group>\n</world>\n");
    const test::CommandResult r =
        test::run(test::sh_quote(test::bin_path("orreryc")) + " " + test::sh_quote(scene) + " -o " +
                  test::sh_quote(test::tmp_path("student_nan_normals.orb")));
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(contains(r.output, obj + ":4: warning: 1 of the 1 normals ('vn') are not finite"))
        << r.output;
}

// ---- through orreryc -------------------------------------------------------------------------

// Each format written to a file named as the course names models (.3d), read from the disk by
// its content.
TEST(StudentFormatFiles, OrrerycReadsEachByContent) {
    const std::vector<std::pair<std::string, ModelFormat>> files = {
        {kIndexLine, ModelFormat::IndexLine},
        {"t: 0,0,0 0,0,1 1,0,0\nn: 0,1,0 0,1,0 0,1,0\nv: 0,0 0,1 1,0\n", ModelFormat::CommaTriples},
        {kXmlModel, ModelFormat::XmlModel},
        {counted_dump(true), ModelFormat::FloatDump},
        {vertex_records(), ModelFormat::VertexRecords},
    };
    for (size_t i = 0; i < files.size(); ++i) {
        const std::string name = "student_format_" + std::to_string(i) + ".3d";
        SCOPED_TRACE(name);
        test::write_text(test::tmp_path(name), files[i].first);
        const std::string scene = test::tmp_path("student_format_" + std::to_string(i) + ".xml");
        test::write_text(scene, "<world>\n<group>\n<models><model file=\"" + name +
                                    "\"/></models>\n</group>\n</world>\n");
        const test::CommandResult r = test::run(
            test::sh_quote(test::bin_path("orreryc")) + " -v " + test::sh_quote(scene) + " -o " +
            test::sh_quote(test::tmp_path("student_format_" + std::to_string(i) + ".orb")));
        EXPECT_EQ(r.status, 0) << r.output;
        EXPECT_TRUE(contains(r.output, std::string("(") + model_format_name(files[i].second)))
            << r.output;
        EXPECT_TRUE(contains(r.output, "vertices 3, triangles 1,")) << r.output;
    }
}

// ---- robustness -------------------------------------------------------------------------------

TEST(StudentFormatRobust, CutOrGarbledFilesNeverCrash) {
    expect_cut_or_garbled_never_crash({
        kIndexLine,
        "t: 0,0,0 0,0,1 1,0,0\nn: 0,1,0 0,1,0 0,1,0\nv: 0,0 0,1 1,0\n",
        "0,0,0 0,0,1 1,0,0\n0,0,0 1,0,0 0,-1,0\n",
        kXmlModel,
        counted_dump(true),
        counted_dump(false),
        vertex_records(),
        "v 0 0 0\nv 0 0 1\nv 1 0 0\nvn -nan -nan -nan\nf 1//1 2//1 3//1\n",
    });
}

} // namespace
} // namespace orrery
