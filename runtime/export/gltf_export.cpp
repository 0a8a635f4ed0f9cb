// The glTF export's driver: builds the model part by part, serialises it with tinygltf and
// writes the files whole.
#include "export/gltf_export.h"

#include "atomic_file.h"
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

Result<gltf::Builder> build(const BlobView& blob, const GltfExportOptions& options,
                            GltfExportStats& stats) {
    const fb::Scene& scene = *blob.scene;
    gltf::Builder b;
    b.compress = options.compress_mesh;
    b.model.asset.version = "2.0";
    b.model.asset.generator =
        "orrery export (from " +
        (scene.generator() ? gltf::utf8_text(scene.generator()->string_view()) : "orreryc") + ")";
    if (Result<void> r = gltf::add_materials(b, scene, blob); !r) return r.error();
    std::vector<gltf::OpNode> animated;
    if (Result<void> r = gltf::add_nodes(b, scene, blob, animated, stats); !r) return r.error();
    if (Result<void> r = gltf::add_animation(b, scene, animated, options, stats); !r)
        return r.error();
    // Compressed meshes' normals are normalised shorts, which only KHR_mesh_quantization
    // allows; keyframes alone need only the meshopt extension.
    std::vector<const char*> required;
    if (!b.meshopt.empty()) required.push_back("EXT_meshopt_compression");
    if (b.compress && !b.model.meshes.empty()) required.push_back("KHR_mesh_quantization");
    for (const char* e : required) {
        b.model.extensionsUsed.push_back(e);
        b.model.extensionsRequired.push_back(e);
    }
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

// tinygltf's text for the model: the .glb, or the .gltf's JSON. Every string is UTF-8
// (utf8_text) and every number finite, so nlohmann::json should not throw; should it still,
// that is an error message, not std::terminate.
Result<std::string> serialise(tinygltf::Model& model, bool binary) {
    tinygltf::TinyGLTF writer;
    std::ostringstream stream;
    try {
        if (!writer.WriteGltfSceneToStream(&model, stream, !binary, binary))
            return Error{"tinygltf could not serialise the scene"};
    } catch (const std::exception& e) {
        return Error{std::string("tinygltf could not serialise the scene: ") + e.what()};
    }
    return stream.str();
}

std::string bin_path_of(const std::string& path) {
    return path.substr(0, path.rfind('.')) + ".bin";
}

} // namespace

Result<GltfExport> export_gltf(const BlobView& blob, const GltfExportOptions& options,
                               GltfContainer container, const std::string& bin_name) {
    if (!(options.tolerance > 0) || !(options.duration >= 0))
        return Error{"the tolerance must be positive and the duration not negative"};
    GltfExport out;
    Result<gltf::Builder> b = build(blob, options, out.stats);
    if (!b) return b.error();
    const bool binary = container == GltfContainer::Binary;
    if (options.compress_mesh) {
        // tinygltf's JSON without buffers; compact_gltf adds them and the container.
        Result<std::string> text = serialise(b->model, false);
        if (!text) return text.error();
        Result<std::vector<uint8_t>> file =
            gltf::compact_gltf(*text, *b, binary, gltf::uri_of_file_name(bin_name));
        if (!file) return file.error();
        out.json_or_glb = std::move(*file);
        if (!binary) out.bin = std::move(b->bin);
        return out;
    }
    const bool has_buffer = !b->bin.empty(); // glTF forbids an empty buffer
    if (has_buffer) {
        tinygltf::Buffer buffer;
        if (binary)
            buffer.data = std::move(b->bin);
        else
            out.bin = std::move(b->bin);
        b->model.buffers.push_back(std::move(buffer));
    }
    Result<std::string> text = serialise(b->model, binary);
    if (!text) return text.error();
    if (!binary && has_buffer && !point_at_bin(*text, bin_name, out.bin.size()))
        return Error{"the buffer's entry was not found in tinygltf's output"};
    out.json_or_glb = bytes_of(*text);
    return out;
}

Result<GltfContainer> gltf_container_of(const std::string& path) {
    const size_t dot = path.rfind('.');
    const std::string ext = dot == std::string::npos ? "" : path.substr(dot);
    if (ext == ".glb") return GltfContainer::Binary;
    if (ext == ".gltf") return GltfContainer::Separate;
    return Error{"the output must end in .glb or .gltf"};
}

std::string gltf_bin_name(const std::string& path) {
    const std::string bin = bin_path_of(path);
    return bin.substr(bin.rfind('/') + 1);
}

Result<void> write_gltf(const std::string& path, const GltfExport& out) {
    if (!out.bin.empty()) {
        const std::string bin = bin_path_of(path);
        if (Result<void> written = write_file_atomically(bin, out.bin); !written)
            return Error{"cannot write its buffer " + bin + ": " + written.error().what};
    }
    return write_file_atomically(path, out.json_or_glb);
}

} // namespace orrery
