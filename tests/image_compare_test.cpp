// orrery_conformance --compare: one image scored against another, through the library and
// through the binary the browser tests run.
#include "conformance.h"
#include "test_util.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <string>

namespace orrery::conformance {
namespace {

using test::bin_path;
using test::contains;
using test::run;
using test::sh_quote;
using test::tmp_path;

// Black with two white lines and an orange block: both a wireframe and a lit look.
Image drawing(int width, int height, int shift) {
    Image image;
    image.width = width;
    image.height = height;
    image.rgba.assign(size_t(width) * height * 4, 0);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            uint8_t* p = &image.rgba[(size_t(y) * width + x) * 4];
            p[3] = 255;
            const int sx = x - shift;
            const bool outline = (sx == 10 || sx == 50) && y >= 10 && y <= 50;
            const bool block = sx > 60 && sx < 90 && y > 20 && y < 40;
            if (outline) p[0] = p[1] = p[2] = 255;
            if (block) {
                p[0] = 180;
                p[1] = 120;
                p[2] = 40;
            }
        }
    }
    return image;
}

TEST(ImageCompare, IdenticalImagesScoreOne) {
    const Image a = drawing(100, 60, 0);
    const Result<Comparison> c = compare_images(a, a);
    ASSERT_TRUE(c) << c.error().what;
    EXPECT_EQ(c->width, 100);
    EXPECT_EQ(c->height, 60);
    EXPECT_DOUBLE_EQ(c->block.score, 1.0);
    EXPECT_DOUBLE_EQ(c->geometry.f1, 1.0);
    EXPECT_DOUBLE_EQ(c->silhouette.f1, 1.0);
}

TEST(ImageCompare, ShiftedDrawingScoresLower) {
    const Result<Comparison> c = compare_images(drawing(100, 60, 6), drawing(100, 60, 0));
    ASSERT_TRUE(c) << c.error().what;
    EXPECT_LT(c->block.score, 0.9);
    EXPECT_LT(c->geometry.f1, 0.5);
}

TEST(ImageCompare, DifferentSizesAreAnError) {
    const Result<Comparison> c = compare_images(drawing(100, 60, 0), drawing(100, 61, 0));
    ASSERT_FALSE(c);
    EXPECT_EQ(c.error().what, "the images differ in size: 100x60 against the reference's 100x61");
}

TEST(ImageCompare, JsonHoldsEveryScore) {
    const Result<Comparison> c = compare_images(drawing(100, 60, 6), drawing(100, 60, 0));
    ASSERT_TRUE(c);
    const nlohmann::json j = nlohmann::json::parse(comparison_json(*c));
    EXPECT_EQ(j["width"], 100);
    EXPECT_EQ(j["height"], 60);
    EXPECT_NEAR(j["block_score"].get<double>(), c->block.score, 1e-4);
    EXPECT_NEAR(j["block_error"].get<double>(), c->block.error, 1e-4);
    EXPECT_NEAR(j["geometry"]["f1"].get<double>(), c->geometry.f1, 1e-4);
    EXPECT_NEAR(j["silhouette"]["recall"].get<double>(), c->silhouette.recall, 1e-4);
}

// Each test writes its own images: ctest runs the tests of a suite in processes side by side,
// and write_png's temporary file beside the path would be shared.
class CompareCommand : public ::testing::Test {
  protected:
    void SetUp() override {
        const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
        ours_ = tmp_path("image_compare_" + test + "_ours.png");
        shifted_ = tmp_path("image_compare_" + test + "_shifted.png");
        taller_ = tmp_path("image_compare_" + test + "_taller.png");
        ASSERT_TRUE(write_png(ours_, drawing(100, 60, 0)));
        ASSERT_TRUE(write_png(shifted_, drawing(100, 60, 6)));
        ASSERT_TRUE(write_png(taller_, drawing(100, 61, 0)));
    }
    std::string compare(const std::string& a, const std::string& b, const std::string& extra) {
        return bin_path("orrery_conformance") + " --compare " + sh_quote(a) + " " + sh_quote(b) +
               extra;
    }
    std::string ours_, shifted_, taller_;
};

TEST_F(CompareCommand, PrintsJson) {
    const test::CommandResult same = run(compare(ours_, ours_, " --json"));
    ASSERT_EQ(same.status, 0) << same.output;
    const nlohmann::json j = nlohmann::json::parse(same.output);
    EXPECT_DOUBLE_EQ(j["block_score"].get<double>(), 1.0);
    EXPECT_DOUBLE_EQ(j["geometry"]["f1"].get<double>(), 1.0);

    const test::CommandResult moved = run(compare(shifted_, ours_, " --json"));
    ASSERT_EQ(moved.status, 0) << moved.output;
    EXPECT_LT(nlohmann::json::parse(moved.output)["block_score"].get<double>(), 0.9);
}

TEST_F(CompareCommand, PrintsTextWithoutJson) {
    const test::CommandResult r = run(compare(ours_, ours_, ""));
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(contains(r.output, "size 100x60\n")) << r.output;
    EXPECT_TRUE(contains(r.output, "block_score 1.0000\n")) << r.output;
    EXPECT_TRUE(contains(r.output, "geometry_f1 1.0000\n")) << r.output;
}

TEST_F(CompareCommand, ReportsBadInput) {
    const test::CommandResult sizes = run(compare(ours_, taller_, " --json"));
    EXPECT_EQ(sizes.status, 1);
    EXPECT_TRUE(contains(sizes.output, ours_ + ": error: the images differ in size: 100x60 "
                                               "against the reference's 100x61"))
        << sizes.output;

    const std::string missing = tmp_path("image_compare_missing.png");
    const test::CommandResult absent = run(compare(ours_, missing, ""));
    EXPECT_EQ(absent.status, 1);
    EXPECT_TRUE(contains(absent.output, missing + ": error: cannot open the image"))
        << absent.output;
}

TEST_F(CompareCommand, ReportsBadUsage) {
    EXPECT_EQ(run(bin_path("orrery_conformance")).status, 2);
    const test::CommandResult one = run(bin_path("orrery_conformance") + " --compare " + ours_);
    EXPECT_EQ(one.status, 2) << one.output;
    const test::CommandResult both = run(compare(ours_, ours_, " /tmp"));
    EXPECT_EQ(both.status, 2) << both.output;
}

} // namespace
} // namespace orrery::conformance
