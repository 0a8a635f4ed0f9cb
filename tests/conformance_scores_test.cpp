// The conformance tool's scores and crop finder on synthetic images, where the right answer
// is known by construction.
#include "conformance.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

namespace orrery::conformance {
namespace {

Image filled(int width, int height, uint8_t r, uint8_t g, uint8_t b, uint8_t a = 255) {
    Image image;
    image.width = width;
    image.height = height;
    image.rgba.resize(size_t(width) * height * 4);
    for (size_t i = 0; i < image.rgba.size(); i += 4) {
        image.rgba[i] = r;
        image.rgba[i + 1] = g;
        image.rgba[i + 2] = b;
        image.rgba[i + 3] = a;
    }
    return image;
}

void set(Image& image, int x, int y, uint8_t r, uint8_t g, uint8_t b) {
    uint8_t* p = &image.rgba[(size_t(y) * image.width + x) * 4];
    p[0] = r;
    p[1] = g;
    p[2] = b;
    p[3] = 255;
}

// A white wireframe-like drawing: a square outline, a diagonal and a red axis line, moved by
// (dx, dy).
Image lines(int dx, int dy) {
    Image image = filled(128, 128, 0, 0, 0);
    for (int i = 20; i <= 100; ++i) {
        set(image, i + dx, 20 + dy, 255, 255, 255);
        set(image, i + dx, 100 + dy, 255, 255, 255);
        set(image, 20 + dx, i + dy, 255, 255, 255);
        set(image, 100 + dx, i + dy, 255, 255, 255);
        set(image, i + dx, i + dy, 255, 255, 255);
        set(image, i + dx, 60 + dy, 255, 0, 0);
    }
    return image;
}

TEST(ConformanceScores, PixelClasses) {
    const uint8_t white[4] = {255, 255, 255, 255}, grey[4] = {120, 130, 140, 255},
                  red[4] = {200, 10, 10, 255}, blue[4] = {0, 0, 255, 255},
                  yellow[4] = {255, 255, 0, 255}, dark[4] = {20, 20, 20, 255};
    EXPECT_TRUE(is_geometry_pixel(white));
    EXPECT_TRUE(is_geometry_pixel(grey));
    EXPECT_FALSE(is_geometry_pixel(red));
    EXPECT_TRUE(is_axis_pixel(red));
    EXPECT_TRUE(is_axis_pixel(blue));
    EXPECT_FALSE(is_axis_pixel(yellow));
    EXPECT_FALSE(is_axis_pixel(white));
    EXPECT_TRUE(is_silhouette_pixel(yellow));
    EXPECT_TRUE(is_silhouette_pixel(white));
    EXPECT_FALSE(is_silhouette_pixel(red));
    EXPECT_FALSE(is_silhouette_pixel(dark));
}

TEST(ConformanceScores, IdenticalLinesScoreOne) {
    const Mask m = make_mask(lines(0, 0), PixelClass::Geometry);
    const LineScore s = line_f1(m, m);
    EXPECT_DOUBLE_EQ(s.precision, 1.0);
    EXPECT_DOUBLE_EQ(s.recall, 1.0);
    EXPECT_DOUBLE_EQ(s.f1, 1.0);
    EXPECT_DOUBLE_EQ(
        line_f1(make_mask(lines(0, 0), PixelClass::Axes), make_mask(lines(0, 0), PixelClass::Axes))
            .f1,
        1.0);
}

TEST(ConformanceScores, LinesShiftedOnePixelStillMatch) {
    const Mask ours = make_mask(lines(1, 0), PixelClass::Geometry);
    const Mask reference = make_mask(lines(0, 0), PixelClass::Geometry);
    EXPECT_DOUBLE_EQ(line_f1(ours, reference).f1, 1.0);
    EXPECT_DOUBLE_EQ(line_f1(make_mask(lines(1, 1), PixelClass::Geometry), reference).f1, 1.0);
}

TEST(ConformanceScores, LinesShiftedFivePixelsScoreLow) {
    const Mask ours = make_mask(lines(5, 5), PixelClass::Geometry);
    const Mask reference = make_mask(lines(0, 0), PixelClass::Geometry);
    // Only where the shifted square crosses the original (and along the diagonal, which
    // slides onto itself) do pixels still match.
    EXPECT_LT(line_f1(ours, reference).f1, 0.4);
    const Mask axes_ours = make_mask(lines(0, 5), PixelClass::Axes);
    EXPECT_LT(line_f1(axes_ours, make_mask(lines(0, 0), PixelClass::Axes)).f1, 0.05);
}

TEST(ConformanceScores, EmptyAgainstLinesScoresZero) {
    const Mask empty = make_mask(filled(128, 128, 0, 0, 0), PixelClass::Geometry);
    const Mask reference = make_mask(lines(0, 0), PixelClass::Geometry);
    EXPECT_DOUBLE_EQ(line_f1(empty, reference).f1, 0.0);
    EXPECT_DOUBLE_EQ(line_f1(reference, empty).f1, 0.0);
    EXPECT_DOUBLE_EQ(line_f1(empty, empty).f1, 1.0);
}

TEST(ConformanceScores, OverlapIsAlignedTopLeft) {
    const Image reference = lines(0, 0);
    Image bigger = filled(140, 130, 0, 0, 0);
    for (int y = 0; y < reference.height; ++y)
        for (int x = 0; x < reference.width; ++x)
            std::copy_n(reference.pixel(x, y), 4, &bigger.rgba[(size_t(y) * 140 + x) * 4]);
    EXPECT_DOUBLE_EQ(
        line_f1(make_mask(bigger, PixelClass::Geometry), make_mask(reference, PixelClass::Geometry))
            .f1,
        1.0);
    EXPECT_DOUBLE_EQ(block_score(bigger, reference).score, 1.0);
}

// A lit-looking frame: a gradient background with a bright square.
Image lit(double brightness) {
    Image image = filled(96, 80, 0, 0, 0);
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            const bool square = x > 30 && x < 70 && y > 20 && y < 60;
            const double r = square ? 250 : 2 * x, g = square ? 240 : 2 * y, b = square ? 60 : 90;
            set(image, x, y, uint8_t(r * brightness + 0.5), uint8_t(g * brightness + 0.5),
                uint8_t(b * brightness + 0.5));
        }
    }
    return image;
}

TEST(ConformanceScores, BlockScore) {
    const Image reference = lit(1.0);
    const BlockScore same = block_score(reference, reference);
    EXPECT_DOUBLE_EQ(same.error, 0.0);
    EXPECT_DOUBLE_EQ(same.score, 1.0);

    const BlockScore black = block_score(filled(96, 80, 0, 0, 0), reference);
    EXPECT_GT(black.error, 50.0);
    EXPECT_DOUBLE_EQ(black.error, black.black_error);
    EXPECT_DOUBLE_EQ(black.score, 0.0);

    const BlockScore darker = block_score(lit(0.8), reference);
    EXPECT_NEAR(darker.score, 0.8, 0.01);
    EXPECT_NEAR(darker.error, 0.2 * darker.black_error, 0.5);

    // Worse than black clamps at 0.
    EXPECT_DOUBLE_EQ(block_score(filled(96, 80, 255, 255, 255), reference).score, 0.0);
}

// A window capture as the course's screenshots are: a dark top edge, a 30-row light title bar
// with dark text, a 1-px grey frame left, right and bottom, and the client area inside.
Image capture(int left_border, int top_edge, int bottom_border, int right_border) {
    const int width = left_border + 512 + right_border;
    const int height = top_edge + 30 + 512 + bottom_border;
    Image image = filled(width, height, 0, 0, 0);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            if (y < top_edge) {
                set(image, x, y, 4, 4, 4);
            } else if (y < top_edge + 30) {
                const bool text =
                    x > 20 && x < 200 && y > top_edge + 10 && y < top_edge + 20 && (x / 3) % 2 == 0;
                if (text)
                    set(image, x, y, 30, 30, 30);
                else
                    set(image, x, y, 255, 255, 255);
            } else if (x < left_border || x >= width - right_border ||
                       y >= height - bottom_border) {
                set(image, x, y, 53, 53, 53);
            }
        }
    }
    // Some scene: white lines and the axes, touching the client area's edges.
    const int cx = left_border, cy = top_edge + 30;
    for (int i = 0; i < 512; ++i) {
        set(image, cx + i, cy + 200, 255, 0, 0);
        set(image, cx + 256, cy + i, 0, 255, 0);
        set(image, cx + i, cy + i, 255, 255, 255);
    }
    return image;
}

TEST(ConformanceScores, FindsTheClientAreaOfACapture) {
    const Image frame = capture(1, 1, 1, 1);
    ASSERT_EQ(frame.width, 514);
    ASSERT_EQ(frame.height, 544);
    const Rect r = find_client_area(frame);
    EXPECT_EQ(r.x, 1);
    EXPECT_EQ(r.y, 31);
    EXPECT_EQ(r.width, 512);
    EXPECT_EQ(r.height, 512);

    const Image client = crop(frame, r);
    EXPECT_EQ(client.width, 512);
    EXPECT_EQ(client.height, 512);
    EXPECT_EQ(client.pixel(0, 0)[0], 255); // the diagonal's first pixel
    EXPECT_EQ(client.pixel(256, 100)[1], 255);
}

TEST(ConformanceScores, FindsTheClientAreaOfACroppedCapture) {
    // No top edge and no bottom frame (as test_2_3), no left frame (as test_2_4).
    Rect r = find_client_area(capture(1, 0, 0, 1));
    EXPECT_EQ(r.x, 1);
    EXPECT_EQ(r.y, 30);
    EXPECT_EQ(r.width, 512);
    EXPECT_EQ(r.height, 512);
    r = find_client_area(capture(0, 1, 1, 1));
    EXPECT_EQ(r.x, 0);
    EXPECT_EQ(r.y, 31);
    EXPECT_EQ(r.width, 512);
    EXPECT_EQ(r.height, 512);
    // A transparent column outside the frame (as test_2_2).
    Image wide = capture(1, 1, 1, 2);
    for (int y = 0; y < wide.height; ++y)
        wide.rgba[(size_t(y) * wide.width + wide.width - 1) * 4 + 3] = 0;
    r = find_client_area(wide);
    EXPECT_EQ(r.x, 1);
    EXPECT_EQ(r.width, 512);
    // No frame at all: the whole image.
    r = find_client_area(lines(0, 0));
    EXPECT_EQ(r.x, 0);
    EXPECT_EQ(r.y, 0);
    EXPECT_EQ(r.width, 128);
    EXPECT_EQ(r.height, 128);
}

TEST(ConformanceScores, PhaseAndReferenceNames) {
    EXPECT_EQ(test_phase("/x/test_files_phase_2/test_2_3.xml"), 2);
    EXPECT_EQ(test_phase("/x/test_files_phase_4/scene.xml"), 4);
    EXPECT_EQ(test_phase("/x/y/scene.xml"), 0);
    const std::string dir = test::tmp_path("conformance_refs");
    std::filesystem::create_directories(dir);
    test::write_text(dir + "/test_9_1.xml", "<world/>");
    test::write_text(dir + "/9_1.png", "");
    test::write_text(dir + "/test_9_2.xml", "<world/>");
    test::write_text(dir + "/test_9_2.png", "");
    test::write_text(dir + "/test_9_3.xml", "<world/>");
    EXPECT_EQ(find_reference(dir + "/test_9_1.xml"), dir + "/9_1.png");
    EXPECT_EQ(find_reference(dir + "/test_9_2.xml"), dir + "/test_9_2.png");
    EXPECT_EQ(find_reference(dir + "/test_9_3.xml"), "");
}

} // namespace
} // namespace orrery::conformance
