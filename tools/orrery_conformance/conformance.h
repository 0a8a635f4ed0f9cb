// Conformance: how close our frames come to the course's reference screenshots.
//
// Finds the client area inside a window capture, scores our frame against it (line F1 for
// wireframe scenes, 8×8 block error and silhouette F1 for lit ones) and writes the
// side-by-side images, index.html, summary.png and summary.json. Scores are measurements to
// read, never a pass/fail verdict. Must not compile or load scenes (the tool's main does that);
// only the time search renders (through render_image, in the caller's context); the reference
// images are the course's and are only read.
#pragma once

#include "blob/blob.h"
#include "headless/headless.h"
#include "orrery_generated.h"
#include "reference/image_scores.h"
#include "reference/reference_crop.h"
#include "result.h"

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace orrery::conformance {

// ---- image files (image_io.cpp) ----

// Decodes a PNG (or any image the compiler reads: cook/cook.h) as RGBA8, top row first; an
// error says why it cannot (the caller names `path`).
Result<Image> read_image(const std::string& path);

// ---- references (reference_files.cpp; the crop is reference/reference_crop.h) ----

// The reference screenshot of a test: NAME.png beside the XML, else the name without its
// "test_" prefix (4_1.png for test_4_1.xml). Empty when there is none.
std::string find_reference(const std::string& xml_path);

// ---- one frame against another (image_compare.cpp) ----

// Every score of one frame against a reference of the same size: the block score for lit
// frames, the line F1 of white geometry for wireframe ones, the silhouette F1 for both.
struct Comparison {
    int width = 0, height = 0;
    BlockScore block;
    LineScore geometry;
    LineScore silhouette;
};

// An error when the sizes differ: a frame drawn at the wrong size is a fault to report, not a
// partial overlap to score.
Result<Comparison> compare_images(const Image& ours, const Image& reference);
std::string comparison_json(const Comparison& c); // one JSON object and a newline
std::string comparison_text(const Comparison& c); // lines of "name value" for people

// ---- the time an animated reference shows (time_search.cpp) ----

// The scene's period: the shortest time, up to `longest` seconds, that is a whole number of
// periods of every timed op (30 for a 3-s rotation and a 10-s curve); `longest` when there is
// none that short; 0 for a static scene.
double scene_period(const fb::Scene& scene, double longest = 120.0);

struct TimeSearch {
    double coarse_step = 0.05; // seconds between the samples of the first stage
    int refine = 5;            // each later stage samples ±1 step of the last at step / refine
    int stages = 3;
    size_t keep = 6; // candidate times carried from one stage to the next
};

struct TimeFit {
    double time = 0.0;  // in [0, period)
    double score = 0.0; // the fitness there (higher is better)
};

// Coarse to fine over one period: samples the whole period at `coarse_step`, then around the
// best local maxima at ever finer steps. `fitness(time, stage)` scores a frame (stage 0 the
// coarsest, so a caller may score it more leniently); the best of the last stage is returned.
TimeFit search_time(double period, const std::function<double(double, int)>& fitness,
                    const TimeSearch& search = {});

// One scene's frames at any times, drawn as render_image draws `request` (its time aside) but
// with one renderer and one framebuffer for them all: a time search draws hundreds of frames,
// and making a renderer compiles its programs again each time. Needs a current context.
class TimedFrames {
  public:
    static Result<TimedFrames> create(const BlobView& blob, const RenderRequest& request);
    TimedFrames(TimedFrames&&) noexcept;
    TimedFrames& operator=(TimedFrames&&) noexcept;
    ~TimedFrames();
    Image at(double time);

  private:
    TimedFrames();
    std::unique_ptr<Renderer> renderer_;
    std::unique_ptr<OffscreenTarget> target_;
    FrameParams params_;
    int width_ = 0, height_ = 0;
};

enum class TestKind { Wireframe, Lit };

// How well a frame fits the reference, higher better: the white-line F1 of a wireframe test
// (lines within `tolerance` px), the block score of a lit one.
double fitness(TestKind kind, const Image& ours, const Image& reference, int tolerance = 2);

// An animated scene's screenshot was taken at a time nobody wrote down: the time in the
// scene's first period whose frame (rendered as `request` asks) fits `reference` best.
// Nothing for a static scene or an empty reference: those are scored at t = 0.
std::optional<double> fit_reference_time(TestKind kind, const BlobView& blob,
                                         const RenderRequest& request, const Image& reference);

// ---- images for people (composite.cpp) ----

// |a − b| × 2 per channel over the overlapping area, opaque.
Image difference_image(const Image& a, const Image& b);
// reference | ours | difference, side by side on a dark background.
Image side_by_side(const Image& reference, const Image& ours);
// Box-filtered to 1/`factor` of the size.
Image downscale(const Image& image, int factor);
// The images in a grid, `columns` per row, each cell as large as the largest image.
Image contact_sheet(const std::vector<Image>& images, int columns);

// ---- reports (report_writer.cpp) ----

struct TestResult {
    std::string name;      // the XML's stem, e.g. test_1_1
    std::string xml;       // the XML's path
    std::string reference; // the reference screenshot's path; empty when there is none
    int phase = 0;         // from test_N_... or the folder's phase_N; 0 when unknown
    TestKind kind = TestKind::Wireframe;
    bool compiled = false;
    bool rendered = false;
    std::string error; // why it did not compile or render
    Rect client;       // where the client area was found in the reference
    std::optional<LineScore> geometry, axes, silhouette;
    std::optional<BlockScore> block;
    std::optional<double> time; // an animated scene: the time that fits the reference best
    std::string image;          // the side-by-side PNG's file name inside the output folder
};

// The phase of a test from its name (test_3_2 → 3) or else its folder (test_files_phase_3).
int test_phase(const std::string& xml_path);

std::string summary_json(const std::vector<TestResult>& results);
std::string index_html(const std::vector<TestResult>& results, const std::string& summary_png);
std::string score_table(const std::vector<TestResult>& results); // for stdout

} // namespace orrery::conformance
