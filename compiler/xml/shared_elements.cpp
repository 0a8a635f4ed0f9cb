// Elements that read the same in both dialects: lights, curves, rotations, model sources.
#include "geometry/primitives.h"
#include "xml/reader_context.h"

#include <algorithm>
#include <cctype>
#include <strings.h>

namespace orrery::xml {

void read_light_list(ReaderContext& r, const XMLElement* lights, int group) {
    r.check_attributes(lights, {});
    for (const XMLElement* e = lights->FirstChildElement(); e; e = e->NextSiblingElement()) {
        if (std::string(e->Name()) != "light") {
            r.unknown_element(e, {"light"});
            continue;
        }
        r.check_attributes(
            e, {"type", "posX", "posY", "posZ", "dirX", "dirY", "dirZ", "cutoff", "angle"});
        Light light;
        light.line = e->GetLineNum();
        light.group = group;
        const char* type = r.attribute(e, "type");
        const std::string kind = lowercase(type ? type : "");
        if (kind == "point")
            light.type = LightType::Point;
        else if (kind == "directional")
            light.type = LightType::Directional;
        else if (kind == "spot" || kind == "spotlight")
            light.type = LightType::Spot;
        else {
            r.error(e, std::string("<light> type must be point, directional or spot, not '") +
                           (type ? type : "") + "'");
            continue;
        }
        light.position = r.vector(e, light.position, "posX", "posY", "posZ");
        light.direction = r.vector(e, light.direction, "dirX", "dirY", "dirZ");
        if (light.type == LightType::Spot) {
            light.cutoff_degrees = 45.0f;
            r.number(e, r.has(e, "cutoff") ? "cutoff" : "angle", light.cutoff_degrees);
            if (!(light.cutoff_degrees > 0 && light.cutoff_degrees <= 90))
                r.error(e, "<light> spot cutoff must be between 0 and 90 degrees");
        }
        if (light.type != LightType::Point && light.direction == glm::vec3(0.0f)) {
            r.error(e, "<light> direction dirX, dirY, dirZ must not be all zero");
            continue;
        }
        if (r.scene.lights.size() == kMaxLights) {
            r.error(e, "a scene can have at most " + std::to_string(kMaxLights) + " lights");
            continue;
        }
        r.scene.lights.push_back(light);
    }
}

void read_curve(ReaderContext& r, const XMLElement* e, TransformOp& op) {
    r.number(e, "time", op.period);
    op.align = r.boolean(e, "align", false);
    if (!(op.period > 0)) r.error(e, "<translate> time must be a number of seconds above 0");
    for (const XMLElement* p = e->FirstChildElement(); p; p = p->NextSiblingElement()) {
        if (std::string(p->Name()) != "point") {
            r.unknown_element(p, {"point"});
            continue;
        }
        r.check_attributes(p, {"x", "y", "z"});
        op.points.push_back(r.vector(p, glm::vec3(0.0f)));
    }
    if (op.points.size() < 4)
        r.error(e, "<translate time=...> needs at least 4 <point>s for a Catmull-Rom curve, not " +
                       std::to_string(op.points.size()));
}

bool read_rotation(ReaderContext& r, const XMLElement* e, TransformOp& op) {
    if (op.vector == glm::vec3(0.0f)) {
        r.error(e, "<rotate> axis must not be all zero");
        return false;
    }
    if (r.has(e, "time")) {
        op.kind = TransformKind::Spin;
        r.number(e, "time", op.period);
        if (r.has(e, "angle")) r.warning(e, "<rotate> has both time and angle; angle is ignored");
        if (op.period > 0) return true;
        r.error(e, "<rotate> time must be a number of seconds above 0");
        return false;
    }
    op.kind = TransformKind::Rotate;
    if (!r.has(e, "angle")) {
        r.error(e, "<rotate> needs an 'angle' in degrees or a 'time' in seconds");
        return false;
    }
    return r.number(e, "angle", op.angle_degrees);
}

int add_group(ReaderContext& r, const XMLElement* e, int parent) {
    r.check_attributes(e, {});
    Group group;
    group.parent = parent;
    group.line = e->GetLineNum();
    r.scene.groups.push_back(group);
    return static_cast<int>(r.scene.groups.size()) - 1;
}

void read_model_list(ReaderContext& r, const XMLElement* models, int group,
                     ModelReader read_model) {
    r.check_attributes(models, {});
    for (const XMLElement* e = models->FirstChildElement(); e; e = e->NextSiblingElement()) {
        if (std::string(e->Name()) == "model")
            read_model(r, e, group);
        else
            r.unknown_element(e, {"model"});
    }
}

bool read_model_source(ReaderContext& r, const XMLElement* e, Model& model,
                       std::initializer_list<const char*> also_known) {
    const char* file = r.attribute(e, "file");
    const char* primitive = r.attribute(e, "primitive");
    if (primitive && *primitive) {
        model.primitive = lowercase(primitive);
        const std::vector<std::string> names = primitive_parameters(model.primitive);
        if (names.empty()) {
            r.error(e, std::string("<model> primitive '") + primitive + "' is not one of: " +
                           "plane, box, sphere, cone, torus, cylinder, ring, disc, patch");
            return false;
        }
        for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
            const std::string name = lowercase(a->Name());
            const bool is_param = std::find(names.begin(), names.end(), name) != names.end();
            const bool known =
                is_param || name == "primitive" ||
                std::any_of(also_known.begin(), also_known.end(),
                            [&](const char* k) { return strcasecmp(k, a->Name()) == 0; });
            if (is_param) model.params.emplace_back(name, a->Value());
            if (!known) {
                const std::string close = closest_name(a->Name(), names);
                r.warning(e, std::string("unknown attribute '") + a->Name() +
                                 "' on <model primitive=\"" + model.primitive + "\"> is ignored" +
                                 (close.empty() ? "" : " (did you mean '" + close + "'?)"));
            }
        }
        return true;
    }
    if (!file || !*file) {
        r.error(e, "<model> needs a 'file' naming a .3d model (or a 'primitive')");
        return false;
    }
    model.file = file;
    for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
        const bool known = strcasecmp(a->Name(), "file") == 0 ||
                           std::any_of(also_known.begin(), also_known.end(), [&](const char* k) {
                               return strcasecmp(k, a->Name()) == 0;
                           });
        if (!known)
            r.warning(e,
                      std::string("unknown attribute '") + a->Name() + "' on <model> is ignored");
    }
    return true;
}

} // namespace orrery::xml
