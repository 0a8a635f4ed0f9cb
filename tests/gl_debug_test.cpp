// GL debug output (gl/gl_debug.h): the tests' headless context is a debug context whose errors
// fail the test that caused them (render_helpers.h), and `orrery render --debug-gl` prints the
// driver's messages. Here: that the check is on, that it catches an error made on purpose, and
// that a frame of a scene causes none.
#include "render_helpers.h"

#include <epoxy/gl.h>

#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <sstream>
#include <string>

namespace orrery {
namespace {

using test::contains;

class GlDebug : public test::HeadlessTest {
  protected:
    GlDebug() : HeadlessTest("gl_debug_") {}
};

TEST_F(GlDebug, TheTestContextReportsErrors) {
    GlDebugLog* log = context_->debug_log();
    ASSERT_NE(log, nullptr);
    ASSERT_TRUE(log->active()) << "no GL debug output on " << context_->renderer_name();
    glEnable(0xDEAD); // not a capability: GL_INVALID_ENUM
    const std::vector<GlDebugMessage> errors = log->take_errors();
    ASSERT_EQ(errors.size(), 1u);
    EXPECT_TRUE(errors[0].is_error());
    EXPECT_EQ(errors[0].source, uint32_t(GL_DEBUG_SOURCE_API));
    EXPECT_TRUE(contains(errors[0].describe(), "GL debug: error, high, api: "))
        << errors[0].describe();
    EXPECT_TRUE(log->take_errors().empty()); // taken
}

// What TearDown checks after every test that draws fails on an error.
TEST_F(GlDebug, AnErrorFailsTheTest) {
    EXPECT_NONFATAL_FAILURE(
        {
            glBindBuffer(GL_ARRAY_BUFFER, 123456); // never generated: GL_INVALID_OPERATION
            test::expect_no_gl_errors(*context_);
        },
        "GL debug: error");
    // Nothing left for TearDown.
}

TEST_F(GlDebug, AFrameCausesNone) {
    std::optional<Blob> blob = compile("frame", R"(<world>
<window width="64" height="64" />
<lights><light type="spot" posX="0" posY="4" posZ="0" dirX="0" dirY="-1" dirZ="0" cutoff="40" /></lights>
<group><models><model file="sphere_1_8_8.3d" /></models>
<group><transform><rotate time="3" x="0" y="1" z="0" /><translate time="4">
<point x="2" y="0" z="0" /><point x="0" y="0" z="2" /><point x="-2" y="0" z="0" />
<point x="0" y="0" z="-2" /></translate></transform>
<models><model file="box_1_1.3d" lines="true" /></models></group></group>
</world>
)");
    ASSERT_TRUE(blob);
    RenderRequest request;
    request.time = 1.0;
    request.axes = request.paths = request.normals = request.cull = true;
    ASSERT_TRUE(render_and_keep("frame", blob->view, request));
    test::expect_no_gl_errors(*context_);
}

// The context orrery render and view make by default has no debug output: it costs time.
TEST(GlDebugOff, ByDefault) {
    Result<std::unique_ptr<HeadlessContext>> context = HeadlessContext::create();
    ASSERT_TRUE(context) << context.error().what;
    EXPECT_EQ((*context)->debug_log(), nullptr);
    GLint flags = 0;
    glGetIntegerv(GL_CONTEXT_FLAGS, &flags);
    EXPECT_EQ(flags & GL_CONTEXT_FLAG_DEBUG_BIT, 0);
}

// With an echo, each message is written as it comes and none is kept.
TEST(GlDebugEcho, WritesEachMessage) {
    std::ostringstream echo;
    HeadlessOptions options;
    options.debug = true;
    options.debug_echo = &echo;
    Result<std::unique_ptr<HeadlessContext>> context = HeadlessContext::create(options);
    ASSERT_TRUE(context) << context.error().what;
    glEnable(0xDEAD);
    EXPECT_TRUE(contains(echo.str(), "GL debug: error, high, api: ")) << echo.str();
    EXPECT_TRUE((*context)->debug_log()->take_errors().empty());
}

TEST(GlDebugCli, RenderPrintsNothingForAGoodScene) {
    const std::string xml = test::tmp_path("gl_debug_cli.xml");
    test::write_text(xml, "<world><window width=\"32\" height=\"32\" /><group><models>"
                          "<model file=\"sphere_1_8_8.3d\" /></models></group></world>");
    const std::string blob = test::tmp_path("gl_debug_cli.orb");
    const test::CommandResult compiled =
        test::run(test::bin_path("orreryc") + " " + xml + " -o " + blob);
    ASSERT_EQ(compiled.status, 0) << compiled.output;
    const test::CommandResult rendered =
        test::run(test::bin_path("orrery") + " render --debug-gl " + blob + " -o " +
                  test::tmp_path("gl_debug_cli.png"));
    EXPECT_EQ(rendered.status, 0) << rendered.output;
    EXPECT_FALSE(contains(rendered.output, "GL debug: error")) << rendered.output;
}

} // namespace
} // namespace orrery
