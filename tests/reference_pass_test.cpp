// The viewer's reference overlay on the GPU (gl/reference_pass.h) against the CPU's
// (reference_overlay.h's overlay_image, what `orrery render --overlay` writes): the same bytes
// for every pair of levels in each mode, and a reference scaled to a frame of another size.
#include "gl/reference_pass.h"
#include "reference/reference_overlay.h"
#include "render_helpers.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <string>

namespace orrery {
namespace {

// 256 × 256 opaque pixels: the frame's red is x and green y, the reference's the other way
// round, so that between them every pair of levels (frame, reference) occurs.
Image level_pairs(bool reference) {
    Image image;
    image.width = image.height = 256;
    image.rgba.resize(size_t(256) * 256 * 4);
    for (int y = 0; y < 256; ++y) {
        for (int x = 0; x < 256; ++x) {
            uint8_t* p = &image.rgba[(size_t(y) * 256 + x) * 4];
            p[0] = uint8_t(reference ? y : x);
            p[1] = uint8_t(reference ? x : y);
            p[2] = uint8_t(reference ? 255 - x : (x * 7 + y) & 255);
            p[3] = 255;
        }
    }
    return image;
}

class ReferencePassTest : public test::HeadlessTest {
  protected:
    ReferencePassTest() : HeadlessTest("reference_pass_") {}

    // `frame` put into an offscreen target (by a pass that draws it alone), then `reference`
    // laid over it on the GPU; the target's pixels.
    Image overlay_on_gpu(const Image& frame, const Image& reference, OverlayMode mode,
                         float opacity) {
        OffscreenTarget target(frame.width, frame.height);
        EXPECT_TRUE(target.complete());
        target.bind();
        Result<ReferencePass> put =
            ReferencePass::create(frame.rgba.data(), frame.width, frame.height);
        Result<ReferencePass> pass =
            ReferencePass::create(reference.rgba.data(), reference.width, reference.height);
        EXPECT_TRUE(put && pass) << (put ? pass.error().what : put.error().what);
        if (!put || !pass) return {};
        put->draw(OverlayMode::Flicker, 0.0f, frame.width, frame.height);
        EXPECT_EQ(read_pixels(frame.width, frame.height).rgba, frame.rgba)
            << "the frame is drawn as it is";
        pass->draw(mode, opacity, frame.width, frame.height);
        Image out = read_pixels(frame.width, frame.height);
        keep(std::string(overlay_mode_name(mode)), out);
        return out;
    }
};

TEST_F(ReferencePassTest, EveryModeIsTheCpuOverlayByteForByte) {
    const Image frame = level_pairs(false), reference = level_pairs(true);
    for (const OverlayMode mode :
         {OverlayMode::Difference, OverlayMode::Blend, OverlayMode::Flicker}) {
        SCOPED_TRACE(overlay_mode_name(mode));
        const Image gpu = overlay_on_gpu(frame, reference, mode, 0.5f);
        const Image cpu = overlay_image(frame, reference, mode, 0.5);
        ASSERT_EQ(gpu.rgba.size(), cpu.rgba.size());
        size_t differing = 0;
        for (size_t i = 0; i < cpu.rgba.size(); ++i)
            differing += gpu.rgba[i] != cpu.rgba[i];
        EXPECT_EQ(differing, 0u) << "bytes that differ";
    }
}

// Another opacity than a half: float on the GPU, double on the CPU, at most one level apart.
TEST_F(ReferencePassTest, BlendAtAnyOpacityIsWithinOneLevel) {
    const Image frame = level_pairs(false), reference = level_pairs(true);
    for (const float opacity : {0.0f, 0.3f, 0.75f, 1.0f}) {
        SCOPED_TRACE(opacity);
        const Image gpu = overlay_on_gpu(frame, reference, OverlayMode::Blend, opacity);
        const Image cpu = overlay_image(frame, reference, OverlayMode::Blend, opacity);
        ASSERT_EQ(gpu.rgba.size(), cpu.rgba.size());
        int worst = 0;
        for (size_t i = 0; i < cpu.rgba.size(); ++i)
            worst = std::max(worst, std::abs(int(gpu.rgba[i]) - int(cpu.rgba[i])));
        EXPECT_LE(worst, 1);
        if (opacity == 0.0f) {
            EXPECT_EQ(gpu.rgba, frame.rgba);
        }
        if (opacity == 1.0f) {
            EXPECT_EQ(gpu.rgba, reference.rgba);
        }
    }
}

// A window resized away from the reference's size: the reference is scaled, each frame pixel
// taking the reference pixel it falls in.
TEST_F(ReferencePassTest, AReferenceOfAnotherSizeIsScaled) {
    const Image reference = level_pairs(true);
    Image frame;
    frame.width = frame.height = 512;
    frame.rgba.assign(size_t(512) * 512 * 4, 255);
    const Image gpu = overlay_on_gpu(frame, reference, OverlayMode::Flicker, 0.5f);
    ASSERT_EQ(gpu.width, 512);
    for (int y = 0; y < 512; y += 7)
        for (int x = 0; x < 512; x += 5)
            ASSERT_EQ(0, std::memcmp(gpu.pixel(x, y), reference.pixel(x / 2, y / 2), 4))
                << x << "," << y;
}

} // namespace
} // namespace orrery
