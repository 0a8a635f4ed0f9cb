// The <world> dialect (2021/22 onwards): <window>, <camera>, <lights>, nested <group>s with a
// <transform> block and a <models> block.
#include "xml/dialects.h"

#include <glm/vector_relational.hpp>

#include <algorithm>

namespace orrery::xml {
namespace {

void read_window(ReaderContext& r, const XMLElement* e) {
    r.check_attributes(e, {"width", "height"});
    float width = static_cast<float>(r.scene.window.width);
    float height = static_cast<float>(r.scene.window.height);
    if (!r.number(e, "width", width) || !r.number(e, "height", height)) return;
    if (width < 1 || height < 1 || width > 16384 || height > 16384) {
        r.error(e, "<window> width and height must be between 1 and 16384 pixels");
        return;
    }
    r.scene.window = {static_cast<int>(width), static_cast<int>(height)};
}

void read_camera(ReaderContext& r, const XMLElement* camera) {
    r.check_attributes(camera, {});
    Camera& c = r.scene.camera;
    for (const XMLElement* e = camera->FirstChildElement(); e; e = e->NextSiblingElement()) {
        const std::string name = e->Name();
        if (name == "position" || name == "lookAt" || name == "up") {
            r.check_attributes(e, {"x", "y", "z"});
            glm::vec3& target = name == "position" ? c.position
                                : name == "lookAt" ? c.look_at
                                                   : c.up;
            target = r.vector(e, target);
            if (name == "position") c.has_position = true;
            if (name == "lookAt") c.has_look_at = true;
            if (name == "up" && c.up == glm::vec3(0.0f))
                r.error(e, "<up> must not be the zero vector");
        } else if (name == "projection") {
            r.check_attributes(e, {"fov", "near", "far"});
            r.number(e, "fov", c.fov_degrees);
            r.number(e, "near", c.near);
            r.number(e, "far", c.far);
            if (!(c.fov_degrees > 0 && c.fov_degrees < 180))
                r.error(e, "<projection> fov must be between 0 and 180 degrees");
            if (!(c.near > 0 && c.far > c.near)) r.error(e, "<projection> needs 0 < near < far");
        } else {
            r.unknown_element(e, {"position", "lookAt", "up", "projection"});
        }
    }
}

void read_translate(ReaderContext& r, const XMLElement* e, TransformOp& op) {
    op.kind = TransformKind::Translate;
    if (!r.has(e, "time")) {
        r.check_attributes(e, {"x", "y", "z"});
        op.vector = r.vector(e, glm::vec3(0.0f));
        return;
    }
    r.check_attributes(e, {"time", "align"});
    op.kind = TransformKind::Curve;
    read_curve(r, e, op);
}

void read_rotate(ReaderContext& r, const XMLElement* e, TransformOp& op, bool& ok) {
    r.check_attributes(e, {"angle", "time", "x", "y", "z"});
    op.vector = r.vector(e, glm::vec3(0.0f));
    ok = read_rotation(r, e, op);
}

void read_transform(ReaderContext& r, const XMLElement* transform, Group& group) {
    r.check_attributes(transform, {});
    r.check_text(transform);
    for (const XMLElement* e = transform->FirstChildElement(); e; e = e->NextSiblingElement()) {
        const std::string name = e->Name();
        TransformOp op;
        op.line = e->GetLineNum();
        bool ok = true;
        if (name == "translate") {
            read_translate(r, e, op);
        } else if (name == "rotate") {
            read_rotate(r, e, op, ok);
        } else if (name == "scale") {
            r.check_attributes(e, {"x", "y", "z"});
            op.kind = TransformKind::Scale;
            op.vector = r.vector(e, glm::vec3(1.0f));
        } else {
            r.unknown_element(e, {"translate", "rotate", "scale"});
            continue;
        }
        if (ok) group.transforms.push_back(op);
    }
}

// 0..255 colour components R, G, B (zero-padded values such as "000" are fine).
glm::vec3 read_rgb(ReaderContext& r, const XMLElement* e, glm::vec3 fallback) {
    r.check_attributes(e, {"R", "G", "B"});
    glm::vec3 rgb = fallback * 255.0f;
    rgb = r.vector(e, rgb, "R", "G", "B");
    if (glm::any(glm::lessThan(rgb, glm::vec3(0.0f))) ||
        glm::any(glm::greaterThan(rgb, glm::vec3(255.0f)))) {
        r.error(e, std::string("<") + e->Name() + "> R, G and B must be between 0 and 255");
        return fallback;
    }
    return rgb / 255.0f;
}

void read_color(ReaderContext& r, const XMLElement* color, MaterialDesc& m) {
    r.check_attributes(color, {});
    for (const XMLElement* e = color->FirstChildElement(); e; e = e->NextSiblingElement()) {
        const std::string name = e->Name();
        if (name == "diffuse")
            m.diffuse = read_rgb(r, e, m.diffuse);
        else if (name == "ambient")
            m.ambient = read_rgb(r, e, m.ambient);
        else if (name == "specular")
            m.specular = read_rgb(r, e, m.specular);
        else if (name == "emissive")
            m.emissive = read_rgb(r, e, m.emissive);
        else if (name == "shininess") {
            r.check_attributes(e, {"value"});
            r.number(e, "value", m.shininess);
            if (!(m.shininess >= 0 && m.shininess <= 128))
                r.error(e, "<shininess> value must be between 0 and 128");
        } else
            r.unknown_element(e, {"diffuse", "ambient", "specular", "emissive", "shininess"});
    }
}

void read_model(ReaderContext& r, const XMLElement* e, int group) {
    Model model;
    model.group = group;
    model.line = e->GetLineNum();
    if (!read_model_source(r, e, model)) return;
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
        const std::string name = c->Name();
        if (name == "color") {
            read_color(r, c, model.material);
        } else if (name == "texture") {
            r.check_attributes(c, {"file"});
            const char* file = r.attribute(c, "file");
            if (!file || !*file) {
                r.error(c, "<texture> needs a 'file' attribute naming an image");
                continue;
            }
            model.texture = file;
            model.texture_line = c->GetLineNum();
        } else {
            r.unknown_element(c, {"color", "texture"});
        }
    }
    r.scene.models.push_back(model);
}

void read_group(ReaderContext& r, const XMLElement* e, int parent) {
    const int index = add_group(r, e, parent);

    // Child groups are read after this group's own transforms and models are complete, so
    // the group table stays parent-first.
    std::vector<const XMLElement*> children;
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
        const std::string name = c->Name();
        if (name == "transform")
            read_transform(r, c, r.scene.groups[index]);
        else if (name == "models")
            read_model_list(r, c, index, read_model);
        else if (name == "lights")
            read_light_list(r, c, index);
        else if (name == "group")
            children.push_back(c);
        else
            r.unknown_element(c, {"transform", "models", "group", "lights"});
    }
    for (const XMLElement* c : children)
        read_group(r, c, index);
}

} // namespace

void read_world(ReaderContext& r, const XMLElement* world) {
    r.check_attributes(world, {});
    for (const XMLElement* e = world->FirstChildElement(); e; e = e->NextSiblingElement()) {
        const std::string name = e->Name();
        if (name == "window")
            read_window(r, e);
        else if (name == "camera")
            read_camera(r, e);
        else if (name == "lights")
            read_light_list(r, e, -1);
        else if (name == "group")
            read_group(r, e, -1);
        else
            r.unknown_element(e, {"window", "camera", "lights", "group"});
    }
}

} // namespace orrery::xml
