// The <world> dialect (2021/22 onwards): <window>, <camera>, <lights>, nested <group>s with a
// <transform> block and a <models> block.
#include "xml/dialects.h"

#include <glm/vector_relational.hpp>

#include <algorithm>
#include <cstdio>

namespace orrery::xml {
namespace {

// `seen` holds the first translate, rotate and scale of the group, across its <transform>
// blocks: the statement allows one of each, which only --strict enforces (engines apply them
// all, in order, and so does Orrery).
void read_transform(ReaderContext& r, const XMLElement* transform, Group& group,
                    const XMLElement* (&seen)[3]) {
    r.check_attributes(transform, {});
    r.check_text(transform);
    for (const XMLElement* e = transform->FirstChildElement(); e; e = e->NextSiblingElement()) {
        const std::string_view name = r.element_name(e, {"translate", "rotate", "scale"});
        const int kind = name == "translate" ? 0 : name == "rotate" ? 1 : name == "scale" ? 2 : -1;
        if (kind < 0) {
            r.unknown_element(e, {"translate", "rotate", "scale"});
            continue;
        }
        if (seen[kind] && r.options.strict)
            r.error(e, "a group may have only one <" + std::string(name) +
                           "> (the first is on line " + std::to_string(seen[kind]->GetLineNum()) +
                           ") [--strict]");
        seen[kind] = seen[kind] ? seen[kind] : e;
        TransformOp op;
        if (read_transform_op(r, e, name, op)) group.transforms.push_back(std::move(op));
    }
}

void read_model(ReaderContext& r, const XMLElement* e, int group) {
    if (!room_for_model(r, e)) return;
    Model model;
    model.group = group;
    model.line = e->GetLineNum();
    if (!read_model_source(r, e, model, kModelAttributes2017)) return;
    if (read_model_attributes_2017(r, e, model))
        r.lenient(e, "texture, colour and shininess attributes on <model> are the 2017 "
                     "statement's form (here: <texture file=...>, <color>); read as it reads them");
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement())
        if (!read_model_part(r, c, model)) r.unknown_element(c, {"color", "texture"});
    r.scene.models.push_back(std::move(model));
}

void read_group(ReaderContext& r, const XMLElement* e, int parent);

// What a <group> may hold, for suggestions.
const std::initializer_list<const char*> kGroupParts = {
    "transform", "models", "group", "lights", "color", "model", "translate", "rotate", "scale"};

// A group's elements. The statement applies the group's <transform> to all of its models and
// subgroups wherever it is written, as every engine that looks the element up does.
void read_group_parts(ReaderContext& r, const XMLElement* e, int index) {
    // Child groups are read after this group's own transforms and models are complete, so
    // the group table stays parent-first.
    std::vector<const XMLElement*> children;
    const XMLElement* seen[3] = {nullptr, nullptr, nullptr}; // translate, rotate, scale
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
        const std::string_view name = r.element_name(c, kGroupParts);
        if (name == "transform") {
            // Several blocks read as one list, in document order.
            read_transform(r, c, r.scene.groups[index], seen);
        } else if (name == "models") {
            read_model_list(r, c, index, read_model);
        } else if (name == "model") {
            r.lenient(c, "<model> belongs inside <models>; read as if it were");
            read_model(r, c, index);
        } else if (name == "lights") {
            read_light_list(r, c, index);
        } else if (name == "color") {
            read_group_color(r, c, r.scene.groups[index]);
        } else if (name == "group") {
            children.push_back(c);
        } else if (name == "translate" || name == "rotate" || name == "scale") {
            r.lenient(c, "<" + std::string(name) +
                             "> belongs inside <transform> in this dialect; read as if "
                             "it were");
            TransformOp op;
            if (read_transform_op(r, c, name, op))
                r.scene.groups[index].transforms.push_back(std::move(op));
        } else {
            r.unknown_element(c, kGroupParts);
        }
    }
    for (const XMLElement* c : children)
        read_group(r, c, index);
}

void read_group(ReaderContext& r, const XMLElement* e, int parent) {
    const int index = add_group(r, e, parent);
    if (index < 0) return;
    read_group_parts(r, e, index);
    if (const char* file = r.attribute(e, "file")) read_included_file(r, e, file, index);
}

const std::initializer_list<const char*> kWorldParts = {"window", "camera", "lights",
                                                        "group",  "skybox", "models"};

} // namespace

void read_skybox(ReaderContext& r, const XMLElement* e) {
    static const char* const kFaces[6] = {"right", "left", "top", "bottom", "front", "back"};
    r.check_attributes(e, {"right", "left", "top", "bottom", "front", "back", "file"});
    if (r.scene.skybox) {
        r.error(e, "a scene can have only one <skybox> (the first is on line " +
                       std::to_string(r.scene.skybox->line) + ")");
        return;
    }
    Skybox sky;
    sky.line = e->GetLineNum();
    sky.source_file = r.file;
    int faces = 0;
    for (int i = 0; i < 6; ++i) {
        const char* face = r.attribute(e, kFaces[i]);
        if (face && *face) sky.faces[i] = face, ++faces;
    }
    const char* file = r.attribute(e, "file");
    if (file && *file) sky.file = file;
    if (sky.file.empty() == (faces == 0) || (faces != 0 && faces != 6)) {
        r.error(e, "<skybox> needs either all six faces (right, left, top, bottom, front, back) "
                   "or one 'file' (an equirectangular image or a cube cross)");
        return;
    }
    r.scene.skybox = sky;
}

void read_window(ReaderContext& r, const XMLElement* e) {
    r.check_attributes(e, {"width", "height", "axis"});
    // Our extension axis="true": the scene asks for the axes (orrery render --axes) by default.
    const bool axes = r.boolean(e, "axis", false);
    float width = static_cast<float>(r.scene.window.width);
    float height = static_cast<float>(r.scene.window.height);
    if (!r.number(e, "width", width) || !r.number(e, "height", height)) return;
    if (width > kMaxWindowSize || height > kMaxWindowSize) {
        const bool wide = width > kMaxWindowSize;
        char written[32];
        std::snprintf(written, sizeof written, "%.9g", double(wide ? width : height));
        r.error(e, "<window> " + std::string(wide ? "width " : "height ") + written +
                       " is more than the " + std::to_string(kMaxWindowSize) +
                       " pixels orreryc allows");
        return;
    }
    if (width < 1 || height < 1) {
        r.error(e, "<window> width and height must be between 1 and " +
                       std::to_string(kMaxWindowSize) + " pixels");
        return;
    }
    r.scene.window = {static_cast<int>(width), static_cast<int>(height), axes};
}

void read_camera(ReaderContext& r, const XMLElement* camera) {
    r.check_attributes(camera, {});
    Camera& c = r.scene.camera;
    static const std::initializer_list<const char*> kParts = {"position", "lookAt", "up",
                                                              "projection"};
    for (const XMLElement* e = camera->FirstChildElement(); e; e = e->NextSiblingElement()) {
        const std::string_view name = r.element_name(e, kParts);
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
            r.unknown_element(e, kParts);
        }
    }
}

void read_world_group(ReaderContext& r, const XMLElement* group, int parent) {
    read_group(r, group, parent);
}

void read_world(ReaderContext& r, const XMLElement* world, int parent) {
    r.check_attributes(world, {});
    const bool included = parent >= 0;
    int root_models = -1; // <models> straight in <world>: the group they were given
    for (const XMLElement* e = world->FirstChildElement(); e; e = e->NextSiblingElement()) {
        const std::string_view name = r.element_name(e, kWorldParts);
        if (included &&
            (name == "window" || name == "camera" || name == "lights" || name == "skybox")) {
            r.note(e, "<" + std::string(name) +
                          "> of an included file is ignored: the including scene's count");
        } else if (name == "window") {
            read_window(r, e);
        } else if (name == "camera") {
            read_camera(r, e);
        } else if (name == "lights") {
            read_light_list(r, e, -1);
        } else if (name == "skybox") {
            read_skybox(r, e);
        } else if (name == "group") {
            read_group(r, e, parent);
        } else if (name == "models") {
            r.lenient(e, "<models> belongs inside a <group>; read as if in one of its own");
            if (root_models < 0) root_models = add_implicit_group(r, parent, e->GetLineNum());
            read_model_list(r, e, root_models, read_model);
        } else {
            r.unknown_element(e, kWorldParts);
        }
    }
}

} // namespace orrery::xml
