// Helpers shared by the tests: temporary files, text searches, running the command-line
// tools, and aligned copies of bytes.
#pragma once

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace orrery::test {

// A copy of `size` bytes that starts on a 64-byte boundary, as a mapped blob does (the blob
// reader requires its sections aligned); a string's or a vector's bytes need not be.
class AlignedBytes {
  public:
    AlignedBytes(const void* data, size_t size) : blocks_(size / 64 + 1), size_(size) {
        if (size) std::memcpy(blocks_.data(), data, size);
    }
    explicit AlignedBytes(const std::vector<uint8_t>& bytes)
        : AlignedBytes(bytes.data(), bytes.size()) {}
    uint8_t* data() { return blocks_.data()->bytes; }
    size_t size() const { return size_; }

  private:
    struct alignas(64) Block {
        uint8_t bytes[64];
    };
    std::vector<Block> blocks_;
    size_t size_;
};

inline std::string tmp_path(const std::string& name) {
    return std::string(ORRERY_TEST_TMP_DIR) + "/" + name;
}

inline std::string bin_path(const std::string& tool) {
    return std::string(ORRERY_BIN_DIR) + "/" + tool;
}

// Writes a temporary file beside `path` and renames it over `path`. ctest runs a suite's tests
// in processes side by side, and many write the same scene or blob: a rewrite in place would
// cut short a file another test is reading or has mapped (SIGBUS), a rename never does.
inline void write_text(const std::string& path, const std::string& text) {
    const std::string temporary = path + ".test-tmp-" + std::to_string(::getpid());
    { std::ofstream(temporary, std::ios::binary) << text; }
    std::rename(temporary.c_str(), path.c_str());
}

inline std::string read_text(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream out;
    out << in.rdbuf();
    return out.str();
}

inline bool file_exists(const std::string& path) {
    return std::ifstream(path).good();
}

inline bool contains(const std::string& text, const std::string& piece) {
    return text.find(piece) != std::string::npos;
}

// `s` in single quotes, for a shell command line (paths with spaces or double quotes). Not
// named `quoted`: argument-dependent lookup would find std::quoted for std::string arguments.
inline std::string sh_quote(const std::string& s) {
    return "'" + s + "'";
}

struct CommandResult {
    int status = -1;    // the process's exit status
    std::string output; // stdout and stderr together
};

// Runs a shell command line, capturing its output and exit status.
inline CommandResult run(const std::string& command) {
    CommandResult result;
    FILE* pipe = popen((command + " 2>&1").c_str(), "r");
    if (!pipe) return result;
    char buffer[4096];
    size_t n;
    while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0)
        result.output.append(buffer, n);
    int raw = pclose(pipe);
    result.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    return result;
}

} // namespace orrery::test
