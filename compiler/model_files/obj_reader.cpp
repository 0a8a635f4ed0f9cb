// Wavefront OBJ: tinyobjloader parses and triangulates; our own pass first checks what it takes
// on trust, so that every mistake is an error with its line instead of a silent 0 or a skipped
// face.
#include "ir/limits.h"
#include "model_files/model_readers.h"

#include <meshoptimizer.h>
#include <tiny_obj_loader.h>

#include <cstdlib>

namespace orrery {
namespace {

// tinyobjloader's ear clipping takes time quadratic in a polygon's corners: about a second and a
// half at this many. No generator writes more (the primitives' slice counts stop here too).

struct ObjCounts {
    uint64_t positions = 0, normals = 0, uvs = 0;
    uint64_t triangles = 0; // what the faces make once triangulated
    // Normals written as NaN or infinity ("vn -nan -nan -nan"): exporters write them for
    // degenerate faces, and the file's other normals are then not to be trusted either.
    uint64_t not_finite_normals = 0;
    int first_not_finite_line = 0;
    std::string first_not_finite_word;
};

// A number as printf, iostreams or MSVC write NaN and infinity: "nan", "-nan", "nan(ind)",
// "inf", "-1.#IND", "1.#QNAN", "-1.#INF00" (any case).
bool is_not_finite_spelling(std::string_view word) {
    std::string lower;
    for (char c : word)
        lower += static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
    if (!lower.empty() && (lower[0] == '-' || lower[0] == '+')) lower.erase(0, 1);
    if (lower.compare(0, 3, "nan") == 0 || lower.compare(0, 3, "inf") == 0) return true;
    return lower.find(".#ind") != std::string::npos || lower.find(".#inf") != std::string::npos ||
           lower.find(".#qnan") != std::string::npos || lower.find(".#snan") != std::string::npos;
}

// A "vn" line whose three words are numbers, at least one of them NaN or infinite.
bool is_not_finite_normal(const std::vector<std::string_view>& words) {
    if (words.size() != 4) return false;
    bool any = false;
    double value = 0.0;
    for (size_t i = 1; i < 4; ++i) {
        if (is_not_finite_spelling(words[i])) {
            any = true;
        } else if (!parse_number(words[i], value)) {
            return false;
        }
    }
    return any;
}

// An OBJ index: 1-based, or negative to count back from the last element defined so far.
// On success `out` is 0-based.
bool resolve_index(std::string_view word, uint64_t defined, uint64_t& out, std::string& why,
                   const char* what) {
    const bool negative = !word.empty() && word[0] == '-';
    uint64_t value = 0;
    if (!parse_whole(negative ? word.substr(1) : word, kMaxModelCount, value)) {
        why = std::string("is not a whole number for the ") + what;
        return false;
    }
    if (value == 0) {
        why = "has index 0; OBJ indices start at 1 (or count back from -1)";
        return false;
    }
    if (value > defined) {
        why = std::string("refers to ") + what + " " + (negative ? "-" : "") +
              std::to_string(value) + ", but only " + std::to_string(defined) +
              " come before this line";
        return false;
    }
    out = negative ? defined - value : value - 1;
    return true;
}

// What is wrong with one face corner (v, v/vt, v//vn or v/vt/vn, each index defined before the
// line); empty when nothing is.
std::string check_corner(std::string_view corner, const ObjCounts& counts) {
    std::string_view part[3];
    size_t parts = 0;
    bool too_many = false;
    for (size_t at = 0;;) {
        const size_t slash = corner.find('/', at);
        if (parts == 3) {
            too_many = true;
            break;
        }
        part[parts++] = corner.substr(at, slash == std::string_view::npos ? slash : slash - at);
        if (slash == std::string_view::npos) break;
        at = slash + 1;
    }
    const std::string quoted = "face corner '" + std::string(corner) + "' ";
    if (too_many || part[0].empty() || (parts == 3 && part[2].empty()) ||
        (parts == 2 && part[1].empty()))
        return quoted + "is not v, v/vt, v//vn or v/vt/vn";
    uint64_t index = 0;
    std::string why;
    if (!resolve_index(part[0], counts.positions, index, why, "vertex") ||
        (!part[1].empty() &&
         !resolve_index(part[1], counts.uvs, index, why, "texture coordinate")) ||
        (parts == 3 && !resolve_index(part[2], counts.normals, index, why, "normal")))
        return quoted + why;
    return {};
}

// tinyobjloader reads a malformed number as 0, keeps a face whose index is out of range (with a
// warning) and ends with no line for either; this pass finds them first, with their lines.
Result<void> check_obj_lines(const std::string& text, ObjCounts& counts) {
    LineReader lines(text);
    TextLine line;
    auto fail = [&](std::string message) -> Result<void> {
        return Error{std::move(message), line.number};
    };
    // What is wrong with a statement's numbers; empty when nothing is.
    auto numbers = [&](const std::vector<std::string_view>& words, size_t least, size_t most,
                       const char* what) -> std::string {
        if (words.size() - 1 < least || words.size() - 1 > most) return what;
        for (size_t i = 1; i < words.size(); ++i) {
            double value = 0.0;
            if (!parse_number(words[i], value))
                return "'" + std::string(words[i]) + "' is not a finite number";
        }
        return {};
    };
    std::string wrong;
    std::vector<std::string_view> words;
    while (lines.next(line)) {
        split_words(line.text, false, words);
        const std::string_view keyword = words[0];
        if (keyword == "v") {
            if (words.size() == 9)
                return fail("a vertex ('v') has 8 numbers; OBJ's are x y z [w] or x y z r g b "
                            "(v x y z nx ny nz u v is the '# Vertexes' format, which starts with a "
                            "'# Vertexes' line)");
            wrong = numbers(words, 3, 7, "a vertex ('v') needs x y z (and at most w or r g b)");
            if (!wrong.empty()) return fail(wrong);
            if (++counts.positions > kMaxModelCount)
                return fail("more than the " + std::to_string(kMaxModelCount) +
                            " vertices orreryc allows");
        } else if (keyword == "vn" && is_not_finite_normal(words)) {
            if (counts.not_finite_normals++ == 0) {
                counts.first_not_finite_line = line.number;
                counts.first_not_finite_word = std::string(line.text);
            }
            if (++counts.normals > kMaxModelCount)
                return fail("more than the " + std::to_string(kMaxModelCount) +
                            " normals orreryc allows");
        } else if (keyword == "vn") {
            wrong = numbers(words, 3, 3, "a normal ('vn') needs 3 numbers: x y z");
            if (!wrong.empty()) return fail(wrong);
            double x = 0, y = 0, z = 0;
            parse_number(words[1], x);
            parse_number(words[2], y);
            parse_number(words[3], z);
            if (x == 0 && y == 0 && z == 0) return fail("a normal ('vn') is zero");
            if (++counts.normals > kMaxModelCount)
                return fail("more than the " + std::to_string(kMaxModelCount) +
                            " normals orreryc allows");
        } else if (keyword == "vt") {
            wrong = numbers(words, 1, 3, "a texture coordinate ('vt') needs u [v [w]]");
            if (!wrong.empty()) return fail(wrong);
            if (++counts.uvs > kMaxModelCount)
                return fail("more than the " + std::to_string(kMaxModelCount) +
                            " texture coordinates orreryc allows");
        } else if (keyword == "f") {
            if (words.size() < 4) return fail("a face ('f') needs at least 3 corners");
            if (words.size() - 1 > kMaxFaceCorners)
                return fail("a face ('f') of " + std::to_string(words.size() - 1) +
                            " corners, more than the " + std::to_string(kMaxFaceCorners) +
                            " orreryc allows");
            for (size_t i = 1; i < words.size(); ++i) {
                const std::string why = check_corner(words[i], counts);
                if (!why.empty()) return fail(why);
            }
            counts.triangles += words.size() - 3;
            if (counts.triangles > kMaxModelCount)
                return fail("more than the " + std::to_string(kMaxModelCount) +
                            " triangles orreryc allows");
        }
        // Everything else (o, g, s, usemtl, mtllib, l, p, ...) carries nothing we draw.
    }
    return {};
}

// tinyobjloader's messages name their line as "line 12." or "line: 12" (after other uses of
// the word: "Failed parse `f' line(e.g. ...) line 4.)").
int line_in_message(const std::string& message) {
    for (size_t at = message.find("line"); at != std::string::npos;
         at = message.find("line", at + 4)) {
        const size_t digits = message.find_first_not_of(" :", at + 4);
        if (digits != std::string::npos && message[digits] >= '0' && message[digits] <= '9')
            return std::atoi(message.c_str() + digits);
    }
    return 0;
}

// A corner's indices, compared as bytes to weld equal corners.
struct CornerKey {
    int v, vn, vt;
};

// One vertex per distinct (position, normal, uv) index triple; without normals, per
// (position, uv) pair, the normals computed afterwards.
Mesh obj_mesh(const tinyobj::attrib_t& attrib, const std::vector<tinyobj::shape_t>& shapes,
              size_t corners, bool normals_given, bool uvs_given, ReadNotes& notes) {
    auto position = [&](int i) {
        return glm::vec3(attrib.vertices[3 * i], attrib.vertices[3 * i + 1],
                         attrib.vertices[3 * i + 2]);
    };
    auto uv = [&](int i) {
        return i < 0 ? glm::vec2(0.0f)
                     : glm::vec2(attrib.texcoords[2 * i], attrib.texcoords[2 * i + 1]);
    };
    std::vector<CornerKey> keys;
    keys.reserve(corners);
    for (const tinyobj::shape_t& shape : shapes)
        for (const tinyobj::index_t& i : shape.mesh.indices)
            keys.push_back({i.vertex_index, normals_given ? i.normal_index : -1, i.texcoord_index});
    // Ids in order of first use, so the vertices come in the file's order.
    std::vector<uint32_t> indices(corners);
    const size_t unique = meshopt_generateVertexRemap(indices.data(), nullptr, corners, keys.data(),
                                                      corners, sizeof(CornerKey));
    std::vector<glm::vec3> positions(normals_given ? 0 : unique);
    std::vector<glm::vec2> uvs(normals_given ? 0 : unique);
    Mesh mesh;
    if (normals_given) mesh.vertices.resize(unique);
    for (size_t c = 0; c < corners; ++c) {
        const CornerKey& k = keys[c];
        const uint32_t out = indices[c];
        if (normals_given) {
            const glm::vec3 n(attrib.normals[3 * k.vn], attrib.normals[3 * k.vn + 1],
                              attrib.normals[3 * k.vn + 2]);
            mesh.vertices[out] = {position(k.v), unit_normal(n), uv(k.vt)};
        } else {
            positions[out] = position(k.v);
            uvs[out] = uv(k.vt);
        }
    }
    if (!normals_given) {
        if (!uvs_given) uvs.clear(); // assemble_mesh notes that they are absent
        return assemble_mesh(positions, {}, uvs, std::move(indices), false, notes);
    }
    if (!uvs_given) notes.add("texture coordinates absent, set to 0");
    mesh.indices = std::move(indices);
    return mesh;
}

} // namespace

Result<Mesh> read_obj(const std::string& text, ReadNotes& notes) {
    ObjCounts counts;
    if (Result<void> checked = check_obj_lines(text, counts); !checked) return checked.error();
    if (counts.triangles == 0) return Error{"no faces ('f' lines): nothing to draw"};

    tinyobj::ObjReaderConfig config;
    config.triangulate = true;
    config.vertex_color = false;
    tinyobj::ObjReader reader;
    // From the text, with no .mtl text: a mtllib line finds no materials and is only a warning,
    // so a missing .mtl beside the file is no error (materials come from the scene).
    if (!reader.ParseFromString(text, std::string(), config)) {
        std::string message = reader.Error();
        while (!message.empty() && (message.back() == '\n' || message.back() == '\r'))
            message.pop_back();
        return Error{"tinyobjloader: " + message, line_in_message(message)};
    }
    const tinyobj::attrib_t& attrib = reader.GetAttrib();
    const size_t position_count = attrib.vertices.size() / 3;
    const size_t normal_count = attrib.normals.size() / 3;
    const size_t uv_count = attrib.texcoords.size() / 2;

    size_t corners = 0, with_normal = 0, with_uv = 0;
    for (const tinyobj::shape_t& shape : reader.GetShapes())
        for (const tinyobj::index_t& i : shape.mesh.indices) {
            // Checked above already; tinyobjloader's output is checked again rather than trusted.
            if (i.vertex_index < 0 || size_t(i.vertex_index) >= position_count ||
                (i.normal_index >= 0 && size_t(i.normal_index) >= normal_count) ||
                (i.texcoord_index >= 0 && size_t(i.texcoord_index) >= uv_count))
                return Error{"tinyobjloader returned an index out of range"};
            ++corners;
            with_normal += i.normal_index >= 0;
            with_uv += i.texcoord_index >= 0;
        }
    if (corners == 0)
        return Error{"every face is a degenerate polygon that triangulation left empty"};
    if (corners / 3 < counts.triangles)
        notes.add(std::to_string(counts.triangles - corners / 3) +
                  " triangles of degenerate or self-intersecting polygons were lost in "
                  "triangulation");
    const bool normals_given = with_normal == corners && counts.not_finite_normals == 0;
    if (counts.not_finite_normals > 0)
        notes.warn(counts.first_not_finite_line,
                   std::to_string(counts.not_finite_normals) + " of the " +
                       std::to_string(counts.normals) +
                       " normals ('vn') are not finite, the first " +
                       quote_line(counts.first_not_finite_word) +
                       ": every normal of the file is computed instead");
    else if (with_normal > 0 && !normals_given)
        notes.add("normals missing on some faces");
    if (with_uv > 0 && with_uv < corners)
        notes.add("texture coordinates missing on some faces, set to 0");

    return obj_mesh(attrib, reader.GetShapes(), corners, normals_given, with_uv > 0, notes);
}

} // namespace orrery
