// The glTF export's driver: builds the model part by part, serialises it with tinygltf and
// writes the files whole.
#include "export/gltf_export.h"

#include "atomic_file.h"
#include "cli.h"
#include "export/gltf_internal.h"

#include <exception>
#include <sstream>

namespace orrery {
namespace {

void add_notes(const fb::Scene& scene, GltfExportStats& stats) {
    if (scene.skybox())
        stats.notes.push_back("the skybox is left out: glTF has no sky or environment map");
    bool lines = false, wireframe = false;
    for (const fb::Batch* batch : *scene.batches()) {
        lines = lines || batch->pipeline() == fb::Pipeline::LitLines;
        wireframe = wireframe || batch->pipeline() == fb::Pipeline::Wireframe;
    }
    if (lines) stats.notes.push_back("lines=\"true\" models are written as filled triangles");
    if (wireframe)
        stats.notes.push_back("the scene has no lights: its wireframe look is written as "
                              "unlit filled triangles (KHR_materials_unlit)");
}

std::optional<gltf::Builder> build(const BlobView& blob, const GltfExportOptions& options,
                                   GltfExportStats& stats, std::string& error) {
    const fb::Scene& scene = *blob.scene;
    gltf::Builder b;
    b.model.asset.version = "2.0";
    b.model.asset.generator =
        "orrery export (from " +
        (scene.generator() ? gltf::utf8_text(scene.generator()->string_view()) : "orreryc") + ")";
    if (!gltf::add_materials(b, scene, blob, error)) return std::nullopt;
    std::vector<gltf::OpNode> animated;
    if (!gltf::add_nodes(b, scene, blob, animated, stats, error)) return std::nullopt;
    if (!gltf::add_animation(b, scene, animated, options, stats, error)) return std::nullopt;
    stats.materials = b.model.materials.size();
    stats.textures = b.model.textures.size();
    add_notes(scene, stats);
    return b;
}

std::vector<uint8_t> bytes_of(const std::string& text) {
    return {text.begin(), text.end()};
}

// tinygltf writes a buffer either into the .glb or as a data: URI; for a .bin beside the
// .gltf the buffer is serialised empty and its byteLength and uri are then set in the text.
bool point_at_bin(std::string& json, const std::string& bin_name, size_t bytes) {
    const std::string uri = "\"data:application/octet-stream;base64,\"";
    const size_t at = json.find(uri);
    if (at == std::string::npos) return false;
    json.replace(at, uri.size(), "\"" + gltf::uri_of_file_name(bin_name) + "\"");
    const std::string length = "\"byteLength\": 0";
    const size_t l = json.rfind(length, at);
    if (l == std::string::npos) return false;
    json.replace(l, length.size(), "\"byteLength\": " + std::to_string(bytes));
    return true;
}

} // namespace

std::optional<GltfExport> export_gltf(const BlobView& blob, const GltfExportOptions& options,
                                      GltfContainer container, const std::string& bin_name,
                                      std::string& error) {
    if (!(options.tolerance > 0) || !(options.duration >= 0)) {
        error = "the tolerance must be positive and the duration not negative";
        return std::nullopt;
    }
    GltfExport out;
    std::optional<gltf::Builder> b = build(blob, options, out.stats, error);
    if (!b) return std::nullopt;
    const bool has_buffer = !b->bin.empty(); // glTF forbids an empty buffer
    if (has_buffer) {
        tinygltf::Buffer buffer;
        if (container == GltfContainer::Binary)
            buffer.data = std::move(b->bin);
        else
            out.bin = std::move(b->bin);
        b->model.buffers.push_back(std::move(buffer));
    }
    tinygltf::TinyGLTF writer;
    std::ostringstream stream;
    const bool binary = container == GltfContainer::Binary;
    // Every string is UTF-8 (utf8_text) and every number finite, so nlohmann::json should not
    // throw; should it still, that is an error message, not std::terminate.
    try {
        if (!writer.WriteGltfSceneToStream(&b->model, stream, !binary, binary)) {
            error = "tinygltf could not serialise the scene";
            return std::nullopt;
        }
    } catch (const std::exception& e) {
        error = std::string("tinygltf could not serialise the scene: ") + e.what();
        return std::nullopt;
    }
    std::string text = stream.str();
    if (!binary && has_buffer && !point_at_bin(text, bin_name, out.bin.size())) {
        error = "the buffer's entry was not found in tinygltf's output";
        return std::nullopt;
    }
    out.json_or_glb = bytes_of(text);
    return out;
}

std::optional<GltfExportStats> write_gltf(const BlobView& blob, const std::string& input,
                                          const std::string& path, const GltfExportOptions& options,
                                          std::string& message) {
    const size_t dot = path.rfind('.');
    const std::string ext = dot == std::string::npos ? "" : path.substr(dot);
    if (ext != ".glb" && ext != ".gltf") {
        message = error_message(path, "the output must end in .glb or .gltf");
        return std::nullopt;
    }
    std::string error;
    const bool binary = ext == ".glb";
    const std::string bin_path = path.substr(0, dot) + ".bin";
    const std::string bin_name = bin_path.substr(bin_path.rfind('/') + 1);
    std::optional<GltfExport> out = export_gltf(
        blob, options, binary ? GltfContainer::Binary : GltfContainer::Separate, bin_name, error);
    if (!out) {
        message = error_message(input, error);
        return std::nullopt;
    }
    // The .bin first: a .gltf never names a .bin that is not there whole.
    if (!binary && !out->bin.empty())
        if (Result<void> written = write_file_atomically(bin_path, out->bin); !written) {
            message = error_message(bin_path, written.error().what);
            return std::nullopt;
        }
    if (Result<void> written = write_file_atomically(path, out->json_or_glb); !written) {
        message = error_message(path, written.error().what);
        return std::nullopt;
    }
    return out->stats;
}

} // namespace orrery
