// Comma triples: one triangle a line as "x,y,z x,y,z x,y,z" (the early form), or lines
// prefixed "t:" (positions), "n:" (normals) and "v:" (UVs "u,v") in whatever order a generator
// wrote them. Each prefix's numbers go on its own list; the k-th position pairs with the k-th
// normal and UV. A file with one normal a triangle (one "n:" corner per triangle) is flat.
#include "model_files/model_readers.h"

#include <algorithm>

namespace orrery {
namespace {

enum List { kPositions, kNormals, kUvs };

constexpr const char* kListName[] = {"positions ('t:')", "normals ('n:')", "UVs ('v:')"};

// The prefix of a line ("t:", "n:", "v:"; none: a position line of the early form) and the
// text after it.
List list_of(std::string_view& line) {
    if (line.size() >= 2 && line[1] == ':') {
        const char c = line[0];
        line.remove_prefix(2);
        return c == 'n' ? kNormals : c == 'v' ? kUvs : kPositions;
    }
    return kPositions;
}

bool has_prefix(std::string_view line) {
    return line.size() >= 2 && line[1] == ':' &&
           (line[0] == 't' || line[0] == 'n' || line[0] == 'v');
}

struct Lists {
    std::vector<double> numbers[3];
    int first_line[3] = {0, 0, 0};
};

// One line's corners, each "a,b,c" (UVs "a,b"), appended to the line's list.
Result<void> read_line(const TextLine& line, Lists& lists) {
    std::string_view rest = line.text;
    const List list = list_of(rest);
    const size_t per_corner = list == kUvs ? 2 : 3;
    std::vector<std::string_view> parts;
    double value = 0.0;
    for (std::string_view corner : split_words(rest, false)) {
        split_words(corner, true, parts);
        if (parts.size() != per_corner || corner.front() == ',' || corner.back() == ',')
            return Error{"'" + std::string(corner) + "' is not " +
                             (per_corner == 2 ? "u,v" : "x,y,z") +
                             " (numbers joined by commas, corners separated by spaces)",
                         line.number};
        for (std::string_view part : parts) {
            if (!parse_number(part, value))
                return Error{"'" + std::string(part) + "' is not a finite number", line.number};
            lists.numbers[list].push_back(value);
        }
        if (lists.numbers[list].size() > kMaxModelCount * 3)
            return Error{"more than the " + std::to_string(kMaxModelCount) +
                             " vertices orreryc allows",
                         line.number};
        if (list != kNormals) continue;
        const double* n = &lists.numbers[list][lists.numbers[list].size() - 3];
        if (n[0] == 0.0 && n[1] == 0.0 && n[2] == 0.0)
            return Error{"a normal is zero", line.number};
    }
    if (lists.first_line[list] == 0) lists.first_line[list] = line.number;
    return {};
}

} // namespace

bool is_comma_triples_line(std::string_view line) {
    if (has_prefix(line)) return true;
    const std::vector<std::string_view> corners = split_words(line, false);
    if (corners.size() != 3) return false;
    std::vector<double> numbers;
    std::string_view bad;
    for (std::string_view corner : corners) {
        if (std::count(corner.begin(), corner.end(), ',') != 2 || corner.front() == ',' ||
            corner.back() == ',' || !parse_number_line(corner, numbers, bad) || numbers.size() != 3)
            return false;
    }
    return true;
}

Result<Mesh> read_comma_triples(const std::string& text, ReadNotes& notes) {
    LineReader lines(text);
    TextLine line;
    Lists lists;
    while (lines.next(line))
        if (Result<void> r = read_line(line, lists); !r) return r.error();

    const size_t corners = lists.numbers[kPositions].size() / 3;
    if (corners == 0) return Error{"no positions: nothing to draw"};
    if (corners % 3 != 0)
        return Error{std::to_string(corners) + " corners do not make whole triangles (three each)",
                     lists.first_line[kPositions]};
    std::vector<glm::vec3> positions(corners), normals;
    std::vector<glm::vec2> uvs;
    for (size_t i = 0; i < corners; ++i)
        positions[i] =
            glm::vec3(lists.numbers[kPositions][3 * i], lists.numbers[kPositions][3 * i + 1],
                      lists.numbers[kPositions][3 * i + 2]);
    const size_t normal_count = lists.numbers[kNormals].size() / 3;
    // One normal a triangle is given to its three corners.
    const size_t normal_step = normal_count * 3 == corners && normal_count != corners ? 3 : 1;
    if (normal_count != 0 && normal_count * normal_step != corners)
        return Error{std::to_string(normal_count) + " " + kListName[kNormals] + " for " +
                         std::to_string(corners) +
                         " corners: there must be one a corner or one a triangle",
                     lists.first_line[kNormals]};
    if (normal_step == 3) notes.add("one normal a triangle, given to its three corners");
    for (size_t i = 0; normal_count != 0 && i < corners; ++i) {
        const double* n = &lists.numbers[kNormals][3 * (i / normal_step)];
        normals.push_back(glm::vec3(n[0], n[1], n[2]));
    }
    const size_t uv_count = lists.numbers[kUvs].size() / 2;
    if (uv_count != 0 && uv_count != corners)
        return Error{std::to_string(uv_count) + " " + kListName[kUvs] + " for " +
                         std::to_string(corners) + " corners: there must be one each",
                     lists.first_line[kUvs]};
    for (size_t i = 0; i < uv_count; ++i)
        uvs.push_back(glm::vec2(lists.numbers[kUvs][2 * i], lists.numbers[kUvs][2 * i + 1]));

    std::vector<uint32_t> indices(corners);
    for (uint32_t i = 0; i < corners; ++i)
        indices[i] = i;
    return assemble_mesh(positions, normals, uvs, std::move(indices), true, notes);
}

} // namespace orrery
