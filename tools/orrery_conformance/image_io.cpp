// Screenshots and reference images read with the compiler's decoder (cook/cook.h: PNG through
// libpng, JPEG through libjpeg-turbo), top row first. PNGs are written with the runtime's
// orrery::write_png.
#include "conformance.h"

#include "cook/cook.h"

#include <fstream>
#include <iterator>

namespace orrery::conformance {

Result<Image> read_image(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return Error{"cannot open the image"};
    const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    Result<MipLevel> decoded =
        decode_image(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
    if (!decoded) return decoded.error();
    Image image;
    image.width = int(decoded->width);
    image.height = int(decoded->height);
    image.rgba = std::move(decoded->rgba);
    return image;
}

} // namespace orrery::conformance
