#include "model_files/model_text.h"

#include "model_files/vertex_normals.h"

#include <glm/geometric.hpp>
#include <meshoptimizer.h>

#include <algorithm>
#include <cfloat>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>

namespace orrery {

bool LineReader::next(TextLine& out) {
    while (!rest.empty()) {
        const size_t nl = rest.find('\n');
        std::string_view text = rest.substr(0, nl);
        rest = nl == std::string_view::npos ? std::string_view() : rest.substr(nl + 1);
        ++line;
        const size_t first = text.find_first_not_of(" \t\r");
        if (first == std::string_view::npos) continue;
        text = text.substr(first, text.find_last_not_of(" \t\r") + 1 - first);
        if (skip_hash_comments && text.front() == '#') continue;
        out = {text, line};
        return true;
    }
    return false;
}

void split_words(std::string_view line, bool commas, std::vector<std::string_view>& words) {
    const char* separators = commas ? " \t\r," : " \t\r";
    words.clear();
    size_t at = line.find_first_not_of(separators);
    while (at != std::string_view::npos) {
        const size_t end = line.find_first_of(separators, at);
        words.push_back(line.substr(at, end == std::string_view::npos ? end : end - at));
        at = end == std::string_view::npos ? end : line.find_first_not_of(separators, end);
    }
}

bool parse_number(std::string_view word, double& out) {
    // from_chars takes no '+' sign; files written by hand or by printf("%+f") have them.
    if (word.size() > 1 && word[0] == '+' && word[1] != '-' && word[1] != '+')
        word.remove_prefix(1);
    if (word.empty()) return false;
    const char* end = word.data() + word.size();
    double value = 0.0;
    const auto [stop, ec] = std::from_chars(word.data(), end, value);
    if (stop != end) return false;
    if (ec == std::errc::result_out_of_range) {
        // Out of range is either an overflow (refused) or an underflow to a tiny or zero value,
        // which is a fine coordinate; strtod tells them apart.
        const std::string copy(word);
        value = std::strtod(copy.c_str(), nullptr);
    } else if (ec != std::errc()) {
        return false;
    }
    // Meshes keep floats: a number past FLT_MAX would become infinite there.
    if (!std::isfinite(value) || std::fabs(value) > double(FLT_MAX)) return false;
    out = value;
    return true;
}

bool parse_whole(std::string_view word, uint64_t limit, uint64_t& out) {
    if (word.empty() || word[0] < '0' || word[0] > '9') return false;
    const char* end = word.data() + word.size();
    uint64_t value = 0;
    const auto [stop, ec] = std::from_chars(word.data(), end, value);
    if (stop != end || ec != std::errc() || value > limit) return false;
    out = value;
    return true;
}

bool parse_number_line(std::string_view line, std::vector<double>& out, std::string_view& bad) {
    out.clear();
    constexpr const char* kSeparators = " \t\r,";
    for (size_t at = line.find_first_not_of(kSeparators); at != std::string_view::npos;) {
        const size_t end = line.find_first_of(kSeparators, at);
        const std::string_view word =
            line.substr(at, end == std::string_view::npos ? end : end - at);
        double value = 0.0;
        if (!parse_number(word, value)) {
            bad = word;
            return false;
        }
        out.push_back(value);
        at = end == std::string_view::npos ? end : line.find_first_not_of(kSeparators, end);
    }
    return true;
}

std::string quote_line(std::string_view text) {
    constexpr size_t kMax = 60;
    std::string out = "'";
    for (size_t i = 0; i < text.size() && i < kMax; ++i) {
        const unsigned char c = static_cast<unsigned char>(text[i]);
        out += c >= 0x20 && c < 0x7f ? static_cast<char>(c) : '?';
    }
    out += text.size() > kMax ? "...'" : "'";
    return out;
}

uint32_t index_base(const std::vector<uint32_t>& indices, uint64_t vertex_count) {
    if (indices.empty()) return 0;
    if (std::find(indices.begin(), indices.end(), 0u) != indices.end()) return 0;
    const uint32_t largest = *std::max_element(indices.begin(), indices.end());
    return uint64_t(largest) == vertex_count ? 1 : 0;
}

glm::vec3 unit_normal(glm::vec3 n) {
    const glm::dvec3 d(n);
    const double length = glm::length(d);
    if (!(length > 0.0) || !std::isfinite(length)) return {0.0f, 1.0f, 0.0f};
    // One that is unit already keeps its exact bits, so files round-trip.
    if (std::fabs(length - 1.0) <= 1e-7) return n;
    return glm::vec3(d / length);
}

Mesh assemble_mesh(const std::vector<glm::vec3>& positions, const std::vector<glm::vec3>& normals,
                   const std::vector<glm::vec2>& uvs, std::vector<uint32_t> indices, bool weld,
                   ReadNotes& notes) {
    if (normals.empty())
        notes.add("normals computed, smooth within " +
                  std::to_string(static_cast<int>(kCreaseAngleDegrees)) + " degrees");
    if (uvs.empty()) notes.add("texture coordinates absent, set to 0");
    if (normals.empty()) return compute_vertex_normals(positions, uvs, indices);

    Mesh mesh;
    mesh.vertices.resize(positions.size());
    for (size_t i = 0; i < positions.size(); ++i) {
        Vertex& v = mesh.vertices[i];
        v.position = positions[i];
        v.normal = unit_normal(normals[i]);
        if (!uvs.empty()) v.uv = uvs[i];
    }
    mesh.indices = std::move(indices);
    if (weld) weld_identical_vertices(mesh);
    return mesh;
}

} // namespace orrery
