// A compressed .glb (EXT_meshopt_compression) as the plain .glb a reader without the
// extension could load: every compressed buffer view decoded with meshoptimizer's own decoder
// and filters into a buffer appended to the binary chunk. Independent of the exporter's code:
// it reads only the file's JSON and chunks, as the extension's spec describes them.
#pragma once

#include <meshoptimizer.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace orrery::test {

struct GlbParts {
    nlohmann::json json;
    std::vector<uint8_t> bin;
};

// The JSON and binary chunks of a .glb; false when it is not one.
inline bool split_glb(const std::vector<uint8_t>& glb, GlbParts& out) {
    uint32_t header[3];
    if (glb.size() < 20) return false;
    std::memcpy(header, glb.data(), 12);
    if (header[0] != 0x46546C67 || header[1] != 2 || header[2] != glb.size()) return false;
    size_t at = 12;
    while (at + 8 <= glb.size()) {
        uint32_t chunk[2];
        std::memcpy(chunk, &glb[at], 8);
        if (at + 8 + chunk[0] > glb.size()) return false;
        const char* data = reinterpret_cast<const char*>(&glb[at + 8]);
        if (chunk[1] == 0x4E4F534A) out.json = nlohmann::json::parse(data, data + chunk[0]);
        if (chunk[1] == 0x004E4942) out.bin.assign(data, data + chunk[0]);
        at += 8 + chunk[0];
    }
    return !out.json.is_null();
}

inline std::vector<uint8_t> join_glb(const GlbParts& parts) {
    std::string text = parts.json.dump();
    text.resize((text.size() + 3) & ~size_t(3), ' ');
    std::vector<uint8_t> bin = parts.bin;
    bin.resize((bin.size() + 3) & ~size_t(3), 0);
    const uint32_t length = uint32_t(12 + 8 + text.size() + (bin.empty() ? 0 : 8 + bin.size()));
    std::vector<uint8_t> out(12);
    const uint32_t header[3] = {0x46546C67, 2, length};
    std::memcpy(out.data(), header, 12);
    auto chunk = [&](const void* p, size_t n, uint32_t type) {
        const uint32_t h[2] = {uint32_t(n), type};
        out.insert(out.end(), reinterpret_cast<const uint8_t*>(h),
                   reinterpret_cast<const uint8_t*>(h) + 8);
        out.insert(out.end(), static_cast<const uint8_t*>(p), static_cast<const uint8_t*>(p) + n);
    };
    chunk(text.data(), text.size(), 0x4E4F534A);
    if (!bin.empty()) chunk(bin.data(), bin.size(), 0x004E4942);
    return out;
}

// Decodes one view's extension object into `out` (count * byteStride bytes); an error text or "".
inline std::string decode_meshopt_view(const nlohmann::json& e, const std::vector<uint8_t>& bin,
                                       std::vector<uint8_t>& out) {
    const size_t offset = e.value("byteOffset", size_t(0));
    const size_t length = e.at("byteLength").get<size_t>();
    const size_t stride = e.at("byteStride").get<size_t>();
    const size_t count = e.at("count").get<size_t>();
    const std::string mode = e.at("mode").get<std::string>();
    const std::string filter = e.value("filter", std::string("NONE"));
    if (e.value("buffer", -1) != 0 || offset + length > bin.size()) return "outside buffer 0";
    out.assign(count * stride, 0);
    const unsigned char* src = bin.data() + offset;
    int rc = -1;
    if (mode == "ATTRIBUTES")
        rc = meshopt_decodeVertexBuffer(out.data(), count, stride, src, length);
    else if (mode == "TRIANGLES")
        rc = meshopt_decodeIndexBuffer(out.data(), count, stride, src, length);
    else if (mode == "INDICES")
        rc = meshopt_decodeIndexSequence(out.data(), count, stride, src, length);
    if (rc != 0) return "meshopt decode of mode " + mode + " failed (" + std::to_string(rc) + ")";
    if (filter == "OCTAHEDRAL")
        meshopt_decodeFilterOct(out.data(), count, stride);
    else if (filter == "QUATERNION")
        meshopt_decodeFilterQuat(out.data(), count, stride);
    else if (filter == "EXPONENTIAL")
        meshopt_decodeFilterExp(out.data(), count, stride);
    else if (filter != "NONE")
        return "unknown filter " + filter;
    return "";
}

// The decoded .glb, or empty with `error` set. Views that name the fallback buffer move into
// the binary chunk, after the data that was there; EXT_meshopt_compression leaves the lists.
inline std::vector<uint8_t> decompressed_glb(const std::vector<uint8_t>& glb, std::string& error) {
    GlbParts parts;
    if (!split_glb(glb, parts)) return error = "not a .glb", std::vector<uint8_t>{};
    nlohmann::json& j = parts.json;
    const size_t base = (parts.bin.size() + 3) & ~size_t(3);
    std::vector<uint8_t> decoded_all;
    if (!j.contains("buffers")) return glb; // no data at all: nothing to decode
    for (nlohmann::json& view : j["bufferViews"]) {
        if (!view.contains("extensions") || !view["extensions"].contains("EXT_meshopt_compression"))
            continue;
        std::vector<uint8_t> decoded;
        error =
            decode_meshopt_view(view["extensions"]["EXT_meshopt_compression"], parts.bin, decoded);
        if (!error.empty()) return {};
        const size_t at = view.value("byteOffset", size_t(0));
        if (view.at("byteLength").get<size_t>() != decoded.size())
            return error = "a view's byteLength is not count * byteStride", std::vector<uint8_t>{};
        decoded_all.resize(std::max(decoded_all.size(), at + decoded.size()), 0);
        std::copy(decoded.begin(), decoded.end(), decoded_all.begin() + at);
        view["buffer"] = 0;
        view["byteOffset"] = base + at;
        view.erase("extensions");
    }
    if (j["buffers"].size() == 2 &&
        j["buffers"][1].at("byteLength").get<size_t>() < decoded_all.size())
        return error = "the fallback buffer is shorter than its views", std::vector<uint8_t>{};
    parts.bin.resize(base, 0);
    parts.bin.insert(parts.bin.end(), decoded_all.begin(), decoded_all.end());
    j["buffers"] = nlohmann::json::array({{{"byteLength", parts.bin.size()}}});
    for (const char* list : {"extensionsUsed", "extensionsRequired"}) {
        if (!j.contains(list)) continue;
        nlohmann::json kept = nlohmann::json::array();
        for (const auto& name : j[list])
            if (name != "EXT_meshopt_compression") kept.push_back(name);
        if (kept.empty())
            j.erase(list);
        else
            j[list] = kept;
    }
    return join_glb(parts);
}

} // namespace orrery::test
