// The course's phase 3 animation (test_3_1): a teapot on a 10 s Catmull-Rom loop through four
// points, inside a group spinning about Y every 3 s. At t = 0, T/4 and T/2 the teapot must be at
// the loop's control points (turned by the spin), on screen where the camera puts them, and
// the whole motion must repeat every 30 s (both periods at once). Skips without ../shared.
#include "render_helpers.h"
#include "test_util.h"

#include "anim/node_animator.h"
#include "blob/blob.h"
#include "compile.h"
#include "headless/headless.h"
#include "view/camera.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace orrery {
namespace {

const std::string kScene =
    std::string(ORRERY_SHARED_DIR) + "/uminho/2022-23/test_files_phase_3/test_3_1.xml";

// The scene's own numbers: <rotate time="3"> about Y around <translate time="10"> through
// (0,0,4), (4,0,0), (0,0,-4), (-4,10,0).
constexpr double kSpinPeriod = 3.0, kCurvePeriod = 10.0;
const glm::vec3 kPoints[] = {{0, 0, 4}, {4, 0, 0}, {0, 0, -4}, {-4, 10, 0}};

glm::vec3 expected_position(double time, int point) {
    const float angle = static_cast<float>(2.0 * M_PI * std::fmod(time / kSpinPeriod, 1.0));
    return glm::vec3(glm::rotate(glm::mat4(1.0f), angle, glm::vec3(0, 1, 0)) *
                     glm::vec4(kPoints[point], 1.0f));
}

class CourseAnimation : public ::testing::Test {
  protected:
    void SetUp() override {
        if (!std::filesystem::exists(kScene)) GTEST_SKIP() << "no course material at " << kScene;
        Diagnostics diagnostics;
        const CompileResult result = compile_scene(kScene, diagnostics);
        ASSERT_FALSE(result.blob.empty()) << diagnostics.to_string();
        path_ = test::tmp_path("course_animation_3_1.orb");
        std::ofstream(path_, std::ios::binary)
            .write(reinterpret_cast<const char*>(result.blob.data()),
                   static_cast<std::streamsize>(result.blob.size()));
        Result<Blob> blob = load_blob(path_);
        ASSERT_TRUE(blob) << blob.error().what;
        blob_ = std::make_unique<Blob>(std::move(*blob));
        ASSERT_EQ(blob_->scene->draws()->size(), 1u);
        teapot_ = blob_->scene->draws()->Get(0)->node();
    }

    glm::vec3 teapot_origin(NodeAnimator& animator, double time) const {
        animator.evaluate(time);
        return glm::vec3(animator.worlds()[teapot_] * glm::vec4(0, 0, 0, 1));
    }

    glm::vec2 to_pixel(const glm::vec3& p) const {
        const fb::Camera& camera = *blob_->scene->camera();
        const glm::vec3 w =
            glm::project(p, view_matrix(scene_camera_pose(camera)),
                         projection_matrix(camera, 512, 512), glm::vec4(0, 0, 512, 512));
        return {w.x, 512.0f - w.y}; // image rows run top-down
    }

    std::string path_;
    std::unique_ptr<Blob> blob_;
    uint32_t teapot_ = 0;
};

TEST_F(CourseAnimation, TeapotIsAtTheCurvePointsAtZeroQuarterAndHalf) {
    NodeAnimator animator(*blob_->scene);
    for (int k = 0; k < 3; ++k) {
        const double time = k * kCurvePeriod / 4;
        const glm::vec3 got = teapot_origin(animator, time), want = expected_position(time, k);
        EXPECT_LT(glm::length(got - want), 1e-4f) << "t = " << time;
        // On screen within a pixel of where the camera puts the control point.
        EXPECT_LT(glm::length(to_pixel(got) - to_pixel(want)), 1.0f) << "t = " << time;
    }
}

TEST_F(CourseAnimation, MotionRepeatsEveryThirtySeconds) {
    NodeAnimator animator(*blob_->scene);
    for (double time : {0.0, 1.3, 7.7, 22.1}) {
        animator.evaluate(time);
        const glm::mat4 a = animator.worlds()[teapot_];
        animator.evaluate(time + 30.0);
        const glm::mat4 b = animator.worlds()[teapot_];
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r)
                EXPECT_NEAR(a[c][r], b[c][r], 1e-3f) << "t = " << time;
    }
    // And not before: a quarter of the spin later the teapot has moved.
    animator.evaluate(0.75);
    const glm::vec3 later = glm::vec3(animator.worlds()[teapot_][3]);
    EXPECT_GT(glm::length(later - kPoints[0]), 0.5f);
}

TEST_F(CourseAnimation, RenderedTeapotSitsOnTheProjectedPoint) {
    Result<std::unique_ptr<HeadlessContext>> context = test::make_test_context();
    ASSERT_TRUE(context) << context.error().what;
    for (int k = 0; k < 3; ++k) {
        const double time = k * kCurvePeriod / 4;
        RenderRequest request;
        request.time = time;
        Result<RenderResult> frame = render_image(blob_->view, request);
        ASSERT_TRUE(frame) << frame.error().what;
        const glm::vec2 centre = to_pixel(expected_position(time, k));
        int near = 0, far = 0;
        for (int y = 0; y < frame->image.height; ++y)
            for (int x = 0; x < frame->image.width; ++x) {
                if (frame->image.pixel(x, y)[0] < 128) continue;
                const float d = glm::length(glm::vec2(x, y) - centre);
                (d < 60.0f ? near : far)++;
            }
        // The teapot (half size, about 3 units across at 23 units away, some 60 px) is drawn there,
        // and nothing else is drawn at all.
        EXPECT_GT(near, 50) << "t = " << time << ": no teapot near (" << centre.x << ", "
                            << centre.y << ")";
        EXPECT_EQ(far, 0) << "t = " << time;
    }
    test::expect_no_gl_errors(**context);
}

} // namespace
} // namespace orrery
