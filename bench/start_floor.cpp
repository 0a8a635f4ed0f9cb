// Start-up against its floor, measured in one run (docs/BENCHMARKS.md, loading).
//
//   orrery_start_floor BLOB EMPTY_BLOB [--runs N] [--size WxH] [--view]
//
// Runs `orrery render -v` (or, with --view, `orrery view -v --screenshot-after 1`, which needs
// a display) on BLOB and on EMPTY_BLOB N times each, alternately, and reads their stage times;
// times, in a fresh process of its own, N times, the driver's copy of BLOB's vertex and index
// arrays and one draw of their triangles with the simplest program; and, for reference, a warm
// frame of BLOB from `orrery bench`. Prints the medians, the floor (empty start + the copy +
// the draw) and the ratios. Start to first frame is map + verify + context + upload + first
// frame.
#include "blob/blob.h"
#include "cli.h"
#include "headless/headless.h"
#include "view/camera.h"

#include <epoxy/gl.h>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

std::string run_command(const std::string& command) {
    std::string output;
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) return output;
    char buffer[4096];
    size_t n;
    while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0)
        output.append(buffer, n);
    pclose(pipe);
    return output;
}

// "  first frame     12.34 ms" lines of orrery -v, by stage name.
std::map<std::string, double> parse_stages(const std::string& text) {
    std::map<std::string, double> stages;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
        if (line.size() < 6 || line.compare(0, 2, "  ") != 0 ||
            line.compare(line.size() - 3, 3, " ms") != 0)
            continue;
        const std::string body = line.substr(2, line.size() - 5);
        const size_t cut = body.find_last_of(' ');
        if (cut == std::string::npos) continue;
        std::string name = body.substr(0, cut);
        name.erase(name.find_last_not_of(' ') + 1);
        stages[name] = std::atof(body.c_str() + cut + 1);
    }
    return stages;
}

double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v.size() % 2 ? v[v.size() / 2] : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2;
}

double json_number(const std::string& json, const std::string& key) {
    const size_t at = json.find("\"" + key + "\":");
    return at == std::string::npos ? 0.0 : std::atof(json.c_str() + at + key.size() + 3);
}

const char* const kStartStages[] = {"map", "verify", "context", "upload", "first frame"};

double start_to_first_frame(const std::map<std::string, double>& stages) {
    double total = 0.0;
    for (const char* s : kStartStages)
        total += stages.count(s) ? stages.at(s) : 0.0;
    return total;
}

GLuint compile(GLenum type, const char* source) {
    const GLuint shader = glCreateShader(type);
    glShaderSource(shader, 1, &source, nullptr);
    glCompileShader(shader);
    return shader;
}

// The simplest program that draws the triangles: position times one matrix, white.
GLuint minimal_program() {
    const GLuint vs = compile(GL_VERTEX_SHADER, R"(#version 450 core
layout(location = 0) in vec3 position;
layout(location = 0) uniform mat4 mvp;
void main() { gl_Position = mvp * vec4(position, 1.0); })");
    const GLuint fs = compile(GL_FRAGMENT_SHADER, R"(#version 450 core
out vec4 color;
void main() { color = vec4(1.0); })");
    const GLuint program = glCreateProgram();
    glAttachShader(program, vs);
    glAttachShader(program, fs);
    glLinkProgram(program);
    glDeleteShader(vs);
    glDeleteShader(fs);
    return program;
}

// The child: a fresh process that makes a context, gives the driver the two arrays and draws
// their triangles once as the scene's look draws them (edges of front faces, depth tested),
// with the simplest program, into a width x height framebuffer: the floor's second and third
// terms. Prints both times (each finished).
int measure_copy_and_draw(const char* path, int width, int height) {
    auto context = orrery::HeadlessContext::create();
    if (!context) {
        std::fprintf(stderr, "%s\n", orrery::error_message(path, context.error().what).c_str());
        return 1;
    }
    orrery::Result<orrery::Blob> blob = orrery::load_blob(path);
    if (!blob) {
        std::fprintf(stderr, "%s\n", orrery::error_message(path, blob.error().what).c_str());
        return 1;
    }
    const orrery::fb::Scene& s = *blob->scene;
    const GLuint program = minimal_program();
    orrery::OffscreenTarget target(width, height);
    target.bind();
    glFinish();

    const Clock::time_point start = Clock::now();
    GLuint buffers[2] = {0, 0};
    glCreateBuffers(2, buffers);
    glNamedBufferStorage(buffers[0], GLsizeiptr(blob->view.vertices.bytes()),
                         blob->view.vertices.data, 0);
    glNamedBufferStorage(buffers[1], GLsizeiptr(blob->view.indices.bytes()),
                         blob->view.indices.data, 0);
    glFinish();
    const Clock::time_point copied = Clock::now();

    GLuint vao = 0;
    glCreateVertexArrays(1, &vao);
    glVertexArrayVertexBuffer(vao, 0, buffers[0], 0, sizeof(orrery::fb::Vertex));
    glEnableVertexArrayAttrib(vao, 0);
    glVertexArrayAttribFormat(vao, 0, 3, GL_FLOAT, GL_FALSE, 0);
    glVertexArrayAttribBinding(vao, 0, 0);
    glVertexArrayElementBuffer(vao, buffers[1]);
    glViewport(0, 0, width, height);
    glEnable(GL_DEPTH_TEST);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_CULL_FACE);
    glPolygonMode(GL_FRONT_AND_BACK, s.lights()->size() ? GL_FILL : GL_LINE);
    glUseProgram(program);
    glBindVertexArray(vao);
    const glm::mat4 view_projection = orrery::projection_matrix(*s.camera(), width, height) *
                                      orrery::view_matrix(orrery::scene_camera_pose(*s.camera()));
    for (const orrery::fb::Draw* d : *s.draws()) {
        const orrery::fb::Mesh& m = *s.meshes()->Get(d->mesh());
        const glm::mat4 mvp =
            view_projection * glm::make_mat4(s.nodes()->Get(d->node())->world().m()->data());
        glUniformMatrix4fv(0, 1, GL_FALSE, glm::value_ptr(mvp));
        glDrawElementsBaseVertex(GL_TRIANGLES, GLsizei(m.index_count()), GL_UNSIGNED_INT,
                                 reinterpret_cast<const void*>(uintptr_t(m.first_index()) * 4),
                                 GLint(m.base_vertex()));
    }
    glFinish();
    const Clock::time_point drawn = Clock::now();
    std::printf("copy %.3f ms\ndraw %.3f ms\n",
                std::chrono::duration<double, std::milli>(copied - start).count(),
                std::chrono::duration<double, std::milli>(drawn - copied).count());
    return 0;
}

struct Args {
    std::string blob, empty;
    int runs = 7;
    std::string size = "512x512";
    bool view = false;
};

// Every run's stages and times: "full" for the blob, "bare" for the empty one.
struct Samples {
    std::map<std::string, std::vector<double>> full, bare;
    std::vector<double> full_start, bare_start, copies, draws, full_wall, bare_wall;
    double warm_frame = 0.0;
};

Samples measure(const Args& a, const std::string& self) {
    const std::string orrery = ORRERY_BIN_DIR "/orrery";
    const std::string png = std::string(ORRERY_BENCH_TMP_DIR) + "/start_floor.png";
    auto start_command = [&](const std::string& path) {
        return a.view ? orrery + " view -v '" + path + "' --screenshot-after 1 --screenshot '" +
                            png + "' 2>/dev/null"
                      : orrery + " render -v '" + path + "' -o '" + png + "' --size " + a.size +
                            " 2>/dev/null";
    };
    Samples s;
    int width = 512, height = 512;
    std::sscanf(a.size.c_str(), "%dx%d", &width, &height);
    for (int r = 0; r < a.runs; ++r) {
        for (int which = 0; which < 2; ++which) {
            const Clock::time_point t0 = Clock::now();
            const std::map<std::string, double> stages =
                parse_stages(run_command(start_command(which ? a.empty : a.blob)));
            const double wall =
                std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
            for (const auto& [name, ms] : stages)
                (which ? s.bare : s.full)[name].push_back(ms);
            (which ? s.bare_start : s.full_start).push_back(start_to_first_frame(stages));
            (which ? s.bare_wall : s.full_wall).push_back(wall);
        }
        const std::map<std::string, double> floor = parse_stages(
            run_command(self + " --copy-and-draw '" + a.blob + "' " + std::to_string(width) + " " +
                        std::to_string(height) + " 2>/dev/null | sed 's/^/  /'"));
        if (floor.count("copy") && floor.count("draw")) {
            s.copies.push_back(floor.at("copy"));
            s.draws.push_back(floor.at("draw"));
        }
    }
    const std::string bench =
        run_command(orrery + " bench '" + a.blob + "' --frames 5 --size " + a.size + " --json");
    s.warm_frame = json_number(bench, "frame_ms");
    return s;
}

void print_report(const Args& a, Samples& s) {
    std::printf("%s, %d runs each, medians (ms):\n", a.view ? "orrery view -v" : "orrery render -v",
                a.runs);
    std::printf("  %-14s %10s %10s\n", "stage", "blob", "empty");
    for (const auto& [name, values] : s.full)
        std::printf("  %-14s %10.2f %10.2f\n", name.c_str(), median(values), median(s.bare[name]));
    const double full_ms = median(s.full_start), bare_ms = median(s.bare_start);
    const double copy_ms = median(s.copies), draw_ms = median(s.draws);
    const double floor_ms = bare_ms + copy_ms + draw_ms;
    std::printf("  %-14s %10.2f %10.2f\n", "start to first frame", full_ms, bare_ms);
    std::printf("  %-14s %10.2f %10.2f\n", "process wall", median(s.full_wall),
                median(s.bare_wall));
    std::printf("driver's copy of the arrays (fresh process): %.2f ms\n", copy_ms);
    std::printf("llvmpipe drawing the same triangles (there, first draw): %.2f ms\n", draw_ms);
    std::printf("a warm frame of the scene (orrery bench): %.2f ms\n", s.warm_frame);
    std::printf("floor = empty start %.2f + copy %.2f + draw %.2f = %.2f ms\n", bare_ms, copy_ms,
                draw_ms, floor_ms);
    std::printf("start to first frame / floor: %.2f\n", floor_ms > 0 ? full_ms / floor_ms : 0.0);
    const double map_verify = median(s.full["map"]) + median(s.full["verify"]);
    std::printf("map + verify: %.2f ms (the course engine's 1.88 s parse / %.0f; target 1/50)\n",
                map_verify, map_verify > 0 ? 1880.0 / map_verify : 0.0);
    if (orrery::Result<orrery::Blob> b = orrery::load_blob(a.blob)) {
        const double bytes = double(b->view.indices.bytes());
        const double verify = median(s.full["verify"]);
        std::printf("indices: %.1f MB, verify %.2f ms: checked at %.1f GB/s or faster\n",
                    bytes / 1e6, verify, verify > 0 ? bytes / verify / 1e6 : 0.0);
    }
    std::printf("start to first frame: %.2f ms (target 240 ms, 10x faster than the engine)\n",
                full_ms);
}

} // namespace

int main(int argc, char** argv) {
    if (argc == 5 && std::strcmp(argv[1], "--copy-and-draw") == 0)
        return measure_copy_and_draw(argv[2], std::atoi(argv[3]), std::atoi(argv[4]));
    if (argc < 3) {
        std::fprintf(stderr, "usage: %s BLOB EMPTY_BLOB [--runs N] [--size WxH] [--view]\n",
                     argv[0]);
        return 2;
    }
    Args a;
    a.blob = argv[1];
    a.empty = argv[2];
    for (int i = 3; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--runs") && i + 1 < argc)
            a.runs = std::atoi(argv[++i]);
        else if (!std::strcmp(argv[i], "--size") && i + 1 < argc)
            a.size = argv[++i];
        else if (!std::strcmp(argv[i], "--view"))
            a.view = true;
    }
    Samples s = measure(a, argv[0]);
    print_report(a, s);
    return 0;
}
