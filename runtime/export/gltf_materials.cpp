// Materials and textures. The fixed-function colours become metallic-roughness as far as it
// goes (base colour the diffuse, no metal, roughness from the shininess, emissive past 1 as
// KHR_materials_emissive_strength; in a scene without lights the unlit colour under
// KHR_materials_unlit), with the exact colours in extras.orrery. Each texture's level 0
// becomes a PNG in the buffer, rows turned to glTF's top-left origin, S3TC blocks decoded with
// libsquish as the GPU would.
#include "export/gltf_internal.h"

#include <glm/vec3.hpp>
#include <squish.h>
#include <stb_image_write.h>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace orrery::gltf {
namespace {

double clamp01(double v) {
    return std::clamp(v, 0.0, 1.0);
}

tinygltf::Value colour(const fb::Vec4& c) {
    return number_array({c.x(), c.y(), c.z(), c.w()});
}

std::vector<double> clamped_rgba(const fb::Vec4& c) {
    return {clamp01(c.x()), clamp01(c.y()), clamp01(c.z()), clamp01(c.w())};
}

// Blinn-Phong exponent n to GGX: alpha = sqrt(2 / (n + 2)), roughness = sqrt(alpha); no
// specular colour at all is fully rough.
double roughness(const fb::Material& m) {
    const fb::Vec4& s = m.specular();
    if (s.x() <= 0 && s.y() <= 0 && s.z() <= 0) return 1.0;
    return clamp01(std::pow(2.0 / (std::max(double(m.shininess()), 0.0) + 2.0), 0.25));
}

tinygltf::Value exact_colours(const fb::Material& m) {
    tinygltf::Value::Object o;
    o["diffuse"] = colour(m.diffuse());
    o["ambient"] = colour(m.ambient());
    o["specular"] = colour(m.specular());
    o["emissive"] = colour(m.emissive());
    o["color"] = colour(m.color());
    o["shininess"] = tinygltf::Value(double(m.shininess()));
    tinygltf::Value::Object extras;
    extras["orrery"] = tinygltf::Value(std::move(o));
    return tinygltf::Value(std::move(extras));
}

// Emissive colours past 1 (the blob allows them) as a colour within 0..1 times a strength
// (KHR_materials_emissive_strength).
void set_emissive(tinygltf::Material& out, const fb::Vec4& e) {
    glm::dvec3 rgb(std::max(double(e.x()), 0.0), std::max(double(e.y()), 0.0),
                   std::max(double(e.z()), 0.0));
    const double peak = std::max({rgb.x, rgb.y, rgb.z});
    if (peak > 1.0) {
        rgb /= peak;
        tinygltf::Value::Object strength;
        strength["emissiveStrength"] = tinygltf::Value(peak);
        out.extensions["KHR_materials_emissive_strength"] = tinygltf::Value(std::move(strength));
    }
    out.emissiveFactor = {clamp01(rgb.x), clamp01(rgb.y), clamp01(rgb.z)};
}

tinygltf::Material material(const fb::Material& m, uint32_t index, bool lit) {
    tinygltf::Material out;
    out.name = "material " + std::to_string(index);
    out.pbrMetallicRoughness.metallicFactor = 0.0;
    if (lit) {
        out.pbrMetallicRoughness.baseColorFactor = clamped_rgba(m.diffuse());
        out.pbrMetallicRoughness.roughnessFactor = roughness(m);
        set_emissive(out, m.emissive());
    } else {
        out.pbrMetallicRoughness.baseColorFactor = clamped_rgba(m.color());
        out.pbrMetallicRoughness.roughnessFactor = 1.0;
        out.extensions["KHR_materials_unlit"] = tinygltf::Value(tinygltf::Value::Object());
    }
    out.pbrMetallicRoughness.baseColorFactor[3] = 1.0; // drawn opaque: the blob never blends
    if (m.texture() >= 0) out.pbrMetallicRoughness.baseColorTexture.index = m.texture();
    out.extras = exact_colours(m);
    return out;
}

void append_bytes(void* context, void* data, int size) {
    auto* out = static_cast<std::vector<uint8_t>*>(context);
    const uint8_t* p = static_cast<const uint8_t*>(data);
    out->insert(out->end(), p, p + size);
}

// Level 0 of a texture as RGBA8, rows top-down.
Result<std::vector<uint8_t>> decode_level(const BlobView& blob, const fb::Texture& texture,
                                          const fb::TextureLevel& level) {
    const size_t w = level.width(), h = level.height();
    std::vector<uint8_t> bottom_up(w * h * 4);
    const uint8_t* texels = blob.texels.data + level.offset();
    if (texture.format() == fb::TextureFormat::RGBA8) {
        std::memcpy(bottom_up.data(), texels, bottom_up.size());
    } else if (texture.format() == fb::TextureFormat::BC1 ||
               texture.format() == fb::TextureFormat::BC3) {
        const int flags =
            texture.format() == fb::TextureFormat::BC1 ? squish::kDxt1 : squish::kDxt5;
        squish::DecompressImage(bottom_up.data(), int(w), int(h), texels, flags);
    } else {
        return Error{"texture of an unknown format"};
    }
    std::vector<uint8_t> rgba(bottom_up.size());
    for (size_t row = 0; row < h; ++row)
        std::memcpy(&rgba[row * w * 4], &bottom_up[(h - 1 - row) * w * 4], w * 4);
    return rgba;
}

Result<void> add_texture(Builder& b, const BlobView& blob, uint32_t index) {
    const fb::Scene& scene = *blob.scene;
    const fb::Texture& texture = *scene.textures()->Get(index);
    const fb::TextureLevel& level = *scene.texture_levels()->Get(texture.first_level());
    const Result<std::vector<uint8_t>> rgba = decode_level(blob, texture, level);
    if (!rgba) return rgba.error();
    std::vector<uint8_t> png;
    const int w = int(level.width()), h = int(level.height());
    if (!stbi_write_png_to_func(append_bytes, &png, w, h, 4, rgba->data(), w * 4))
        return Error{"texture " + std::to_string(index) + " cannot be encoded as PNG"};
    tinygltf::Image image;
    image.name = "texture " + std::to_string(index);
    if (const auto* sources = scene.texture_sources(); sources && index < sources->size())
        image.name = utf8_text(sources->Get(index)->string_view());
    image.mimeType = "image/png";
    image.bufferView = add_buffer_view(b, png.data(), png.size(), 0);
    b.model.images.push_back(std::move(image));
    tinygltf::Texture out;
    out.sampler = 0;
    out.source = int(index);
    b.model.textures.push_back(std::move(out));
    return {};
}

} // namespace

Result<void> add_materials(Builder& b, const fb::Scene& scene, const BlobView& blob) {
    const bool lit = scene.lights()->size() > 0;
    if (!lit && scene.materials()->size() > 0)
        b.model.extensionsUsed.push_back("KHR_materials_unlit");
    bool strength = false;
    for (uint32_t i = 0; i < scene.materials()->size(); ++i) {
        b.model.materials.push_back(material(*scene.materials()->Get(i), i, lit));
        strength = strength ||
                   b.model.materials.back().extensions.count("KHR_materials_emissive_strength");
    }
    if (strength) b.model.extensionsUsed.push_back("KHR_materials_emissive_strength");
    if (scene.textures()->size() == 0) return {};
    // As the runtime samples them: trilinear, repeat.
    tinygltf::Sampler sampler;
    sampler.magFilter = TINYGLTF_TEXTURE_FILTER_LINEAR;
    sampler.minFilter = TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_LINEAR;
    sampler.wrapS = sampler.wrapT = TINYGLTF_TEXTURE_WRAP_REPEAT;
    b.model.samplers.push_back(sampler);
    for (uint32_t i = 0; i < scene.textures()->size(); ++i)
        if (Result<void> added = add_texture(b, blob, i); !added) return added;
    return {};
}

} // namespace orrery::gltf
