// Internal to gl/: the blob's textures and skybox as GL textures, every level straight from
// the mapping (the compiler made the whole mip chain; the verifier checked the sizes).
#pragma once

#include "blob/blob.h"
#include "gl/gl_handles.h"

namespace orrery {

gl::Texture upload_texture(const BlobView& blob, const fb::Texture& texture);
// The skybox as a cube map.
gl::Texture upload_skybox(const BlobView& blob, const fb::Skybox& sky);
// Whether the blob has S3TC textures (or sky), which the context must be able to sample.
bool uses_s3tc(const fb::Scene& scene);

} // namespace orrery
