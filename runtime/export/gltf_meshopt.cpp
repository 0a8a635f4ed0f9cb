// EXT_meshopt_compression buffer views: the bytes meshoptimizer's encoders make of vertex
// attributes, triangle indices and animation keys, and the filters that quantise them first.
// The vertex codec is version 0 and the index codec version 1, the ones the extension names.
#include "export/gltf_internal.h"

#include <meshoptimizer.h>

#include <cassert>
#include <cstring>

namespace orrery::gltf {
namespace {

// The encoded bytes of `count` elements of `stride` bytes.
std::vector<uint8_t> encode(const void* bytes, size_t count, size_t stride, MeshoptMode mode) {
    std::vector<uint8_t> out;
    switch (mode) {
    case MeshoptMode::Attributes:
        meshopt_encodeVertexVersion(0);
        out.resize(meshopt_encodeVertexBufferBound(count, stride));
        out.resize(meshopt_encodeVertexBuffer(out.data(), out.size(), bytes, count, stride));
        return out;
    case MeshoptMode::Triangles: {
        std::vector<unsigned int> indices(count);
        for (size_t i = 0; i < count; ++i)
            indices[i] = stride == 2 ? static_cast<const uint16_t*>(bytes)[i]
                                     : static_cast<const uint32_t*>(bytes)[i];
        unsigned int vertices = 0;
        for (unsigned int i : indices)
            vertices = std::max(vertices, i + 1);
        meshopt_encodeIndexVersion(1);
        out.resize(meshopt_encodeIndexBufferBound(count, vertices));
        out.resize(meshopt_encodeIndexBuffer(out.data(), out.size(), indices.data(), count));
        return out;
    }
    }
    return out;
}

} // namespace

int add_meshopt_view(Builder& b, const void* bytes, size_t count, size_t stride, MeshoptMode mode,
                     MeshoptFilter filter, int target) {
    const std::vector<uint8_t> encoded = encode(bytes, count, stride, mode);
    assert(!encoded.empty()); // the bound is always enough
    b.bin.resize((b.bin.size() + 3) & ~size_t(3), 0);
    MeshoptView view;
    view.offset = b.bin.size();
    view.length = encoded.size();
    view.stride = stride;
    view.count = count;
    view.mode = mode;
    view.filter = filter;
    b.bin.insert(b.bin.end(), encoded.begin(), encoded.end());
    tinygltf::BufferView decoded;
    decoded.buffer = 1;
    b.fallback_size = (b.fallback_size + 3) & ~size_t(3);
    decoded.byteOffset = b.fallback_size;
    decoded.byteLength = count * stride;
    decoded.target = target;
    if (target == TINYGLTF_TARGET_ARRAY_BUFFER) decoded.byteStride = stride;
    b.fallback_size += decoded.byteLength;
    b.model.bufferViews.push_back(std::move(decoded));
    view.buffer_view = int(b.model.bufferViews.size() - 1);
    b.meshopt.push_back(view);
    return view.buffer_view;
}

int add_meshopt_accessor(Builder& b, const void* bytes, size_t count, size_t stride,
                         int component_type, int type, MeshoptFilter filter, int target) {
    const MeshoptMode mode = target == TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER
                                 ? MeshoptMode::Triangles
                                 : MeshoptMode::Attributes;
    tinygltf::Accessor accessor;
    accessor.bufferView = add_meshopt_view(b, bytes, count, stride, mode, filter, target);
    accessor.componentType = component_type;
    accessor.type = type;
    accessor.count = count;
    b.model.accessors.push_back(std::move(accessor));
    return int(b.model.accessors.size() - 1);
}

std::vector<int16_t> octahedral(const std::vector<float>& xyzw, int bits) {
    std::vector<int16_t> out(xyzw.size());
    meshopt_encodeFilterOct(out.data(), xyzw.size() / 4, 8, bits, xyzw.data());
    return out;
}

std::vector<int16_t> quaternions(const std::vector<float>& xyzw, int bits) {
    std::vector<int16_t> out(xyzw.size());
    meshopt_encodeFilterQuat(out.data(), xyzw.size() / 4, 8, bits, xyzw.data());
    return out;
}

std::vector<uint32_t> exponential3(const std::vector<float>& xyz, int bits) {
    std::vector<uint32_t> out(xyz.size());
    meshopt_encodeFilterExp(out.data(), xyz.size() / 3, 12, bits, xyz.data());
    return out;
}

std::vector<float> decoded_exponential3(std::vector<uint32_t> encoded) {
    meshopt_decodeFilterExp(encoded.data(), encoded.size() / 3, 12);
    std::vector<float> out(encoded.size());
    std::memcpy(out.data(), encoded.data(), out.size() * sizeof(float));
    return out;
}

} // namespace orrery::gltf
