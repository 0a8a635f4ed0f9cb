// The conformance tool's time search: an animated reference was captured at a time nobody
// wrote down, so the tool looks for the time in one period of the scene that fits it best.
// A synthetic scene rendered at a known time must be found at that time; test_3_1, compiled
// with the course's align, must fit its screenshot with a geometry F1 of at least 0.9 (skipped
// without ../shared).
#include "render_helpers.h"
#include "test_util.h"

#include "blob/blob.h"
#include "compile.h"
#include "conformance.h"
#include "headless/headless.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

namespace orrery::conformance {
namespace {

std::vector<uint8_t> compile_file(const std::string& path, bool course_align) {
    CompileOptions options;
    options.course_align = course_align;
    return test::compile_bytes(path, options);
}

// As the tool renders a test: the axes and the curves drawn.
RenderRequest tool_request() {
    RenderRequest request;
    request.axes = true;
    request.paths = true;
    return request;
}

class TimeSearchTest : public ::testing::Test {
  protected:
    void SetUp() override {
        auto made = HeadlessContext::create();
        if (!made) GTEST_SKIP() << "no headless GL context: " << made.error().what;
        context_ = std::move(*made);
    }
    std::unique_ptr<HeadlessContext> context_;
};

TEST(TimeSearch, FindsTheHighestPeakOfAFunction) {
    // A narrow true peak at 7.123 s, a broader lower one at 2 s, over a 10-s period.
    auto f = [](double t, int) {
        return 0.9 * std::exp(-std::pow((t - 7.123) / 0.03, 2)) +
               0.6 * std::exp(-std::pow((t - 2.0) / 0.5, 2));
    };
    const TimeFit fit = search_time(10.0, f);
    EXPECT_NEAR(fit.time, 7.123, 0.002);
    EXPECT_GT(fit.score, 0.89);
}

TEST(TimeSearch, ScenePeriodIsTheCommonMultipleOfItsOps) {
    const std::string path = test::tmp_path("time_period.xml");
    test::write_text(path, "<world><group><transform><rotate time=\"3\" x=\"0\" y=\"1\" z=\"0\"/>"
                           "<translate time=\"10\"><point x=\"0\" y=\"0\" z=\"4\"/><point x=\"4\" "
                           "y=\"0\" z=\"0\"/><point x=\"0\" y=\"0\" z=\"-4\"/><point x=\"-4\" "
                           "y=\"0\" z=\"0\"/></translate></transform><models><model "
                           "file=\"box_1_1.3d\"/></models></group></world>");
    const std::vector<uint8_t> bytes = compile_file(path, false);
    const Result<BlobView> view = view_blob(bytes.data(), bytes.size());
    ASSERT_TRUE(view) << view.error().what;
    EXPECT_DOUBLE_EQ(scene_period(*view->scene), 30.0);

    const std::string still = test::tmp_path("time_static.xml");
    test::write_text(still, "<world><group><models><model file=\"box_1_1.3d\"/></models>"
                            "</group></world>");
    const std::vector<uint8_t> static_bytes = compile_file(still, false);
    const Result<BlobView> static_view = view_blob(static_bytes.data(), static_bytes.size());
    ASSERT_TRUE(static_view);
    EXPECT_EQ(scene_period(*static_view->scene), 0.0);
    EXPECT_FALSE(fit_reference_time(TestKind::Wireframe, *static_view, tool_request(),
                                    Image{512, 512, std::vector<uint8_t>(512 * 512 * 4)}));
}

TEST_F(TimeSearchTest, FindsTheTimeASyntheticFrameWasRenderedAt) {
    // A box off the axis on a 4-s turn: every time in the period puts it somewhere else.
    const std::string path = test::tmp_path("time_search.xml");
    test::write_text(path,
                     "<world><window width=\"256\" height=\"256\"/><camera><position x=\"0\" "
                     "y=\"12\" z=\"12\"/><lookAt x=\"0\" y=\"0\" z=\"0\"/></camera><group>"
                     "<transform><rotate time=\"4\" x=\"0\" y=\"1\" z=\"0\"/><translate x=\"3\" "
                     "y=\"0\" z=\"0\"/></transform><models><model file=\"box_2_1.3d\"/>"
                     "</models></group></world>");
    const std::vector<uint8_t> bytes = compile_file(path, false);
    const Result<BlobView> view = view_blob(bytes.data(), bytes.size());
    ASSERT_TRUE(view) << view.error().what;
    RenderRequest request = tool_request();
    request.time = 1.3;
    const Result<RenderResult> reference = render_image(*view, request);
    ASSERT_TRUE(reference) << reference.error().what;

    const std::optional<double> time =
        fit_reference_time(TestKind::Wireframe, *view, tool_request(), reference->image);
    ASSERT_TRUE(time);
    EXPECT_NEAR(*time, 1.3, 0.01);
}

TEST_F(TimeSearchTest, Test31FitsItsScreenshotWithTheCourseAlign) {
    const std::string xml =
        std::string(ORRERY_SHARED_DIR) + "/uminho/2022-23/test_files_phase_3/test_3_1.xml";
    if (!std::filesystem::exists(xml)) GTEST_SKIP() << "no course material at " << xml;
    const std::vector<uint8_t> bytes = compile_file(xml, true);
    const Result<BlobView> view = view_blob(bytes.data(), bytes.size());
    ASSERT_TRUE(view) << view.error().what;
    const Result<Image> capture = read_image(find_reference(xml));
    ASSERT_TRUE(capture) << capture.error().what;
    const Image reference = crop(*capture, find_client_area(*capture));

    const std::optional<double> time =
        fit_reference_time(TestKind::Wireframe, *view, tool_request(), reference);
    ASSERT_TRUE(time);
    RenderRequest request = tool_request();
    request.time = *time;
    const Result<RenderResult> frame = render_image(*view, request);
    ASSERT_TRUE(frame) << frame.error().what;
    const double f1 = line_f1(make_mask(frame->image, PixelClass::Geometry),
                              make_mask(reference, PixelClass::Geometry))
                          .f1;
    EXPECT_GE(f1, 0.9) << "at t = " << *time;
}

} // namespace
} // namespace orrery::conformance
