// The runtime encodes PNGs (screenshots, `orrery render`) but never decodes an image.
#include "headless/headless.h"

#include <stb_image_write.h>

#include <cstdio>
#include <filesystem>

namespace orrery {

Result<void> write_png(const std::string& path, const Image& image) {
    // Encode beside the target and rename, so a failed write leaves no partial image.
    const std::string temp = path + ".tmp";
    if (!stbi_write_png(temp.c_str(), image.width, image.height, 4, image.rgba.data(),
                        image.width * 4)) {
        std::remove(temp.c_str());
        return Error{"cannot write the PNG"};
    }
    std::error_code ec;
    std::filesystem::rename(temp, path, ec);
    if (ec) {
        std::remove(temp.c_str());
        return Error{"cannot write the PNG: " + ec.message()};
    }
    return {};
}

} // namespace orrery
