// The index line format: line 1 every 0-based index, each followed by a comma; then a count and
// that many positions "x y z", a count and that many normals, a count and that many UVs "u v".
// The normal and UV sections may be left out (from the end), as early versions of the generator
// did.
#include "model_files/model_readers.h"

namespace orrery {
namespace {

struct Section {
    const char* name;
    size_t per_item;
    bool normals; // a zero item is refused: it has no direction
};

constexpr Section kSections[] = {{"positions", 3, false}, {"normals", 3, true}, {"UVs", 2, false}};

// Reads one section: its count line and that many lines of `per_item` numbers into `out`.
// Returns false at the end of the file before the count line (the section is absent).
Result<bool> read_section(LineReader& lines, const Section& section, uint64_t expected,
                          std::vector<double>& out) {
    TextLine line;
    if (!lines.next(line)) return false;
    const std::vector<std::string_view> words = split_words(line.text, false);
    uint64_t count = 0;
    if (words.size() != 1 || !parse_whole(words[0], UINT64_MAX, count))
        return Error{std::string("expected the number of ") + section.name +
                         " (one whole number), not " + quote_line(line.text),
                     line.number};
    if (count > kMaxModelCount)
        return Error{"the count " + std::to_string(count) + " is more than the " +
                         std::to_string(kMaxModelCount) + " orreryc allows",
                     line.number};
    if (expected != UINT64_MAX && count != expected)
        return Error{std::to_string(count) + " " + section.name + " for " +
                         std::to_string(expected) + " positions: there must be one each",
                     line.number};
    const int count_line = line.number;
    std::vector<double> f;
    std::string_view bad;
    for (uint64_t i = 0; i < count; ++i) {
        if (!lines.next(line))
            return Error{"the file ends after " + std::to_string(i) + " of the " +
                             std::to_string(count) + " " + section.name + " counted on line " +
                             std::to_string(count_line),
                         lines.line};
        if (!parse_number_line(line.text, f, bad))
            return Error{"'" + std::string(bad) + "' is not a finite number", line.number};
        if (f.size() != section.per_item)
            return Error{std::string("a line of ") + section.name + " needs " +
                             std::to_string(section.per_item) + " numbers; this one has " +
                             std::to_string(f.size()),
                         line.number};
        if (section.normals && f[0] == 0.0 && f[1] == 0.0 && f[2] == 0.0)
            return Error{"a normal is zero", line.number};
        out.insert(out.end(), f.begin(), f.end());
    }
    return true;
}

// Line 1's indices; `line` is its number.
Result<std::vector<uint32_t>> read_index_words(const TextLine& line) {
    std::vector<uint32_t> indices;
    for (std::string_view word : split_words(line.text, true)) {
        uint64_t index = 0;
        if (!parse_whole(word, UINT32_MAX - 1, index))
            return Error{"'" + std::string(word) +
                             "' is not an index (a whole number, then a comma)",
                         line.number};
        indices.push_back(static_cast<uint32_t>(index));
        if (indices.size() > kMaxModelCount * 3)
            return Error{"more than the " + std::to_string(kMaxModelCount) +
                             " triangles orreryc allows",
                         line.number};
    }
    if (indices.size() % 3 != 0)
        return Error{std::to_string(indices.size()) +
                         " indices do not make whole triangles (three each)",
                     line.number};
    return indices;
}

} // namespace

bool is_index_line(std::string_view line) {
    if (line.empty() || line.back() != ',') return false;
    bool digit = false;
    for (char c : line) {
        if (c >= '0' && c <= '9') {
            digit = true;
        } else if (c == ',' && digit) {
            digit = false;
        } else {
            return false;
        }
    }
    return true;
}

Result<Mesh> read_index_line(const std::string& text, ReadNotes& notes) {
    LineReader lines(text);
    TextLine first;
    if (!lines.next(first)) return Error{"the file is empty"};
    Result<std::vector<uint32_t>> indices = read_index_words(first);
    if (!indices) return indices.error();

    std::vector<double> numbers[3];
    uint64_t vertex_count = UINT64_MAX;
    for (int s = 0; s < 3; ++s) {
        Result<bool> present = read_section(lines, kSections[s], vertex_count, numbers[s]);
        if (!present) return present.error();
        if (!*present && s == 0) return Error{"no positions after the index line", first.number};
        if (!*present) break;
        if (s == 0) vertex_count = numbers[0].size() / 3;
    }
    TextLine extra;
    if (lines.next(extra))
        return Error{"unexpected text after the UVs: " + quote_line(extra.text), extra.number};
    for (uint32_t index : *indices)
        if (index >= vertex_count)
            return Error{"index " + std::to_string(index) + " is past the " +
                             std::to_string(vertex_count) + " positions (counted from 0)",
                         first.number};
    if (indices->empty()) return Error{"no indices: nothing to draw", first.number};

    std::vector<glm::vec3> positions(vertex_count), normals(numbers[1].size() / 3);
    std::vector<glm::vec2> uvs(numbers[2].size() / 2);
    for (size_t i = 0; i < positions.size(); ++i)
        positions[i] = glm::vec3(numbers[0][3 * i], numbers[0][3 * i + 1], numbers[0][3 * i + 2]);
    for (size_t i = 0; i < normals.size(); ++i)
        normals[i] = glm::vec3(numbers[1][3 * i], numbers[1][3 * i + 1], numbers[1][3 * i + 2]);
    for (size_t i = 0; i < uvs.size(); ++i)
        uvs[i] = glm::vec2(numbers[2][2 * i], numbers[2][2 * i + 1]);
    return assemble_mesh(positions, normals, uvs, std::move(indices).value(), false, notes);
}

} // namespace orrery
