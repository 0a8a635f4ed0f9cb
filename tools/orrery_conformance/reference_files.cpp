// Which capture goes with a test.
#include "conformance.h"

#include <filesystem>

namespace orrery::conformance {
std::string find_reference(const std::string& xml_path) {
    namespace fs = std::filesystem;
    const fs::path xml(xml_path);
    const std::string stem = xml.stem().string();
    std::vector<fs::path> candidates{xml.parent_path() / (stem + ".png")};
    if (stem.rfind("test_", 0) == 0)
        candidates.push_back(xml.parent_path() / (stem.substr(5) + ".png"));
    for (const fs::path& p : candidates) {
        std::error_code ec;
        if (fs::is_regular_file(p, ec)) return p.string();
    }
    return {};
}

} // namespace orrery::conformance
