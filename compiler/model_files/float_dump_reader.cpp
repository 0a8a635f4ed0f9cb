// Raw little-endian float dumps that students' generators write with fwrite: a count header and
// the arrays (positions, normals, UVs, or positions alone), or 40-byte vertex records with no
// header. There is no magic number, so a file is taken as one only when its size is exactly what
// its header (or the record layout) says: any other binary file, or a text file, is none.
#include "model_files/model_readers.h"

#include <cmath>
#include <cstring>

namespace orrery {
namespace {

constexpr uint64_t kCountedFullBytes = 32; // 3 + 3 + 2 floats a vertex
constexpr uint64_t kCountedPositionBytes = 12;
constexpr uint64_t kRecordBytes = 40;
constexpr uint64_t kRecordTriangleBytes = 3 * kRecordBytes;
constexpr uint32_t kOneFloatBits = 0x3F800000u; // 1.0f: every record's w

// Bytes are assembled little-endian whatever the host's order.
uint32_t u32_at(std::string_view bytes, uint64_t at) {
    const auto b = [&](uint64_t k) { return uint32_t(static_cast<unsigned char>(bytes[at + k])); };
    return b(0) | b(1) << 8 | b(2) << 16 | b(3) << 24;
}

float f32_at(std::string_view bytes, uint64_t at) {
    const uint32_t bits = u32_at(bytes, at);
    float value;
    std::memcpy(&value, &bits, sizeof value);
    return value;
}

// The header's count when the size is exactly 4 + N x `per_vertex`; 0 otherwise.
uint64_t counted_vertices(std::string_view bytes, uint64_t per_vertex) {
    if (bytes.size() < 4) return 0;
    const uint64_t n = u32_at(bytes, 0);
    if (n == 0 || n > kMaxModelCount) return 0;
    return uint64_t(bytes.size()) == 4 + n * per_vertex ? n : 0;
}

bool records_layout(std::string_view bytes) {
    if (bytes.empty() || bytes.size() % kRecordTriangleBytes != 0) return false;
    for (uint64_t at = 0; at < bytes.size(); at += kRecordBytes)
        if (u32_at(bytes, at + 12) != kOneFloatBits || u32_at(bytes, at + 36) != 0) return false;
    return true;
}

// Where each of a vertex's floats lies and how many there are of each.
struct DumpLayout {
    uint64_t vertices = 0;
    uint64_t position_at = 0, position_stride = 0;
    uint64_t normal_at = 0, normal_stride = 0; // stride 0: no normals
    uint64_t uv_at = 0, uv_stride = 0;         // stride 0: no UVs
};

DumpLayout layout_of(std::string_view bytes, FloatDumpKind kind) {
    if (kind == FloatDumpKind::Records)
        return {bytes.size() / kRecordBytes, 0, kRecordBytes, 16, kRecordBytes, 28, kRecordBytes};
    if (const uint64_t n = counted_vertices(bytes, kCountedFullBytes))
        return {n, 4, 12, 4 + 12 * n, 12, 4 + 24 * n, 8};
    return {counted_vertices(bytes, kCountedPositionBytes), 4, 12, 0, 0, 0, 0};
}

// One float, refused with its byte offset when it is not finite.
Result<void> finite_at(std::string_view bytes, uint64_t at, const char* what, uint64_t vertex,
                       float& out) {
    out = f32_at(bytes, at);
    if (std::isfinite(out)) return {};
    return Error{std::string("the float at byte ") + std::to_string(at) + " (vertex " +
                 std::to_string(vertex) + "'s " + what + ") is not finite"};
}

} // namespace

FloatDumpKind float_dump_format(std::string_view bytes) {
    if (counted_vertices(bytes, kCountedFullBytes) ||
        counted_vertices(bytes, kCountedPositionBytes))
        return FloatDumpKind::Counted;
    // A multiple of 40 is never 4 + 32 N, nor 4 + 12 N when it is a multiple of 120.
    return records_layout(bytes) ? FloatDumpKind::Records : FloatDumpKind::None;
}

Result<Mesh> read_float_dump(std::string_view bytes, FloatDumpKind kind, ReadNotes& notes) {
    const DumpLayout d = layout_of(bytes, kind);
    if (d.vertices == 0) return Error{"not a float dump: its size fits no header"};
    if (d.vertices % 3 != 0)
        return Error{"the header counts " + std::to_string(d.vertices) +
                     " vertices, which do not make whole triangles (three each)"};
    std::vector<glm::vec3> positions(d.vertices), normals(d.normal_stride ? d.vertices : 0);
    std::vector<glm::vec2> uvs(d.uv_stride ? d.vertices : 0);
    for (uint64_t i = 0; i < d.vertices; ++i) {
        for (int k = 0; k < 3; ++k) {
            Result<void> r = finite_at(bytes, d.position_at + i * d.position_stride + 4 * k,
                                       "position", i, positions[i][k]);
            if (!r) return r.error();
            if (!d.normal_stride) continue;
            r = finite_at(bytes, d.normal_at + i * d.normal_stride + 4 * k, "normal", i,
                          normals[i][k]);
            if (!r) return r.error();
        }
        if (d.normal_stride && normals[i] == glm::vec3(0.0f))
            return Error{"vertex " + std::to_string(i) + "'s normal (at byte " +
                         std::to_string(d.normal_at + i * d.normal_stride) + ") is zero"};
        for (int k = 0; k < 2 && d.uv_stride; ++k)
            if (Result<void> r =
                    finite_at(bytes, d.uv_at + i * d.uv_stride + 4 * k, "UV", i, uvs[i][k]);
                !r)
                return r.error();
    }
    std::vector<uint32_t> indices(d.vertices);
    for (uint32_t i = 0; i < d.vertices; ++i)
        indices[i] = i;
    return assemble_mesh(positions, normals, uvs, std::move(indices), true, notes);
}

std::string float_dump_near_miss(std::string_view bytes) {
    if (bytes.size() >= 4 && bytes.find('\0') != std::string_view::npos) {
        const uint64_t n = u32_at(bytes, 0);
        const uint64_t size = bytes.size();
        // Within a vertex of either size: a dump cut short, not just any binary file.
        if (n > 0 && n <= kMaxModelCount && size < 4 + n * kCountedFullBytes &&
            size + kCountedFullBytes > 4 + n * kCountedPositionBytes)
            return "it is binary; read as a float dump, its first 4 bytes count " +
                   std::to_string(n) + " vertices, which take " +
                   std::to_string(4 + n * kCountedFullBytes) +
                   " bytes (positions, normals, UVs) or " +
                   std::to_string(4 + n * kCountedPositionBytes) +
                   " (positions), but the file has " + std::to_string(size) + ": cut short?";
    }
    if (bytes.size() >= kRecordBytes && u32_at(bytes, 12) == kOneFloatBits &&
        u32_at(bytes, 36) == 0)
        return "it is binary and starts like 40-byte vertex records (w = 1.0, id 0), but its " +
               std::to_string(bytes.size()) +
               " bytes are not whole triangles of them (a multiple " +
               "of 120, every record's w 1.0 and id 0): cut short?";
    return {};
}

} // namespace orrery
