// The 2017/18 <scene> dialect: transforms directly inside <group> with X= Y= Z= and axisX=,
// colours and texture as <model> attributes in 0..1, lights as <light type="POINT" posX=...>.
// The statement's "invalid examples" (several transforms of one kind in a group, transforms
// after child groups, several <models>) are read as an engine running the file top to bottom
// draws them, with a warning; they are errors under --strict.
#include "xml/dialects.h"

#include <glm/vector_relational.hpp>

#include <cstring>
#include <strings.h>

namespace orrery::xml {
namespace {

void read_model(ReaderContext& r, const XMLElement* e, int group) {
    if (!room_for_model(r, e)) return;
    Model model;
    model.group = group;
    model.line = e->GetLineNum();
    if (!read_model_source(r, e, model, kModelAttributes2017)) return;
    read_model_attributes_2017(r, e, model);
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement())
        if (!read_model_part(r, c, model)) r.unknown_element(c, {"color", "texture"});
    r.scene.models.push_back(std::move(model));
}

const std::initializer_list<const char*> kGroupParts = {
    "translate", "rotate", "scale", "models", "group", "lights", "color", "model", "transform"};

// A group's elements in document order, as an engine executing the file top to bottom applies
// them: a transform written after a model or a child group moves only what follows it. Such a
// transform starts an implicit group below the current one, so everything written before it
// keeps the matrix it saw.
void read_group(ReaderContext& r, const XMLElement* e, int parent) {
    const int index = add_group(r, e, parent);
    if (index < 0) return;
    int current = index; // the group that items read now belong to
    bool used = false;   // a model, light or child group already belongs to `current`
    const XMLElement* first_used = nullptr;
    std::vector<std::pair<const XMLElement*, int>> children; // element, parent group
    const XMLElement* first_models = nullptr;
    const XMLElement* seen[3] = {nullptr, nullptr, nullptr}; // translate, rotate, scale
    // The later dialect's <transform> block, met in a 2017 scene: its children are read in
    // its place, in order.
    std::vector<const XMLElement*> items;
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
        if (r.element_name(c, kGroupParts) != "transform") {
            items.push_back(c);
            continue;
        }
        r.lenient(c, "<transform> is the later statements' form; in a <scene> transforms sit "
                     "directly in the <group>; read as if they did");
        for (const XMLElement* t = c->FirstChildElement(); t; t = t->NextSiblingElement())
            items.push_back(t);
    }
    for (const XMLElement* c : items) {
        const std::string_view name = r.element_name(c, kGroupParts);
        const int kind = name == "translate" ? 0 : name == "rotate" ? 1 : name == "scale" ? 2 : -1;
        if (kind >= 0) {
            TransformOp op;
            if (!read_transform_op(r, c, name, op)) continue;
            if (seen[kind])
                r.lenient(c, "a group may have only one <" + std::string(name) +
                                 "> (the first is on line " +
                                 std::to_string(seen[kind]->GetLineNum()) +
                                 "); applied in document order, after what comes before it");
            seen[kind] = seen[kind] ? seen[kind] : c;
            if (used) {
                r.lenient(c, "<" + std::string(name) +
                                 "> must come before the group's models and child groups "
                                 "(the <" +
                                 std::string(first_used->Name()) + "> on line " +
                                 std::to_string(first_used->GetLineNum()) +
                                 "); applied in document order, it moves only what follows it");
                current = add_implicit_group(r, current, c->GetLineNum());
                used = false;
            }
            r.scene.groups[current].transforms.push_back(std::move(op));
            continue;
        }
        if (name == "models" || name == "model" || name == "group" || name == "lights") {
            first_used = used ? first_used : c;
            used = true;
        }
        if (name == "models") {
            if (first_models)
                r.lenient(c, "a group may have only one <models> (the first is on line " +
                                 std::to_string(first_models->GetLineNum()) +
                                 "); its models are read as well");
            first_models = first_models ? first_models : c;
            read_model_list(r, c, current, read_model);
        } else if (name == "model") {
            r.lenient(c, "<model> belongs inside <models>; read as if it were");
            read_model(r, c, current);
        } else if (name == "group") {
            children.emplace_back(c, current);
        } else if (name == "lights") {
            read_light_list(r, c, current);
        } else if (name == "color") {
            read_group_color(r, c, r.scene.groups[index]);
        } else {
            r.unknown_element(c, kGroupParts);
        }
    }
    for (const auto& [c, group] : children)
        read_group(r, c, group);
    // The included content is the group's content after its own: it sees every transform the
    // group wrote.
    if (const char* file = r.attribute(e, "file")) read_included_file(r, e, file, current);
}

} // namespace

void read_scene2017_group(ReaderContext& r, const XMLElement* group, int parent) {
    read_group(r, group, parent);
}

void read_scene2017(ReaderContext& r, const XMLElement* scene, int parent) {
    static const std::initializer_list<const char*> kSceneParts = {
        "group", "lights", "model", "models", "camera", "window", "skybox"};
    r.check_attributes(scene, {});
    int root_models = -1; // phase 1 puts <model>s straight into <scene>: give them a group
    for (const XMLElement* e = scene->FirstChildElement(); e; e = e->NextSiblingElement()) {
        const std::string_view name = r.element_name(e, kSceneParts);
        if ((name == "camera" || name == "window" || name == "skybox") && parent >= 0) {
            r.note(e, "<" + std::string(name) +
                          "> of an included file is ignored: the including scene's count");
        } else if (name == "camera" || name == "window") {
            // The 2017 statement has neither; engines that added them wrote them as the later
            // statements do.
            r.lenient(e, "<" + std::string(name) +
                             "> is not in the 2017 statement; read as the later "
                             "statements write it");
            if (name == "camera")
                read_camera(r, e);
            else
                read_window(r, e);
        } else if (name == "skybox") {
            read_skybox(r, e); // an extension: both dialects, no warning
        } else if (name == "group") {
            read_group(r, e, parent);
        } else if (name == "lights" && parent >= 0) {
            r.note(e, "<lights> of an included file are ignored: the including scene's count");
        } else if (name == "lights") {
            read_light_list(r, e, -1);
        } else if (name == "model" || name == "models") {
            if (root_models < 0) root_models = add_implicit_group(r, parent, e->GetLineNum());
            if (name == "model")
                read_model(r, e, root_models);
            else
                read_model_list(r, e, root_models, read_model);
        } else {
            r.unknown_element(e, kSceneParts);
        }
    }
}

} // namespace orrery::xml
