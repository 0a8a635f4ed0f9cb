// An orrery built with -DORRERY_WEB=OFF: no page script to write.
#include "export/web_bundle.h"

namespace orrery {

std::optional<WebBundle> built_in_web_bundle() {
    return std::nullopt;
}

} // namespace orrery
