// Offline checks of a glTF model against the Khronos validator's structural rules that need
// no network and no renderer, and a glTF animation player, for the export tests. Independent
// of the exporter's code: it reads only what tinygltf loaded.
#pragma once

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat4x4.hpp>
#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <set>
#include <string>
#include <vector>

namespace orrery::test {

// The bytes of accessor `index`'s elements, tightly packed (no sparse accessors are written).
inline std::vector<uint8_t> accessor_bytes(const tinygltf::Model& m, int index) {
    const tinygltf::Accessor& a = m.accessors[index];
    const tinygltf::BufferView& v = m.bufferViews[a.bufferView];
    const size_t element = size_t(tinygltf::GetComponentSizeInBytes(a.componentType)) *
                           size_t(tinygltf::GetNumComponentsInType(a.type));
    const size_t stride = v.byteStride ? v.byteStride : element;
    std::vector<uint8_t> out(a.count * element);
    const uint8_t* base = m.buffers[v.buffer].data.data() + v.byteOffset + a.byteOffset;
    for (size_t i = 0; i < a.count; ++i)
        std::memcpy(&out[i * element], base + i * stride, element);
    return out;
}

template <typename T> std::vector<T> accessor_values(const tinygltf::Model& m, int index) {
    const std::vector<uint8_t> bytes = accessor_bytes(m, index);
    std::vector<T> out(bytes.size() / sizeof(T));
    std::memcpy(out.data(), bytes.data(), out.size() * sizeof(T));
    return out;
}

// Accessor `index`'s components as floats: FLOAT as it is, the integer types of
// KHR_mesh_quantization as their values, or as glTF's normalised reading (max(c / 127, -1),
// c / 255, max(c / 32767, -1), c / 65535) when the accessor is `normalized`.
inline std::vector<float> accessor_floats(const tinygltf::Model& m, int index) {
    const tinygltf::Accessor& a = m.accessors[index];
    const bool n = a.normalized;
    std::vector<float> out;
    switch (a.componentType) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
        return accessor_values<float>(m, index);
    case TINYGLTF_COMPONENT_TYPE_BYTE:
        for (int8_t c : accessor_values<int8_t>(m, index))
            out.push_back(n ? std::max(c / 127.0f, -1.0f) : float(c));
        return out;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        for (uint8_t c : accessor_values<uint8_t>(m, index))
            out.push_back(n ? c / 255.0f : float(c));
        return out;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
        for (int16_t c : accessor_values<int16_t>(m, index))
            out.push_back(n ? std::max(c / 32767.0f, -1.0f) : float(c));
        return out;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
        for (uint16_t c : accessor_values<uint16_t>(m, index))
            out.push_back(n ? c / 65535.0f : float(c));
        return out;
    default:
        return out;
    }
}

inline std::vector<uint32_t> index_values(const tinygltf::Model& m, int index) {
    const int type = m.accessors[index].componentType;
    std::vector<uint32_t> out;
    if (type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) return accessor_values<uint32_t>(m, index);
    if (type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT)
        for (uint16_t v : accessor_values<uint16_t>(m, index))
            out.push_back(v);
    if (type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE)
        for (uint8_t v : accessor_values<uint8_t>(m, index))
            out.push_back(v);
    return out;
}

class GltfValidator {
  public:
    explicit GltfValidator(const tinygltf::Model& m) : m_(m) {}

    // Every problem found, one line each; empty when the model passes.
    std::vector<std::string> run() {
        buffer_views();
        accessors();
        meshes();
        node_tree();
        animations();
        extensions();
        references();
        return problems_;
    }

  private:
    void fail(const std::string& what) { problems_.push_back(what); }

    void buffer_views() {
        for (size_t i = 0; i < m_.buffers.size(); ++i)
            if (m_.buffers[i].data.empty()) fail("buffer " + std::to_string(i) + " is empty");
        for (size_t i = 0; i < m_.bufferViews.size(); ++i) {
            const tinygltf::BufferView& v = m_.bufferViews[i];
            if (v.buffer < 0 || size_t(v.buffer) >= m_.buffers.size()) {
                fail("bufferView " + std::to_string(i) + ": no such buffer");
                continue;
            }
            if (v.byteLength == 0 || v.byteOffset + v.byteLength > m_.buffers[v.buffer].data.size())
                fail("bufferView " + std::to_string(i) + ": outside its buffer");
        }
    }

    bool accessor_in_range(size_t i) {
        const tinygltf::Accessor& a = m_.accessors[i];
        if (a.bufferView < 0 || size_t(a.bufferView) >= m_.bufferViews.size()) return false;
        const tinygltf::BufferView& v = m_.bufferViews[a.bufferView];
        const int component = tinygltf::GetComponentSizeInBytes(a.componentType);
        const int components = tinygltf::GetNumComponentsInType(a.type);
        if (component <= 0 || components <= 0 || a.count == 0) return false;
        const size_t element = size_t(component) * size_t(components);
        const size_t stride = v.byteStride ? v.byteStride : element;
        return a.byteOffset % size_t(component) == 0 &&
               a.byteOffset + stride * (a.count - 1) + element <= v.byteLength &&
               (v.byteOffset + a.byteOffset) % size_t(component) == 0;
    }

    void accessors() {
        for (size_t i = 0; i < m_.accessors.size(); ++i)
            if (!accessor_in_range(i)) fail("accessor " + std::to_string(i) + ": out of range");
    }

    bool is(int accessor, int component, int type) const {
        const tinygltf::Accessor& a = m_.accessors[accessor];
        return a.componentType == component && a.type == type;
    }

    // glTF's own types, and KHR_mesh_quantization's when the model uses it.
    bool quantization() const {
        return std::count(m_.extensionsUsed.begin(), m_.extensionsUsed.end(),
                          "KHR_mesh_quantization") > 0;
    }

    bool attribute_type_allowed(const std::string& name, const tinygltf::Accessor& a) const {
        const int c = a.componentType;
        const bool floats = c == TINYGLTF_COMPONENT_TYPE_FLOAT && !a.normalized;
        const bool signed_norm =
            (c == TINYGLTF_COMPONENT_TYPE_BYTE || c == TINYGLTF_COMPONENT_TYPE_SHORT) &&
            a.normalized;
        const bool small_int =
            c == TINYGLTF_COMPONENT_TYPE_BYTE || c == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
            c == TINYGLTF_COMPONENT_TYPE_SHORT || c == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
        const bool q = quantization();
        if (name == "POSITION") return a.type == TINYGLTF_TYPE_VEC3 && (floats || (q && small_int));
        if (name == "NORMAL") return a.type == TINYGLTF_TYPE_VEC3 && (floats || (q && signed_norm));
        if (name == "TEXCOORD_0") {
            const bool unsigned_norm = (c == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                                        c == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) &&
                                       a.normalized;
            return a.type == TINYGLTF_TYPE_VEC2 && (floats || unsigned_norm || (q && small_int));
        }
        return false;
    }

    // Whether core glTF allows the attribute's type without KHR_mesh_quantization.
    static bool quantization_free(const std::string& name, const tinygltf::Accessor& a) {
        if (a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT) return true;
        return name == "TEXCOORD_0" && a.normalized &&
               (a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
    }

    void position_bounds(int accessor, const std::string& where) {
        const tinygltf::Accessor& a = m_.accessors[accessor];
        if (a.minValues.size() != 3 || a.maxValues.size() != 3) {
            fail(where + ": POSITION without min and max");
            return;
        }
        const std::vector<float> p = accessor_floats(m_, accessor);
        for (int k = 0; k < 3; ++k) {
            float lo = INFINITY, hi = -INFINITY;
            for (size_t i = k; i < p.size(); i += 3)
                lo = std::min(lo, p[i]), hi = std::max(hi, p[i]);
            if (float(a.minValues[k]) != lo || float(a.maxValues[k]) != hi)
                fail(where + ": POSITION min/max are not the positions' bounds");
        }
    }

    void primitive(const tinygltf::Primitive& p, const std::string& where) {
        const auto position = p.attributes.find("POSITION");
        if (position == p.attributes.end()) return fail(where + ": no POSITION");
        for (const auto& [name, accessor] : p.attributes) {
            if (accessor < 0 || size_t(accessor) >= m_.accessors.size())
                return fail(where + ": " + name + " names no accessor");
            if (m_.accessors[accessor].count != m_.accessors[position->second].count)
                fail(where + ": " + name + " has another count than POSITION");
            if (!attribute_type_allowed(name, m_.accessors[accessor]))
                fail(where + ": " + name + " of a wrong componentType or type");
        }
        if (!accessor_in_range(size_t(position->second))) return;
        position_bounds(position->second, where);
        if (const auto n = p.attributes.find("NORMAL"); n != p.attributes.end()) {
            // Quantised normals are unit up to their rounding (glTF: "unit length").
            const std::vector<float> v = accessor_floats(m_, n->second);
            const float slack =
                m_.accessors[n->second].componentType == TINYGLTF_COMPONENT_TYPE_FLOAT ? 5e-4f
                                                                                       : 2e-3f;
            for (size_t i = 0; i + 2 < v.size(); i += 3)
                if (std::fabs(std::sqrt(v[i] * v[i] + v[i + 1] * v[i + 1] + v[i + 2] * v[i + 2]) -
                              1.0f) > slack)
                    return fail(where + ": a NORMAL is not of unit length");
        }
        if (p.indices < 0) return;
        const tinygltf::Accessor& ia = m_.accessors[p.indices];
        if (ia.type != TINYGLTF_TYPE_SCALAR ||
            (ia.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
             ia.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
             ia.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT))
            return fail(where + ": indices of a wrong componentType or type");
        if (ia.count % 3 != 0) fail(where + ": index count not a multiple of 3");
        const uint32_t restart = ia.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ? 0xFFFF
                                 : ia.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE
                                     ? 0xFF
                                     : 0xFFFFFFFF;
        const size_t vertices = m_.accessors[position->second].count;
        for (uint32_t i : index_values(m_, p.indices))
            if (i >= vertices || i == restart)
                return fail(where + ": an index past the vertex count or the restart value");
        if (p.material >= int(m_.materials.size())) fail(where + ": no such material");
    }

    void meshes() {
        for (size_t i = 0; i < m_.meshes.size(); ++i)
            for (size_t k = 0; k < m_.meshes[i].primitives.size(); ++k)
                primitive(m_.meshes[i].primitives[k],
                          "mesh " + std::to_string(i) + " primitive " + std::to_string(k));
    }

    void node_tree() {
        std::vector<int> parents(m_.nodes.size(), 0);
        for (const tinygltf::Node& n : m_.nodes)
            for (int c : n.children) {
                if (c < 0 || size_t(c) >= m_.nodes.size()) return fail("a child names no node");
                ++parents[c];
            }
        for (size_t i = 0; i < parents.size(); ++i)
            if (parents[i] > 1) fail("node " + std::to_string(i) + " has several parents");
        // Acyclic: a walk from every root reaches no node twice, and every node from some root.
        std::vector<int> seen(m_.nodes.size(), 0);
        std::function<void(int, int)> walk = [&](int n, int depth) {
            if (seen[n]++ || depth > int(m_.nodes.size())) return fail("the node tree has a cycle");
            for (int c : m_.nodes[n].children)
                walk(c, depth + 1);
        };
        for (const tinygltf::Scene& s : m_.scenes)
            for (int root : s.nodes) {
                if (parents[root] != 0) fail("a scene root is a child");
                walk(root, 0);
            }
        for (size_t i = 0; i < seen.size(); ++i)
            if (seen[i] != 1) fail("node " + std::to_string(i) + " is not in the scene once");
        for (size_t i = 0; i < m_.nodes.size(); ++i) {
            const tinygltf::Node& n = m_.nodes[i];
            if (!n.matrix.empty() &&
                (!n.translation.empty() || !n.rotation.empty() || !n.scale.empty()))
                fail("node " + std::to_string(i) + ": both a matrix and TRS");
            if (n.rotation.size() == 4) {
                const double l =
                    std::sqrt(n.rotation[0] * n.rotation[0] + n.rotation[1] * n.rotation[1] +
                              n.rotation[2] * n.rotation[2] + n.rotation[3] * n.rotation[3]);
                if (std::fabs(l - 1.0) > 1e-5)
                    fail("node " + std::to_string(i) + ": rotation not unit");
            }
        }
    }

    void sampler(const tinygltf::Animation& a, const tinygltf::AnimationSampler& s,
                 const std::string& path, const std::string& where) {
        if (s.input < 0 || s.output < 0) return fail(where + ": sampler without input or output");
        const tinygltf::Accessor& in = m_.accessors[s.input];
        if (!is(s.input, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR))
            return fail(where + ": input not float scalars");
        const std::vector<float> t = accessor_values<float>(m_, s.input);
        for (size_t i = 1; i < t.size(); ++i)
            if (!(t[i] > t[i - 1])) return fail(where + ": input times not strictly increasing");
        if (in.minValues.size() != 1 || in.maxValues.size() != 1 ||
            float(in.minValues[0]) != t.front() || float(in.maxValues[0]) != t.back() ||
            t.front() < 0)
            fail(where + ": input min/max missing or wrong");
        if (!output_type_allowed(path, m_.accessors[s.output]))
            fail(where + ": output of a wrong componentType or type for " + path);
        if (m_.accessors[s.output].count != in.count)
            fail(where + ": output count is not the input's");
        if (s.interpolation != "LINEAR" && s.interpolation != "STEP")
            fail(where + ": interpolation " + s.interpolation);
        (void)a;
    }

    // Rotations float or normalised signed integers (what the export writes of glTF's list),
    // translations float, or with KHR_mesh_quantization any 8- or 16-bit integer type.
    bool output_type_allowed(const std::string& path, const tinygltf::Accessor& a) const {
        const int c = a.componentType;
        const bool floats = c == TINYGLTF_COMPONENT_TYPE_FLOAT && !a.normalized;
        const bool small_int =
            c == TINYGLTF_COMPONENT_TYPE_BYTE || c == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
            c == TINYGLTF_COMPONENT_TYPE_SHORT || c == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
        if (path == "rotation")
            return a.type == TINYGLTF_TYPE_VEC4 &&
                   (floats ||
                    ((c == TINYGLTF_COMPONENT_TYPE_BYTE || c == TINYGLTF_COMPONENT_TYPE_SHORT) &&
                     a.normalized));
        return a.type == TINYGLTF_TYPE_VEC3 && (floats || (quantization() && small_int));
    }

    void animations() {
        for (size_t i = 0; i < m_.animations.size(); ++i) {
            const tinygltf::Animation& a = m_.animations[i];
            std::set<std::pair<int, std::string>> targets;
            for (size_t c = 0; c < a.channels.size(); ++c) {
                const tinygltf::AnimationChannel& ch = a.channels[c];
                const std::string where =
                    "animation " + std::to_string(i) + " channel " + std::to_string(c);
                if (ch.target_node < 0 || size_t(ch.target_node) >= m_.nodes.size())
                    return fail(where + ": no such node");
                if (!m_.nodes[ch.target_node].matrix.empty())
                    fail(where + ": targets a node with a matrix");
                if (!targets.insert({ch.target_node, ch.target_path}).second)
                    fail(where + ": a second channel for the same target");
                if (ch.sampler < 0 || size_t(ch.sampler) >= a.samplers.size())
                    return fail(where + ": no such sampler");
                sampler(a, a.samplers[ch.sampler], ch.target_path, where);
            }
        }
    }

    void extensions() {
        std::set<std::string> used;
        for (const tinygltf::Material& mat : m_.materials)
            for (const auto& [name, value] : mat.extensions)
                used.insert(name);
        for (const tinygltf::Node& n : m_.nodes)
            for (const auto& [name, value] : n.extensions)
                used.insert(name);
        if (!m_.lights.empty()) used.insert("KHR_lights_punctual");
        for (const tinygltf::Mesh& mesh : m_.meshes)
            for (const tinygltf::Primitive& p : mesh.primitives)
                for (const auto& [name, accessor] : p.attributes)
                    if (!quantization_free(name, m_.accessors[accessor]))
                        used.insert("KHR_mesh_quantization");
        for (const tinygltf::Animation& a : m_.animations)
            for (const tinygltf::AnimationSampler& s : a.samplers)
                if (m_.accessors[s.output].type == TINYGLTF_TYPE_VEC3 &&
                    m_.accessors[s.output].componentType != TINYGLTF_COMPONENT_TYPE_FLOAT)
                    used.insert("KHR_mesh_quantization");
        const std::set<std::string> listed(m_.extensionsUsed.begin(), m_.extensionsUsed.end());
        for (const std::string& e : used)
            if (!listed.count(e)) fail("extension " + e + " is used but not in extensionsUsed");
        for (const std::string& e : listed)
            if (!used.count(e)) fail("extension " + e + " is in extensionsUsed but not used");
    }

    void references() {
        for (const tinygltf::Node& n : m_.nodes) {
            if (n.mesh >= int(m_.meshes.size())) fail("a node names no mesh");
            if (n.camera >= int(m_.cameras.size())) fail("a node names no camera");
            if (auto e = n.extensions.find("KHR_lights_punctual"); e != n.extensions.end()) {
                const int light = e->second.Get("light").GetNumberAsInt();
                if (light < 0 || light >= int(m_.lights.size())) fail("a node names no light");
            }
        }
        for (const tinygltf::Material& mat : m_.materials) {
            const int t = mat.pbrMetallicRoughness.baseColorTexture.index;
            if (t >= int(m_.textures.size())) fail("a material names no texture");
            for (double c : mat.pbrMetallicRoughness.baseColorFactor)
                if (!(c >= 0 && c <= 1)) fail("a baseColorFactor outside 0..1");
            for (double c : mat.emissiveFactor)
                if (!(c >= 0 && c <= 1)) fail("an emissiveFactor outside 0..1");
            if (auto s = mat.extensions.find("KHR_materials_emissive_strength");
                s != mat.extensions.end() &&
                !(s->second.Get("emissiveStrength").GetNumberAsDouble() >= 0))
                fail("a negative emissiveStrength");
        }
        for (const tinygltf::Texture& t : m_.textures)
            if (t.source < 0 || t.source >= int(m_.images.size()) ||
                t.sampler >= int(m_.samplers.size()))
                fail("a texture names no image or sampler");
        for (const tinygltf::Image& im : m_.images)
            if (im.bufferView < 0 || size_t(im.bufferView) >= m_.bufferViews.size() ||
                (im.mimeType != "image/png" && im.mimeType != "image/jpeg"))
                fail("an image without a buffer view and a mimeType");
        for (const tinygltf::Camera& c : m_.cameras)
            if (c.type != "perspective" || !(c.perspective.yfov > 0) ||
                !(c.perspective.znear > 0) || !(c.perspective.zfar > c.perspective.znear) ||
                !(c.perspective.aspectRatio > 0))
                fail("a camera with a bad perspective");
        for (const tinygltf::Light& l : m_.lights)
            if (l.type == "spot" &&
                !(l.spot.innerConeAngle >= 0 && l.spot.innerConeAngle < l.spot.outerConeAngle &&
                  l.spot.outerConeAngle <= M_PI / 2 + 1e-9))
                fail("a spot light with bad cone angles");
    }

    const tinygltf::Model& m_;
    std::vector<std::string> problems_;
};

// Plays a glTF model's first animation: every node's world matrix at a time, as the glTF
// spec's LINEAR interpolation (lerp, slerp) gives it.
class GltfPlayer {
  public:
    explicit GltfPlayer(const tinygltf::Model& m) : m_(m), parent_(m.nodes.size(), -1) {
        for (size_t i = 0; i < m.nodes.size(); ++i)
            for (int c : m.nodes[i].children)
                parent_[c] = int(i);
    }

    std::vector<glm::dmat4> worlds(double time) const {
        std::vector<glm::dvec3> t(m_.nodes.size()), s(m_.nodes.size());
        std::vector<glm::dquat> r(m_.nodes.size());
        for (size_t i = 0; i < m_.nodes.size(); ++i) {
            const tinygltf::Node& n = m_.nodes[i];
            t[i] = n.translation.size() == 3
                       ? glm::dvec3(n.translation[0], n.translation[1], n.translation[2])
                       : glm::dvec3(0.0);
            s[i] = n.scale.size() == 3 ? glm::dvec3(n.scale[0], n.scale[1], n.scale[2])
                                       : glm::dvec3(1.0);
            r[i] = n.rotation.size() == 4
                       ? glm::dquat(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2])
                       : glm::dquat(1, 0, 0, 0);
        }
        if (!m_.animations.empty()) apply(m_.animations[0], time, t, r);
        std::vector<glm::dmat4> local(m_.nodes.size()), world(m_.nodes.size());
        for (size_t i = 0; i < m_.nodes.size(); ++i) {
            const tinygltf::Node& n = m_.nodes[i];
            if (n.matrix.size() == 16)
                local[i] = glm::make_mat4(n.matrix.data());
            else
                local[i] = glm::translate(glm::dmat4(1.0), t[i]) * glm::mat4_cast(r[i]) *
                           glm::scale(glm::dmat4(1.0), s[i]);
        }
        std::vector<int> done(m_.nodes.size(), 0);
        std::function<const glm::dmat4&(int)> get = [&](int i) -> const glm::dmat4& {
            if (!done[i]) {
                world[i] = parent_[i] >= 0 ? get(parent_[i]) * local[i] : local[i];
                done[i] = 1;
            }
            return world[i];
        };
        for (size_t i = 0; i < m_.nodes.size(); ++i)
            get(int(i));
        return world;
    }

  private:
    void apply(const tinygltf::Animation& a, double time, std::vector<glm::dvec3>& t,
               std::vector<glm::dquat>& r) const {
        for (const tinygltf::AnimationChannel& ch : a.channels) {
            const tinygltf::AnimationSampler& s = a.samplers[ch.sampler];
            const std::vector<float> in = accessor_values<float>(m_, s.input);
            const std::vector<float> out = accessor_floats(m_, s.output);
            const size_t k = std::upper_bound(in.begin(), in.end(), float(time)) - in.begin();
            const size_t i0 = k == 0 ? 0 : std::min(k - 1, in.size() - 1);
            const size_t i1 = std::min(i0 + 1, in.size() - 1);
            const double u =
                i1 == i0 ? 0.0 : std::clamp((time - in[i0]) / (in[i1] - in[i0]), 0.0, 1.0);
            if (ch.target_path == "translation") {
                const glm::dvec3 a0(out[i0 * 3], out[i0 * 3 + 1], out[i0 * 3 + 2]);
                const glm::dvec3 a1(out[i1 * 3], out[i1 * 3 + 1], out[i1 * 3 + 2]);
                t[ch.target_node] = glm::mix(a0, a1, u);
            } else if (ch.target_path == "rotation") {
                const glm::dquat q0(out[i0 * 4 + 3], out[i0 * 4], out[i0 * 4 + 1], out[i0 * 4 + 2]);
                const glm::dquat q1(out[i1 * 4 + 3], out[i1 * 4], out[i1 * 4 + 1], out[i1 * 4 + 2]);
                r[ch.target_node] = glm::normalize(glm::slerp(q0, q1, u));
            }
        }
    }

    const tinygltf::Model& m_;
    std::vector<int> parent_;
};

} // namespace orrery::test
