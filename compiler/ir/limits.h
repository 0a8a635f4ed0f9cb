// Every bound the compiler puts on its input, in one place. Each is checked before the memory
// it guards is allocated (a count is checked when it is read, a file's size before it is read,
// an image's size from its header before it is decoded), and going past one is an error that
// names the bound and its value: "sphere slices 100000 is more than the 16384 orreryc allows".
// docs/xml-language.md ("Limits") lists them for users; docs/blob-format.md lists the
// runtime's own.
#pragma once

#include "gpu_contract.h"

#include <cstdint>
#include <string>

namespace orrery {

// ---- Input files (read whole into memory, so their size is checked first, from fstat) ----

// Scene XML files, each included one too. tinyxml2's DOM takes several times the text; the
// largest scene measured (the 19 MB benchmark scene) is 13 times smaller than this.
inline constexpr uint64_t kMaxSceneFileBytes = uint64_t(256) << 20;
// Model files (.3d, OBJ, student formats). About what a mesh at kMaxTrianglesPerMesh takes as
// .3d text (25 M vertex lines of ~80 bytes and 50 M triangle lines of ~25).
inline constexpr uint64_t kMaxModelFileBytes = uint64_t(4) << 30;
// Bezier .patch files: kMaxPatches lines of 16 indices (~80 bytes) and kMaxPatchPoints / 8
// control points fit; the course's teapot is 12 KB.
inline constexpr uint64_t kMaxPatchFileBytes = uint64_t(256) << 20;
// Images (textures, skybox faces): an uncompressed 16384 x 16384 RGBA BMP or TGA is 1 GiB.
inline constexpr uint64_t kMaxImageFileBytes = uint64_t(1) << 30;

// ---- Scene structure (the XML front-end) ----

// Scene files nested: the scene, a file it includes, a file that one includes, ... No scene
// needs more, and the recursion must end.
inline constexpr int kMaxIncludeDepth = 32;
// Groups nested, counted across included files (tinyxml2 alone stops one file at 100
// elements deep). The demo's solar system is 5 deep; each level is one more matrix product
// for every node below it, and the readers recurse once per level.
inline constexpr int kMaxGroupDepth = 256;
// Groups (the blob's nodes, implicit 2017 subgroups included) and models (its draws) in one
// scene. 10 times the 100,000 animated nodes that already cost 7 ms of CPU per frame
// (docs/BENCHMARKS.md); the node table's matrices alone are then 64 MiB.
inline constexpr uint64_t kMaxGroups = uint64_t(1) << 20;
inline constexpr uint64_t kMaxModels = uint64_t(1) << 20;
// Points of one Catmull-Rom <translate time=...>. Course and demo orbits use 4 to a few
// hundred; a 65536-point loop compiles in 0.5 s using 40 MB peak on a loaded 2-core VM (200,000
// took 1.8 s and 110 MB there), and a loop that fine is smoother than any frame rate can show
// (a 60 s orbit at 60 FPS visits 3600 of them).
inline constexpr uint64_t kMaxCurvePoints = 65536;
// Lights in one scene and <window width height>: the blob's contract with the runtime
// (schema/gpu_contract.h), which its shaders and verifier hold to.
inline constexpr int kMaxLights = int(gpu::kMaxLights);
inline constexpr int kMaxWindowSize = int(gpu::kMaxWindowSize);

// ---- Geometry ----

// Slices, stacks, divisions and tessellation levels. A circle of 16384 segments is within
// 2e-8 of its radius of a true one, below float precision; the triangle bound below stops the
// product of two large counts.
inline constexpr int kMaxDivisions = 16384;
// Triangles of one mesh, generated or read: 50 M triangles are a blob of over 1 GiB.
inline constexpr uint64_t kMaxTrianglesPerMesh = 50'000'000;
// Vertex, normal, texture-coordinate and triangle counts a model file may declare or hold,
// refused before anything is allocated for them (2^28 vertices of 32 bytes are 8 GiB).
inline constexpr uint64_t kMaxModelCount = uint64_t(1) << 28;
// Corners of one OBJ face (fanned into triangles).
inline constexpr uint64_t kMaxFaceCorners = 16384;
// Patches in a .patch file (the teapot has 32), and control points (16 per patch at most).
inline constexpr uint64_t kMaxPatches = uint64_t(1) << 20;
inline constexpr uint64_t kMaxPatchPoints = kMaxPatches * 16;

// ---- Images (the cook stage) ----

// Pixels a side of a texture or skybox image, checked from its header before it is decoded:
// 16384² RGBA8 is 1 GiB with its mips, and the runtime's verifier refuses larger
// (schema/gpu_contract.h).
inline constexpr int kMaxImageSize = int(gpu::kMaxTextureSize);

// ---- The blob (the pack stage) ----
// FlatBuffers' 2 GiB for the tables is schema/blob_layout.h's kMaxFlatBufferBytes, shared with
// the runtime. Vertices and indices of the whole blob: GL's DrawElementsIndirectCommand has a
// signed 32-bit base_vertex and an unsigned 32-bit first_index.
inline constexpr uint64_t kMaxBlobVertices = (uint64_t(1) << 31) - 1;
inline constexpr uint64_t kMaxBlobIndices = (uint64_t(1) << 32) - 1;

// "N bytes" as the limit messages write file sizes: "300 MiB", "4 GiB", "12345 bytes".
inline std::string byte_size_text(uint64_t bytes) {
    if (bytes >= (uint64_t(1) << 30) && bytes % (uint64_t(1) << 30) == 0)
        return std::to_string(bytes >> 30) + " GiB";
    if (bytes >= (uint64_t(1) << 20) && bytes % (uint64_t(1) << 20) == 0)
        return std::to_string(bytes >> 20) + " MiB";
    return std::to_string(bytes) + " bytes";
}

} // namespace orrery
