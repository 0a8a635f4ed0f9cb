// <lights> and <light>, which read the same in both dialects: the kind, position and direction,
// the spot cutoff and our soft edge, colours and attenuation, each bad value reported as GL
// would treat it.
#include "gpu_contract.h"
#include "xml/reader_context.h"

#include <string>

namespace orrery::xml {

namespace {

// Our light colour children: <diffuse R= G= B=/>, <specular .../>, <ambient .../>.
void read_light_colours(ReaderContext& r, const XMLElement* light, Light& out) {
    for (const XMLElement* c = light->FirstChildElement(); c; c = c->NextSiblingElement()) {
        const std::string_view name = r.element_name(c, {"diffuse", "specular", "ambient"});
        glm::vec3* target = name == "diffuse"    ? &out.diffuse
                            : name == "specular" ? &out.specular
                            : name == "ambient"  ? &out.ambient
                                                 : nullptr;
        if (!target) {
            r.unknown_element(c, {"diffuse", "specular", "ambient"});
            continue;
        }
        r.check_attributes(c, {"R", "G", "B"});
        if (std::optional<glm::vec3> rgb = read_color_attributes(r, c)) *target = *rgb;
    }
}

bool read_light_kind(ReaderContext& r, const XMLElement* e, Light& light) {
    const char* type = r.attribute(e, "type");
    const std::string kind = lowercase(type ? type : "");
    if (kind == "point") {
        light.type = LightType::Point;
    } else if (kind == "directional") {
        light.type = LightType::Directional;
    } else if (kind == "spot" || kind == "spotlight") {
        light.type = LightType::Spot;
    } else {
        r.error(e, std::string("<light> type must be point, directional or spot, not '") +
                       (type ? type : "") + "'");
        return false;
    }
    return true;
}

bool has_any(const ReaderContext& r, const XMLElement* e, const char* a, const char* b,
             const char* c) {
    return r.given(e, a) || r.given(e, b) || r.given(e, c);
}

void read_light_vectors(ReaderContext& r, const XMLElement* e, Light& light) {
    light.position = r.vector(e, light.position, "posX", "posY", "posZ");
    light.direction = r.vector(e, light.direction, "dirX", "dirY", "dirZ");
    const bool pos = has_any(r, e, "posX", "posY", "posZ");
    const bool dir = has_any(r, e, "dirX", "dirY", "dirZ");
    if (!pos && has_any(r, e, "x", "y", "z")) {
        r.lenient(e, "<light> position is posX, posY, posZ; x, y, z read as it");
        light.position = r.vector(e, light.position);
    }
    if (light.type == LightType::Directional && !dir && (pos || has_any(r, e, "x", "y", "z"))) {
        // glLightfv(GL_POSITION, {x, y, z, 0}) is how GL itself says "directional": the
        // position is the direction towards the light.
        r.lenient(e, "a directional <light> takes dirX, dirY, dirZ; its position is read as the "
                     "direction towards the light, as GL's w = 0 position means");
        light.direction = light.position;
    }
}

bool read_attenuation(ReaderContext& r, const XMLElement* e, Light& light) {
    if (!(r.number(e, "constant", light.constant_attenuation) &&
          r.number(e, "linear", light.linear_attenuation) &&
          r.number(e, "quadratic", light.quadratic_attenuation)))
        return false;
    if (light.constant_attenuation < 0 || light.linear_attenuation < 0 ||
        light.quadratic_attenuation < 0) {
        r.error(e, "<light> attenuation constant, linear and quadratic must not be negative");
        return false;
    }
    if (light.constant_attenuation == 0 && light.linear_attenuation == 0 &&
        light.quadratic_attenuation == 0) {
        r.error(e, "<light> attenuation constant, linear and quadratic must not all be 0");
        return false;
    }
    return true;
}

const char* light_kind_name(LightType type) {
    switch (type) {
    case LightType::Point:
        return "point";
    case LightType::Directional:
        return "directional";
    case LightType::Spot:
        return "spot";
    }
    return "";
}

// cutoff, else angle; an empty cutoff="" is warned about and the angle read.
void read_spot_cutoff(ReaderContext& r, const XMLElement* e, Light& light) {
    light.cutoff_degrees = 45.0f;
    r.number(e, "cutoff", light.cutoff_degrees);
    if (!r.given(e, "cutoff")) r.number(e, "angle", light.cutoff_degrees);
    if (light.cutoff_degrees >= 0 && light.cutoff_degrees <= 90) return;
    // glLightf refuses such a cutoff and keeps its default, 180: a point light.
    r.lenient(e, "<light> spot cutoff must be between 0 and 90 degrees; " +
                     std::to_string(light.cutoff_degrees) +
                     " is drawn as GL would, as a point light");
    light.type = LightType::Point;
    light.cutoff_degrees = 180.0f;
}

// Our soft spot: exponent (GL_SPOT_EXPONENT) and an outer cutoff, spelt outercutoff or, as
// student engines write it, outtercutoff. A value out of range is dropped, as glLightf drops it.
void read_spot_falloff(ReaderContext& r, const XMLElement* e, Light& light) {
    float exponent = 0.0f;
    if (r.number(e, "exponent", exponent) &&
        !(exponent >= 0 && exponent <= gpu::kMaxSpotExponent)) {
        r.lenient(e, "<light> spot exponent must be between 0 and " +
                         std::to_string(int(gpu::kMaxSpotExponent)) + "; " +
                         std::to_string(exponent) +
                         " is read as 0, as GL keeps its default when it refuses one");
        exponent = 0.0f;
    }
    light.spot_exponent = exponent;
    const char* outer_name = r.given(e, "outercutoff") ? "outercutoff" : "outtercutoff";
    if (r.given(e, "outercutoff") && r.given(e, "outtercutoff"))
        r.warning(e, "<light> has both outercutoff and outtercutoff; outtercutoff is ignored");
    float outer = light.cutoff_degrees;
    if (!r.number(e, outer_name, outer)) return;
    if (!(outer >= light.cutoff_degrees && outer <= 90)) {
        r.lenient(e, "<light> spot " + std::string(outer_name) + " must be between the cutoff (" +
                         std::to_string(light.cutoff_degrees) + ") and 90 degrees; " +
                         std::to_string(outer) + " is read as a hard edge at the cutoff");
        return;
    }
    if (outer > light.cutoff_degrees) light.outer_cutoff_degrees = outer;
}

// exponent and the outer cutoff on a light that was never a spot.
void warn_spot_only(ReaderContext& r, const XMLElement* e, const Light& light) {
    for (const char* name : {"exponent", "outercutoff", "outtercutoff"})
        if (r.has(e, name))
            r.warning(e, std::string("<light> attribute '") + name +
                             "' applies to spot lights only; it is ignored on a " +
                             light_kind_name(light.type) + " light");
}

} // namespace

void read_light_list(ReaderContext& r, const XMLElement* lights, int group) {
    r.check_attributes(lights, {});
    for (const XMLElement* e = lights->FirstChildElement(); e; e = e->NextSiblingElement()) {
        if (r.element_name(e, {"light"}) != "light") {
            r.unknown_element(e, {"light"});
            continue;
        }
        r.check_attributes(e, {"type",     "posX",        "posY",        "posZ", "dirX", "dirY",
                               "dirZ",     "cutoff",      "angle",       "r",    "g",    "b",
                               "constant", "linear",      "quadratic",   "x",    "y",    "z",
                               "exponent", "outercutoff", "outtercutoff"});
        Light light;
        light.line = e->GetLineNum();
        light.source_file = r.file;
        light.group = group;
        if (!read_light_kind(r, e, light)) continue;
        read_light_vectors(r, e, light);
        const bool written_as_spot = light.type == LightType::Spot;
        if (written_as_spot) read_spot_cutoff(r, e, light);
        // A spot whose cutoff made it a point light has been warned about once already.
        if (light.type == LightType::Spot) read_spot_falloff(r, e, light);
        if (!written_as_spot) warn_spot_only(r, e, light);
        if (light.type != LightType::Point && light.direction == glm::vec3(0.0f)) {
            r.error(e, "<light> direction dirX, dirY, dirZ must not be all zero");
            continue;
        }
        if (std::optional<glm::vec3> rgb = read_color_attributes(r, e))
            light.diffuse = light.specular = *rgb;
        read_light_colours(r, e, light);
        if (!read_attenuation(r, e, light)) continue;
        if (r.scene.lights.size() == kMaxLights) {
            r.error(e, "light " + std::to_string(kMaxLights + 1) + " is more than the " +
                           std::to_string(kMaxLights) + " lights orreryc allows");
            continue;
        }
        r.scene.lights.push_back(light);
    }
}

} // namespace orrery::xml
