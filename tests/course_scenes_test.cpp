// The course's own phase 1 and 2 test scenes, through the real binaries (orreryc, then
// `orrery render --axes`), scored against the course's reference screenshots.
//
// The references are window captures: a title bar and a frame around the 512×512 client
// area. The score is a line-pixel F1 within 2 px between the reference's white pixels and
// ours; the axes are coloured, so they count in neither.
#include "cook/cook.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace orrery {
namespace {

namespace fs = std::filesystem;
using test::bin_path;
using test::run;
using test::sh_quote;
using test::tmp_path;

const std::string kCourseDir = std::string(ORRERY_SHARED_DIR) + "/uminho/2022-23";
constexpr int kClientSize = 512; // every phase 1 and 2 scene asks for a 512×512 window
constexpr int kTolerance = 2;    // px, Chebyshev
constexpr double kMinimumF1 = 0.9;

// The scenes this test scores; CourseScenes.EveryPhase1And2SceneIsScored keeps it complete.
const char* const kScenes[] = {
    "test_files_phase_1/test_1_1", "test_files_phase_1/test_1_2", "test_files_phase_1/test_1_3",
    "test_files_phase_1/test_1_4", "test_files_phase_1/test_1_5", "test_files_phase_2/test_2_1",
    "test_files_phase_2/test_2_2", "test_files_phase_2/test_2_3", "test_files_phase_2/test_2_4",
};

struct Rgba {
    int width = 0, height = 0;
    std::vector<uint8_t> pixels; // 4 bytes each, top row first
    const uint8_t* at(int x, int y) const { return &pixels[(size_t(y) * width + x) * 4]; }
};

bool decode_png(const std::string& path, Rgba& out, std::string& error) {
    const std::string bytes = test::read_text(path);
    Result<MipLevel> image =
        decode_image(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
    if (!image) {
        error = "cannot decode " + path + ": " + image.error().what;
        return false;
    }
    out.width = int(image->width);
    out.height = int(image->height);
    out.pixels = std::move(image->rgba);
    return true;
}

// A line pixel: what the course's white wireframe looks like, antialiasing and capture
// compression included.
bool is_white(const uint8_t* p) {
    return p[0] > 90 && p[1] > 90 && p[2] > 90;
}

// The light, nearly grey colour of the window's title bar.
bool is_frame_light(const uint8_t* p) {
    const int lo = std::min({p[0], p[1], p[2]}), hi = std::max({p[0], p[1], p[2]});
    return lo >= 200 && hi - lo <= 16;
}

// The window's one-pixel side border: grey, of whatever shade (it is translucent, the desktop
// shows through it), where the client area is black with white lines and coloured axes.
bool is_frame_border(const uint8_t* p) {
    const int lo = std::min({p[0], p[1], p[2]}), hi = std::max({p[0], p[1], p[2]});
    return lo >= 24 && hi - lo <= 24;
}

struct Rect {
    int x = 0, y = 0, width = 0, height = 0;
};

// Where the client area lies in a window capture. A full capture (514×544) has it at (1, 31);
// a few are cropped by a pixel or more on some side, so the edges are found: the client
// starts below the last row of the title bar (a row that is almost all the light frame
// colour) and right of the border column (when the capture still has it: a column that is
// mostly grey), and runs until the next border column or the client size, whichever comes
// first.
Rect find_client_area(const Rgba& image) {
    if (image.width == 514 && image.height == 544) return {1, 31, kClientSize, kClientSize};
    Rect r;
    const int search_rows = std::min(image.height, 64);
    for (int y = 0; y < search_rows; ++y) {
        int light = 0;
        for (int x = 0; x < image.width; ++x)
            light += is_frame_light(image.at(x, y));
        if (light * 10 > image.width * 9) r.y = y + 1;
    }
    r.height = std::min(kClientSize, image.height - r.y);
    auto border_column = [&](int x) {
        int border = 0;
        for (int y = r.y; y < r.y + r.height; ++y)
            border += is_frame_border(image.at(x, y));
        return border * 2 > r.height;
    };
    r.x = border_column(0) ? 1 : 0;
    r.width = 0;
    while (r.width < kClientSize && r.x + r.width < image.width && !border_column(r.x + r.width))
        ++r.width;
    return r;
}

struct Score {
    int reference_white = 0, our_white = 0;
    double precision = 0, recall = 0, f1 = 0;
};

// Line-pixel F1 over the client area: precision is the share of our white pixels within
// kTolerance of a reference white pixel, recall the share of the reference's within
// kTolerance of ours.
Score score(const Rgba& reference, const Rect& client, const Rgba& ours) {
    const int width = std::min(client.width, ours.width);
    const int height = std::min(client.height, ours.height);
    std::vector<uint8_t> ref(size_t(width) * height), our(size_t(width) * height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            ref[size_t(y) * width + x] = is_white(reference.at(client.x + x, client.y + y));
            our[size_t(y) * width + x] = is_white(ours.at(x, y));
        }
    auto near_any = [&](const std::vector<uint8_t>& mask, int x, int y) {
        for (int dy = -kTolerance; dy <= kTolerance; ++dy)
            for (int dx = -kTolerance; dx <= kTolerance; ++dx) {
                const int u = x + dx, v = y + dy;
                if (u >= 0 && v >= 0 && u < width && v < height && mask[size_t(v) * width + u])
                    return true;
            }
        return false;
    };
    Score s;
    int matched_ours = 0, matched_reference = 0;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            if (our[size_t(y) * width + x]) {
                ++s.our_white;
                matched_ours += near_any(ref, x, y);
            }
            if (ref[size_t(y) * width + x]) {
                ++s.reference_white;
                matched_reference += near_any(our, x, y);
            }
        }
    s.precision = s.our_white ? double(matched_ours) / s.our_white : 0.0;
    s.recall = s.reference_white ? double(matched_reference) / s.reference_white : 0.0;
    s.f1 = s.precision + s.recall > 0 ? 2 * s.precision * s.recall / (s.precision + s.recall) : 0.0;
    return s;
}

bool course_material_present() {
    return fs::is_directory(kCourseDir);
}

class CourseScene : public ::testing::TestWithParam<const char*> {};

TEST_P(CourseScene, CompilesRendersAndMatchesTheReference) {
    if (!course_material_present())
        GTEST_SKIP() << "the course material is not here (" << kCourseDir << ")";
    const std::string scene = kCourseDir + "/" + GetParam();
    const std::string stem = fs::path(scene).filename().string();
    const std::string blob = tmp_path("course_" + stem + ".orb");
    const std::string image = tmp_path("course_" + stem + ".png");
    fs::remove(blob);
    fs::remove(image);
    ASSERT_TRUE(fs::is_regular_file(scene + ".xml")) << scene << ".xml";

    const test::CommandResult compiled = run(sh_quote(bin_path("orreryc")) + " " +
                                             sh_quote(scene + ".xml") + " -o " + sh_quote(blob));
    ASSERT_EQ(compiled.status, 0) << "orreryc failed:\n" << compiled.output;
    ASSERT_TRUE(fs::is_regular_file(blob)) << "orreryc wrote no blob";
    ASSERT_GT(fs::file_size(blob), 0u);

    const test::CommandResult rendered = run(sh_quote(bin_path("orrery")) + " render " +
                                             sh_quote(blob) + " -o " + sh_quote(image) + " --axes");
    ASSERT_EQ(rendered.status, 0) << "orrery render failed:\n" << rendered.output;
    ASSERT_TRUE(fs::is_regular_file(image)) << "orrery render wrote no PNG";

    std::string error;
    Rgba ours, reference;
    ASSERT_TRUE(decode_png(image, ours, error)) << error;
    EXPECT_EQ(ours.width, kClientSize) << "the scene's <window> size";
    EXPECT_EQ(ours.height, kClientSize);
    ASSERT_TRUE(decode_png(scene + ".png", reference, error)) << error;

    const Rect client = find_client_area(reference);
    ASSERT_GE(client.width, kClientSize - 4) << "client area not found in the reference";
    ASSERT_GE(client.height, kClientSize - 4) << "client area not found in the reference";
    ASSERT_LE(client.x + client.width, reference.width);
    ASSERT_LE(client.y + client.height, reference.height);

    const Score s = score(reference, client, ours);
    std::ostringstream line;
    line << std::fixed << std::setprecision(4) << stem << ": F1 " << s.f1 << " (precision "
         << s.precision << ", recall " << s.recall << "; white pixels: ours " << s.our_white
         << ", reference " << s.reference_white << "; reference client area at (" << client.x
         << ", " << client.y << ") " << client.width << "x" << client.height << ")";
    std::cout << line.str() << std::endl;
    RecordProperty("f1", std::to_string(s.f1));
    RecordProperty("precision", std::to_string(s.precision));
    RecordProperty("recall", std::to_string(s.recall));

    EXPECT_GT(s.reference_white, 500) << "the reference shows a wireframe";
    EXPECT_GT(s.our_white, 500) << "our render shows a wireframe";
    EXPECT_GE(s.f1, kMinimumF1) << line.str() << "\nours: " << image;
}

INSTANTIATE_TEST_SUITE_P(Phase1And2, CourseScene, ::testing::ValuesIn(kScenes),
                         [](const ::testing::TestParamInfo<const char*>& param) {
                             return fs::path(param.param).filename().string();
                         });

// Every test scene of phases 1 and 2 is in kScenes, and every entry of kScenes exists.
TEST(CourseScenes, EveryPhase1And2SceneIsScored) {
    if (!course_material_present())
        GTEST_SKIP() << "the course material is not here (" << kCourseDir << ")";
    std::set<std::string> listed(std::begin(kScenes), std::end(kScenes)), found;
    for (const char* phase : {"test_files_phase_1", "test_files_phase_2"}) {
        const fs::path dir = fs::path(kCourseDir) / phase;
        ASSERT_TRUE(fs::is_directory(dir)) << dir;
        for (const fs::directory_entry& e : fs::directory_iterator(dir))
            if (e.path().extension() == ".xml")
                found.insert(std::string(phase) + "/" + e.path().stem().string());
    }
    EXPECT_EQ(listed, found);
    for (const std::string& s : found)
        EXPECT_TRUE(fs::is_regular_file(kCourseDir + "/" + s + ".png")) << "no reference for " << s;
}

} // namespace
} // namespace orrery
