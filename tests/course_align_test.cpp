// align="course" and orreryc --align course: the frame the course's engines carry from frame
// to frame, baked at compile time. Checked against a direct, step-by-step run of the course's
// method (Z = normalize(X × Y_prev), Y = normalize(Z × X), Y_prev = (0, 1, 0) at first, one
// step per 1/60 s from t = 0); align="true" blobs must stay as they were, byte for byte.
#include "render_helpers.h"
#include "test_util.h"

#include "anim/node_animator.h"
#include "animation.h"
#include "blob/blob.h"
#include "compile.h"
#include "course_align.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

namespace orrery {
namespace {

// test_3_1's curve: it climbs to y = 10 at its last point, so the carried frame turns.
const glm::vec3 kPoints[] = {{0, 0, 4}, {4, 0, 0}, {0, 0, -4}, {-4, 10, 0}};
constexpr double kPeriod = 10.0;

std::string scene_text(const char* align) {
    return std::string("<world><camera><position x=\"10\" y=\"20\" z=\"8\"/><lookAt x=\"0\" "
                       "y=\"0\" z=\"0\"/></camera><group><transform><translate time=\"10\" "
                       "align=\"") +
           align +
           "\"><point x=\"0\" y=\"0\" z=\"4\"/><point x=\"4\" y=\"0\" z=\"0\"/><point x=\"0\" "
           "y=\"0\" z=\"-4\"/><point x=\"-4\" y=\"10\" z=\"0\"/></translate></transform>"
           "<models><model file=\"box_1_1.3d\"/></models></group></world>";
}

std::vector<uint8_t> compile_text(const std::string& name, const std::string& text,
                                  bool course_align = false) {
    const std::string path = test::tmp_path(name);
    test::write_text(path, text);
    CompileOptions options;
    options.course_align = course_align;
    return test::compile_bytes(path, options);
}

glm::vec3 unit_tangent(double time) {
    const double s = anim::loop_fraction(time, kPeriod);
    return glm::normalize(anim::catmull_rom_loop(kPoints, 4, s).tangent);
}

// The course's engine, run frame by frame: the frame it draws at `time`, having drawn one
// frame every 1/60 s since t = 0 (Y is carried from the last of them).
glm::mat3 course_frame(double time) {
    glm::vec3 up(0, 1, 0);
    const long frames = static_cast<long>(std::floor(time * 60.0 + 1e-9));
    for (long k = 0; k <= frames; ++k) {
        const glm::vec3 x = unit_tangent(static_cast<double>(k) / 60.0);
        up = glm::normalize(glm::cross(glm::normalize(glm::cross(x, up)), x));
    }
    const glm::vec3 x = unit_tangent(time);
    const glm::vec3 z = glm::normalize(glm::cross(x, up));
    return glm::mat3(x, glm::normalize(glm::cross(z, x)), z);
}

float frame_difference(const glm::mat4& m, const glm::mat3& want) {
    float worst = 0.0f;
    for (int c = 0; c < 3; ++c)
        worst = std::max(worst, glm::length(glm::vec3(m[c]) - want[c]));
    return worst;
}

TEST(CourseAlign, BakedFrameIsTheCourseMethodRunFrameByFrame) {
    const std::vector<uint8_t> bytes = compile_text("course_align.xml", scene_text("course"));
    const Result<BlobView> view = view_blob(bytes.data(), bytes.size());
    ASSERT_TRUE(view) << view.error().what;
    ASSERT_TRUE(view->scene->course_frames());
    ASSERT_EQ(view->scene->course_frames()->size(), 1u);
    EXPECT_EQ(view->scene->course_frames()->Get(0)->count(), 601u); // 10 s at 60 Hz, and Y_N
    NodeAnimator animator(*view->scene);
    // On steps, between steps, at the loop's seams, and in the second and third loops.
    for (double time : {0.0, 1.0 / 60, 37.0 / 60, 2.5, 4.99, 7.3 + 0.4 / 60, 9.99, 10.0,
                        10.0 + 1.0 / 60, 13.7, 26.84, 29.99}) {
        animator.evaluate(time);
        const glm::mat4& world = animator.worlds().back();
        // The first loop is the baked steps themselves; later ones turn them by whole loops,
        // which a frame-by-frame run matches to within its rounding.
        const float tolerance = time < kPeriod ? 1e-4f : 2e-3f;
        EXPECT_LT(frame_difference(world, course_frame(time)), tolerance) << "t = " << time;
        const glm::vec3 at =
            anim::catmull_rom_loop(kPoints, 4, anim::loop_fraction(time, kPeriod)).position;
        EXPECT_LT(glm::length(glm::vec3(world[3]) - at), 1e-4f) << "t = " << time;
    }
}

TEST(CourseAlign, CarriedFrameDiffersFromTheTimeFrameOnThisCurve) {
    // What the option is for: on a climbing curve the two frames part after the first step.
    const std::vector<uint8_t> course = compile_text("course_differs.xml", scene_text("course"));
    const std::vector<uint8_t> timed = compile_text("time_differs.xml", scene_text("true"));
    const Result<BlobView> a = view_blob(course.data(), course.size());
    const Result<BlobView> b = view_blob(timed.data(), timed.size());
    ASSERT_TRUE(a && b);
    NodeAnimator ca(*a->scene), cb(*b->scene);
    ca.evaluate(8.0);
    cb.evaluate(8.0);
    glm::mat3 timed_frame(cb.worlds().back());
    EXPECT_GT(frame_difference(ca.worlds().back(), timed_frame), 0.05f);
    ca.evaluate(0.0);
    cb.evaluate(0.0);
    EXPECT_LT(frame_difference(ca.worlds().back(), glm::mat3(cb.worlds().back())), 1e-5f);
}

TEST(CourseAlign, OrrerycOptionBakesTheSameTablesAsTheAttribute) {
    const std::vector<uint8_t> by_attribute = compile_text("course_same.xml", scene_text("course"));
    const std::vector<uint8_t> by_option =
        compile_text("course_same.xml", scene_text("true"), /*course_align=*/true);
    const Result<BlobView> a = view_blob(by_attribute.data(), by_attribute.size());
    const Result<BlobView> b = view_blob(by_option.data(), by_option.size());
    ASSERT_TRUE(a && b);
    ASSERT_TRUE(a->scene->course_up() && b->scene->course_up());
    ASSERT_EQ(a->scene->course_up()->size(), b->scene->course_up()->size());
    EXPECT_EQ(std::memcmp(a->scene->course_up()->data(), b->scene->course_up()->data(),
                          a->scene->course_up()->size() * sizeof(fb::Vec3)),
              0);
}

// A blob without the course's tables must be what the writer made before they existed: the
// Scene's vtable ends before their slots (FlatBuffers writes no slot for an absent field),
// and the same XML compiles to the same bytes with the option on when nothing is aligned.
TEST(CourseAlign, AlignTrueBlobsKeepTheirBytes) {
    const std::vector<uint8_t> timed = compile_text("align_true.xml", scene_text("true"));
    const Result<BlobView> view = view_blob(timed.data(), timed.size());
    ASSERT_TRUE(view);
    EXPECT_FALSE(view->scene->course_frames());
    EXPECT_FALSE(view->scene->course_up());
    // A table starts with the signed offset back to its vtable, whose first field is its size.
    const auto* table = reinterpret_cast<const uint8_t*>(view->scene);
    const uint8_t* vtable = table - flatbuffers::ReadScalar<flatbuffers::soffset_t>(table);
    const auto vtable_bytes = flatbuffers::ReadScalar<flatbuffers::voffset_t>(vtable);
    EXPECT_LE(vtable_bytes, fb::Scene::VT_COURSE_FRAMES);

    EXPECT_EQ(compile_text("align_true.xml", scene_text("true")), timed);
    const std::vector<uint8_t> unaligned = compile_text("align_false.xml", scene_text("false"));
    EXPECT_EQ(compile_text("align_false.xml", scene_text("false"), /*course_align=*/true),
              unaligned);
}

TEST(CourseAlign, VerifierRejectsAnUpVectorThatIsNotUnitLength) {
    std::vector<uint8_t> bytes = compile_text("course_bad.xml", scene_text("course"));
    const Result<BlobView> view = view_blob(bytes.data(), bytes.size());
    ASSERT_TRUE(view);
    const size_t at = static_cast<size_t>(
        reinterpret_cast<const uint8_t*>(view->scene->course_up()->Get(5)) - bytes.data());
    const float two = 2.0f;
    std::memcpy(&bytes[at], &two, sizeof two);
    const Result<BlobView> bad = view_blob(bytes.data(), bytes.size());
    ASSERT_FALSE(bad);
    EXPECT_TRUE(test::contains(bad.error().what, "course frame table 0")) << bad.error().what;
}

TEST(CourseAlign, AnUnknownAlignValueNamesTheThreeItTakes) {
    const std::string path = test::tmp_path("course_align_bad_value.xml");
    test::write_text(path, scene_text("sideways"));
    Diagnostics diagnostics;
    CompileResult result = compile_scene(path, diagnostics);
    EXPECT_TRUE(result.blob.empty());
    EXPECT_TRUE(test::contains(diagnostics.to_string(),
                               "<translate> attribute 'align' must be true, false or course, "
                               "not 'sideways'"))
        << diagnostics.to_string();
    for (const char* fine : {"TRUE", "no", "Course"}) {
        test::write_text(path, scene_text(fine));
        Diagnostics ok;
        EXPECT_FALSE(compile_scene(path, ok).blob.empty()) << fine << ": " << ok.to_string();
    }
}

TEST(CourseAlign, StepsAreSixtyASecondRoundedToWholeLoops) {
    EXPECT_EQ(anim::course_align_steps(10.0), 600u);
    EXPECT_EQ(anim::course_align_steps(0.01), 1u);
    EXPECT_EQ(anim::course_align_steps(2.505), 150u);
}

} // namespace
} // namespace orrery
