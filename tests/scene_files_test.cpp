// Where the compiler finds what a scene names, run as users run it: from the scene's folder
// and from elsewhere, with -I folders, with files that live where their engine's working
// directory was. Also <group file="..."> includes, and one error per unreadable file.
#include "compile.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

namespace orrery {
namespace {

namespace fs = std::filesystem;
using test::bin_path;
using test::contains;
using test::file_exists;
using test::run;
using test::sh_quote;
using test::tmp_path;
using test::write_text;

// A fresh directory tree for one test.
class SceneFiles : public ::testing::Test {
  public:
    void SetUp() override {
        root_ = tmp_path(std::string("files_") +
                         ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(root_);
        // A project of its own, as a student's repository is: the search by name stops here.
        fs::create_directories(root_ + "/.git");
    }
    std::string path(const std::string& name) const { return root_ + "/" + name; }
    void write(const std::string& name, const std::string& text) const {
        fs::create_directories(fs::path(path(name)).parent_path());
        write_text(path(name), text);
    }
    // orreryc run in folder `cwd` (relative to the test's root) with `args`.
    test::CommandResult orreryc(const std::string& cwd, const std::string& args) const {
        return run("cd " + sh_quote(path(cwd)) + " && " + sh_quote(bin_path("orreryc")) + " " +
                   args);
    }
    std::string root_;
};

// A one-triangle Orrery .3d file.
const char* kTriangle3d = "3d 1\nvertices 3\n0 0 0 0 0 1 0 0\n1 0 0 0 0 1 1 0\n0 1 0 0 0 1 0 1\n"
                          "triangles 1\n0 1 2\n";

// One flat bicubic patch over the unit square.
std::string flat_patch() {
    std::string text = "1\n0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15\n16\n";
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            text += std::to_string(j / 3.0) + ", 0, " + std::to_string(i / 3.0) + "\n";
    return text;
}

size_t occurrences(const std::string& text, const std::string& piece) {
    size_t n = 0;
    for (size_t at = text.find(piece); at != std::string::npos; at = text.find(piece, at + 1))
        ++n;
    return n;
}

std::string scene_with_model(const std::string& file) {
    return "<world>\n<group>\n<models>\n<model file=\"" + file +
           "\" />\n</models>\n</group>\n</world>\n";
}

// The same lookup from the scene's own folder and from the folder above it.
void expect_both_ways(const SceneFiles& t, const std::string& folder, const std::string& scene) {
    const test::CommandResult inside = t.orreryc(folder, scene + " -o out.orb");
    EXPECT_EQ(inside.status, 0) << inside.output;
    EXPECT_TRUE(file_exists(t.path(folder + "/out.orb")));
    const test::CommandResult outside = t.orreryc(".", folder + "/" + scene + " -o out.orb");
    EXPECT_EQ(outside.status, 0) << outside.output;
    EXPECT_TRUE(file_exists(t.path("out.orb")));
}

TEST_F(SceneFiles, ModelBesideTheSceneBothWays) {
    write("phase/tri.3d", kTriangle3d);
    write("phase/scene.xml", scene_with_model("tri.3d"));
    expect_both_ways(*this, "phase", "scene.xml");
}

TEST_F(SceneFiles, BezierCourseNameFindsThePatchOneFolderUpBothWays) {
    // The course's layout: teapot.patch above test_files_phase_3/, named as bezier_10.3d.
    write("course/flat.patch", flat_patch());
    write("course/phase_3/scene.xml", scene_with_model("bezier_4.3d"));
    expect_both_ways(*this, "course/phase_3", "scene.xml");
    write("course/phase_3/named.xml", scene_with_model("flat_4.3d"));
    expect_both_ways(*this, "course/phase_3", "named.xml");
}

TEST_F(SceneFiles, PatchPrimitiveFileBothWays) {
    write("p/flat.patch", flat_patch());
    write("p/scene.xml", "<world><group><models><model primitive=\"patch\" file=\"flat.patch\" "
                         "tessellation=\"3\" /></models></group></world>");
    expect_both_ways(*this, "p", "scene.xml");
}

TEST_F(SceneFiles, TextureBesideTheSceneBothWays) {
    // A 1x1 PNG, written byte by byte.
    const unsigned char png[] = {
        0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48,
        0x44, 0x52, 0x00, 0x00, 0x00, 0x01, 0x00, 0x00, 0x00, 0x01, 0x08, 0x02, 0x00, 0x00,
        0x00, 0x90, 0x77, 0x53, 0xde, 0x00, 0x00, 0x00, 0x0c, 0x49, 0x44, 0x41, 0x54, 0x08,
        0xd7, 0x63, 0xf8, 0xcf, 0xc0, 0x00, 0x00, 0x03, 0x01, 0x01, 0x00, 0x18, 0xdd, 0x8d,
        0xb0, 0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82};
    write("t/tex/red.png", std::string(reinterpret_cast<const char*>(png), sizeof png));
    write("t/scene.xml", "<world><lights><light type=\"point\" posX=\"3\" /></lights><group>"
                         "<models><model file=\"box_1_1.3d\"><texture file=\"tex/red.png\" />"
                         "</model></models></group></world>");
    expect_both_ways(*this, "t", "scene.xml");
}

TEST_F(SceneFiles, IncludeBesideTheIncludingFileBothWays) {
    write("i/parts/tri.3d", kTriangle3d);
    write("i/parts/part.xml", scene_with_model("tri.3d"));
    write("i/scene.xml", "<world><group file=\"parts/part.xml\" /></world>");
    expect_both_ways(*this, "i", "scene.xml");
}

TEST_F(SceneFiles, IncludeDirFindsAModelWithANote) {
    write("proj/models/tri.3d", kTriangle3d);
    write("proj/scenes/scene.xml", scene_with_model("tri.3d"));
    // Not where the scene says: found by its name in the project, with a warning that says
    // how to make it exact.
    const test::CommandResult guessed = orreryc("proj", "scenes/scene.xml -o out.orb");
    EXPECT_EQ(guessed.status, 0) << guessed.output;
    EXPECT_TRUE(contains(guessed.output,
                         "scenes/scene.xml:4: warning: model 'tri.3d' is not where the scene says "
                         "(looked for scenes/tri.3d and tri.3d); using models/tri.3d, found by its "
                         "name; write its path relative to scenes/scene.xml, or add -I models"))
        << guessed.output;
    EXPECT_EQ(orreryc("proj", "scenes/scene.xml -o out.orb --werror").status, 1);
    const test::CommandResult found = orreryc("proj", "scenes/scene.xml -I models -o out.orb");
    EXPECT_EQ(found.status, 0) << found.output;
    EXPECT_TRUE(
        contains(found.output, "scenes/scene.xml:4: note: model 'tri.3d' found as models/tri.3d"))
        << found.output;
}

TEST_F(SceneFiles, AFileNowhereIsOneErrorListingThePlacesLooked) {
    write("proj/scenes/scene.xml", scene_with_model("tri.3d"));
    const test::CommandResult missing = orreryc("proj", "scenes/scene.xml -o out.orb");
    EXPECT_EQ(missing.status, 1) << missing.output;
    EXPECT_TRUE(contains(missing.output, "scenes/scene.xml:4: error: cannot find 'tri.3d' (looked "
                                         "for scenes/tri.3d and tri.3d"))
        << missing.output;
    EXPECT_FALSE(file_exists(path("proj/out.orb")));
}

TEST_F(SceneFiles, FoundByNameTheNearestWinsAndTexturesToo) {
    // The engine prefixed "../models/" and "../textures/" to every name.
    write("repo/models/tri.3d", kTriangle3d);
    write("repo/models/old/deep/tri.3d", "not a model\n");
    const unsigned char png[] = {
        0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48,
        0x44, 0x52, 0x00, 0x00, 0x00, 0x01, 0x00, 0x00, 0x00, 0x01, 0x08, 0x02, 0x00, 0x00,
        0x00, 0x90, 0x77, 0x53, 0xde, 0x00, 0x00, 0x00, 0x0c, 0x49, 0x44, 0x41, 0x54, 0x08,
        0xd7, 0x63, 0xf8, 0xcf, 0xc0, 0x00, 0x00, 0x03, 0x01, 0x01, 0x00, 0x18, 0xdd, 0x8d,
        0xb0, 0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82};
    write("repo/textures/Red.png", std::string(reinterpret_cast<const char*>(png), sizeof png));
    write("repo/scenes/phase4/scene.xml",
          "<world><lights><light type=\"point\" posX=\"3\" /></lights><group><models>\n"
          "<model file=\"tri.3d\"><texture file=\"red.png\" /></model>\n</models></group></world>");
    const test::CommandResult r = orreryc("repo/scenes/phase4", "scene.xml -o out.orb");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(contains(r.output, "using ../../models/tri.3d, found by its name")) << r.output;
    EXPECT_TRUE(contains(r.output, "texture 'red.png' is not where the scene says")) << r.output;
    EXPECT_TRUE(contains(r.output, "using ../../textures/Red.png")) << r.output;
}

TEST_F(SceneFiles, IncludeDirsAreSearchedInOrder) {
    write("a/tri.3d", kTriangle3d);
    write("b/tri.3d", "3d 1\nvertices 3\n0 0 0 0 0 1 0 0\n2 0 0 0 0 1 1 0\n0 2 0 0 0 1 0 1\n"
                      "triangles 1\n0 1 2\n");
    write("s/scene.xml", scene_with_model("tri.3d"));
    const test::CommandResult ab = orreryc(".", "s/scene.xml -I b -I a -o out.orb");
    EXPECT_TRUE(contains(ab.output, "found as b/tri.3d")) << ab.output;
    const test::CommandResult ba = orreryc(".", "s/scene.xml -I a -I b -o out.orb");
    EXPECT_TRUE(contains(ba.output, "found as a/tri.3d")) << ba.output;
}

TEST_F(SceneFiles, WorkingDirectoryIsSearchedLast) {
    // The engine ran from build/, so the scene names textures and models from there.
    write("build/models/tri.3d", kTriangle3d);
    write("scenes/scene.xml", scene_with_model("models/tri.3d"));
    const test::CommandResult r = orreryc("build", "../scenes/scene.xml -o out.orb");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(
        contains(r.output, "note: model 'models/tri.3d' found as models/tri.3d (not beside "))
        << r.output;
    // From elsewhere, the model is only found by its name, with a warning.
    const test::CommandResult elsewhere = orreryc(".", "scenes/scene.xml -o out.orb");
    EXPECT_TRUE(contains(elsewhere.output, "warning: model 'models/tri.3d' is not where the scene "
                                           "says"))
        << elsewhere.output;
}

TEST_F(SceneFiles, OneErrorPerMissingFileNamingEveryUse) {
    write("m/scene.xml", R"(<world><group><models>
<model file="gone.3d" />
<model file="gone.3d" />
<model file="gone.3d" />
<model file="other.3d" />
</models></group></world>)");
    const test::CommandResult r = orreryc("m", "scene.xml -o out.orb");
    EXPECT_EQ(r.status, 1);
    const size_t errors = occurrences(r.output, "error:");
    EXPECT_EQ(errors, 2u) << r.output;
    EXPECT_TRUE(contains(r.output, "scene.xml:2: error: cannot find 'gone.3d'")) << r.output;
    EXPECT_TRUE(contains(r.output, "(also used on lines 3 and 4)")) << r.output;
}

TEST_F(SceneFiles, OneErrorPerUnreadableModelFile) {
    write("u/bad.3d", "this is not a model\n");
    write("u/scene.xml", "<world><group><models>\n<model file=\"bad.3d\" />\n<model "
                         "file=\"bad.3d\" />\n</models></group></world>");
    const test::CommandResult r = orreryc("u", "scene.xml -o out.orb");
    EXPECT_EQ(r.status, 1);
    const size_t errors = occurrences(r.output, "error:");
    EXPECT_EQ(errors, 1u) << r.output;
    EXPECT_TRUE(contains(r.output, "bad.3d:1: error:")) << r.output;
    EXPECT_TRUE(contains(r.output, "also used on line 3")) << r.output;
}

TEST_F(SceneFiles, IncludedFilesCameraAndLightsAreIgnoredWithANote) {
    write("n/part.xml", R"(<world>
<camera><position x="9" y="9" z="9" /></camera>
<lights><light type="point" posX="1" /></lights>
<group><models><model file="sphere_1_4_4.3d" /></models></group>
</world>)");
    write("n/scene.xml", "<world>\n<group file=\"part.xml\">\n<transform><translate x=\"2\" "
                         "/></transform>\n</group>\n</world>");
    const test::CommandResult r = orreryc("n", "scene.xml -o out.orb -v");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(contains(r.output, "part.xml:2: note: <camera> of an included file is ignored"))
        << r.output;
    EXPECT_TRUE(contains(r.output, "part.xml:3: note: <lights> of an included file is ignored"))
        << r.output;
    EXPECT_TRUE(contains(r.output, "lights 0")) << r.output;
    // --werror does not turn notes into errors.
    EXPECT_EQ(orreryc("n", "scene.xml -o out.orb --werror").status, 0);
}

TEST_F(SceneFiles, IncludeCycleIsAnErrorNamingTheChain) {
    write("c/a.xml", "<world><group file=\"b.xml\" /></world>");
    write("c/b.xml", "<world><group file=\"a.xml\" /></world>");
    const test::CommandResult r = orreryc("c", "a.xml -o out.orb");
    EXPECT_EQ(r.status, 1);
    EXPECT_TRUE(contains(r.output, "b.xml:1: error: include cycle: a.xml -> b.xml -> a.xml"))
        << r.output;
    EXPECT_TRUE(contains(r.output, "a.xml -> ")) << r.output;
    EXPECT_TRUE(contains(r.output, "b.xml -> ")) << r.output;
    EXPECT_FALSE(file_exists(path("c/out.orb")));
}

TEST_F(SceneFiles, ModelsInAnIncludedFileAreRelativeToIt) {
    write("r/sub/tri.3d", kTriangle3d);
    write("r/sub/part.xml", R"(<world><group><models><model file="tri.3d" /></models></group>
<group><models><model file="tri.3d" /></models></group></world>)");
    write("r/scene.xml", "<world><group file=\"sub/part.xml\" /><group file=\"sub/part.xml\" "
                         "/></world>");
    const test::CommandResult r = orreryc("r", "scene.xml -o out.orb -v");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(contains(r.output, "draws 4")) << r.output;
    EXPECT_TRUE(contains(r.output, "meshes 1")) << r.output;
}

TEST_F(SceneFiles, MissingIncludeListsThePlacesLooked) {
    write("x/scene.xml", "<world>\n<group file=\"nothere.xml\" />\n</world>");
    const test::CommandResult r = orreryc("x", "scene.xml -o out.orb -I ../inc");
    EXPECT_EQ(r.status, 1);
    EXPECT_TRUE(contains(r.output, "scene.xml:2: error: cannot find the included scene "
                                   "'nothere.xml' (looked for nothere.xml and ../inc/nothere.xml)"))
        << r.output;
}

TEST_F(SceneFiles, ASceneThatDrawsNothingIsWarnedAbout) {
    write("e/scene.xml", "<world><group></group></world>");
    const test::CommandResult r = orreryc("e", "scene.xml -o out.orb");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(contains(r.output, "warning: the scene draws nothing")) << r.output;
}

TEST_F(SceneFiles, StrictRefusesWhatIsReadLeniently) {
    write("s/scene.xml", "<scene>\n<group>\n<translate X=\"1\" />\n<translate X=\"2\" />\n"
                         "<models><model file=\"sphere_1_4_4.3d\" /></models>\n</group>\n</scene>");
    const test::CommandResult lenient = orreryc("s", "scene.xml -o out.orb");
    EXPECT_EQ(lenient.status, 0) << lenient.output;
    EXPECT_TRUE(contains(lenient.output, "scene.xml:4: warning: a group may have only one"))
        << lenient.output;
    const test::CommandResult strict = orreryc("s", "scene.xml -o out.orb --strict");
    EXPECT_EQ(strict.status, 1) << strict.output;
    EXPECT_TRUE(contains(strict.output, "scene.xml:4: error: a group may have only one"))
        << strict.output;
    EXPECT_FALSE(file_exists(path("s/out.orb")));
}

TEST_F(SceneFiles, WindowsNamesBackslashesAndLetterCase) {
    write("w/Models/Tri.3D", kTriangle3d);
    write("w/scene.xml", R"(<world><group><models>
<model file="models\tri.3d" />
</models></group></world>)");
    const test::CommandResult r = orreryc("w", "scene.xml -o out.orb");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(
        contains(r.output, "scene.xml:2: note: model 'models\\tri.3d' found as Models/Tri.3D"))
        << r.output;
    EXPECT_TRUE(contains(r.output, "differs in letter case")) << r.output;
}

TEST_F(SceneFiles, ModelFilesAreReadByContentAndVSaysTheFormat) {
    // An OBJ quad under a .3d name, and a headerless triangle soup under .txt.
    write("f/quad.3d", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
    write("f/soup.txt", "0 0 0\n1 0 0\n0 1 0\n");
    write("f/scene.xml", R"(<world><group><models>
<model file="quad.3d" /><model file="soup.txt" />
</models></group></world>)");
    const test::CommandResult r = orreryc("f", "scene.xml -o out.orb -v");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(contains(r.output, "(Wavefront OBJ")) << r.output;
    EXPECT_TRUE(contains(r.output, "triangle soup")) << r.output;
    EXPECT_TRUE(contains(r.output, "triangles 3")) << r.output;
}

TEST_F(SceneFiles, StrictAcceptsEveryOfficialCourseTest) {
    const fs::path course = fs::path(ORRERY_SHARED_DIR) / "uminho/2022-23";
    if (!fs::is_directory(course)) GTEST_SKIP() << course << " is absent";
    int scenes = 0;
    for (const auto& entry : fs::recursive_directory_iterator(course)) {
        if (entry.path().extension() != ".xml") continue;
        ++scenes;
        const test::CommandResult r =
            run("cd " + sh_quote(entry.path().parent_path().string()) + " && " +
                sh_quote(bin_path("orreryc")) + " --strict " +
                sh_quote(entry.path().filename().string()) + " -o " + sh_quote(path("s.orb")));
        EXPECT_EQ(r.status, 0) << entry.path() << "\n" << r.output;
    }
    EXPECT_GE(scenes, 17);
}

TEST_F(SceneFiles, CourseTest32FromItsOwnFolder) {
    const fs::path phase3 = fs::path(ORRERY_SHARED_DIR) / "uminho/2022-23/test_files_phase_3";
    if (!fs::is_directory(phase3)) GTEST_SKIP() << phase3 << " is absent";
    const std::string out = path("test_3_2.orb");
    const test::CommandResult r =
        run("cd " + sh_quote(phase3.string()) + " && " + sh_quote(bin_path("orreryc")) +
            " test_3_2.xml -o " + sh_quote(out));
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(file_exists(out));
}

size_t count_errors(const std::string& output) {
    size_t errors = 0;
    for (size_t at = output.find("error:"); at != std::string::npos;
         at = output.find("error:", at + 1))
        ++errors;
    return errors;
}

TEST_F(SceneFiles, OneErrorPerUnreadableFileUnderEveryName) {
    // bad.3d reached as bad.3d, ./bad.3d and, from an included scene one folder down, ../bad.3d.
    write("v/bad.3d", "this is not a model\n");
    write("v/sub/part.xml", "<world><group><models>\n<model file=\"../bad.3d\" />\n"
                            "</models></group></world>");
    write("v/scene.xml", "<world>\n<group file=\"sub/part.xml\" />\n<group><models>\n"
                         "<model file=\"bad.3d\" />\n<model file=\"./bad.3d\" />\n"
                         "</models></group>\n</world>");
    const test::CommandResult r = orreryc("v", "scene.xml -o out.orb");
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(count_errors(r.output), 1u) << r.output;
    EXPECT_TRUE(contains(r.output, "(model '../bad.3d', sub/part.xml line 2) (also used on lines "
                                   "4 and 5 of scene.xml)"))
        << r.output;
}

TEST_F(SceneFiles, AlsoUsedLinesInAnotherFileNameIt) {
    // scene.xml and the part it includes are in one folder, so 'gone.3d' is one lookup and one
    // error; the line of the other file's use must say which file it is in.
    write("g/part.xml", "<world><group><models>\n\n<model file=\"gone.3d\" />\n"
                        "<model file=\"gone.3d\" />\n</models></group></world>");
    write("g/scene.xml", "<world>\n<group><models>\n<model file=\"gone.3d\" />\n<model "
                         "file=\"gone.3d\" />\n</models></group>\n<group file=\"part.xml\" "
                         "/>\n</world>");
    const test::CommandResult r = orreryc("g", "scene.xml -o out.orb");
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(count_errors(r.output), 1u) << r.output;
    EXPECT_TRUE(contains(r.output, "scene.xml:3: error: cannot find 'gone.3d'")) << r.output;
    EXPECT_TRUE(contains(r.output, "(also used on line 4; lines 3 and 4 of part.xml)")) << r.output;
}

TEST_F(SceneFiles, AFileIncludedManyTimesIsListedAndReportedOnce) {
    // An asteroid belt: one rock, with a problem of its own, included five times.
    write("b/rock.xml", "<group>\n<transform><translate x=\"1\" bogus=\"2\" /></transform>\n"
                        "<models><model file=\"sphere_1_4_4.3d\" /></models>\n</group>\n");
    std::string scene = "<world>\n";
    for (int i = 0; i < 5; ++i)
        scene += "<group file=\"rock.xml\"><transform><translate x=\"" + std::to_string(i) +
                 "\" /></transform></group>\n";
    write("b/scene.xml", scene + "</world>\n");
    const test::CommandResult r = orreryc("b", "scene.xml -o out.orb --deps out.d -v");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(contains(r.output, "draws 5")) << r.output;
    size_t warnings = 0;
    for (size_t at = r.output.find("unknown attribute 'bogus'"); at != std::string::npos;
         at = r.output.find("unknown attribute 'bogus'", at + 1))
        ++warnings;
    EXPECT_EQ(warnings, 1u) << r.output;
    const std::string deps = test::read_text(path("b/out.d"));
    EXPECT_EQ(deps.find("rock.xml"), deps.rfind("rock.xml")) << deps;
}

TEST_F(SceneFiles, AnIncludeFoundInAnIncludeDirWatchesTheFolderBeforeIt) {
    // part.xml found through -I: one written beside the scene later would be used instead, so
    // --watch must look for it there (it does for models).
    write("i/inc/part.xml", "<world><group><models><model file=\"sphere_1_4_4.3d\" "
                            "/></models></group></world>");
    write("i/scene.xml", "<world><group file=\"part.xml\" /></world>");
    Diagnostics diagnostics;
    CompileOptions options;
    options.search.include_dirs = {path("i/inc")};
    const CompileResult r = compile_scene(path("i/scene.xml"), diagnostics, options);
    EXPECT_FALSE(diagnostics.has_errors()) << diagnostics.to_string();
    EXPECT_NE(std::find(r.missing.begin(), r.missing.end(), path("i/part.xml")), r.missing.end());
    EXPECT_NE(std::find(r.inputs.begin(), r.inputs.end(), path("i/inc/part.xml")), r.inputs.end());
}

} // namespace
} // namespace orrery
