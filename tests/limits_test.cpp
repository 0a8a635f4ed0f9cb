// Every bound in compiler/ir/limits.h: just past it is refused with an error that names the
// bound and its value, and at it (or at a realistic large value) the scene compiles. Each bound
// is checked before the work it guards, so these tests are fast: files past a size bound are
// sparse, images past the size bound are headers alone.
#include "compile.h"
#include "ir/limits.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

namespace orrery {
namespace {

namespace fs = std::filesystem;
using test::contains;
using test::tmp_path;
using test::write_text;

std::string dir_for(const std::string& name) {
    const std::string dir = tmp_path("limits/" + name);
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

struct Outcome {
    bool ok = false;
    std::string messages; // every diagnostic, formatted, one a line
};

Outcome compile(const std::string& scene) {
    Diagnostics diagnostics;
    CompileResult result = compile_scene(scene, diagnostics);
    Outcome out;
    out.ok = !diagnostics.has_errors() && !result.blob.empty();
    for (const Diagnostic& d : diagnostics.items)
        out.messages += format_diagnostic(d) + "\n";
    return out;
}

// The scene is refused with `message`, reported as `file:line: error: ...`.
void expect_refused(const std::string& scene, const std::string& located,
                    const std::string& message) {
    const Outcome out = compile(scene);
    EXPECT_FALSE(out.ok);
    EXPECT_TRUE(contains(out.messages, located + ": error: ")) << out.messages;
    EXPECT_TRUE(contains(out.messages, message)) << out.messages;
}

void expect_accepted(const std::string& scene) {
    const Outcome out = compile(scene);
    EXPECT_TRUE(out.ok) << out.messages;
}

std::string one_model(const std::string& model) {
    return "<world>\n<group>\n<models>\n" + model + "\n</models>\n</group>\n</world>\n";
}

// A file of `bytes` bytes that takes no disk space.
void sparse_file(const std::string& path, uint64_t bytes) {
    std::ofstream(path, std::ios::binary).put(' ');
    fs::resize_file(path, bytes);
}

// A 24-bit BMP of width x height, grey; with `header_only`, no pixels at all (a decoder would
// fail, so a refusal that names the size was made from the header).
void write_bmp(const std::string& path, uint32_t width, uint32_t height, bool header_only) {
    const uint32_t row = (width * 3 + 3) / 4 * 4;
    const uint32_t pixels = row * height;
    std::string b(54, '\0');
    auto put32 = [&](size_t at, uint32_t v) { std::memcpy(&b[at], &v, 4); };
    auto put16 = [&](size_t at, uint16_t v) { std::memcpy(&b[at], &v, 2); };
    b[0] = 'B', b[1] = 'M';
    put32(2, 54 + pixels);
    put32(10, 54);
    put32(14, 40);
    put32(18, width);
    put32(22, height);
    put16(26, 1);
    put16(28, 24);
    put32(34, pixels);
    if (!header_only) b.append(pixels, char(128));
    write_text(path, b);
}

TEST(Limits, TessellationDivisions) {
    const std::string d = dir_for("divisions");
    write_text(
        d + "/past.xml",
        one_model("<model primitive=\"sphere\" radius=\"1\" slices=\"16385\" stacks=\"2\"/>"));
    expect_refused(d + "/past.xml", d + "/past.xml:4",
                   "sphere slices 16385 is more than the 16384 orreryc allows");
    write_text(d + "/name.xml", one_model("<model file=\"torus_1_0.5_8_100000.3d\"/>"));
    expect_refused(d + "/name.xml", d + "/name.xml:4",
                   "torus stacks 100000 is more than the 16384 orreryc allows");
    write_text(
        d + "/at.xml",
        one_model("<model primitive=\"sphere\" radius=\"1\" slices=\"16384\" stacks=\"2\"/>"));
    expect_accepted(d + "/at.xml");
}

TEST(Limits, TrianglesPerMesh) {
    const std::string d = dir_for("triangles");
    // 2 x 5001 x 5001 = 50,020,002 triangles, counted before any is made.
    write_text(d + "/past.xml", one_model("<model file=\"plane_1_5001.3d\"/>"));
    expect_refused(d + "/past.xml", d + "/past.xml:4",
                   "more than the 50000000 orreryc allows in one mesh");
}

TEST(Limits, ImageSizeFromTheHeader) {
    const std::string d = dir_for("image");
    write_bmp(d + "/wide.bmp", 16385, 1, true);
    write_text(d + "/past.xml",
               one_model("<model file=\"box_1_1.3d\"><texture file=\"wide.bmp\"/></model>"));
    expect_refused(d + "/past.xml", d + "/past.xml:4",
                   "the image is 16385x1, more than the 16384 pixels a side orreryc allows");
    write_text(d + "/sky.xml", "<world>\n<skybox file=\"wide.bmp\"/>\n" +
                                   one_model("<model file=\"box_1_1.3d\"/>").substr(8));
    const Outcome sky = compile(d + "/sky.xml");
    EXPECT_FALSE(sky.ok);
    EXPECT_TRUE(contains(sky.messages, "16385x1, more than the 16384 pixels a side orreryc allows"))
        << sky.messages;
    write_bmp(d + "/at.bmp", 16384, 1, false);
    write_text(d + "/at.xml",
               one_model("<model file=\"box_1_1.3d\"><texture file=\"at.bmp\"/></model>"));
    expect_accepted(d + "/at.xml");
}

TEST(Limits, InputFileSizes) {
    const std::string d = dir_for("files");
    sparse_file(d + "/huge.xml", kMaxSceneFileBytes + 1);
    expect_refused(d + "/huge.xml", d + "/huge.xml",
                   "the scene file is 268435457 bytes, more than the 256 MiB orreryc allows");

    sparse_file(d + "/part.xml", kMaxSceneFileBytes + 1);
    write_text(d + "/includes.xml", "<world>\n<group file=\"part.xml\"/>\n</world>\n");
    expect_refused(d + "/includes.xml", d + "/includes.xml:2",
                   "is 268435457 bytes, more than the 256 MiB orreryc allows");

    sparse_file(d + "/huge.3d", kMaxModelFileBytes + 1);
    write_text(d + "/model.xml", one_model("<model file=\"huge.3d\"/>"));
    expect_refused(d + "/model.xml", d + "/model.xml:4",
                   "is 4294967297 bytes, more than the 4 GiB orreryc allows");

    sparse_file(d + "/huge.patch", kMaxPatchFileBytes + 1);
    write_text(d + "/patch.xml",
               one_model("<model primitive=\"patch\" file=\"huge.patch\" tessellation=\"2\"/>"));
    expect_refused(d + "/patch.xml", d + "/patch.xml:4",
                   "the patch file is 268435457 bytes, more than the 256 MiB orreryc allows");

    sparse_file(d + "/huge.bmp", kMaxImageFileBytes + 1);
    write_text(d + "/image.xml",
               one_model("<model file=\"box_1_1.3d\"><texture file=\"huge.bmp\"/></model>"));
    expect_refused(d + "/image.xml", d + "/image.xml:4",
                   "the image file is 1073741825 bytes, more than the 1 GiB orreryc allows");
}

TEST(Limits, PatchCounts) {
    const std::string d = dir_for("patch");
    write_text(d + "/many.patch", "1048577\n");
    write_text(d + "/many.xml",
               one_model("<model primitive=\"patch\" file=\"many.patch\" tessellation=\"2\"/>"));
    expect_refused(d + "/many.xml", d + "/many.xml:4",
                   "the file has 1048577 patches, more than the 1048576 orreryc allows");
    write_text(d + "/points.patch",
               "1\n0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15\n16777217\n");
    write_text(d + "/points.xml",
               one_model("<model primitive=\"patch\" file=\"points.patch\" tessellation=\"2\"/>"));
    expect_refused(d + "/points.xml", d + "/points.xml:4",
                   "the file has 16777217 control points, more than the 16777216 orreryc allows");
}

std::string curve_scene(uint64_t points) {
    std::string s = "<world>\n<group>\n<transform>\n<translate time=\"10\">\n";
    s.reserve(points * 40);
    for (uint64_t i = 0; i < points; ++i) {
        const double a = 6.283185307179586 * double(i) / double(points);
        s += "<point x=\"" + std::to_string(std::cos(a)) + "\" y=\"0\" z=\"" +
             std::to_string(std::sin(a)) + "\"/>\n";
    }
    return s + "</translate>\n</transform>\n<models><model file=\"box_1_1.3d\"/></models>\n"
               "</group>\n</world>\n";
}

TEST(Limits, CurvePoints) {
    const std::string d = dir_for("curve");
    write_text(d + "/past.xml", curve_scene(kMaxCurvePoints + 1));
    expect_refused(d + "/past.xml", d + "/past.xml:4",
                   "<translate time=...> has 65537 points, more than the 65536 orreryc allows");
    write_text(d + "/at.xml", curve_scene(kMaxCurvePoints));
    const auto start = std::chrono::steady_clock::now();
    expect_accepted(d + "/at.xml");
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_LT(seconds, 10.0) << "a curve at the bound should compile in well under a second";
}

// `files` scene files, each `depth` groups deep, the innermost including the next; the last
// holds `last_depth` groups and a model.
std::string nested_files(const std::string& d, int files, int depth, int last_depth) {
    for (int f = 0; f <= files; ++f) {
        const int k = f == files ? last_depth : depth;
        std::string s = "<world>\n";
        for (int i = 0; i < k; ++i)
            s += i + 1 == k && f < files ? "<group file=\"n" + std::to_string(f + 1) + ".xml\">\n"
                                         : "<group>\n";
        if (f == files) s += "<models><model file=\"box_1_1.3d\"/></models>\n";
        for (int i = 0; i < k; ++i)
            s += "</group>\n";
        write_text(d + "/n" + std::to_string(f) + ".xml", s + "</world>\n");
    }
    return d + "/n0.xml";
}

TEST(Limits, GroupDepth) {
    // 4 files of 64 nested groups: 256, the bound; one more group in a fifth file passes it.
    expect_accepted(nested_files(dir_for("depth_at"), 3, 64, 64));
    const std::string d = dir_for("depth_past");
    expect_refused(nested_files(d, 4, 64, 1), d + "/n4.xml:2",
                   "groups nested 257 deep (included files count) are more than the 256 orreryc "
                   "allows");
}

TEST(Limits, IncludeDepth) {
    // The scene and 31 included files, each including the next: 32 files deep, the bound.
    expect_accepted(nested_files(dir_for("include_at"), 31, 1, 1));
    const std::string d = dir_for("include_past");
    const std::string root = nested_files(d, 32, 1, 1);
    expect_refused(root, d + "/n31.xml:2",
                   "scene files nested 33 deep (the scene and the files it includes) are more "
                   "than the 32 orreryc allows");
}

// 1025 inclusions of a file of `per_file` items: just past 2^20 (1025 x 1024 = 1,049,600).
TEST(Limits, GroupCount) {
    const std::string d = dir_for("groups");
    std::string part = "<world>\n";
    for (int i = 0; i < 1023; ++i)
        part += "<group/>\n";
    write_text(d + "/part.xml", part + "</world>\n");
    std::string root = "<world>\n";
    for (int i = 0; i < 1025; ++i)
        root += "<group file=\"part.xml\"/>\n";
    write_text(d + "/root.xml", root + "</world>\n");
    expect_refused(d + "/root.xml", d + "/root.xml:1026",
                   "the scene has more than the 1048576 groups orreryc allows");
}

TEST(Limits, ModelCount) {
    const std::string d = dir_for("models");
    std::string part = "<world>\n<group>\n<models>\n";
    for (int i = 0; i < 1024; ++i)
        part += "<model file=\"box_1_1.3d\"/>\n";
    write_text(d + "/part.xml", part + "</models>\n</group>\n</world>\n");
    std::string root = "<world>\n";
    for (int i = 0; i < 1025; ++i)
        root += "<group file=\"part.xml\"/>\n";
    write_text(d + "/root.xml", root + "</world>\n");
    expect_refused(d + "/root.xml", d + "/part.xml:4",
                   "the scene has more than the 1048576 models orreryc allows");
}

TEST(Limits, Lights) {
    const std::string d = dir_for("lights");
    auto scene = [](int lights) {
        std::string s = "<world>\n<lights>\n";
        for (int i = 0; i < lights; ++i)
            s += "<light type=\"point\" posx=\"0\" posy=\"10\" posz=\"0\"/>\n";
        return s + "</lights>\n<group><models><model file=\"box_1_1.3d\"/></models></group>\n" +
               "</world>\n";
    };
    write_text(d + "/past.xml", scene(9));
    expect_refused(d + "/past.xml", d + "/past.xml:11",
                   "light 9 is more than the 8 lights orreryc allows");
    write_text(d + "/at.xml", scene(8));
    expect_accepted(d + "/at.xml");
}

TEST(Limits, WindowSize) {
    const std::string d = dir_for("window");
    const std::string model = "<group><models><model file=\"box_1_1.3d\"/></models></group>\n";
    write_text(d + "/past.xml",
               "<world>\n<window width=\"16385\" height=\"10\"/>\n" + model + "</world>\n");
    expect_refused(d + "/past.xml", d + "/past.xml:2",
                   "<window> width 16385 is more than the 16384 pixels orreryc allows");
    write_text(d + "/at.xml",
               "<world>\n<window width=\"16384\" height=\"16384\"/>\n" + model + "</world>\n");
    expect_accepted(d + "/at.xml");
}

} // namespace
} // namespace orrery
