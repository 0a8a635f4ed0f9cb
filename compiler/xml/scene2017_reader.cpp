// The 2017/18 <scene> dialect: transforms directly inside <group> with X= Y= Z= and axisX=,
// colours and texture as <model> attributes in 0..1, lights as <light type="POINT" posX=...>.
// The statement's "invalid examples" are errors here.
#include "xml/dialects.h"

#include <glm/vector_relational.hpp>

#include <strings.h>

namespace orrery::xml {
namespace {

// The colour attribute spellings groups used: diffR, diffuseR; specR; emisR, emissR,
// emissiveR, emissionR; ambR, ambientR.
struct ColourForm {
    const char* prefixes[4];
    glm::vec3 MaterialDesc::*member;
};

const ColourForm kColourForms[] = {
    {{"diff", "diffuse", nullptr, nullptr}, &MaterialDesc::diffuse},
    {{"spec", "specular", nullptr, nullptr}, &MaterialDesc::specular},
    {{"emis", "emiss", "emissive", "emission"}, &MaterialDesc::emissive},
    {{"amb", "ambient", nullptr, nullptr}, &MaterialDesc::ambient},
};

void read_model_colours(ReaderContext& r, const XMLElement* e, MaterialDesc& m) {
    for (const ColourForm& form : kColourForms) {
        for (const char* prefix : form.prefixes) {
            if (!prefix) continue;
            const std::string p = prefix;
            glm::vec3& colour = m.*form.member;
            colour = r.vector(e, colour, (p + "R").c_str(), (p + "G").c_str(), (p + "B").c_str());
        }
        const glm::vec3& c = m.*form.member;
        if (glm::any(glm::lessThan(c, glm::vec3(0.0f))) ||
            glm::any(glm::greaterThan(c, glm::vec3(1.0f))))
            r.error(e, "<model> colour components in this dialect are between 0 and 1");
    }
    r.number(e, "shininess", m.shininess);
    if (!(m.shininess >= 0 && m.shininess <= 128))
        r.error(e, "<model> shininess must be between 0 and 128");
}

void read_model(ReaderContext& r, const XMLElement* e, int group) {
    Model model;
    model.group = group;
    model.line = e->GetLineNum();
    static const std::initializer_list<const char*> kColourAttributes = {
        "texture",   "shininess", "diffR",     "diffG",     "diffB",     "diffuseR",  "diffuseG",
        "diffuseB",  "specR",     "specG",     "specB",     "specularR", "specularG", "specularB",
        "emisR",     "emisG",     "emisB",     "emissR",    "emissG",    "emissB",    "emissiveR",
        "emissiveG", "emissiveB", "emissionR", "emissionG", "emissionB", "ambR",      "ambG",
        "ambB",      "ambientR",  "ambientG",  "ambientB"};
    if (!read_model_source(r, e, model, kColourAttributes)) return;
    read_model_colours(r, e, model.material);
    if (const char* texture = r.attribute(e, "texture"); texture && *texture) {
        model.texture = texture;
        model.texture_line = model.line;
    }
    r.scene.models.push_back(model);
}

bool read_transform(ReaderContext& r, const XMLElement* e, TransformOp& op) {
    const std::string name = e->Name();
    op.line = e->GetLineNum();
    if (name == "translate") {
        if (r.has(e, "time")) {
            r.check_attributes(e, {"time", "align"});
            op.kind = TransformKind::Curve;
            read_curve(r, e, op);
            return op.points.size() >= 4;
        }
        r.check_attributes(e, {"X", "Y", "Z"});
        op.kind = TransformKind::Translate;
        op.vector = r.vector(e, glm::vec3(0.0f), "X", "Y", "Z");
        return true;
    }
    if (name == "rotate") {
        r.check_attributes(e, {"angle", "time", "axisX", "axisY", "axisZ"});
        op.vector = r.vector(e, glm::vec3(0.0f), "axisX", "axisY", "axisZ");
        return read_rotation(r, e, op);
    }
    r.check_attributes(e, {"X", "Y", "Z"});
    op.kind = TransformKind::Scale;
    op.vector = r.vector(e, glm::vec3(1.0f), "X", "Y", "Z");
    return true;
}

void read_group(ReaderContext& r, const XMLElement* e, int parent) {
    const int index = add_group(r, e, parent);

    std::vector<const XMLElement*> children;
    const XMLElement* first_models = nullptr;
    const XMLElement* seen[3] = {nullptr, nullptr, nullptr}; // translate, rotate, scale
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
        const std::string name = c->Name();
        const int kind = name == "translate" ? 0 : name == "rotate" ? 1 : name == "scale" ? 2 : -1;
        if (kind >= 0) {
            if (seen[kind]) {
                r.error(c, "a group may have only one <" + name + "> (the first is on line " +
                               std::to_string(seen[kind]->GetLineNum()) + ")");
                continue;
            }
            seen[kind] = c;
            if (!children.empty()) {
                r.error(c, "<" + name +
                               "> must come before the group's child groups (they "
                               "inherit it), not after the <group> on line " +
                               std::to_string(children.front()->GetLineNum()));
                continue;
            }
            TransformOp op;
            if (read_transform(r, c, op)) r.scene.groups[index].transforms.push_back(op);
        } else if (name == "models") {
            if (first_models) {
                r.error(c, "a group may have only one <models> (the first is on line " +
                               std::to_string(first_models->GetLineNum()) +
                               "); put every <model> in it");
                continue;
            }
            first_models = c;
            read_model_list(r, c, index, read_model);
        } else if (name == "group") {
            children.push_back(c);
        } else if (name == "lights") {
            read_light_list(r, c, index);
        } else {
            r.unknown_element(c, {"translate", "rotate", "scale", "models", "group", "lights"});
        }
    }
    for (const XMLElement* c : children)
        read_group(r, c, index);
}

} // namespace

void read_scene2017(ReaderContext& r, const XMLElement* scene) {
    r.check_attributes(scene, {});
    int root_models = -1; // phase 1 puts <model>s straight into <scene>: give them a group
    for (const XMLElement* e = scene->FirstChildElement(); e; e = e->NextSiblingElement()) {
        const std::string name = e->Name();
        if (name == "group") {
            read_group(r, e, -1);
        } else if (name == "lights") {
            read_light_list(r, e, -1);
        } else if (name == "model" || name == "models") {
            if (root_models < 0) {
                root_models = static_cast<int>(r.scene.groups.size());
                Group group;
                group.line = e->GetLineNum();
                r.scene.groups.push_back(group);
            }
            if (name == "model")
                read_model(r, e, root_models);
            else
                read_model_list(r, e, root_models, read_model);
        } else {
            r.unknown_element(e, {"group", "lights", "model", "models"});
        }
    }
}

} // namespace orrery::xml
