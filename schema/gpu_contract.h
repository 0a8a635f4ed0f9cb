// The GPU contract: every number that the blob's writer (compiler/pack), its verifier
// (runtime/blob), the renderer's C++ (runtime/gl) and its GLSL must agree on, written once.
// The renderer passes each one to the shaders as a #define (runtime/gl/shaders.cpp), so that
// the GLSL names them instead of repeating them.
//
// Must not: include GL, FlatBuffers or anything else; hold a number only one side uses.
#pragma once

#include <cstdint>

namespace orrery::gpu {

// ---- The blob ----

// Lights one scene may have: fixed-function GL's GL_LIGHT0..7, which the course's engines
// use. The shaders' Lights block holds this many.
inline constexpr uint32_t kMaxLights = 8;
// A spot light's GL_SPOT_EXPONENT is at most this, as glLightf allows (LightSpot).
inline constexpr float kMaxSpotExponent = 128.0f;
// The blob's command list is aligned to this many bytes (orrery.fbs says so with force_align,
// which cannot name a constant), and a blob in memory too, so that the commands are read in
// place as GL's DrawElementsIndirectCommand array.
inline constexpr uint32_t kCommandAlignment = 16;
// Vertices one chunk of a Quantized16 mesh may reach from its base: what 16-bit indices
// address.
inline constexpr uint32_t kMaxChunkVertices = 65536;
// A quantised position counts steps of 1/kQuantizedSteps of its mesh's bounds per axis.
inline constexpr uint32_t kQuantizedSteps = 65535;
// Window and texture sides, in pixels: the largest framebuffer and GL_MAX_TEXTURE_SIZE that
// GL implementations commonly allow.
inline constexpr uint32_t kMaxWindowSize = 16384;
inline constexpr uint32_t kMaxTextureSize = 16384;
// The most segments a curve's always-drawn path may ask for (<translate segments="N">).
inline constexpr uint32_t kMaxPathSegments = 100000;

// ---- Shader interface: binding points and locations ----

// Uniform blocks (std140).
inline constexpr uint32_t kFrameUniforms = 0; // view and projection
inline constexpr uint32_t kLightUniforms = 1; // the lights, in eye space
// Storage buffers (std430): the blob's tables as they lie in it, and the world matrices.
inline constexpr uint32_t kWorldStorage = 0;
inline constexpr uint32_t kDrawStorage = 1;
inline constexpr uint32_t kMaterialStorage = 2;
inline constexpr uint32_t kMeshStorage = 3;
// The culling pass's own buffers, beyond the ones above.
inline constexpr uint32_t kCullCommandStorage = 4;
inline constexpr uint32_t kCullVisibleStorage = 5;
inline constexpr uint32_t kCullCountStorage = 6;
inline constexpr uint32_t kCullBatchStorage = 7;
// Texture units.
inline constexpr uint32_t kSceneTextureUnit = 0; // a lit batch's texture
inline constexpr uint32_t kSkyTextureUnit = 1;   // the skybox's cube map
inline constexpr uint32_t kMaskTextureUnit = 2;  // the selection's ID mask, for the outline
// The viewer's reference overlay (gl/reference_pass.h): a copy of the frame and the screenshot.
inline constexpr uint32_t kOverlayFrameTextureUnit = 3;
inline constexpr uint32_t kOverlayReferenceTextureUnit = 4;
// Vertex attributes of the scene's vertex arrays; the draw index is per instance.
inline constexpr uint32_t kPositionAttribute = 0;
inline constexpr uint32_t kNormalAttribute = 1;
inline constexpr uint32_t kUvAttribute = 2;
inline constexpr uint32_t kDrawAttribute = 3;
// The debug lines' per-vertex colour (lights, frames): their program reads no normal.
inline constexpr uint32_t kLineColorAttribute = 1;
// Uniform locations. Each program uses only some; two that never share a program may share a
// location.
inline constexpr uint32_t kTexturedUniform = 0;     // lit: whether the batch is textured
inline constexpr uint32_t kNormalLengthUniform = 1; // normals view: the lines' length
inline constexpr uint32_t kModelUniform = 1;        // paths view: the curve's placement
inline constexpr uint32_t kQuantizedUniform = 3;    // scene: whether vertices are Quantized16
// The reference overlay's: its mode (0 blend, 1 difference, 2 the reference alone) and the
// blend's weight of the reference.
inline constexpr uint32_t kOverlayModeUniform = 0;
inline constexpr uint32_t kOverlayOpacityUniform = 1;

// The culling pass's workgroup: this many draws are tested at once, one per invocation.
inline constexpr uint32_t kCullGroupSize = 256;

} // namespace orrery::gpu
