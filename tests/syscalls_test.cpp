// What the programs ask of the kernel, seen through strace: every `orrery` command runs in the
// one process it was started as (one execve: no re-execution to change its own environment),
// and a plain compile writes its blob without waiting for the disk (no fsync) while
// `orreryc --fsync` does. Skips where strace is missing or may not trace (some containers).
#include "test_util.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

namespace orrery {
namespace {

namespace fs = std::filesystem;
using test::bin_path;
using test::contains;
using test::read_text;
using test::run;
using test::sh_quote;
using test::tmp_path;
using test::write_text;

bool strace_works() {
    return run("strace -f -o /dev/null true").status == 0;
}

// Runs `command` under `strace -f -e trace=CALLS`, logging to `log`, and returns the calls it
// made, one a line (the program's own output is discarded).
std::vector<std::string> traced_calls(const std::string& log, const std::string& calls,
                                      const std::string& command, int& status) {
    fs::remove(log);
    status = run("strace -f -qq -o " + sh_quote(log) + " -e trace=" + calls + " " + command +
                 " >/dev/null")
                 .status;
    std::vector<std::string> lines;
    std::istringstream in(read_text(log));
    for (std::string line; std::getline(in, line);)
        if (!line.empty() && !contains(line, "+++ exited") && !contains(line, "--- SIG"))
            lines.push_back(line);
    return lines;
}

class Syscalls : public ::testing::Test {
  protected:
    void SetUp() override {
        if (!strace_works()) GTEST_SKIP() << "strace is not installed or may not trace here";
        // A folder per test: ctest runs them in parallel.
        dir_ = tmp_path(std::string("syscalls_") +
                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
        scene_ = dir_ + "/scene.xml";
        write_text(scene_, R"(<world><window width="64" height="48"/>
  <camera><position x="0" y="0" z="5"/><lookAt x="0" y="0" z="0"/></camera>
  <group><models><model file="box.3d"/></models></group></world>)");
        ASSERT_EQ(run(bin_path("generator") + " box 1 2 " + sh_quote(dir_ + "/box.3d")).status, 0);
        blob_ = dir_ + "/scene.orb";
        log_ = dir_ + "/strace.log";
        ASSERT_EQ(
            run(bin_path("orreryc") + " " + sh_quote(scene_) + " -o " + sh_quote(blob_)).status, 0);
    }
    std::string dir_, scene_, blob_, log_;
};

TEST_F(Syscalls, EveryOrreryCommandIsOneExecve) {
    const std::string orrery = bin_path("orrery");
    const std::string blob = sh_quote(blob_);
    const std::vector<std::string> commands = {
        "--help",
        "--version",
        "view --help",
        "info " + blob,
        "info --json " + blob,
        "render " + blob + " -o " + sh_quote(dir_ + "/frame.png"),
        "bench " + blob + " --frames 2",
        "export " + blob + " -o " + sh_quote(dir_ + "/scene.glb"),
        "info " + sh_quote(dir_ + "/missing.orb"),
        // No display here: the viewer refuses, in the same one process.
        "view " + blob + " --screenshot-after 1",
    };
    for (const std::string& args : commands) {
        int status = 0;
        const std::vector<std::string> execs = traced_calls(
            log_, "execve", "env -u DISPLAY -u WAYLAND_DISPLAY " + orrery + " " + args, status);
        // The first execve is env's own; the second starts orrery.
        ASSERT_GE(execs.size(), 1u) << args;
        size_t orrery_execs = 0;
        for (const std::string& line : execs)
            orrery_execs += contains(line, "execve(\"" + orrery + "\"");
        EXPECT_EQ(orrery_execs, 1u) << "orrery " << args << ":\n"
                                    << [&] {
                                           std::string all;
                                           for (const std::string& line : execs)
                                               all += line + "\n";
                                           return all;
                                       }();
    }
}

TEST_F(Syscalls, PlainCompileDoesNotFsyncAndFsyncFlagDoes) {
    const std::string orreryc = bin_path("orreryc") + " " + sh_quote(scene_);
    int status = 0;
    const std::vector<std::string> plain =
        traced_calls(log_, "fsync,fdatasync,sync_file_range,syncfs",
                     orreryc + " -o " + sh_quote(dir_ + "/a.orb"), status);
    EXPECT_EQ(status, 0);
    EXPECT_TRUE(plain.empty()) << plain.front();
    EXPECT_TRUE(fs::exists(dir_ + "/a.orb"));

    const std::vector<std::string> synced = traced_calls(
        log_, "fsync,fdatasync", orreryc + " --fsync -o " + sh_quote(dir_ + "/b.orb"), status);
    EXPECT_EQ(status, 0);
    // The blob, then its folder (for the rename).
    EXPECT_GE(synced.size(), 2u);
    for (const std::string& line : synced)
        EXPECT_TRUE(contains(line, "= 0")) << line;
    EXPECT_EQ(read_text(dir_ + "/a.orb"), read_text(dir_ + "/b.orb"));

    // A depfile is written the same way.
    const std::vector<std::string> with_deps = traced_calls(
        log_, "fsync,fdatasync",
        orreryc + " --fsync -o " + sh_quote(dir_ + "/c.orb") + " --deps " + sh_quote(dir_ + "/c.d"),
        status);
    EXPECT_EQ(status, 0);
    EXPECT_GE(with_deps.size(), 4u);
}

} // namespace
} // namespace orrery
