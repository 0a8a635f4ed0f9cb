// Camera framing: completes a scene camera that leaves out its position or lookAt.
#pragma once

#include "ir/mesh.h"
#include "ir/scene.h"

namespace orrery {

// A camera given in full is returned as it is. A missing lookAt becomes the centre of
// `bounds`; a missing position is placed on the (1, 1, 1) diagonal from the lookAt, far enough
// that the bounding sphere fits the vertical field of view. `has_bounds` false (nothing drawn)
// frames the unit sphere.
Camera frame_camera(const Camera& camera, const Bounds& bounds, bool has_bounds);

} // namespace orrery
