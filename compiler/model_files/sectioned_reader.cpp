// Sectioned indexed text: "Vertices: N" and N positions, optional "Normals: N" and
// "TexCoords: N" with one per vertex, "Indices: N" and the triangles' indices, in any order.
#include "model_files/model_readers.h"

#include <cctype>
#include <cmath>

namespace orrery {
namespace {

enum Section { kVertices, kNormals, kTexCoords, kIndices, kSectionCount };

constexpr const char* kSectionName[kSectionCount] = {"Vertices", "Normals", "TexCoords", "Indices"};
constexpr size_t kPerItem[kSectionCount] = {3, 3, 2, 1};

// The section a header line names (its word before ':', any case), or -1.
int section_of(std::string_view line, std::string_view& after_colon) {
    const size_t colon = line.find(':');
    if (colon == std::string_view::npos) return -1;
    std::string name(line.substr(0, colon));
    while (!name.empty() && (name.back() == ' ' || name.back() == '\t'))
        name.pop_back();
    for (char& c : name)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    after_colon = line.substr(colon + 1);
    if (name == "vertices" || name == "vertexes") return kVertices;
    if (name == "normals") return kNormals;
    if (name == "texcoords" || name == "uvs") return kTexCoords;
    if (name == "indices") return kIndices;
    return -1;
}

struct SectionData {
    int header_line = 0; // 0: the file has no such section
    bool has_count = false;
    uint64_t count = 0;
    std::vector<double> numbers;
    std::vector<int> number_line; // for indices only: where each was written
};

} // namespace

bool is_section_header(std::string_view line) {
    std::string_view after;
    return section_of(line, after) >= 0;
}

std::optional<Mesh> read_sectioned(const std::string& text, ReadReport& report) {
    LineReader lines(text);
    TextLine line;
    auto fail = [&](int at, const std::string& message) {
        report.error_line = at;
        report.error = message;
        return std::nullopt;
    };

    SectionData sections[kSectionCount];
    int current = -1;
    std::vector<double> f;
    std::string_view bad;
    while (lines.next(line)) {
        std::string_view after;
        const int section = section_of(line.text, after);
        if (section >= 0) {
            SectionData& s = sections[section];
            if (s.header_line != 0)
                return fail(line.number, std::string("a second '") + kSectionName[section] +
                                             ":' section (the first is on line " +
                                             std::to_string(s.header_line) + ")");
            s.header_line = line.number;
            const std::vector<std::string_view> words = split_words(after, false);
            if (words.size() > 1 ||
                (words.size() == 1 && !parse_whole(words[0], UINT64_MAX, s.count)))
                return fail(line.number, std::string("expected '") + kSectionName[section] +
                                             ": N', N the number of " +
                                             (section == kIndices ? "indices" : "items") +
                                             " on the lines that follow");
            s.has_count = words.size() == 1;
            if (s.count > kMaxModelCount)
                return fail(line.number, "the count " + std::to_string(s.count) +
                                             " is more than the " + std::to_string(kMaxModelCount) +
                                             " orreryc allows");
            current = section;
            continue;
        }
        if (current < 0)
            return fail(line.number,
                        "expected a section header ('Vertices: N', 'Normals: N', 'TexCoords: "
                        "N' or 'Indices: N') before " +
                            quote_line(line.text));
        if (!parse_number_line(line.text, f, bad))
            return fail(line.number, "'" + std::string(bad) + "' is not a finite number");
        SectionData& s = sections[current];
        for (double value : f) {
            if (current == kIndices) {
                if (!(value >= 0.0) || value != std::floor(value) || value > double(UINT32_MAX - 1))
                    return fail(line.number, "an index must be a whole number >= 0, not " +
                                                 std::to_string(value));
                s.number_line.push_back(line.number);
            }
            s.numbers.push_back(value);
            if (s.numbers.size() > kMaxModelCount * 3)
                return fail(line.number, "more than the " + std::to_string(kMaxModelCount) + " " +
                                             kSectionName[current] + " orreryc allows");
            // Checked as each normal is completed, while its line is known.
            if (current == kNormals && s.numbers.size() % 3 == 0 &&
                s.numbers[s.numbers.size() - 1] == 0.0 && s.numbers[s.numbers.size() - 2] == 0.0 &&
                s.numbers[s.numbers.size() - 3] == 0.0)
                return fail(line.number, "a normal is zero");
        }
    }

    for (int i = 0; i < kSectionCount; ++i) {
        const SectionData& s = sections[i];
        if (s.header_line == 0) continue;
        const size_t per_item = kPerItem[i];
        const std::string name = std::string("'") + kSectionName[i] + ":'";
        if (s.numbers.size() % per_item != 0)
            return fail(s.header_line, name + " has " + std::to_string(s.numbers.size()) +
                                           " numbers, not " + std::to_string(per_item) +
                                           " for each item");
        const uint64_t items = s.numbers.size() / per_item;
        if (i == kIndices && s.has_count && s.count * 3 == items && items != 0) {
            // Some generators count the triangles here rather than the indices; accepted.
            report.add_note("'Indices: " + std::to_string(s.count) +
                            "' taken as the number of triangles");
        } else if (s.has_count && s.count != items) {
            return fail(s.header_line, name + " announces " + std::to_string(s.count) + ", but " +
                                           std::to_string(items) + " follow");
        }
    }
    const SectionData& vertices = sections[kVertices];
    const SectionData& normals = sections[kNormals];
    const SectionData& uvs = sections[kTexCoords];
    const SectionData& index = sections[kIndices];
    if (vertices.header_line == 0) return fail(0, "no 'Vertices:' section");
    if (index.header_line == 0) return fail(0, "no 'Indices:' section");
    const size_t vertex_count = vertices.numbers.size() / 3;
    for (const SectionData* s : {&normals, &uvs}) {
        const size_t per_item = s == &normals ? 3 : 2;
        if (s->header_line != 0 && s->numbers.size() / per_item != vertex_count)
            return fail(s->header_line,
                        std::string("'") + (s == &normals ? "Normals" : "TexCoords") + ":' gives " +
                            std::to_string(s->numbers.size() / per_item) + " for " +
                            std::to_string(vertex_count) + " vertices: there must be one each");
    }
    if (index.numbers.empty()) return fail(index.header_line, "no indices: nothing to draw");
    if (index.numbers.size() % 3 != 0)
        return fail(index.header_line, std::to_string(index.numbers.size()) +
                                           " indices do not make whole triangles (three each)");

    std::vector<uint32_t> indices(index.numbers.size());
    for (size_t i = 0; i < indices.size(); ++i)
        indices[i] = static_cast<uint32_t>(index.numbers[i]);
    const uint32_t base = index_base(indices, vertex_count);
    if (base == 1)
        report.add_note("indices taken as counted from 1 (none is 0 and the largest is the "
                        "number of vertices)");
    for (size_t i = 0; i < indices.size(); ++i) {
        indices[i] -= base;
        if (indices[i] >= vertex_count)
            return fail(index.number_line[i], "index " + std::to_string(indices[i] + base) +
                                                  " is past the " + std::to_string(vertex_count) +
                                                  " vertices (counted from " +
                                                  std::to_string(base) + ")");
    }

    std::vector<glm::vec3> positions(vertex_count), normal_values;
    std::vector<glm::vec2> uv_values;
    for (size_t i = 0; i < vertex_count; ++i)
        positions[i] = glm::vec3(vertices.numbers[3 * i], vertices.numbers[3 * i + 1],
                                 vertices.numbers[3 * i + 2]);
    if (normals.header_line != 0) {
        normal_values.resize(vertex_count);
        for (size_t i = 0; i < vertex_count; ++i)
            normal_values[i] = glm::vec3(normals.numbers[3 * i], normals.numbers[3 * i + 1],
                                         normals.numbers[3 * i + 2]);
    }
    if (uvs.header_line != 0) {
        uv_values.resize(vertex_count);
        for (size_t i = 0; i < vertex_count; ++i)
            uv_values[i] = glm::vec2(uvs.numbers[2 * i], uvs.numbers[2 * i + 1]);
    }
    return assemble_mesh(positions, normal_values, uv_values, std::move(indices), false, report);
}

} // namespace orrery
