// The web page export (`orrery export BLOB -o scene.html`): one self-contained HTML file that
// draws the scene with three.js in any browser, from file:// or a web server, offline.
//
// Does: the scene's glb (export_gltf) as base64 text, gzip'd first unless asked not to; the
// skybox faces as PNGs (export/sky_faces.h); the window size; the bundled script and style
// sheet (export/web_bundle.h) inline. docs/web-page.md says what the page holds.
// Must not: refer to anything outside the file (no URL, no fetch); write a partial file;
// depend on the time or the machine (the same blob and options give byte-identical pages).
#pragma once

#include "blob/blob.h"
#include "export/gltf_export.h"
#include "export/web_bundle.h"
#include "result.h"

#include <cstdint>
#include <string>
#include <vector>

namespace orrery {

// The most scene data (the glb and the sky's PNGs, before encoding) a page may hold: browsers
// keep the page's text, the decoded bytes and the GPU's copies at once.
inline constexpr uint64_t kMaxPageDataBytes = uint64_t(256) << 20;

struct HtmlPageOptions {
    GltfExportOptions gltf;                      // how the scene's glTF is made
    uint64_t max_data_bytes = kMaxPageDataBytes; // larger scenes are refused
    bool gzip = true;                            // gzip+base64 (else base64) for the glb
    std::string title = "Orrery scene";          // the page's <title>
};

struct HtmlPage {
    std::vector<uint8_t> html;
    GltfExportStats stats;
    size_t glb_bytes = 0;      // the glb as export_gltf wrote it
    size_t sky_bytes = 0;      // the skybox's six PNGs
    size_t embedded_bytes = 0; // the scene's text in the page (the glb's and the sky's)
    size_t code_bytes = 0;     // everything else: markup, script, style
};

// The page for `blob`. An error says what glTF cannot hold, or that the scene's data is larger
// than options.max_data_bytes (naming both sizes); the caller names the blob.
Result<HtmlPage> make_html_page(const BlobView& blob, const HtmlPageOptions& options,
                                const WebBundle& bundle);

// Writes the page to `path` through a temporary file and a rename: a failed write leaves the
// previous file. The error says what went wrong (the caller names `path`).
Result<void> write_html_page(const std::string& path, const HtmlPage& page);

// Whether `path` asks for a page: it ends in .html or .htm.
bool is_html_path(const std::string& path);

} // namespace orrery
