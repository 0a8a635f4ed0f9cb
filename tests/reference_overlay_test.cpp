// `orrery render --reference --overlay`, the program itself: the overlay's pixels in each mode,
// the conformance score it prints, and the messages for a reference it cannot use.
#include "cook/cook.h"
#include "render_helpers.h"
#include "test_util.h"

#include <gtest/gtest.h>
#include <stb_image_write.h>

#include <cstdlib>
#include <optional>
#include <string>

namespace orrery {
namespace {

using test::run;
using test::sh_quote;

// 96×80, lit when `lit`, else drawn as the course's wireframe.
std::string scene(bool lit) {
    return std::string(R"(<world>
    <window width="96" height="80" />
    <camera>
        <position x="3" y="2" z="4" /><lookAt x="0" y="0" z="0" /><up x="0" y="1" z="0" />
        <projection fov="60" near="1" far="100" />
    </camera>
    )") + (lit ? R"(<lights><light type="point" posx="3" posy="5" posz="2" /></lights>)" : "") +
           R"(
    <group><models><model file="sphere_1_16_16.3d" /></models></group>
</world>
)";
}

std::string path(const std::string& name) {
    return test::tmp_path("reference_overlay_" + name);
}

test::CommandResult render(const std::string& orb, const std::string& png,
                           const std::string& options = "") {
    return run(sh_quote(test::bin_path("orrery")) + " render " + sh_quote(orb) + " -o " +
               sh_quote(png) + " " + options);
}

// The scene rendered plainly to <name>.png; its blob is <name>.orb.
std::string rendered(const std::string& name, bool lit) {
    if (!test::compile_to_blob("reference_overlay_" + name, name, scene(lit))) return "";
    const test::CommandResult r = render(path(name + ".orb"), path(name + ".png"));
    EXPECT_EQ(r.status, 0) << r.output;
    return path(name + ".png");
}

MipLevel pixels(const std::string& png) {
    Result<MipLevel> image = decode_image_file(png);
    EXPECT_TRUE(image) << png;
    return image ? *image : MipLevel{};
}

void write_black(const std::string& png, int width, int height) {
    std::vector<uint8_t> opaque(size_t(width) * height * 4, 0);
    for (size_t i = 3; i < opaque.size(); i += 4)
        opaque[i] = 255;
    ASSERT_TRUE(stbi_write_png(png.c_str(), width, height, 4, opaque.data(), width * 4));
}

TEST(ReferenceOverlay, AFrameMinusItselfIsBlackAndScoresOne) {
    const std::string frame = rendered("lit", true);
    ASSERT_FALSE(frame.empty());
    const test::CommandResult r =
        render(path("lit.orb"), path("lit_difference.png"),
               "--reference " + sh_quote(frame) + " --overlay difference");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(test::contains(r.output, "block score 1.0000")) << r.output;
    const MipLevel diff = pixels(path("lit_difference.png"));
    ASSERT_EQ(diff.width, 96u);
    size_t lit_pixels = 0;
    for (size_t i = 0; i < diff.rgba.size(); i += 4) {
        EXPECT_EQ(diff.rgba[i] | diff.rgba[i + 1] | diff.rgba[i + 2], 0) << "pixel " << i / 4;
        if (diff.rgba[i] | diff.rgba[i + 1] | diff.rgba[i + 2]) break;
    }
    // The frame itself is not black: a difference of two black frames would prove nothing.
    const MipLevel plain = pixels(frame);
    for (size_t i = 0; i < plain.rgba.size(); i += 4)
        lit_pixels += plain.rgba[i] + plain.rgba[i + 1] + plain.rgba[i + 2] > 30;
    EXPECT_GT(lit_pixels, 200u);
}

TEST(ReferenceOverlay, AWireframeFrameAgainstItselfHasALineF1OfOne) {
    const std::string frame = rendered("wire", false);
    ASSERT_FALSE(frame.empty());
    const test::CommandResult r =
        render(path("wire.orb"), path("wire_blend.png"), "--reference " + sh_quote(frame));
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(test::contains(r.output, "line F1 1.0000")) << r.output;
}

TEST(ReferenceOverlay, BlendWithBlackHalvesTheFrameAndFlickerShowsTheReference) {
    const std::string frame = rendered("half", true);
    ASSERT_FALSE(frame.empty());
    write_black(path("black.png"), 96, 80);
    const std::string reference = "--reference " + sh_quote(path("black.png"));
    test::CommandResult r =
        render(path("half.orb"), path("half_blend.png"), reference + " --overlay blend");
    ASSERT_EQ(r.status, 0) << r.output;
    const MipLevel plain = pixels(frame), blend = pixels(path("half_blend.png"));
    ASSERT_EQ(plain.rgba.size(), blend.rgba.size());
    for (size_t i = 0; i < plain.rgba.size(); ++i) {
        if (i % 4 == 3) continue;
        ASSERT_LE(std::abs(int(blend.rgba[i]) - int(plain.rgba[i]) / 2), 1) << "byte " << i;
    }
    // --overlay-opacity weighs the reference: a quarter of black leaves three quarters.
    r = render(path("half.orb"), path("half_quarter.png"),
               reference + " --overlay blend --overlay-opacity 0.25");
    ASSERT_EQ(r.status, 0) << r.output;
    const MipLevel quarter = pixels(path("half_quarter.png"));
    ASSERT_EQ(plain.rgba.size(), quarter.rgba.size());
    for (size_t i = 0; i < plain.rgba.size(); ++i) {
        if (i % 4 == 3) continue;
        ASSERT_LE(std::abs(int(quarter.rgba[i]) - int(plain.rgba[i]) * 3 / 4), 1) << "byte " << i;
    }
    r = render(path("half.orb"), path("half_flicker.png"), reference + " --overlay flicker");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(pixels(path("half_flicker.png")).rgba, pixels(path("black.png")).rgba);
}

TEST(ReferenceOverlay, AReferenceOfTheWrongSizeOrNoneIsAnError) {
    ASSERT_FALSE(rendered("bad", true).empty());
    write_black(path("small.png"), 50, 40);
    test::CommandResult r =
        render(path("bad.orb"), path("bad_out.png"), "--reference " + sh_quote(path("small.png")));
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_TRUE(test::contains(r.output, "small.png: error: the reference is 50x40 (its client "
                                         "area), the frame 96x80"))
        << r.output;
    test::write_text(path("not_a.png"), "not a PNG");
    r = render(path("bad.orb"), path("bad_out.png"), "--reference " + sh_quote(path("not_a.png")));
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_TRUE(test::contains(r.output, "not_a.png: error: cannot read the reference"))
        << r.output;
    r = render(path("bad.orb"), path("bad_out.png"), "--reference " + sh_quote(path("none.png")));
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_TRUE(test::contains(r.output, "none.png: error: cannot read the reference")) << r.output;
    // The overlay's options need a reference; an opacity is between 0 and 1.
    r = render(path("bad.orb"), path("bad_out.png"), "--overlay difference");
    EXPECT_EQ(r.status, 2) << r.output;
    r = render(path("bad.orb"), path("bad_out.png"),
               "--reference " + sh_quote(path("small.png")) + " --overlay-opacity 1.5");
    EXPECT_EQ(r.status, 2) << r.output;
}

} // namespace
} // namespace orrery
