#include "view/camera_xml.h"

#include "view/xml_elements.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace orrery {
namespace {

// Nine significant digits: the shortest count that brings every float back to its bits.
std::string number(float value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.9g", double(value));
    return text;
}

std::string vector_element(const char* name, const glm::vec3& v) {
    return std::string("    <") + name + " x=\"" + number(v.x) + "\" y=\"" + number(v.y) +
           "\" z=\"" + number(v.z) + "\" />\n";
}

bool same_name(const std::string& a, const char* b) {
    return std::equal(
        a.begin(), a.end(), b, b + std::char_traits<char>::length(b),
        [](unsigned char x, unsigned char y) { return std::tolower(x) == std::tolower(y); });
}

// A plain decimal number as orreryc reads one (strtod, then float), or an error.
Result<float> read_number(const XmlElement& e, const std::string& key, const std::string& text) {
    errno = 0;
    char* end = nullptr;
    const double value = std::strtod(text.c_str(), &end);
    while (end && std::isspace(static_cast<unsigned char>(*end)))
        ++end;
    const bool whole = end != text.c_str() && *end == '\0';
    if (!whole || errno == ERANGE || !std::isfinite(value) ||
        !std::isfinite(static_cast<float>(value)))
        return Error{"<" + e.name + "> attribute '" + key + "' must be a number, not '" + text +
                         "'",
                     e.line};
    return static_cast<float>(value);
}

// Sets `out[k]` for each attribute named `names[k]`; any other attribute is an error.
template <size_t N>
Result<void> read_numbers(const XmlElement& e, const char* const (&names)[N], float (&out)[N]) {
    for (const auto& [key, text] : e.attributes) {
        const auto* known = std::find_if(std::begin(names), std::end(names),
                                         [&](const char* n) { return same_name(key, n); });
        if (known == std::end(names)) {
            std::string expected;
            for (const char* n : names)
                expected += std::string(expected.empty() ? "" : ", ") + n;
            return Error{"<" + e.name + "> has no attribute '" + key + "' (it has " + expected +
                             ")",
                         e.line};
        }
        const Result<float> value = read_number(e, key, text);
        if (!value) return value.error();
        out[known - std::begin(names)] = *value;
    }
    return {};
}

Result<fb::Vec3> read_vector(const XmlElement& e, const fb::Vec3& fallback) {
    static const char* const kAxes[3] = {"x", "y", "z"};
    float v[3] = {fallback.x(), fallback.y(), fallback.z()};
    if (const Result<void> read = read_numbers(e, kAxes, v); !read) return read.error();
    return fb::Vec3(v[0], v[1], v[2]);
}

// The camera after one <camera> element's children, over `c`.
Result<fb::Camera> read_camera_children(const std::vector<XmlElement>& elements, int camera,
                                        fb::Camera c) {
    for (const XmlElement& e : elements) {
        if (e.parent != camera) continue;
        if (same_name(e.name, "projection")) {
            static const char* const kNames[3] = {"fov", "near", "far"};
            float p[3] = {c.fov_y_degrees(), c.near(), c.far()};
            if (const Result<void> read = read_numbers(e, kNames, p); !read) return read.error();
            if (!(p[0] > 0 && p[0] < 180))
                return Error{"<projection> fov must be between 0 and 180 degrees", e.line};
            if (!(p[1] > 0 && p[2] > p[1]))
                return Error{"<projection> needs 0 < near < far", e.line};
            c = fb::Camera(c.position(), c.look_at(), c.up(), p[0], p[1], p[2]);
            continue;
        }
        const bool position = same_name(e.name, "position"), look_at = same_name(e.name, "lookAt");
        if (!position && !look_at && !same_name(e.name, "up"))
            return Error{"<camera> has no element <" + e.name +
                             "> (it has position, lookAt, up and projection)",
                         e.line};
        const fb::Vec3& old = position ? c.position() : look_at ? c.look_at() : c.up();
        const Result<fb::Vec3> v = read_vector(e, old);
        if (!v) return v.error();
        if (!position && !look_at && v->x() == 0 && v->y() == 0 && v->z() == 0)
            return Error{"<up> must not be the zero vector", e.line};
        c = fb::Camera(position ? *v : c.position(), look_at ? *v : c.look_at(),
                       !position && !look_at ? *v : c.up(), c.fov_y_degrees(), c.near(), c.far());
    }
    return c;
}

} // namespace

std::string camera_xml(const CameraPose& pose, const fb::Camera& projection) {
    return "<camera>\n" + vector_element("position", pose.position) +
           vector_element("lookAt", pose.target) + vector_element("up", pose.up) +
           "    <projection fov=\"" + number(projection.fov_y_degrees()) + "\" near=\"" +
           number(projection.near()) + "\" far=\"" + number(projection.far()) + "\" />\n" +
           "</camera>\n";
}

Result<fb::Camera> read_camera_xml(std::string_view text, const fb::Camera& fallback) {
    const Result<std::vector<XmlElement>> scanned = scan_xml_elements(text);
    if (!scanned) return scanned.error();
    const std::vector<XmlElement>& elements = *scanned;
    // The root itself, or each <camera> straight inside it, in order (as orreryc reads them).
    fb::Camera camera = fallback;
    bool found = false;
    for (size_t i = 0; i < elements.size(); ++i) {
        const XmlElement& e = elements[i];
        const bool root = e.parent < 0;
        const bool in_root = e.parent == 0 && !same_name(elements[0].name, "camera");
        if (!same_name(e.name, "camera") || !(root || in_root)) continue;
        if (!e.attributes.empty())
            return Error{"<camera> has no attributes ('" + e.attributes[0].first + "')", e.line};
        Result<fb::Camera> read = read_camera_children(elements, static_cast<int>(i), camera);
        if (!read) return read.error();
        camera = *read;
        found = true;
    }
    if (!found)
        return Error{"no <camera> element, neither alone nor in the scene's root <" +
                         elements[0].name + ">",
                     elements[0].line};
    return camera;
}

} // namespace orrery
