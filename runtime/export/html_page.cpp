#include "export/html_page.h"

#include "atomic_file.h"
#include "export/page_encoding.h"
#include "export/sky_faces.h"
#include "html_text.h"

#include <algorithm>
#include <cstdio>

namespace orrery {
namespace {

std::string mebibytes(uint64_t bytes) {
    char text[64];
    std::snprintf(text, sizeof text, "%.1f MiB", double(bytes) / double(1 << 20));
    return text;
}

// The sky's JSON: {"faces": [six base64 PNGs]} in three.js's CubeTexture order, or null.
std::string sky_json(const std::vector<std::vector<uint8_t>>& faces) {
    if (faces.empty()) return "null";
    std::string out = "{\"faces\":[";
    for (size_t k = 0; k < faces.size(); ++k)
        out += (k ? ",\"" : "\"") + base64(faces[k]) + "\"";
    return out + "]}";
}

// What the page needs beside the glb: the <window> size the scene asks for.
std::string scene_json(const fb::Scene& scene) {
    const fb::Window* window = scene.window();
    const uint32_t w = window ? window->width() : 800, h = window ? window->height() : 800;
    return "{\"width\":" + std::to_string(w) + ",\"height\":" + std::to_string(h) + "}";
}

struct PageParts {
    std::string glb_text, encoding, sky, scene;
};

std::string assemble(const PageParts& parts, const WebBundle& bundle, const std::string& title) {
    std::string page;
    page.reserve(parts.glb_text.size() + parts.sky.size() + bundle.script.size() + 4096);
    page += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
            "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
            "<meta name=\"generator\" content=\"orrery export\">\n"
            // An empty icon of its own: otherwise a browser asks the server for /favicon.ico.
            "<link rel=\"icon\" href=\"data:,\">\n<title>";
    page += html_escape(title);
    page += "</title>\n<style>\n";
    page += bundle.style;
    page += "</style>\n</head>\n<body>\n<div id=\"orrery-stage\"><canvas id=\"orrery-canvas\">"
            "</canvas></div>\n<div id=\"orrery-ui\"></div>\n"
            "<script id=\"orrery-scene\" type=\"application/json\">";
    page += parts.scene;
    page += "</script>\n<script id=\"orrery-sky\" type=\"application/json\">";
    page += parts.sky;
    page += "</script>\n<script id=\"orrery-glb\" type=\"application/octet-stream\" "
            "data-encoding=\"" +
            parts.encoding + "\">";
    page += parts.glb_text;
    page += "</script>\n<script>\n";
    page += bundle.script;
    page += "</script>\n</body>\n</html>\n";
    return page;
}

} // namespace

Result<HtmlPage> make_html_page(const BlobView& blob, const HtmlPageOptions& options,
                                const WebBundle& bundle) {
    // Always compressed: three.js's MeshoptDecoder, in the bundle, reads it.
    GltfExportOptions gltf_options = options.gltf;
    gltf_options.compress_mesh = true;
    Result<GltfExport> gltf = export_gltf(blob, gltf_options, GltfContainer::Binary, "");
    if (!gltf) return gltf.error();
    Result<std::vector<std::vector<uint8_t>>> faces = sky_faces_for_three(blob);
    if (!faces) return faces.error();
    HtmlPage page;
    page.glb_bytes = gltf->json_or_glb.size();
    for (const std::vector<uint8_t>& face : *faces)
        page.sky_bytes += face.size();
    const uint64_t data = uint64_t(page.glb_bytes) + page.sky_bytes;
    if (data > options.max_data_bytes)
        return Error{"the scene's data is " + mebibytes(data) + " (" + std::to_string(data) +
                     " bytes), more than the " + mebibytes(options.max_data_bytes) + " (" +
                     std::to_string(options.max_data_bytes) + " bytes) a web page may hold"};
    PageParts parts;
    parts.encoding = options.gzip ? "gzip+base64" : "base64";
    if (options.gzip) {
        Result<std::vector<uint8_t>> packed = gzip(gltf->json_or_glb);
        if (!packed) return packed.error();
        parts.glb_text = base64(*packed);
    } else {
        parts.glb_text = base64(gltf->json_or_glb);
    }
    parts.sky = sky_json(*faces);
    parts.scene = scene_json(*blob.scene);
    const std::string html = assemble(parts, bundle, options.title);
    page.html.assign(html.begin(), html.end());
    page.embedded_bytes = parts.glb_text.size() + parts.sky.size();
    page.code_bytes = page.html.size() - page.embedded_bytes;
    page.stats = std::move(gltf->stats);
    // The glTF leaves the sky out; the page carries it as the background.
    if (!faces->empty()) {
        std::vector<std::string>& notes = page.stats.notes;
        notes.erase(std::remove_if(
                        notes.begin(), notes.end(),
                        [](const std::string& note) { return note.rfind("the skybox", 0) == 0; }),
                    notes.end());
    }
    return page;
}

Result<void> write_html_page(const std::string& path, const HtmlPage& page) {
    return write_file_atomically(path, page.html);
}

bool is_html_path(const std::string& path) {
    const size_t dot = path.rfind('.');
    const std::string ext = dot == std::string::npos ? "" : path.substr(dot);
    return ext == ".html" || ext == ".htm";
}

} // namespace orrery
