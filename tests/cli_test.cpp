// The command-line tools, run as a user runs them: exit statuses, messages and files.
#include "blob/blob.h"
#include "mesh_checks.h"
#include "model_files/model_file.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

namespace orrery {
namespace {

namespace fs = std::filesystem;
using test::bin_path;
using test::contains;
using test::file_exists;
using test::read_text;
using test::run;
using test::sh_quote;
using test::tmp_path;
using test::write_text;

std::string orreryc(const std::string& args) {
    return sh_quote(bin_path("orreryc")) + " " + args;
}
std::string orrery_bin(const std::string& args) {
    return sh_quote(bin_path("orrery")) + " " + args;
}
std::string generator(const std::string& args) {
    return sh_quote(bin_path("generator")) + " " + args;
}

// A fresh directory for one test's files.
class Cli : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = tmp_path(std::string("cli_") +
                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    std::string path(const std::string& name) const { return dir_ + "/" + name; }
    std::string scene(const std::string& name, const std::string& xml) const {
        write_text(path(name), xml);
        return path(name);
    }
    // Names in the directory that look like a temporary file.
    std::vector<std::string> temp_files() const {
        std::vector<std::string> out;
        for (const fs::directory_entry& e : fs::directory_iterator(dir_))
            if (contains(e.path().filename().string(), ".tmp")) out.push_back(e.path().string());
        return out;
    }

    std::string dir_;
};

const char* kGoodScene = R"(<world>
    <camera><position x="3" y="3" z="3" /><lookAt x="0" y="0" z="0" /></camera>
    <group>
        <models><model file="sphere_1_10_10.3d" /><model file="box_1_2.3d" /></models>
    </group>
</world>
)";

const char* kMissingModel = R"(<world>
    <group>
        <models>
            <model file="x.3d" />
        </models>
    </group>
</world>
)";

// ---- orreryc --------------------------------------------------------------------------------

TEST_F(Cli, OrrerycHelp) {
    const test::CommandResult r = run(orreryc("--help"));
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(contains(r.output, "orreryc")) << r.output;
    EXPECT_TRUE(contains(r.output, "--output")) << r.output;
}

TEST_F(Cli, OrrerycVersion) {
    const test::CommandResult r = run(orreryc("--version"));
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(r.output.rfind("orreryc ", 0), 0u) << r.output;
}

TEST_F(Cli, OrrerycNoArguments) {
    const test::CommandResult r = run(orreryc(""));
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_TRUE(contains(r.output, "error")) << r.output;
}

TEST_F(Cli, OrrerycUnknownOption) {
    const std::string s = scene("scene.xml", kGoodScene);
    const test::CommandResult r = run(orreryc("--frobnicate " + sh_quote(s)));
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_TRUE(contains(r.output, "frobnicate")) << r.output;
    EXPECT_FALSE(file_exists(path("scene.orb")));
}

TEST_F(Cli, MissingModelNamesItsLine) {
    const std::string s = scene("scene.xml", kMissingModel);
    const test::CommandResult r = run(orreryc(sh_quote(s)));
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_TRUE(contains(r.output, s + ":4: error: cannot find 'x.3d'")) << r.output;
}

TEST_F(Cli, MalformedXmlNamesItsLine) {
    const std::string s =
        scene("broken.xml", "<world>\n    <group>\n        <models bad>\n    </group>\n</world>\n");
    const test::CommandResult r = run(orreryc(sh_quote(s)));
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_TRUE(contains(r.output, s + ":3: error: ")) << r.output;
    EXPECT_TRUE(contains(r.output, "malformed XML")) << r.output;
    EXPECT_FALSE(file_exists(path("broken.orb")));
}

TEST_F(Cli, MissingSceneFile) {
    const test::CommandResult r = run(orreryc(sh_quote(path("nowhere.xml"))));
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_TRUE(contains(r.output, path("nowhere.xml") + ": error: ")) << r.output;
}

TEST_F(Cli, FailedCompileLeavesNoOutput) {
    const std::string s = scene("scene.xml", kMissingModel);
    const test::CommandResult r = run(orreryc(sh_quote(s) + " -o " + sh_quote(path("out.orb"))));
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_FALSE(file_exists(path("out.orb")));
    EXPECT_FALSE(file_exists(path("scene.orb")));
    EXPECT_TRUE(temp_files().empty());
}

TEST_F(Cli, FailedCompileRemovesStaleOutput) {
    const std::string s = scene("scene.xml", kMissingModel);
    write_text(path("out.orb"), "an old blob");
    write_text(path("scene.orb"), "an old blob");
    test::CommandResult r = run(orreryc(sh_quote(s) + " -o " + sh_quote(path("out.orb"))));
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_FALSE(file_exists(path("out.orb"))) << "a stale blob survived a failed compile";
    // The default output, beside the scene.
    r = run(orreryc(sh_quote(s)));
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_FALSE(file_exists(path("scene.orb"))) << "a stale blob survived a failed compile";
    EXPECT_TRUE(temp_files().empty());
}

TEST_F(Cli, GoodCompileWritesBlob) {
    const std::string s = scene("scene.xml", kGoodScene);
    const test::CommandResult r = run(orreryc(sh_quote(s)));
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(r.output, "") << "a clean compile prints nothing";
    ASSERT_TRUE(file_exists(path("scene.orb")));
    Result<Blob> blob = load_blob(path("scene.orb"));
    ASSERT_TRUE(blob) << blob.error().what;
    EXPECT_EQ(blob->scene->meshes()->size(), 2u);
    EXPECT_EQ(blob->scene->draws()->size(), 2u);
    EXPECT_TRUE(temp_files().empty()) << temp_files().front();
    // Readable by others, like any other output.
    const fs::perms perms = fs::status(path("scene.orb")).permissions();
    EXPECT_NE(perms & fs::perms::others_read, fs::perms::none);
}

// --compress: the textures come out as S3TC (earth.png is opaque: BC1), smaller and
// repeatable; --compress-quality takes range or cluster and nothing else.
TEST_F(Cli, CompressWritesBc1Textures) {
    const std::string xml = "<world><lights><light type=\"point\" posx=\"0\" posy=\"5\" posz=\"5\" "
                            "/></lights><group><models><model file=\"sphere_1_8_8.3d\"><texture "
                            "file=\"" ORRERY_SOURCE_DIR "/textures/earth.png\" /></model></models>"
                            "</group></world>";
    const std::string s = scene("scene.xml", xml);
    const std::string plain = path("plain.orb"), packed = path("packed.orb"),
                      again = path("again.orb");
    ASSERT_EQ(run(orreryc(sh_quote(s) + " -o " + sh_quote(plain))).status, 0);
    test::CommandResult r = run(orreryc("--compress " + sh_quote(s) + " -o " + sh_quote(packed)));
    ASSERT_EQ(r.status, 0) << r.output;
    ASSERT_EQ(run(orreryc("--compress " + sh_quote(s) + " -o " + sh_quote(again))).status, 0);
    EXPECT_EQ(read_text(packed), read_text(again)) << "the same bytes every run";
    EXPECT_LT(fs::file_size(packed) * 4, fs::file_size(plain));
    Result<Blob> blob = load_blob(packed);
    ASSERT_TRUE(blob) << blob.error().what;
    EXPECT_EQ(blob->scene->textures()->Get(0)->format(), fb::TextureFormat::BC1);

    r = run(
        orreryc("--compress --compress-quality cluster " + sh_quote(s) + " -o " + sh_quote(again)));
    EXPECT_EQ(r.status, 0) << r.output;
    r = run(orreryc("--compress --compress-quality best " + sh_quote(s)));
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_TRUE(contains(r.output, "--compress-quality")) << r.output;
}

TEST_F(Cli, CompileOverwritesAndIsRepeatable) {
    const std::string s = scene("scene.xml", kGoodScene);
    write_text(path("out.orb"), "an old blob");
    test::CommandResult r = run(orreryc("-o " + sh_quote(path("out.orb")) + " " + sh_quote(s)));
    EXPECT_EQ(r.status, 0) << r.output;
    const std::string first = read_text(path("out.orb"));
    EXPECT_NE(first, "an old blob");
    r = run(orreryc(sh_quote(s) + " --output " + sh_quote(path("out.orb"))));
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(read_text(path("out.orb")), first);
    EXPECT_TRUE(temp_files().empty());
}

TEST_F(Cli, VerboseSummary) {
    const std::string s = scene("scene.xml", kGoodScene);
    const test::CommandResult r = run(orreryc("-v " + sh_quote(s)));
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(contains(r.output, "nodes 1 (0 animated), meshes 2")) << r.output;
    EXPECT_TRUE(contains(r.output, "draws 2, batches 1")) << r.output;
    EXPECT_TRUE(contains(r.output, "read XML")) << r.output;
}

TEST_F(Cli, WarningsAndWerror) {
    const std::string s = scene("scene.xml", "<world>\n<fog />\n</world>\n");
    test::CommandResult r = run(orreryc(sh_quote(s)));
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(contains(r.output, s + ":2: warning: ")) << r.output;
    EXPECT_TRUE(file_exists(path("scene.orb")));
    r = run(orreryc("--werror " + sh_quote(s)));
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_TRUE(contains(r.output, s + ":2: error: ")) << r.output;
    EXPECT_FALSE(file_exists(path("scene.orb")));
}

TEST_F(Cli, UnwritableOutput) {
    const std::string s = scene("scene.xml", kGoodScene);
    const std::string out = path("no_such_dir/out.orb");
    const test::CommandResult r = run(orreryc(sh_quote(s) + " -o " + sh_quote(out)));
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_TRUE(contains(r.output, out + ": error: ")) << r.output;
}

// ---- generator ------------------------------------------------------------------------------

TEST_F(Cli, GeneratorWritesModel) {
    const test::CommandResult r = run(generator("sphere 1 10 10 " + sh_quote(path("out.3d"))));
    EXPECT_EQ(r.status, 0) << r.output;
    ASSERT_TRUE(file_exists(path("out.3d")));
    const std::string text = read_text(path("out.3d"));
    EXPECT_EQ(text.rfind("# generator sphere 1 10 10\n", 0), 0u) << text.substr(0, 80);
    const Result<Mesh> mesh = parse_3d(text);
    ASSERT_TRUE(mesh) << mesh.error().line << ": " << mesh.error().what;
    EXPECT_EQ(mesh->vertices.size(), 2u * 10 + 11u * 9);
    EXPECT_EQ(mesh->indices.size() / 3, 2u * 10 * 9);
    EXPECT_TRUE(temp_files().empty());
}

TEST_F(Cli, GeneratorEachPrimitive) {
    struct Case {
        const char* args;
        size_t vertices, triangles;
    };
    const Case cases[] = {{"plane 2 3", 16, 18},
                          {"box 2 3", 96, 108},
                          {"cone 1 2 4 3", 24, 24},
                          {"sphere 1.0 3 2", 10, 6}};
    for (const Case& c : cases) {
        fs::remove(path("m.3d"));
        const test::CommandResult r =
            run(generator(std::string(c.args) + " " + sh_quote(path("m.3d"))));
        EXPECT_EQ(r.status, 0) << c.args << ": " << r.output;
        const Result<Mesh> mesh = parse_3d(read_text(path("m.3d")));
        ASSERT_TRUE(mesh) << c.args << ": " << mesh.error().line << ": " << mesh.error().what;
        EXPECT_EQ(mesh->vertices.size(), c.vertices) << c.args;
        EXPECT_EQ(mesh->indices.size() / 3, c.triangles) << c.args;
    }
}

TEST_F(Cli, GeneratorOutputCompiles) {
    ASSERT_EQ(run(generator("cone 1 2 8 2 " + sh_quote(path("cone.3d")))).status, 0);
    const std::string s =
        scene("scene.xml", "<world><group><models><model file=\"cone.3d\" /></models></group>"
                           "</world>");
    const test::CommandResult r = run(orreryc(sh_quote(s)));
    EXPECT_EQ(r.status, 0) << r.output;
    Result<Blob> blob = load_blob(path("scene.orb"));
    ASSERT_TRUE(blob) << blob.error().what;
    EXPECT_EQ(blob->scene->meshes()->Get(0)->index_count(), 3u * 2 * 8 * 2);
}

// The geometry sections of a blob, byte for byte.
std::string geometry_bytes(const Blob& blob) {
    const BlobView& v = blob.view;
    auto bytes = [](const auto& span) {
        return std::string(reinterpret_cast<const char*>(span.data), span.bytes());
    };
    return bytes(v.vertices) + "|" + bytes(v.indices) + "|" + bytes(v.quantized_vertices) + "|" +
           bytes(v.indices16);
}

// A blob's first mesh (a Float32 one) as an indexed mesh.
Mesh first_mesh(const Blob& blob) {
    const fb::Mesh& m = *blob.scene->meshes()->Get(0);
    Mesh mesh;
    for (uint32_t i = 0; i < m.vertex_count(); ++i) {
        const fb::Vertex& v = blob.view.vertices[m.base_vertex() + i];
        Vertex out;
        out.position = {v.position().x(), v.position().y(), v.position().z()};
        out.normal = {v.normal().x(), v.normal().y(), v.normal().z()};
        out.uv = {v.uv()->Get(0), v.uv()->Get(1)};
        mesh.vertices.push_back(out);
    }
    for (uint32_t i = 0; i < m.index_count(); ++i)
        mesh.indices.push_back(blob.view.indices[m.first_index() + i]);
    return mesh;
}

TEST_F(Cli, GeneratorInsideModelEqualsTheGeneratorsFile) {
    ASSERT_EQ(run(generator("sphere 1 10 10 " + sh_quote(path("ball.3d")))).status, 0);
    const Result<Mesh> written = parse_3d(read_text(path("ball.3d")));
    ASSERT_TRUE(written) << written.error().what;
    const char* models[] = {"<model><generator>sphere 1 10 10</generator></model>",
                            "<model><generator type=\"sphere\">1 10 10</generator></model>",
                            "<model><generator type=\"Sphere\" radius=\"1\" slices=\"10\" "
                            "stacks=\"10\"/></model>",
                            "<model file=\"ball.3d\"/>"};
    std::string first;
    for (const char* model : models) {
        const std::string s = scene("scene.xml", std::string("<world><group><models>") + model +
                                                     "</models></group></world>");
        const test::CommandResult r = run(orreryc(sh_quote(s)));
        ASSERT_EQ(r.status, 0) << model << ": " << r.output;
        EXPECT_FALSE(contains(r.output, "warning")) << model << ": " << r.output;
        Result<Blob> blob = load_blob(path("scene.orb"));
        ASSERT_TRUE(blob) << blob.error().what;
        ASSERT_EQ(blob->scene->meshes()->size(), 1u);
        ASSERT_EQ(blob->scene->meshes()->Get(0)->format(), fb::VertexFormat::Float32);
        // The same vertices and triangles as the generator's file (a file's mesh may be
        // reordered for the vertex cache, so the triangles are compared as a set).
        const Mesh mesh = first_mesh(*blob);
        EXPECT_EQ(mesh.vertices.size(), written->vertices.size()) << model;
        EXPECT_EQ(mesh.indices.size(), written->indices.size()) << model;
        EXPECT_EQ(test::triangle_set_digest(mesh), test::triangle_set_digest(*written)) << model;
        // The three ways of writing the generator give the same blob geometry.
        if (contains(model, "file=")) continue;
        if (first.empty()) first = geometry_bytes(*blob);
        EXPECT_TRUE(geometry_bytes(*blob) == first) << model;
    }
}

TEST_F(Cli, GeneratorInsideModelErrors) {
    struct Case {
        const char* model;
        const char* message;
    };
    const Case cases[] = {
        {"<model><generator>cube 1 2</generator></model>",
         "<generator> primitive 'cube' is not one of"},
        {"<model><generator>sphere 1 10</generator></model>",
         "<generator> takes sphere radius slices stacks (3 parameters), not 2"},
        {"<model><generator/></model>", "<generator> needs a primitive"},
        {"<model file=\"a.3d\"><generator>box 1 1</generator></model>",
         "takes either a <generator> or a 'file'"},
        {"<model><generator>sphere 0 10 10</generator></model>", "radius must be greater than 0"},
    };
    for (const Case& c : cases) {
        const std::string s = scene("scene.xml", std::string("<world><group><models>") + c.model +
                                                     "</models></group></world>");
        const test::CommandResult r = run(orreryc(sh_quote(s)));
        EXPECT_NE(r.status, 0) << c.model;
        EXPECT_TRUE(contains(r.output, "scene.xml:1: error: ")) << c.model << ": " << r.output;
        EXPECT_TRUE(contains(r.output, c.message)) << c.model << ": " << r.output;
    }
}

TEST_F(Cli, GeneratorBadParameters) {
    struct Case {
        const char* args;
        const char* message;
    };
    const Case cases[] = {
        {"sphere 1 2 10", "generator: error: sphere slices must be a whole number from 3"},
        {"sphere 0 10 10", "generator: error: sphere radius must be greater than 0"},
        {"sphere 1 10", "generator: error: sphere takes 3 parameters"},
        {"box one 2", "generator: error: box length must be a number, not 'one'"},
        {"cube 1 2", "generator: error: unknown primitive 'cube'"},
    };
    for (const Case& c : cases) {
        const test::CommandResult r =
            run(generator(std::string(c.args) + " " + sh_quote(path("bad.3d"))));
        EXPECT_EQ(r.status, 2) << c.args << ": " << r.output;
        EXPECT_TRUE(contains(r.output, c.message)) << c.args << ": " << r.output;
        EXPECT_FALSE(file_exists(path("bad.3d"))) << c.args;
    }
}

TEST_F(Cli, GeneratorBadUsage) {
    test::CommandResult r = run(generator(""));
    EXPECT_EQ(r.status, 2) << r.output;
    r = run(generator("sphere"));
    EXPECT_EQ(r.status, 2) << r.output;
    r = run(generator("--help"));
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(contains(r.output, "sphere radius slices stacks")) << r.output;
}

// A patch file's contents are input, not usage: whatever is wrong in it exits 1 and is reported
// as FILE:LINE: error: what, while a bad parameter beside a good file is still usage (2).
TEST_F(Cli, GeneratorBadPatchFileIsBadInput) {
    std::string points;
    for (int i = 0; i < 16; ++i)
        points += std::to_string(i % 4) + ".0, " + std::to_string(i / 4) + ".0, 0.0\n";
    const std::string bad_index = path("bad_index.patch");
    write_text(bad_index, "1\n0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 99\n16\n" + points);
    const std::string bad_first = path("bad_first.patch");
    write_text(bad_first, "one patch\n");
    const std::string good = path("good.patch");
    write_text(good, "1\n0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15\n16\n" + points);
    struct Case {
        std::string args;
        int status;
        std::string message;
    };
    const Case cases[] = {
        {"patch " + sh_quote(bad_index) + " 4", 1,
         bad_index + ":2: error: patch 0 refers to control point 99, but there are only 16"},
        {"bezier " + sh_quote(bad_index) + " 4", 1, bad_index + ":2: error: "},
        {"patch " + sh_quote(bad_first) + " 4", 1, bad_first + ":1: error: expected the number"},
        {"patch " + sh_quote(path("absent.patch")) + " 4", 1,
         path("absent.patch") + ": error: cannot open the patch file"},
        {"patch " + sh_quote(good) + " x", 2,
         "generator: error: patch tessellation must be a number, not 'x'"},
        {"patch " + sh_quote(bad_index) + " x", 2,
         "generator: error: patch tessellation must be a number, not 'x'"},
        {"patch " + sh_quote(good), 2, "generator: error: patch takes 2 parameters"},
    };
    for (const Case& c : cases) {
        const test::CommandResult r = run(generator(c.args + " " + sh_quote(path("out.3d"))));
        EXPECT_EQ(r.status, c.status) << c.args << ": " << r.output;
        EXPECT_TRUE(contains(r.output, c.message)) << c.args << ": " << r.output;
        EXPECT_FALSE(contains(r.output, "generator: error: " + dir_)) << c.args << ": " << r.output;
        EXPECT_FALSE(file_exists(path("out.3d"))) << c.args;
    }
    EXPECT_EQ(run(generator("patch " + sh_quote(good) + " 4 " + sh_quote(path("out.3d")))).status,
              0);
}

// A usage error names the program as it is called, not the path it was run by.
TEST_F(Cli, UsageErrorsNameTheProgram) {
    struct Case {
        std::string command, message;
    };
    const Case cases[] = {
        {orreryc("--frobnicate x.xml"), "orreryc: error: "},
        {orreryc(""), "orreryc: error: "},
        {orrery_bin("fly"), "orrery: error: "},
        {orrery_bin("render " + sh_quote(path("x.orb"))), "orrery: error: "},
        {generator(""), "generator: error: "},
    };
    for (const Case& c : cases) {
        const test::CommandResult r = run(c.command);
        EXPECT_EQ(r.status, 2) << c.command << ": " << r.output;
        EXPECT_EQ(r.output.rfind(c.message, 0), 0u) << c.command << ": " << r.output;
    }
}

// bezier_4.3d names no patch file; with several in the folder the message says which folder,
// "." for the current one, never an empty name.
TEST_F(Cli, SeveralPatchFilesNameTheirFolder) {
    const std::string xml = "<world>\n<group>\n<models><model file=\"bezier_4.3d\" /></models>\n"
                            "</group>\n</world>\n";
    fs::create_directories(path("sub"));
    write_text(path("sub/scene.xml"), xml);
    for (const char* name : {"a.patch", "b.patch"})
        write_text(path(std::string("sub/") + name), "1\n0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15\n");
    test::CommandResult r = run("cd " + sh_quote(path("sub")) + " && " + orreryc("scene.xml"));
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_TRUE(contains(r.output, "scene.xml:3: error: ")) << r.output;
    EXPECT_TRUE(contains(r.output, "several .patch files are in .; name one")) << r.output;
    r = run("cd " + sh_quote(dir_) + " && " + orreryc("sub/scene.xml"));
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_TRUE(contains(r.output, "several .patch files are in sub; name one")) << r.output;
    EXPECT_FALSE(contains(r.output, "are in ;")) << r.output;
}

// ---- orrery ---------------------------------------------------------------------------------

TEST_F(Cli, OrreryHelp) {
    const test::CommandResult r = run(orrery_bin("--help"));
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(contains(r.output, "render")) << r.output;
    EXPECT_TRUE(contains(r.output, "view")) << r.output;
    EXPECT_EQ(run(orrery_bin("render --help")).status, 0);
    EXPECT_EQ(run(orrery_bin("--version")).status, 0);
}

TEST_F(Cli, OrreryBadUsage) {
    EXPECT_EQ(run(orrery_bin("")).status, 2);
    EXPECT_EQ(run(orrery_bin("fly")).status, 2);
    EXPECT_EQ(run(orrery_bin("render " + sh_quote(path("x.orb")))).status, 2); // no -o
}

TEST_F(Cli, RenderRefusesNonBlob) {
    const std::string file = path("notes.txt");
    write_text(file, "this is not a blob\n");
    const test::CommandResult r =
        run(orrery_bin("render " + sh_quote(file) + " -o " + sh_quote(path("out.png"))));
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_TRUE(contains(r.output, file + ": error: not an Orrery blob")) << r.output;
    EXPECT_FALSE(file_exists(path("out.png")));
}

TEST_F(Cli, RenderRefusesMissingAndEmptyFiles) {
    test::CommandResult r = run(
        orrery_bin("render " + sh_quote(path("none.orb")) + " -o " + sh_quote(path("out.png"))));
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_TRUE(contains(r.output, path("none.orb") + ": error: cannot open")) << r.output;
    write_text(path("empty.orb"), "");
    r = run(
        orrery_bin("render " + sh_quote(path("empty.orb")) + " -o " + sh_quote(path("out.png"))));
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_TRUE(contains(r.output, path("empty.orb") + ": error: the file is empty")) << r.output;
}

TEST_F(Cli, RenderBadSize) {
    const std::string s = scene("scene.xml", kGoodScene);
    ASSERT_EQ(run(orreryc(sh_quote(s))).status, 0);
    for (const char* size : {"0x0", "640", "big", "20000x10", "64x-1", "-5x5"}) {
        const test::CommandResult r =
            run(orrery_bin("render " + sh_quote(path("scene.orb")) + " -o " +
                           sh_quote(path("out.png")) + " --size=" + size));
        EXPECT_EQ(r.status, 2) << size << ": " << r.output;
        EXPECT_TRUE(contains(r.output, "--size")) << size << ": " << r.output;
        EXPECT_FALSE(file_exists(path("out.png"))) << size;
    }
}

// --show names the debug views; the ones that are also flags or --polygon modes draw the same
// picture byte for byte, and an unknown name is a usage error that names the option.
TEST_F(Cli, RenderShowsDebugViews) {
    const std::string s = scene("scene.xml", kGoodScene);
    ASSERT_EQ(run(orreryc(sh_quote(s))).status, 0);
    const auto render_to = [&](const std::string& png, const std::string& options) {
        const test::CommandResult r =
            run(orrery_bin("render " + sh_quote(path("scene.orb")) + " -o " + sh_quote(path(png)) +
                           " --size 64x48 " + options));
        EXPECT_EQ(r.status, 0) << options << ": " << r.output;
        return test::read_text(path(png));
    };
    const std::string plain = render_to("plain.png", "");
    for (const char* view : {"lights", "faces", "uv", "frames"})
        EXPECT_FALSE(render_to(std::string(view) + ".png", std::string("--show ") + view).empty());
    EXPECT_NE(render_to("faces.png", "--show faces"), plain);
    EXPECT_NE(render_to("uv.png", "--show uv"), plain);
    EXPECT_EQ(render_to("points.png", "--show points"), render_to("point.png", "--polygon point"));
    EXPECT_EQ(render_to("wire.png", "--show wireframe"), render_to("line.png", "--polygon line"));
    EXPECT_EQ(render_to("aliases.png", "--show normals,axes,paths"),
              render_to("flags.png", "--normals --axes --paths"));
    const test::CommandResult bad =
        run(orrery_bin("render " + sh_quote(path("scene.orb")) + " -o " +
                       sh_quote(path("bad.png")) + " --show faces,sparkles"));
    EXPECT_EQ(bad.status, 2) << bad.output;
    EXPECT_TRUE(contains(bad.output, "--show")) << bad.output;
    EXPECT_FALSE(file_exists(path("bad.png")));
}

} // namespace
} // namespace orrery
