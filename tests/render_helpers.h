// Render helpers shared by the headless pixel tests: compiling scene text to a loaded blob as
// orreryc and `orrery render` do, rendering it, writing a failed test's images, pixel bounds,
// the expected view-projection matrix and where a point lands in the image, colours near a
// point, and a fixture base holding one headless context.
#pragma once

#include "blob/blob.h"
#include "compile.h"
#include "headless/headless.h"
#include "test_util.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <iostream>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace orrery::test {

inline bool inside(const Image& image, int x, int y) {
    return x >= 0 && y >= 0 && x < image.width && y < image.height;
}

// The pixel a continuous image coordinate falls in.
inline int pixel_of(float coordinate) {
    return static_cast<int>(std::floor(coordinate));
}

// Where world point `p` lands in a width × height image seen through `view_projection`:
// continuous image coordinates, x right, y down, (0, 0) the top-left corner of the top-left
// pixel, so that pixel (i, j) covers [i, i+1) × [j, j+1).
inline glm::vec2 image_point(const glm::mat4& view_projection, glm::vec3 p, int width, int height) {
    const glm::vec4 clip = view_projection * glm::vec4(p, 1.0f);
    const glm::vec2 ndc(clip.x / clip.w, clip.y / clip.w);
    return {(ndc.x * 0.5f + 0.5f) * float(width), (0.5f - ndc.y * 0.5f) * float(height)};
}

// An opaque colour, 0..255 per channel, as the line and debug-view tests compare them.
using Rgb = std::array<int, 3>;

inline Rgb rgb_at(const Image& image, int x, int y) {
    const uint8_t* p = image.pixel(x, y);
    return {p[0], p[1], p[2]};
}

// Whether a pixel of exactly `colour` lies within `radius` pixels (a square) of `at`.
inline bool colour_near(const Image& image, glm::vec2 at, int radius, const Rgb& colour) {
    const int cx = pixel_of(at.x), cy = pixel_of(at.y);
    for (int y = cy - radius; y <= cy + radius; ++y)
        for (int x = cx - radius; x <= cx + radius; ++x)
            if (inside(image, x, y) && rgb_at(image, x, y) == colour) return true;
    return false;
}

// glm::perspective × glm::lookAt on the scene's camera numbers.
inline glm::mat4 view_projection_of(glm::vec3 position, glm::vec3 target, glm::vec3 up,
                                    float fov_degrees, int width, int height,
                                    float near_plane = 1.0f, float far_plane = 1000.0f) {
    return glm::perspective(glm::radians(fov_degrees), float(width) / float(height), near_plane,
                            far_plane) *
           glm::lookAt(position, target, up);
}

// The blob orreryc would write for the scene at `path`; a failure (and no bytes) when it does
// not compile.
inline std::vector<uint8_t> compile_bytes(const std::string& path,
                                          const CompileOptions& options = {}) {
    Diagnostics diagnostics;
    CompileResult result = compile_scene(path, diagnostics, options);
    EXPECT_FALSE(result.blob.empty()) << path << ":\n" << diagnostics.to_string();
    return std::move(result.blob);
}

// Writes `xml` to <stem>.xml, compiles it as orreryc does, writes <stem>.orb and maps it back as
// `orrery render` does. Reports a failure (and returns nothing) when any step fails.
inline std::optional<Blob> compile_to_blob(const std::string& stem, const std::string& name,
                                           const std::string& xml,
                                           const CompileOptions& options = {}) {
    const std::string scene_path = tmp_path(stem + ".xml");
    const std::string blob_path = tmp_path(stem + ".orb");
    write_text(scene_path, xml);
    Diagnostics diagnostics;
    CompileResult compiled = compile_scene(scene_path, diagnostics, options);
    if (diagnostics.has_errors() || compiled.blob.empty()) {
        ADD_FAILURE() << name << ": the scene does not compile:\n"
                      << diagnostics.to_string() << "\n"
                      << xml;
        return std::nullopt;
    }
    write_text(blob_path, std::string(compiled.blob.begin(), compiled.blob.end()));
    Result<Blob> blob = load_blob(blob_path);
    if (!blob) {
        ADD_FAILURE() << name << ": the compiled blob does not load: " << blob.error().what;
        return std::nullopt;
    }
    return std::move(*blob);
}

// render_image, reporting a failure when it fails.
inline std::optional<RenderResult> render_or_fail(const std::string& name, const BlobView& scene,
                                                  const RenderRequest& request) {
    Result<RenderResult> result = render_image(scene, request);
    if (!result) {
        ADD_FAILURE() << name << ": render_image failed: " << result.error().what;
        return std::nullopt;
    }
    return std::move(*result);
}

// Writes each named image to <prefix><test name>_<image name>.png beside the other temp files.
inline void write_images_of_failed_test(const std::string& prefix,
                                        const std::vector<std::pair<std::string, Image>>& images) {
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    for (const auto& [name, image] : images) {
        const std::string path = tmp_path(prefix + info->name() + "_" + name + ".png");
        if (const Result<void> written = write_png(path, image))
            std::cout << "  rendered image written to " << path << "\n";
        else
            std::cout << "  cannot write " << path << ": " << written.error().what << "\n";
    }
}

// The context every test that draws uses: a debug context, its GL debug messages kept.
inline Result<std::unique_ptr<HeadlessContext>> make_test_context() {
    HeadlessOptions options;
    options.debug = true;
    return HeadlessContext::create(options);
}

// Fails the current test once per GL error the context reported since the last check (a wrong
// enum, a bad buffer range, a program that did not link, ...), and forgets what was reported.
// A context without debug output fails too: the check would otherwise pass unseen.
inline void expect_no_gl_errors(const HeadlessContext& context) {
    GlDebugLog* log = context.debug_log();
    if (!log || !log->active()) {
        ADD_FAILURE() << "the headless context has no GL debug output";
        return;
    }
    for (const GlDebugMessage& error : log->take_errors())
        ADD_FAILURE() << error.describe();
}

// A fixture base: one headless context for the whole suite, as `orrery render` has one; the
// images a test rendered are written out when it fails, named after `prefix`.
class HeadlessTest : public ::testing::Test {
  protected:
    explicit HeadlessTest(std::string prefix) : prefix_(std::move(prefix)) {}

    static void SetUpTestSuite() {
        Result<std::unique_ptr<HeadlessContext>> context = make_test_context();
        context_error_ = new std::string(context ? "" : context.error().what);
        if (context) context_ = context->release();
    }
    static void TearDownTestSuite() {
        delete context_;
        context_ = nullptr;
        delete context_error_;
        context_error_ = nullptr;
    }

    void SetUp() override {
        ASSERT_NE(context_, nullptr) << "no headless GL context: " << *context_error_;
        if (GlDebugLog* log = context_->debug_log()) log->take_errors(); // an earlier test's
    }

    // Any GL error the test caused fails it. On failure, every image the test rendered is
    // written beside the other temp files.
    void TearDown() override {
        if (context_) expect_no_gl_errors(*context_);
        if (!HasFailure()) return;
        write_images_of_failed_test(prefix_, images_);
    }

    // Compiles `xml` as orreryc does, writes the blob and maps it back as `orrery render` does.
    // Reports a failure (and returns nothing) when any step fails.
    std::optional<Blob> compile(const std::string& name, const std::string& xml,
                                const CompileOptions& options = {}) {
        return compile_to_blob(prefix_ + name, name, xml, options);
    }

    // Renders and keeps the image for TearDown; reports a failure when render_image fails.
    std::optional<RenderResult> render_and_keep(const std::string& name, const BlobView& scene,
                                                const RenderRequest& request) {
        std::optional<RenderResult> result = render_or_fail(name, scene, request);
        if (!result) return std::nullopt;
        keep(name, result->image);
        return result;
    }

    // The image alone, kept as render_and_keep keeps it.
    std::optional<Image> render(const std::string& name, const BlobView& scene,
                                const RenderRequest& request = {}) {
        std::optional<RenderResult> result = render_and_keep(name, scene, request);
        if (!result) return std::nullopt;
        return result->image;
    }

    void keep(const std::string& name, const Image& image) { images_.emplace_back(name, image); }

    inline static HeadlessContext* context_ = nullptr;
    inline static std::string* context_error_ = nullptr;

  private:
    std::string prefix_;
    std::vector<std::pair<std::string, Image>> images_;
};

} // namespace orrery::test
