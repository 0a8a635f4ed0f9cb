// Headerless triangle soup: one vertex per line, three lines a triangle, no indices. What many
// students' first generators write (the course's first phase asked for "a list of vertices").
#include "model_files/model_readers.h"

#include <cmath>

namespace orrery {

namespace {

// The count on the first line may be of vertex lines or of triangles (three lines each):
// generators write either. Whichever matches is taken; neither is an error.
Result<void> check_count(uint64_t count, uint64_t vertex_lines, int count_line, ReadNotes& notes) {
    if (count == vertex_lines) {
        notes.add("the first line's " + std::to_string(count) + " taken as the number of vertices");
        return {};
    }
    if (count * 3 == vertex_lines) {
        notes.add("the first line's " + std::to_string(count) +
                  " taken as the number of triangles");
        return {};
    }
    return Error{"the first line says " + std::to_string(count) + ", but " +
                     std::to_string(vertex_lines) +
                     " vertex lines follow: it must count them or the triangles they make (three "
                     "lines each)",
                 count_line};
}

} // namespace

Result<Mesh> read_triangle_soup(const std::string& text, ReadNotes& notes) {
    LineReader lines(text);
    TextLine line;
    auto fail = [](int at, std::string message) -> Result<Mesh> {
        return Error{std::move(message), at};
    };

    std::vector<glm::vec3> positions, normals;
    std::vector<glm::vec2> uvs;
    std::vector<double> f;
    std::string_view bad;
    bool has_count = false;
    uint64_t count = 0;
    int count_line = 0, first_line = 0, last_line = 0;
    size_t width = 0; // numbers per vertex line, set by the first: 3, 6 or 8
    while (lines.next(line)) {
        if (!parse_number_line(line.text, f, bad))
            return fail(line.number, "'" + std::string(bad) +
                                         "' is not a finite number (a triangle soup has only "
                                         "numbers, one vertex per line)");
        if (positions.empty() && !has_count && f.size() == 1) {
            // A count first. Whether it counts vertices or triangles is settled at the end.
            if (!(f[0] >= 0.0) || f[0] != std::floor(f[0]))
                return fail(line.number, "the count on the first line must be a whole number");
            if (f[0] > double(kMaxModelCount))
                return fail(line.number, "the count " + std::string(line.text) +
                                             " is more than the " + std::to_string(kMaxModelCount) +
                                             " orreryc allows");
            has_count = true;
            count = static_cast<uint64_t>(f[0]);
            count_line = line.number;
            continue;
        }
        if (width == 0) {
            if (f.size() != 3 && f.size() != 6 && f.size() != 8)
                return fail(line.number, "a vertex line needs 3 numbers (x y z), 6 (x y z nx ny "
                                         "nz) or 8 (x y z nx ny nz u v); this one has " +
                                             std::to_string(f.size()));
            width = f.size();
            first_line = line.number;
        } else if (f.size() != width) {
            return fail(line.number, "this line has " + std::to_string(f.size()) +
                                         " numbers, but the first vertex line (line " +
                                         std::to_string(first_line) + ") has " +
                                         std::to_string(width) + ": every line must have as many");
        }
        if (positions.size() >= kMaxModelCount)
            return fail(line.number, "more than the " + std::to_string(kMaxModelCount) +
                                         " vertices orreryc allows");
        positions.push_back(glm::vec3(f[0], f[1], f[2]));
        if (width >= 6) {
            const glm::vec3 n(f[3], f[4], f[5]);
            if (n == glm::vec3(0.0f)) return fail(line.number, "a vertex normal is zero");
            normals.push_back(n);
        }
        if (width == 8) uvs.push_back(glm::vec2(f[6], f[7]));
        last_line = line.number;
    }

    const uint64_t vertex_lines = positions.size();
    if (vertex_lines == 0) return fail(count_line, "no vertex lines: nothing to draw");
    if (has_count) {
        const Result<void> counted = check_count(count, vertex_lines, count_line, notes);
        if (!counted) return counted.error();
    }
    if (vertex_lines % 3 != 0)
        return fail(last_line, std::to_string(vertex_lines) +
                                   " vertex lines do not make whole triangles (three lines each)");

    std::vector<uint32_t> indices(vertex_lines);
    for (uint32_t i = 0; i < vertex_lines; ++i)
        indices[i] = i;
    return assemble_mesh(positions, normals, uvs, std::move(indices), true, notes);
}

} // namespace orrery
