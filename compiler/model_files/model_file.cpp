#include "model_files/model_file.h"

#include "ir/limits.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace orrery {
namespace {

// Walks the text line by line, skipping blank lines and `#` comments.
struct LineCursor {
    const char* p;
    const char* end;
    int line = 0;

    // Returns the next meaningful line as [begin, stop), or false at the end.
    bool next(const char*& begin, const char*& stop) {
        while (p < end) {
            const char* nl = static_cast<const char*>(std::memchr(p, '\n', end - p));
            const char* line_end = nl ? nl : end;
            begin = p;
            stop = line_end;
            p = nl ? nl + 1 : end;
            ++line;
            while (begin < stop && (*begin == ' ' || *begin == '\t'))
                ++begin;
            while (stop > begin && (stop[-1] == '\r' || stop[-1] == ' ' || stop[-1] == '\t'))
                --stop;
            if (begin < stop && *begin != '#') return true;
        }
        return false;
    }
};

bool read_floats(const char* begin, const char* stop, float* out, int count) {
    std::string line(begin, stop); // strtof needs a terminator
    const char* s = line.c_str();
    for (int i = 0; i < count; ++i) {
        char* next = nullptr;
        errno = 0;
        out[i] = std::strtof(s, &next);
        // ERANGE also flags subnormal results, which are fine; only overflow is not.
        if (next == s || !std::isfinite(out[i])) return false;
        s = next;
    }
    while (*s == ' ' || *s == '\t')
        ++s;
    return *s == '\0';
}

bool read_count(const char* begin, const char* stop, const char* keyword, uint64_t& out) {
    std::string line(begin, stop);
    size_t length = std::strlen(keyword);
    if (line.compare(0, length, keyword) != 0) return false;
    const char* s = line.c_str() + length;
    while (*s == ' ' || *s == '\t')
        ++s;
    char* next = nullptr;
    errno = 0;
    unsigned long long value = std::strtoull(s, &next, 10);
    if (next == s || errno == ERANGE || *s == '-') return false;
    while (*next == ' ' || *next == '\t')
        ++next;
    if (*next != '\0') return false;
    out = value;
    return true;
}

} // namespace

std::string format_3d(const Mesh& mesh, const std::string& comment) {
    std::string out;
    out.reserve(mesh.vertices.size() * 96 + mesh.indices.size() * 8 + 64);
    if (!comment.empty()) out += "# " + comment + "\n";
    out += std::string(k3dMagic) + " " + std::to_string(k3dVersion) + "\n";
    out += "vertices " + std::to_string(mesh.vertices.size()) + "\n";
    char buffer[256];
    for (const Vertex& v : mesh.vertices) {
        std::snprintf(buffer, sizeof buffer, "%.9g %.9g %.9g %.9g %.9g %.9g %.9g %.9g\n",
                      v.position.x, v.position.y, v.position.z, v.normal.x, v.normal.y, v.normal.z,
                      v.uv.x, v.uv.y);
        out += buffer;
    }
    out += "triangles " + std::to_string(mesh.indices.size() / 3) + "\n";
    for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
        std::snprintf(buffer, sizeof buffer, "%u %u %u\n", mesh.indices[i], mesh.indices[i + 1],
                      mesh.indices[i + 2]);
        out += buffer;
    }
    return out;
}

Result<Mesh> parse_3d(const std::string& text) {
    LineCursor cursor{text.data(), text.data() + text.size()};
    const char *begin = nullptr, *stop = nullptr;
    auto fail = [&](std::string message) -> Result<Mesh> {
        return Error{std::move(message), cursor.line};
    };

    if (!cursor.next(begin, stop) || std::string(begin, stop) != "3d 1")
        return fail("not an Orrery .3d file: the first line must be '3d 1' (make it with "
                    "`generator`)");
    uint64_t vertex_count = 0;
    if (!cursor.next(begin, stop) || !read_count(begin, stop, "vertices", vertex_count))
        return fail("expected 'vertices N'");
    if (vertex_count > kMaxModelCount)
        return fail("vertices " + std::to_string(vertex_count) + " is more than the " +
                    std::to_string(kMaxModelCount) + " orreryc allows");

    // The arrays grow as lines are read, reserved only as far as the rest of the text could
    // fill them (a vertex line is at least 15 bytes, a triangle line at least 5): a short file
    // that claims millions of vertices is found short before it allocates for them.
    const auto lines_left = [&](uint64_t min_bytes) {
        return uint64_t(cursor.end - cursor.p) / min_bytes + 1;
    };
    Mesh mesh;
    mesh.vertices.reserve(std::min(vertex_count, lines_left(15)));
    for (uint64_t i = 0; i < vertex_count; ++i) {
        Vertex& v = mesh.vertices.emplace_back();
        float f[8];
        if (!cursor.next(begin, stop))
            return fail("the file ends before all " + std::to_string(vertex_count) +
                        " vertices are given");
        if (!read_floats(begin, stop, f, 8))
            return fail("a vertex line needs 8 numbers: x y z nx ny nz u v");
        v.position = {f[0], f[1], f[2]};
        v.normal = {f[3], f[4], f[5]};
        v.uv = {f[6], f[7]};
        const float length = glm::length(v.normal);
        // A normal that is not unit length is renormalised (one that already is keeps its
        // exact bits, so files round-trip); one that is zero has no direction.
        if (!(length > 1e-12f)) return fail("a vertex normal is zero");
        if (std::abs(length - 1.0f) > 1e-5f) v.normal /= length;
    }

    uint64_t triangle_count = 0;
    if (!cursor.next(begin, stop) || !read_count(begin, stop, "triangles", triangle_count))
        return fail("expected 'triangles N'");
    if (triangle_count > kMaxModelCount)
        return fail("triangles " + std::to_string(triangle_count) + " is more than the " +
                    std::to_string(kMaxModelCount) + " orreryc allows");
    mesh.indices.reserve(std::min(triangle_count, lines_left(5)) * 3);
    for (uint64_t t = 0; t < triangle_count; ++t) {
        if (!cursor.next(begin, stop))
            return fail("the file ends before all " + std::to_string(triangle_count) +
                        " triangles are given");
        std::string line(begin, stop);
        unsigned long long a, b, c;
        char tail = 0;
        if (std::sscanf(line.c_str(), "%llu %llu %llu %c", &a, &b, &c, &tail) != 3 ||
            line.find('-') != std::string::npos)
            return fail("a triangle line needs 3 vertex indices");
        if (a >= vertex_count || b >= vertex_count || c >= vertex_count)
            return fail("a triangle refers to a vertex past the " + std::to_string(vertex_count) +
                        " given");
        mesh.indices.push_back(static_cast<uint32_t>(a));
        mesh.indices.push_back(static_cast<uint32_t>(b));
        mesh.indices.push_back(static_cast<uint32_t>(c));
    }
    if (cursor.next(begin, stop)) return fail("unexpected text after the last triangle");
    return mesh;
}

} // namespace orrery
