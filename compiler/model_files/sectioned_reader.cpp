// Sectioned indexed text: "Vertices: N" and N positions, optional "Normals: N" and
// "TexCoords: N" with one per vertex, "Indices: N" and the triangles' indices, in any order.
#include "model_files/model_readers.h"

#include <array>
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

namespace {

using Sections = std::array<SectionData, kSectionCount>;

// A section's header line: where the section starts and its count, if it has one.
Result<void> read_header(const TextLine& line, int section, std::string_view after,
                         Sections& sections) {
    SectionData& s = sections[section];
    if (s.header_line != 0)
        return Error{std::string("a second '") + kSectionName[section] +
                         ":' section (the first is on line " + std::to_string(s.header_line) + ")",
                     line.number};
    s.header_line = line.number;
    const std::vector<std::string_view> words = split_words(after, false);
    if (words.size() > 1 || (words.size() == 1 && !parse_whole(words[0], UINT64_MAX, s.count)))
        return Error{std::string("expected '") + kSectionName[section] + ": N', N the number of " +
                         (section == kIndices ? "indices" : "items") + " on the lines that follow",
                     line.number};
    s.has_count = words.size() == 1;
    if (s.count > kMaxModelCount)
        return Error{"the count " + std::to_string(s.count) + " is more than the " +
                         std::to_string(kMaxModelCount) + " orreryc allows",
                     line.number};
    return {};
}

// One line of numbers in the section `current`.
Result<void> read_numbers(const TextLine& line, int current, std::vector<double>& f,
                          SectionData& s) {
    std::string_view bad;
    if (!parse_number_line(line.text, f, bad))
        return Error{"'" + std::string(bad) + "' is not a finite number", line.number};
    for (double value : f) {
        if (current == kIndices) {
            if (!(value >= 0.0) || value != std::floor(value) || value > double(UINT32_MAX - 1))
                return Error{"an index must be a whole number >= 0, not " + std::to_string(value),
                             line.number};
            s.number_line.push_back(line.number);
        }
        s.numbers.push_back(value);
        if (s.numbers.size() > kMaxModelCount * 3)
            return Error{"more than the " + std::to_string(kMaxModelCount) + " " +
                             kSectionName[current] + " orreryc allows",
                         line.number};
        // Checked as each normal is completed, while its line is known.
        const size_t n = s.numbers.size();
        if (current == kNormals && n % 3 == 0 && s.numbers[n - 1] == 0.0 &&
            s.numbers[n - 2] == 0.0 && s.numbers[n - 3] == 0.0)
            return Error{"a normal is zero", line.number};
    }
    return {};
}

Result<void> read_sections(const std::string& text, Sections& sections) {
    LineReader lines(text);
    TextLine line;
    int current = -1;
    std::vector<double> f;
    while (lines.next(line)) {
        std::string_view after;
        const int section = section_of(line.text, after);
        if (section >= 0) {
            if (Result<void> r = read_header(line, section, after, sections); !r) return r;
            current = section;
            continue;
        }
        if (current < 0)
            return Error{"expected a section header ('Vertices: N', 'Normals: N', 'TexCoords: "
                         "N' or 'Indices: N') before " +
                             quote_line(line.text),
                         line.number};
        if (Result<void> r = read_numbers(line, current, f, sections[current]); !r) return r;
    }
    return {};
}

// Every section holds whole items, as many as its header announces, and one normal and one UV
// per vertex.
Result<void> check_sections(const Sections& sections, ReadNotes& notes) {
    for (int i = 0; i < kSectionCount; ++i) {
        const SectionData& s = sections[i];
        if (s.header_line == 0) continue;
        const size_t per_item = kPerItem[i];
        const std::string name = std::string("'") + kSectionName[i] + ":'";
        if (s.numbers.size() % per_item != 0)
            return Error{name + " has " + std::to_string(s.numbers.size()) + " numbers, not " +
                             std::to_string(per_item) + " for each item",
                         s.header_line};
        const uint64_t items = s.numbers.size() / per_item;
        if (i == kIndices && s.has_count && s.count * 3 == items && items != 0) {
            // Some generators count the triangles here rather than the indices; accepted.
            notes.add("'Indices: " + std::to_string(s.count) +
                      "' taken as the number of triangles");
        } else if (s.has_count && s.count != items) {
            return Error{name + " announces " + std::to_string(s.count) + ", but " +
                             std::to_string(items) + " follow",
                         s.header_line};
        }
    }
    if (sections[kVertices].header_line == 0) return Error{"no 'Vertices:' section"};
    const SectionData& index = sections[kIndices];
    if (index.header_line == 0) return Error{"no 'Indices:' section"};
    const size_t vertex_count = sections[kVertices].numbers.size() / 3;
    for (int i : {kNormals, kTexCoords}) {
        const SectionData& s = sections[i];
        if (s.header_line != 0 && s.numbers.size() / kPerItem[i] != vertex_count)
            return Error{std::string("'") + kSectionName[i] + ":' gives " +
                             std::to_string(s.numbers.size() / kPerItem[i]) + " for " +
                             std::to_string(vertex_count) + " vertices: there must be one each",
                         s.header_line};
    }
    if (index.numbers.empty()) return Error{"no indices: nothing to draw", index.header_line};
    if (index.numbers.size() % 3 != 0)
        return Error{std::to_string(index.numbers.size()) +
                         " indices do not make whole triangles (three each)",
                     index.header_line};
    return {};
}

// The triangles' indices counted from 0, each naming one of the vertices.
Result<std::vector<uint32_t>> read_indices(const SectionData& index, size_t vertex_count,
                                           ReadNotes& notes) {
    std::vector<uint32_t> indices(index.numbers.size());
    for (size_t i = 0; i < indices.size(); ++i)
        indices[i] = static_cast<uint32_t>(index.numbers[i]);
    const uint32_t base = index_base(indices, vertex_count);
    if (base == 1)
        notes.add("indices taken as counted from 1 (none is 0 and the largest is the number of "
                  "vertices)");
    for (size_t i = 0; i < indices.size(); ++i) {
        indices[i] -= base;
        if (indices[i] >= vertex_count)
            return Error{"index " + std::to_string(indices[i] + base) + " is past the " +
                             std::to_string(vertex_count) + " vertices (counted from " +
                             std::to_string(base) + ")",
                         index.number_line[i]};
    }
    return indices;
}

} // namespace

Result<Mesh> read_sectioned(const std::string& text, ReadNotes& notes) {
    Sections sections;
    if (Result<void> r = read_sections(text, sections); !r) return r.error();
    if (Result<void> r = check_sections(sections, notes); !r) return r.error();
    const SectionData& vertices = sections[kVertices];
    const SectionData& normals = sections[kNormals];
    const SectionData& uvs = sections[kTexCoords];
    const size_t vertex_count = vertices.numbers.size() / 3;
    Result<std::vector<uint32_t>> indices = read_indices(sections[kIndices], vertex_count, notes);
    if (!indices) return indices.error();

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
    return assemble_mesh(positions, normal_values, uv_values, std::move(indices).value(), false,
                         notes);
}

} // namespace orrery
