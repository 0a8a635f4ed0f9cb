// The one translation unit of the tool with stb_image compiled in (static: the compiler's
// texture cooking has its own). PNGs are written with the runtime's orrery::write_png.
#include "conformance.h"

#include <stb_image.h>

namespace orrery::conformance {

Result<Image> read_image(const std::string& path) {
    int width = 0, height = 0, channels = 0;
    stbi_set_flip_vertically_on_load_thread(0);
    stbi_uc* pixels = stbi_load(path.c_str(), &width, &height, &channels, 4);
    if (!pixels) return Error{std::string("cannot decode the image: ") + stbi_failure_reason()};
    Image image;
    image.width = width;
    image.height = height;
    image.rgba.assign(pixels, pixels + size_t(width) * height * 4);
    stbi_image_free(pixels);
    return image;
}

} // namespace orrery::conformance
