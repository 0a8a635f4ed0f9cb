// What one frame is drawn with (FrameParams) and what drawing it cost (FrameStats): the
// renderer's per-frame interface, shared by the Renderer and its passes. Plain data, no GL.
#pragma once

#include "blob/blob.h"

#include <glm/mat4x4.hpp>

#include <cstdint>

namespace orrery {

enum class Shading { Vertex, Fragment };
enum class PolygonOverride { Scene, Fill, Line, Point };

struct FrameParams {
    glm::mat4 view{1.0f};
    glm::mat4 projection{1.0f};
    int width = 1; // viewport, in pixels
    int height = 1;
    double time = 0.0; // seconds since the animation started
    bool axes = false; // X, Y, Z from −100 to 100 in red, green, blue
    Shading shading = Shading::Vertex;
    PolygonOverride polygon = PolygonOverride::Scene;
    bool lighting = true;       // false: materials' own colours, no lights
    uint32_t light_mask = 0xFF; // bit i: light i on
    bool normals = false;       // a short line along every vertex normal
    bool paths = false;         // the Catmull-Rom curves animated nodes run along
    bool lights = false;        // each light's position, direction and spot cone, in its colour
    bool faces = false;         // front faces blue, back faces red, nothing culled
    bool uv = false;     // every model's UVs as a checker with a gradient instead of its look
    bool frames = false; // every animated node's axes, and the align frame along its curves
    bool cull = false;   // GPU frustum culling: a compute pass keeps visible draws only
    // The inspector's selection: draw (command) indices, outlined on top of the frame. The
    // caller keeps the indices alive for the call; an index past the draws is ignored.
    BlobSpan<uint32_t> selection;
    bool isolate = false; // draw only the selection
};

struct FrameStats {
    uint32_t draw_calls = 0; // GL draw calls issued, axes included
    uint64_t triangles = 0;  // in the scene's draw commands (what the blob holds)
    // CPU time of the frame's three parts on the calling thread, in milliseconds: evaluating
    // the animated nodes; uploading what changed (their matrices, lights, camera); issuing the
    // state changes and draw calls. A driver that draws in software (llvmpipe) does its
    // geometry work inside the draw calls, so there submit holds the GPU's vertex work too.
    double animate_ms = 0.0;
    double upload_ms = 0.0;
    double submit_ms = 0.0;
};

} // namespace orrery
