// The blob's skybox as six PNG images for the web page, laid out for three.js's CubeTexture
// as scene.background so that it shows what `orrery render` draws.
//
// three.js draws a CubeTexture background with the lookup's x negated (its cube maps follow
// the "seen from inside" convention), so the faces are written mirrored: three's +X face is
// the blob's -X face and three's -X the blob's +X, and every face's rows are reversed left to
// right. Rows stay in GL's t order (t = 0 first), as three uploads cube faces unflipped.
//
// Must not: call GL; depend on the time or the machine.
#pragma once

#include "blob/blob.h"
#include "result.h"

#include <array>
#include <cstdint>
#include <vector>

namespace orrery {

// Level 0 of each face as a PNG, in three.js's order (px, nx, py, ny, pz, nz, mirrored as
// above); none when the scene has no skybox. An error for a format it cannot decode.
Result<std::vector<std::vector<uint8_t>>> sky_faces_for_three(const BlobView& blob);

} // namespace orrery
