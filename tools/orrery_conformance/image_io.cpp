// The one translation unit with stb_image and stb_image_write compiled in. Both are static
// here: the compiler (textures) and the runtime (screenshots) have copies of their own.
#include "conformance.h"

#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wunused-parameter"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wunused-function"
#endif
#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_WRITE_STATIC
#include <stb_image.h>
#include <stb_image_write.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

#include <cstdio>
#include <filesystem>

namespace orrery::conformance {

std::optional<Image> read_image(const std::string& path, std::string& error) {
    int width = 0, height = 0, channels = 0;
    stbi_set_flip_vertically_on_load_thread(0);
    stbi_uc* pixels = stbi_load(path.c_str(), &width, &height, &channels, 4);
    if (!pixels) {
        error = std::string("cannot decode the image: ") + stbi_failure_reason();
        return std::nullopt;
    }
    Image image;
    image.width = width;
    image.height = height;
    image.rgba.assign(pixels, pixels + size_t(width) * height * 4);
    stbi_image_free(pixels);
    return image;
}

bool write_image(const std::string& path, const Image& image, std::string& error) {
    // Encode beside the target and rename, so that a failed write leaves no partial image.
    const std::string temp = path + ".tmp";
    if (image.width <= 0 || image.height <= 0 ||
        !stbi_write_png(temp.c_str(), image.width, image.height, 4, image.rgba.data(),
                        image.width * 4)) {
        error = "cannot write the PNG";
        std::remove(temp.c_str());
        return false;
    }
    std::error_code ec;
    std::filesystem::rename(temp, path, ec);
    if (ec) {
        error = "cannot write the PNG: " + ec.message();
        std::remove(temp.c_str());
        return false;
    }
    return true;
}

} // namespace orrery::conformance
