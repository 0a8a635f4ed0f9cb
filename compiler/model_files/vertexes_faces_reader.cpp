// The "# Vertexes" / "# Faces" format some students' generators write: an OBJ look-alike with
// 8 numbers per vertex (position, normal, uv) and indices counted from 0.
#include "model_files/model_readers.h"

#include <cctype>

namespace orrery {
namespace {

bool equals_lowercase(std::string_view text, const char* word) {
    size_t i = 0;
    for (; word[i]; ++i)
        if (i >= text.size() || std::tolower(static_cast<unsigned char>(text[i])) != word[i])
            return false;
    return i == text.size();
}

} // namespace

bool is_vertexes_faces_marker(std::string_view line, bool faces) {
    if (line.empty() || line[0] != '#') return false;
    line.remove_prefix(1);
    const size_t first = line.find_first_not_of(" \t");
    if (first == std::string_view::npos) return false;
    line.remove_prefix(first);
    const size_t last = line.find_last_not_of(" \t:");
    line = line.substr(0, last == std::string_view::npos ? 0 : last + 1);
    return equals_lowercase(line, "vertexes") || equals_lowercase(line, "vertices") ||
           (faces && equals_lowercase(line, "faces"));
}

Result<Mesh> read_vertexes_faces(const std::string& text, ReadNotes& notes) {
    // The section lines are '#' lines; they are read, not skipped, and say nothing a 'v' or an
    // 'f' does not: any other '#' line is a comment.
    LineReader lines(text, false);
    TextLine line;
    auto fail = [](int at, std::string message) -> Result<Mesh> {
        return Error{std::move(message), at};
    };

    std::vector<glm::vec3> positions, normals;
    std::vector<glm::vec2> uvs;
    std::vector<uint32_t> indices;
    std::vector<int> triangle_line; // for errors found once every vertex is known
    std::vector<double> f;
    std::string_view bad;
    while (lines.next(line)) {
        if (line.text[0] == '#') continue;
        const std::string_view keyword = line.text.substr(0, line.text.find_first_of(" \t"));
        const std::string_view rest = line.text.substr(keyword.size());
        if (keyword == "v") {
            if (!parse_number_line(rest, f, bad))
                return fail(line.number, "'" + std::string(bad) + "' is not a finite number");
            if (f.size() != 8)
                return fail(line.number, "a vertex line needs 8 numbers: v x y z nx ny nz u v");
            if (positions.size() >= kMaxModelCount)
                return fail(line.number, "more than the " + std::to_string(kMaxModelCount) +
                                             " vertices orreryc allows");
            positions.push_back(glm::vec3(f[0], f[1], f[2]));
            const glm::vec3 n(f[3], f[4], f[5]);
            if (n == glm::vec3(0.0f)) return fail(line.number, "a vertex normal is zero");
            normals.push_back(n);
            uvs.push_back(glm::vec2(f[6], f[7]));
        } else if (keyword == "f") {
            const std::vector<std::string_view> words = split_words(rest, true);
            if (words.size() < 3)
                return fail(line.number, "a face line needs 3 vertex indices: f i j k");
            // A polygon of more than three becomes a fan around its first corner.
            uint64_t corner[3] = {0, 0, 0};
            for (size_t k = 0; k < words.size(); ++k) {
                uint64_t index = 0;
                if (!parse_whole(words[k], UINT32_MAX - 1, index))
                    return fail(line.number, "'" + std::string(words[k]) +
                                                 "' is not a vertex index (a whole number "
                                                 "counted from 0)");
                corner[k < 2 ? k : 2] = index;
                if (k < 2) continue;
                if (triangle_line.size() >= kMaxModelCount)
                    return fail(line.number, "more than the " + std::to_string(kMaxModelCount) +
                                                 " triangles orreryc allows");
                indices.insert(indices.end(),
                               {static_cast<uint32_t>(corner[0]), static_cast<uint32_t>(corner[1]),
                                static_cast<uint32_t>(corner[2])});
                triangle_line.push_back(line.number);
                corner[1] = corner[2];
            }
        } else {
            return fail(line.number, "expected a vertex ('v x y z nx ny nz u v') or a face "
                                     "('f i j k'), not " +
                                         quote_line(line.text));
        }
    }
    if (indices.empty()) return fail(0, "no faces ('f' lines): nothing to draw");

    // The format counts from 0, but some generators count from 1 (index_base's rule).
    const uint32_t base = index_base(indices, positions.size());
    if (base == 1)
        notes.add("indices taken as counted from 1 (none is 0 and the largest is the "
                  "number of vertices)");
    for (size_t i = 0; i < indices.size(); ++i) {
        indices[i] -= base;
        if (indices[i] >= positions.size())
            return fail(triangle_line[i / 3],
                        "a face refers to vertex " + std::to_string(indices[i] + base) +
                            ", but there are only " + std::to_string(positions.size()) +
                            " (counted from " + std::to_string(base) + ")");
    }
    return assemble_mesh(positions, normals, uvs, std::move(indices), false, notes);
}

} // namespace orrery
