// The compressed export's JSON and container: tinygltf's JSON with the EXT_meshopt_compression
// parts it cannot write, every number as the shortest text that reads back to the same float32
// (glTF stores float32; the double's 17 digits are bytes no reader uses), and the .glb around it.
#include "export/gltf_internal.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>

namespace orrery::gltf {
namespace {

using nlohmann::json;

// The double of the shortest decimal that reads back as float(v): json writes it as that
// decimal (its output is the shortest text that reads back to the same double).
double shortest_float(double v) {
    const float f = float(v);
    char text[32];
    for (int digits = 1; digits <= 9; ++digits) {
        std::snprintf(text, sizeof text, "%.*g", digits, double(f));
        if (std::strtof(text, nullptr) == f) return std::strtod(text, nullptr);
    }
    return double(f);
}

void compact_numbers(json& j) {
    if (j.is_number_float()) {
        j = shortest_float(j.get<double>());
        return;
    }
    if (j.is_structured())
        for (json& element : j)
            compact_numbers(element);
}

const char* mode_name(MeshoptMode mode) {
    switch (mode) {
    case MeshoptMode::Attributes:
        return "ATTRIBUTES";
    case MeshoptMode::Triangles:
        return "TRIANGLES";
    }
    return "ATTRIBUTES";
}

const char* filter_name(MeshoptFilter filter) {
    switch (filter) {
    case MeshoptFilter::None:
        return "NONE";
    case MeshoptFilter::Octahedral:
        return "OCTAHEDRAL";
    case MeshoptFilter::Quaternion:
        return "QUATERNION";
    case MeshoptFilter::Exponential:
        return "EXPONENTIAL";
    }
    return "NONE";
}

void add_meshopt(json& j, const Builder& b, bool binary, const std::string& bin_uri) {
    json buffer0 = {{"byteLength", b.bin.size()}};
    if (!binary) buffer0["uri"] = bin_uri;
    json buffers = json::array({buffer0});
    if (!b.meshopt.empty())
        buffers.push_back({{"byteLength", b.fallback_size},
                           {"extensions", {{"EXT_meshopt_compression", {{"fallback", true}}}}}});
    j["buffers"] = std::move(buffers);
    for (const MeshoptView& v : b.meshopt) {
        json e = {{"buffer", 0},
                  {"byteLength", v.length},
                  {"byteStride", v.stride},
                  {"count", v.count},
                  {"mode", mode_name(v.mode)}};
        if (v.offset > 0) e["byteOffset"] = v.offset;
        if (v.filter != MeshoptFilter::None) e["filter"] = filter_name(v.filter);
        j["bufferViews"][v.buffer_view]["extensions"]["EXT_meshopt_compression"] = std::move(e);
    }
}

void append_chunk(std::vector<uint8_t>& out, const void* bytes, size_t size, uint32_t type,
                  uint8_t pad) {
    const uint32_t padded = uint32_t((size + 3) & ~size_t(3));
    const uint32_t header[2] = {padded, type};
    const uint8_t* h = reinterpret_cast<const uint8_t*>(header);
    out.insert(out.end(), h, h + 8);
    const uint8_t* p = static_cast<const uint8_t*>(bytes);
    out.insert(out.end(), p, p + size);
    out.resize(out.size() + (padded - size), pad);
}

// The .glb container (glTF 2.0 spec, "Binary glTF Layout"): little-endian, as x86 and ARM are.
std::vector<uint8_t> glb(const std::string& text, const std::vector<uint8_t>& bin) {
    std::vector<uint8_t> out(12);
    append_chunk(out, text.data(), text.size(), 0x4E4F534A, ' ');
    if (!bin.empty()) append_chunk(out, bin.data(), bin.size(), 0x004E4942, 0);
    const uint32_t header[3] = {0x46546C67, 2, uint32_t(out.size())};
    std::memcpy(out.data(), header, sizeof header);
    return out;
}

} // namespace

Result<std::vector<uint8_t>> compact_gltf(const std::string& tinygltf_json, const Builder& b,
                                          bool binary, const std::string& bin_uri) {
    std::string text;
    try {
        json j = json::parse(tinygltf_json);
        compact_numbers(j);
        if (!b.bin.empty()) add_meshopt(j, b, binary, bin_uri);
        text = j.dump();
    } catch (const std::exception& e) {
        return Error{std::string("the compressed glTF's JSON could not be made: ") + e.what()};
    }
    if (binary) return glb(text, b.bin);
    return std::vector<uint8_t>(text.begin(), text.end());
}

} // namespace orrery::gltf
