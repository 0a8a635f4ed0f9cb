// The client area of a course window capture: shared by the conformance tool and `orrery render
// --reference`, so that both compare a frame with the same pixels of a screenshot.
#pragma once

#include "headless/headless.h"

namespace orrery::conformance {

struct Rect {
    int x = 0, y = 0, width = 0, height = 0;
};

// The client area of a window capture: below the light title bar and inside the 1-px frame
// (grey, light or transparent), found by scanning inwards from each edge while a row or column
// is mostly frame-coloured. A capture with no frame gives the whole image.
Rect find_client_area(const Image& capture);
Image crop(const Image& image, const Rect& rect);

} // namespace orrery::conformance
