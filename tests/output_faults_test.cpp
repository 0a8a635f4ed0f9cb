// The compiler's output under faults: a compile killed with SIGKILL at any moment leaves the
// previous blob or none, never a partial one, and no pile of temporary files; two compiles
// writing one output at once leave one of their two blobs, whole; a blob is the same bytes
// every time (the compiler runs on one thread, so there is no thread count to vary).
#include "test_util.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace orrery {
namespace {

namespace fs = std::filesystem;
using test::bin_path;
using test::file_exists;
using test::read_text;
using test::tmp_path;
using test::write_text;

std::string dir_for(const std::string& name) {
    const std::string dir = tmp_path("faults/" + name);
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

// Starts `orreryc SCENE -o OUT`, its output to /dev/null; returns its pid.
pid_t start_compile(const std::string& scene, const std::string& out) {
    const std::string orreryc = bin_path("orreryc");
    const pid_t pid = fork();
    if (pid == 0) {
        const int null = ::open("/dev/null", O_WRONLY);
        ::dup2(null, 1);
        ::dup2(null, 2);
        execl(orreryc.c_str(), orreryc.c_str(), scene.c_str(), "-o", out.c_str(),
              static_cast<char*>(nullptr));
        _exit(127);
    }
    return pid;
}

int wait_for(pid_t pid) {
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    return status;
}

bool exited_ok(int status) {
    return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

// The whole file, in one read (a 59 MB blob, 50 times).
std::string read_bytes(const std::string& path) {
    std::string bytes;
    FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) return bytes;
    std::fseek(f, 0, SEEK_END);
    bytes.resize(size_t(std::ftell(f)));
    std::fseek(f, 0, SEEK_SET);
    bytes.resize(std::fread(bytes.data(), 1, bytes.size(), f));
    std::fclose(f);
    return bytes;
}

// The temporary files a compile to `out` may leave: OUT.orreryc-tmp-PID-XXXXXX.
std::vector<std::string> temp_files(const std::string& out) {
    std::vector<std::string> found;
    const std::string prefix = fs::path(out).filename().string() + ".orreryc-tmp-";
    for (const auto& entry : fs::directory_iterator(fs::path(out).parent_path()))
        if (entry.path().filename().string().rfind(prefix, 0) == 0)
            found.push_back(entry.path().string());
    return found;
}

// A 59 MB blob: long enough to compile that a kill lands in every stage.
const char* const kLargeScene =
    "<world>\n<group>\n<models>\n<model file=\"sphere_1_1024_1024.3d\"/>\n</models>\n"
    "</group>\n</world>\n";

TEST(OutputFaults, KilledCompileLeavesThePreviousBlobOrNone) {
    const std::string d = dir_for("kill");
    const std::string scene = d + "/large.xml", out = d + "/large.orb";
    write_text(scene, kLargeScene);

    // The whole compile, timed (the fastest of three: writing and fsyncing 59 MB varies with
    // the disk's load): the kills are spread over it.
    double seconds = 1e9;
    for (int i = 0; i < 3; ++i) {
        const auto start = std::chrono::steady_clock::now();
        ASSERT_TRUE(exited_ok(wait_for(start_compile(scene, out))));
        seconds = std::min(
            seconds,
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    const std::string complete = read_bytes(out);
    ASSERT_GT(complete.size(), size_t(50) << 20);
    fs::copy_file(out, d + "/complete.orb");

    std::mt19937 random(20261216);
    std::uniform_real_distribution<double> moment(0.0, seconds);
    int absent = 0, previous = 0, killed = 0, finished = 0;
    size_t most_temps = 0;
    for (int run = 0; run < 50; ++run) {
        // One run in five starts from no output at all: it must stay absent or become whole.
        // Four runs in five start from the previous blob, one from none.
        if (run % 5 == 0) {
            fs::remove(out);
        } else if (!file_exists(out)) {
            fs::copy_file(d + "/complete.orb", out + ".previous");
            fs::rename(out + ".previous", out);
        }
        const bool had_output = file_exists(out);
        const pid_t pid = start_compile(scene, out);
        std::this_thread::sleep_for(std::chrono::duration<double>(moment(random)));
        ::kill(pid, SIGKILL);
        const int status = wait_for(pid);
        (WIFSIGNALED(status) ? killed : finished) += 1;
        if (!file_exists(out)) {
            EXPECT_FALSE(had_output) << "run " << run << ": the previous blob disappeared";
            ++absent;
        } else {
            // Compiles are deterministic: the previous blob and a finished new one are the
            // same bytes, and anything partial differs.
            EXPECT_TRUE(read_bytes(out) == complete) << "run " << run << ": a partial blob";
            ++previous;
        }
        most_temps = std::max(most_temps, temp_files(out).size());
    }
    // A killed compile may leave its temporary file; the next compile removes it.
    EXPECT_LE(most_temps, size_t(1)) << "temporary files accumulate";
    ASSERT_TRUE(exited_ok(wait_for(start_compile(scene, out))));
    EXPECT_TRUE(temp_files(out).empty());
    EXPECT_TRUE(read_bytes(out) == complete);
    std::cout << "compile " << seconds << " s; 50 runs: " << killed << " killed, " << finished
              << " finished first; output absent " << absent << ", whole " << previous
              << "; at most " << most_temps << " temporary file(s) left\n";
    EXPECT_GE(killed, 20) << "most kills should land during the compile";
}

TEST(OutputFaults, ConcurrentCompilesToOneOutput) {
    const std::string d = dir_for("concurrent");
    const std::string a = d + "/a.xml", b = d + "/b.xml", out = d + "/out.orb";
    write_text(a, "<world>\n<group><models><model file=\"sphere_1_256_256.3d\"/></models></group>"
                  "\n</world>\n");
    write_text(b, "<world>\n<group><models><model file=\"torus_1_0.3_256_256.3d\"/></models>"
                  "</group>\n</world>\n");
    ASSERT_TRUE(exited_ok(wait_for(start_compile(a, d + "/a.orb"))));
    ASSERT_TRUE(exited_ok(wait_for(start_compile(b, d + "/b.orb"))));
    const std::string blob_a = read_text(d + "/a.orb"), blob_b = read_text(d + "/b.orb");
    ASSERT_NE(blob_a, blob_b);
    for (int round = 0; round < 6; ++round) {
        const pid_t first = start_compile(round % 2 ? a : b, out);
        const pid_t second = start_compile(round % 2 ? b : a, out);
        EXPECT_TRUE(exited_ok(wait_for(first)));
        EXPECT_TRUE(exited_ok(wait_for(second)));
        const std::string result = read_text(out);
        EXPECT_TRUE(result == blob_a || result == blob_b) << "round " << round;
        EXPECT_TRUE(temp_files(out).empty()) << "round " << round;
        const test::CommandResult info =
            test::run(test::sh_quote(bin_path("orrery")) + " info " + test::sh_quote(out));
        EXPECT_EQ(info.status, 0) << info.output;
    }
}

TEST(OutputFaults, BlobsAreTheSameBytesEveryRun) {
    const std::string d = dir_for("determinism");
    const std::string scene = std::string(ORRERY_SOURCE_DIR) + "/scenes/solar_system.xml";
    ASSERT_TRUE(file_exists(scene));
    std::string first;
    for (int run = 0; run < 3; ++run) {
        const std::string out = d + "/run" + std::to_string(run) + ".orb";
        ASSERT_TRUE(exited_ok(wait_for(start_compile(scene, out))));
        const std::string bytes = read_text(out);
        ASSERT_FALSE(bytes.empty());
        if (run == 0)
            first = bytes;
        else
            EXPECT_TRUE(bytes == first) << "run " << run << " differs from run 0";
    }
}

} // namespace
} // namespace orrery
