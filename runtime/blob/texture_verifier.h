// Internal to blob/: the verifier's checks of the textures and the sky, which the GPU
// allocates from what the blob says: each a complete mip chain of a known format, of sizes
// within kMaxTextureSize, every level's bytes inside the texel section. Reads the blob only;
// view_blob (blob_verifier.cpp) runs these after the tables have verified.
#pragma once

#include "blob/blob.h"
#include "result.h"

namespace orrery {

// The texture table and its levels.
Result<void> verify_textures(const BlobView& v);
// The sky, when there is one: six square faces of one size.
Result<void> verify_skybox(const BlobView& v);

} // namespace orrery
