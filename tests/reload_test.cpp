// The watching viewer's reload path, 1,000 times, headless: the BlobWatcher, load_blob in Copy
// mode, and what `orrery view --watch` keeps per reload (the Blob, a Renderer built for it on a
// headless EGL context, the last error message). The file is replaced whole (as orreryc's
// rename does), rewritten in place, cut short and filled with garbage, in turn. Memory must stay
// flat: the resident set after the first 100 reloads and at the end within 5%.
#include "blob/blob.h"
#include "compile.h"
#include "gl/renderer.h"
#include "headless/headless.h"
#include "render_helpers.h"
#include "test_util.h"
#include "view/blob_watcher.h"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <unistd.h>
#include <vector>

namespace orrery {
namespace {

namespace fs = std::filesystem;

uint64_t resident_bytes() {
    std::ifstream statm("/proc/self/statm");
    uint64_t pages = 0, resident = 0;
    statm >> pages >> resident;
    return resident * uint64_t(sysconf(_SC_PAGESIZE));
}

std::vector<uint8_t> compile_text(const std::string& path, const std::string& xml) {
    test::write_text(path, xml);
    Diagnostics diagnostics;
    CompileResult result = compile_scene(path, diagnostics);
    EXPECT_FALSE(diagnostics.has_errors()) << diagnostics.items.size();
    return result.blob;
}

void write_bytes(const std::string& path, const std::vector<uint8_t>& bytes, size_t count) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(count));
}

// What the reloads write: two different good blobs of about 1 MB each, so that a leak of one per
// reload shows, and garbage the size of the first.
struct ReloadFiles {
    std::vector<uint8_t> a, b, garbage;
};

ReloadFiles make_reload_files(const std::string& dir) {
    ReloadFiles files;
    files.a = compile_text(dir + "/a.xml",
                           "<world><lights><light type=\"point\" posx=\"0\" posy=\"5\" posz=\"0\"/>"
                           "</lights><group><models><model file=\"sphere_1_96_96.3d\"/></models>"
                           "</group></world>");
    files.b = compile_text(dir + "/b.xml",
                           "<world><group><rotate time=\"4\" axisY=\"1\"/><models>"
                           "<model file=\"torus_1_0.3_96_96.3d\"/></models></group></world>");
    files.garbage.assign(files.a.size(), 0);
    for (size_t i = 0; i < files.garbage.size(); ++i)
        files.garbage[i] = uint8_t(i * 2654435761u >> 13);
    return files;
}

// Version `i` of the scene file: in turn replaced whole, garbage, cut short and good in place.
void write_version(const std::string& path, int i, const ReloadFiles& files) {
    switch (i % 4) {
    case 0: { // replaced whole, as orreryc writes: a new file renamed over the old
        const std::vector<uint8_t>& next = (i / 4) % 2 ? files.b : files.a;
        write_bytes(path + ".new", next, next.size());
        fs::rename(path + ".new", path);
        break;
    }
    case 1:
        write_bytes(path, files.garbage, files.garbage.size());
        break; // bad, in place
    case 2:
        write_bytes(path, files.a, files.a.size() / 2);
        break; // truncated, in place
    case 3:
        write_bytes(path, files.b, files.b.size());
        break; // good, in place
    }
}

// What the viewer keeps: the blob on screen, its renderer (where there is a GL context), the
// last reload error; and how many reloads it took and how many failed.
struct WatchingViewer {
    HeadlessContext* context;
    std::unique_ptr<Blob> shown;
    std::unique_ptr<Renderer> renderer;
    std::string message;
    int reloaded = 0, failed = 0;

    WatchingViewer(HeadlessContext* gl, Blob first)
        : context(gl), shown(std::make_unique<Blob>(std::move(first))) {
        if (context) {
            Result<std::unique_ptr<Renderer>> made = Renderer::create(shown->view);
            if (made) renderer = std::move(*made);
        }
    }

    // One poll's outcome, as `orrery view --watch` takes it.
    void take(Result<Blob> polled) {
        if (!polled) {
            message = polled.error().what;
            ++failed;
            return;
        }
        auto loaded = std::make_unique<Blob>(std::move(polled).value());
        std::unique_ptr<Renderer> next;
        if (context) {
            Result<std::unique_ptr<Renderer>> made = Renderer::create(loaded->view);
            ASSERT_TRUE(made) << made.error().what;
            next = std::move(*made);
        }
        renderer = std::move(next); // the old renderer refers to the old blob: first
        shown = std::move(loaded);
        message.clear();
        ++reloaded;
    }
};

TEST(Reload, ThousandReloadsKeepMemoryFlat) {
    const std::string dir = test::tmp_path("reload");
    fs::remove_all(dir);
    fs::create_directories(dir);
    const ReloadFiles files = make_reload_files(dir);
    ASSERT_FALSE(files.a.empty());
    ASSERT_FALSE(files.b.empty());

    Result<std::unique_ptr<HeadlessContext>> made_context = test::make_test_context();
    if (!made_context)
        std::cout << "no headless GL context (" << made_context.error().what << "): no Renderer\n";
    std::unique_ptr<HeadlessContext> context = made_context ? std::move(*made_context) : nullptr;

    const std::string path = dir + "/scene.orb";
    write_bytes(path, files.a, files.a.size());
    Result<Blob> first = load_blob(path, LoadMode::Copy);
    ASSERT_TRUE(first) << first.error().what;
    WatchingViewer viewer(context.get(), std::move(*first));

    BlobWatcher watcher(path, 0.0);
    const fs::file_time_type base = fs::last_write_time(path);
    uint64_t after_100 = 0;
    constexpr int kReloads = 1000;
    for (int i = 1; i <= kReloads; ++i) {
        write_version(path, i, files);
        // A stamp of its own, so that no two versions share a modification time.
        fs::last_write_time(path, base + std::chrono::seconds(i));
        std::optional<Result<Blob>> polled = watcher.poll(double(i));
        ASSERT_TRUE(polled) << "reload " << i << " was not seen";
        ASSERT_NO_FATAL_FAILURE(viewer.take(std::move(*polled)));
        if (i == 100) after_100 = resident_bytes();
    }
    const uint64_t at_end = resident_bytes();
    EXPECT_EQ(viewer.reloaded, kReloads / 2);
    EXPECT_EQ(viewer.failed, kReloads / 2);
    std::cout << "resident after 100 reloads " << after_100 / 1024 << " KiB, after " << kReloads
              << " " << at_end / 1024 << " KiB ("
              << (double(at_end) / double(after_100) - 1.0) * 100.0 << "%), renderer "
              << (context ? "on a headless EGL context" : "none") << "\n";
#if defined(__SANITIZE_ADDRESS__)
    // AddressSanitizer keeps freed memory in quarantine (256 MB by default) and its own
    // bookkeeping beside it: resident memory grows without a leak (65% in the CI's ASan run).
    // The reloads above still run under it; the normal build checks the memory.
    std::cout << "(resident memory not checked under AddressSanitizer)\n";
#else
    EXPECT_LE(double(at_end), double(after_100) * 1.05);
#endif
    viewer.renderer.reset();
    if (context) test::expect_no_gl_errors(*context);
}

} // namespace
} // namespace orrery
