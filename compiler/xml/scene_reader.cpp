#include "xml/scene_reader.h"

#include <tinyxml2.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <initializer_list>
#include <sstream>

namespace orrery {
namespace {

using tinyxml2::XMLElement;

// What every reader function needs: where diagnostics go and which file they name.
struct Reader {
    Scene& scene;
    Diagnostics& diagnostics;

    void error(const XMLElement* e, const std::string& message) {
        diagnostics.error(scene.path, e->GetLineNum(), message);
    }
    void warning(const XMLElement* e, const std::string& message) {
        diagnostics.warning(scene.path, e->GetLineNum(), message);
    }
};

bool parse_float(const char* text, float& out) {
    if (!text) return false;
    errno = 0;
    char* end = nullptr;
    double value = std::strtod(text, &end);
    if (end == text || errno == ERANGE) return false;
    while (*end == ' ' || *end == '\t' || *end == '\n' || *end == '\r')
        ++end;
    if (*end != '\0' || !std::isfinite(value)) return false;
    out = static_cast<float>(value);
    return true;
}

// Reads attribute `name` as a float; leaves `out` untouched when it is absent.
// Returns false (after reporting) when it is present but not a number.
bool read_float(Reader& r, const XMLElement* e, const char* name, float& out) {
    const char* text = e->Attribute(name);
    if (!text) return true;
    if (parse_float(text, out)) return true;
    r.error(e, std::string("<") + e->Name() + "> attribute '" + name + "' must be a number, not '" +
                   text + "'");
    return false;
}

glm::vec3 read_xyz(Reader& r, const XMLElement* e, glm::vec3 fallback) {
    read_float(r, e, "x", fallback.x);
    read_float(r, e, "y", fallback.y);
    read_float(r, e, "z", fallback.z);
    return fallback;
}

void warn_unknown_attributes(Reader& r, const XMLElement* e,
                             std::initializer_list<const char*> known) {
    for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
        bool found = false;
        for (const char* k : known)
            found = found || std::string(a->Name()) == k;
        if (!found)
            r.warning(e, std::string("unknown attribute '") + a->Name() + "' on <" + e->Name() +
                             "> is ignored");
    }
}

// Text with surrounding whitespace removed, shortened for a one-line message.
std::string trimmed(const std::string& text) {
    const size_t begin = text.find_first_not_of(" \t\r\n");
    const size_t end = text.find_last_not_of(" \t\r\n");
    std::string out = text.substr(begin, end - begin + 1);
    return out.size() > 20 ? out.substr(0, 20) + "..." : out;
}

void warn_stray_text(Reader& r, const XMLElement* parent) {
    for (const tinyxml2::XMLNode* n = parent->FirstChild(); n; n = n->NextSibling()) {
        const tinyxml2::XMLText* text = n->ToText();
        if (!text) continue;
        std::string value = text->Value();
        if (value.find_first_not_of(" \t\r\n") == std::string::npos) continue;
        r.diagnostics.warning(r.scene.path, n->GetLineNum(),
                              "unexpected text '" + trimmed(value) + "' inside <" + parent->Name() +
                                  "> is ignored");
    }
}

void read_window(Reader& r, const XMLElement* e) {
    warn_unknown_attributes(r, e, {"width", "height"});
    float width = static_cast<float>(r.scene.window.width);
    float height = static_cast<float>(r.scene.window.height);
    bool ok = read_float(r, e, "width", width) && read_float(r, e, "height", height);
    if (!ok) return;
    if (width < 1 || height < 1 || width > 16384 || height > 16384) {
        r.error(e, "<window> width and height must be between 1 and 16384 pixels");
        return;
    }
    r.scene.window = {static_cast<int>(width), static_cast<int>(height)};
}

void read_camera(Reader& r, const XMLElement* camera) {
    warn_unknown_attributes(r, camera, {});
    Camera& c = r.scene.camera;
    for (const XMLElement* e = camera->FirstChildElement(); e; e = e->NextSiblingElement()) {
        std::string name = e->Name();
        if (name == "position") {
            warn_unknown_attributes(r, e, {"x", "y", "z"});
            c.position = read_xyz(r, e, c.position);
            c.has_position = true;
        } else if (name == "lookAt") {
            warn_unknown_attributes(r, e, {"x", "y", "z"});
            c.look_at = read_xyz(r, e, c.look_at);
            c.has_look_at = true;
        } else if (name == "up") {
            warn_unknown_attributes(r, e, {"x", "y", "z"});
            c.up = read_xyz(r, e, c.up);
            if (c.up == glm::vec3(0.0f)) r.error(e, "<up> must not be the zero vector");
        } else if (name == "projection") {
            warn_unknown_attributes(r, e, {"fov", "near", "far"});
            read_float(r, e, "fov", c.fov_degrees);
            read_float(r, e, "near", c.near);
            read_float(r, e, "far", c.far);
            if (c.fov_degrees <= 0 || c.fov_degrees >= 180)
                r.error(e, "<projection> fov must be between 0 and 180 degrees");
            if (c.near <= 0 || c.far <= c.near) r.error(e, "<projection> needs 0 < near < far");
        } else {
            r.warning(e, "unknown element <" + name + "> inside <camera> is ignored");
        }
    }
}

void read_transform(Reader& r, const XMLElement* transform, Group& group) {
    warn_unknown_attributes(r, transform, {});
    warn_stray_text(r, transform);
    for (const XMLElement* e = transform->FirstChildElement(); e; e = e->NextSiblingElement()) {
        std::string name = e->Name();
        TransformOp op;
        op.line = e->GetLineNum();
        if (name == "translate") {
            warn_unknown_attributes(r, e, {"x", "y", "z"});
            op.kind = TransformKind::Translate;
            op.vector = read_xyz(r, e, glm::vec3(0.0f));
        } else if (name == "rotate") {
            warn_unknown_attributes(r, e, {"angle", "x", "y", "z"});
            op.kind = TransformKind::Rotate;
            op.vector = read_xyz(r, e, glm::vec3(0.0f));
            if (!e->Attribute("angle")) {
                r.error(e, "<rotate> needs an 'angle' in degrees");
                continue;
            }
            read_float(r, e, "angle", op.angle_degrees);
            if (op.vector == glm::vec3(0.0f)) {
                r.error(e, "<rotate> axis x, y, z must not be all zero");
                continue;
            }
        } else if (name == "scale") {
            warn_unknown_attributes(r, e, {"x", "y", "z"});
            op.kind = TransformKind::Scale;
            op.vector = read_xyz(r, e, glm::vec3(1.0f));
        } else {
            r.warning(e, "unknown element <" + name + "> inside <transform> is ignored");
            continue;
        }
        group.transforms.push_back(op);
    }
}

void read_models(Reader& r, const XMLElement* models, int group) {
    warn_unknown_attributes(r, models, {});
    for (const XMLElement* e = models->FirstChildElement(); e; e = e->NextSiblingElement()) {
        std::string name = e->Name();
        if (name != "model") {
            r.warning(e, "unknown element <" + name + "> inside <models> is ignored");
            continue;
        }
        warn_unknown_attributes(r, e, {"file"});
        const char* file = e->Attribute("file");
        if (!file || !*file) {
            r.error(e, "<model> needs a 'file' attribute naming a .3d model");
            continue;
        }
        r.scene.models.push_back({group, file, e->GetLineNum()});
    }
}

void read_group(Reader& r, const XMLElement* e, int parent) {
    warn_unknown_attributes(r, e, {});
    int index = static_cast<int>(r.scene.groups.size());
    Group group;
    group.parent = parent;
    group.line = e->GetLineNum();
    r.scene.groups.push_back(group);

    // Children are read after this group's own transforms and models are complete, so the
    // group table stays parent-first.
    std::vector<const XMLElement*> children;
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
        std::string name = c->Name();
        if (name == "transform")
            read_transform(r, c, r.scene.groups[index]);
        else if (name == "models")
            read_models(r, c, index);
        else if (name == "group")
            children.push_back(c);
        else
            r.warning(c, "unknown element <" + name + "> inside <group> is ignored");
    }
    for (const XMLElement* c : children)
        read_group(r, c, index);
}

void read_world(Reader& r, const XMLElement* world) {
    warn_unknown_attributes(r, world, {});
    for (const XMLElement* e = world->FirstChildElement(); e; e = e->NextSiblingElement()) {
        std::string name = e->Name();
        if (name == "window")
            read_window(r, e);
        else if (name == "camera")
            read_camera(r, e);
        else if (name == "group")
            read_group(r, e, -1);
        else
            r.warning(e, "unknown element <" + name + "> inside <world> is ignored");
    }
}

// tinyxml2's ErrorStr() is "Error=XML_ERROR_X ErrorID=N (0xN) Line number=L: detail"; a
// student needs the reason in words and the detail, not the enum.
std::string xml_error_reason(const tinyxml2::XMLDocument& doc) {
    std::string reason;
    switch (doc.ErrorID()) {
    case tinyxml2::XML_ERROR_MISMATCHED_ELEMENT:
        reason = "an element is closed by the wrong end tag";
        break;
    case tinyxml2::XML_ERROR_PARSING_ELEMENT:
        reason = "an element is not closed or is badly formed";
        break;
    case tinyxml2::XML_ERROR_PARSING_ATTRIBUTE:
        reason = "an attribute is badly formed (name=\"value\")";
        break;
    case tinyxml2::XML_ERROR_PARSING_TEXT:
        reason = "stray text cannot be read";
        break;
    case tinyxml2::XML_ERROR_PARSING_COMMENT:
        reason = "a comment is not closed with -->";
        break;
    case tinyxml2::XML_ERROR_EMPTY_DOCUMENT:
        reason = "the file is empty";
        break;
    case tinyxml2::XML_ERROR_PARSING_DECLARATION:
        reason = "the <?xml ...?> declaration is badly formed";
        break;
    default:
        reason = doc.ErrorName();
        break;
    }
    std::string full = doc.ErrorStr() ? doc.ErrorStr() : "";
    size_t colon = full.find(": ");
    if (colon != std::string::npos) reason += " (" + full.substr(colon + 2) + ")";
    return reason;
}

} // namespace

Scene read_scene_text(const std::string& text, const std::string& path, Diagnostics& diagnostics) {
    Scene scene;
    scene.path = path;
    tinyxml2::XMLDocument doc;
    if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS) {
        diagnostics.error(path, doc.ErrorLineNum(), "malformed XML: " + xml_error_reason(doc));
        return scene;
    }
    const XMLElement* root = doc.RootElement();
    if (!root) {
        diagnostics.error(path, 0, "the file has no root element; expected <world>");
        return scene;
    }
    Reader r{scene, diagnostics};
    std::string name = root->Name();
    if (name == "world") {
        read_world(r, root);
    } else {
        r.error(root, "the root element is <" + name + ">; expected <world>");
    }
    return scene;
}

Scene read_scene_file(const std::string& path, Diagnostics& diagnostics) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        diagnostics.error(path, 0, "cannot open the scene file");
        Scene scene;
        scene.path = path;
        return scene;
    }
    std::ostringstream text;
    text << in.rdbuf();
    return read_scene_text(text.str(), path, diagnostics);
}

} // namespace orrery
