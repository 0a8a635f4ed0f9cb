// Elements that read the same in both dialects: curves, rotations, groups, colours and model
// sources (lights are in light_elements.cpp).
#include "gpu_contract.h"
#include "tessellate/primitives.h"
#include "xml/reader_context.h"

#include <glm/vector_relational.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <strings.h>

namespace orrery::xml {

std::optional<glm::vec3> read_color_attributes(ReaderContext& r, const XMLElement* e) {
    glm::vec3 rgb(0.0f);
    const char* text[3];
    r.attributes(e, {"r", "g", "b"}, text);
    if (!text[0] && !text[1] && !text[2]) return std::nullopt; // most models: no colour here
    if (!r.given_text(text[0]) && !r.given_text(text[1]) && !r.given_text(text[2])) {
        // r="" g="" b="" is no colour (each empty one warned about), not black.
        r.number_text(e, "r", text[0], rgb.x);
        r.number_text(e, "g", text[1], rgb.y);
        r.number_text(e, "b", text[2], rgb.z);
        return std::nullopt;
    }
    if (!(r.number_text(e, "r", text[0], rgb.x) && r.number_text(e, "g", text[1], rgb.y) &&
          r.number_text(e, "b", text[2], rgb.z)))
        return std::nullopt;
    if (glm::any(glm::lessThan(rgb, glm::vec3(0.0f)))) {
        r.error(e, std::string("<") + e->Name() + "> colour components must not be negative");
        return std::nullopt;
    }
    // Student engines take glColor3f's 0..1 and the statement's 0..255 alike: a colour whose
    // components are all at most 1 can only have meant 0..1.
    if (glm::all(glm::lessThanEqual(rgb, glm::vec3(1.0f)))) return rgb;
    return rgb / 255.0f;
}

void read_curve(ReaderContext& r, const XMLElement* e, TransformOp& op) {
    r.number(e, "time", op.period);
    const char* align = r.attribute(e, "align");
    op.course_align = align && lowercase(align) == "course";
    if (op.course_align) {
        op.align = true;
    } else if (align && !is_boolean_text(align)) {
        // Named here, not by r.boolean: "course" is a third value its message would not list.
        r.error(e, std::string("<translate> attribute 'align' must be true, false or course, "
                               "not '") +
                       align + "'");
    } else {
        op.align = r.boolean(e, "align", false);
    }
    uint64_t children = 0;
    for (const XMLElement* p = e->FirstChildElement(); p; p = p->NextSiblingElement())
        ++children;
    if (children > kMaxCurvePoints) { // counted before a point is stored
        r.error(e, "<translate time=...> has " + std::to_string(children) +
                       " points, more than the " + std::to_string(kMaxCurvePoints) +
                       " orreryc allows");
        return;
    }
    for (const XMLElement* p = e->FirstChildElement(); p; p = p->NextSiblingElement()) {
        if (r.element_name(p, {"point"}) != "point") {
            r.unknown_element(p, {"point"});
            continue;
        }
        r.check_attributes(p, {"x", "y", "z"});
        op.points.push_back(r.vector(p, glm::vec3(0.0f)));
    }
    if (op.points.size() < 4)
        r.error(e, "<translate time=...> needs at least 4 <point>s for a Catmull-Rom curve, not " +
                       std::to_string(op.points.size()));
    if (op.period < 0) {
        // Students write a negative time to run an orbit backwards. The same loop through
        // P0, Pn-1, ..., P1 is the curve run backwards from P0: a uniform Catmull-Rom segment
        // is symmetric in its four points, so C'(u) = C(1 - u) exactly.
        r.lenient(e, "<translate> time must be above 0; " + std::to_string(op.period) +
                         " runs the curve backwards, once every " + std::to_string(-op.period) +
                         " s");
        op.period = -op.period;
        if (op.points.size() > 1) std::reverse(op.points.begin() + 1, op.points.end());
    }
    if (!(op.period > 0)) r.error(e, "<translate> time must be a number of seconds above 0");
}

bool read_rotation(ReaderContext& r, const XMLElement* e, TransformOp& op) {
    if (op.vector == glm::vec3(0.0f)) {
        // glRotatef with a zero axis leaves the matrix as it was.
        r.lenient(e, "<rotate> axis must not be all zero; read as no rotation");
        return false;
    }
    if (r.given(e, "time")) {
        op.kind = TransformKind::Spin;
        r.number(e, "time", op.period);
        if (r.given(e, "angle")) r.warning(e, "<rotate> has both time and angle; angle is ignored");
        if (op.period < 0) {
            // A turn by -a about the axis is a turn by a about its opposite.
            r.lenient(e, "<rotate> time must be above 0; " + std::to_string(op.period) +
                             " turns the other way, once every " + std::to_string(-op.period) +
                             " s");
            op.period = -op.period;
            op.vector = -op.vector;
        }
        if (op.period > 0) return true;
        r.error(e, "<rotate> time must be a number of seconds above 0");
        return false;
    }
    op.kind = TransformKind::Rotate;
    float ignored = 0.0f;
    if (!r.number(e, "time", ignored)) return false; // time="": its warning, then static
    if (!r.has(e, "angle")) {
        r.error(e, "<rotate> needs an 'angle' in degrees or a 'time' in seconds");
        return false;
    }
    return r.number(e, "angle", op.angle_degrees);
}

// Our extension segments="N" on a <translate time>: its loop is always drawn, with N segments.
bool read_path_segments(ReaderContext& r, const XMLElement* e, TransformOp& op) {
    if (!r.given(e, "segments")) return true;
    float segments = 0.0f;
    if (!r.number(e, "segments", segments)) return false;
    if (!(segments >= 1 && segments <= float(gpu::kMaxPathSegments)) ||
        segments != std::floor(segments)) {
        r.error(e, "<translate> segments must be a whole number from 1 to " +
                       std::to_string(gpu::kMaxPathSegments));
        return false;
    }
    op.path_segments = static_cast<int>(segments);
    return true;
}

bool read_transform_op(ReaderContext& r, const XMLElement* e, std::string_view name,
                       TransformOp& op) {
    op.line = e->GetLineNum();
    if (name == "translate") {
        if (r.given(e, "time")) {
            r.check_attributes(e, {"time", "align", "segments"});
            op.kind = TransformKind::Curve;
            read_curve(r, e, op);
            if (!read_path_segments(r, e, op)) return false;
            return op.points.size() >= 4 && op.period > 0;
        }
        if (r.has(e, "time")) {
            // time="": as if absent, a static translate (after the empty attribute's warning).
            float ignored = 0.0f;
            if (!r.number(e, "time", ignored)) return false;
            r.check_attributes(e, {"x", "y", "z", "time"});
        } else {
            r.check_attributes(e, {"x", "y", "z"});
        }
        op.kind = TransformKind::Translate;
        op.vector = r.vector(e, glm::vec3(0.0f));
        return true;
    }
    if (name == "rotate") {
        r.check_attributes(e, {"angle", "time", "x", "y", "z", "axisX", "axisY", "axisZ"});
        // The 2017 statement names the axis axisX..., the later ones x...; scenes mix them.
        const bool axis_named = r.given(e, "axisX") || r.given(e, "axisY") || r.given(e, "axisZ");
        op.vector = axis_named ? r.vector(e, glm::vec3(0.0f), "axisX", "axisY", "axisZ")
                               : r.vector(e, glm::vec3(0.0f));
        return read_rotation(r, e, op);
    }
    r.check_attributes(e, {"x", "y", "z"});
    op.kind = TransformKind::Scale;
    op.vector = r.vector(e, glm::vec3(1.0f));
    return true;
}

namespace {

// Whether one more group under `parent` stays within kMaxGroups and kMaxGroupDepth; reports
// each bound the first time it is passed.
bool room_for_group(ReaderContext& r, int parent, int line) {
    const int depth = parent < 0 ? 1 : r.group_depth[size_t(parent)] + 1;
    if (depth > kMaxGroupDepth) {
        if (!r.depth_limit_reported)
            r.diagnostics.error(r.path(), line,
                                "groups nested " + std::to_string(depth) +
                                    " deep (included files count) are more than the " +
                                    std::to_string(kMaxGroupDepth) + " orreryc allows");
        r.depth_limit_reported = true;
        return false;
    }
    if (r.scene.groups.size() >= kMaxGroups) {
        if (!r.groups_limit_reported)
            r.diagnostics.error(r.path(), line,
                                "the scene has more than the " + std::to_string(kMaxGroups) +
                                    " groups orreryc allows (included files count once per "
                                    "<group file>)");
        r.groups_limit_reported = true;
        return false;
    }
    return true;
}

} // namespace

int add_group(ReaderContext& r, const XMLElement* e, int parent) {
    r.check_attributes(e, {"file", "name"});
    if (!room_for_group(r, parent, e->GetLineNum())) return -1;
    const int index = add_implicit_group(r, parent, e->GetLineNum());
    if (const char* name = r.attribute(e, "name")) r.scene.groups[size_t(index)].name = name;
    return index;
}

bool room_for_model(ReaderContext& r, const XMLElement* e) {
    if (r.scene.models.size() < kMaxModels) return true;
    if (!r.models_limit_reported)
        r.error(e, "the scene has more than the " + std::to_string(kMaxModels) +
                       " models orreryc allows (included files count once per <group file>)");
    r.models_limit_reported = true;
    return false;
}

int add_implicit_group(ReaderContext& r, int parent, int line) {
    room_for_group(r, parent, line); // reported; appended all the same
    r.group_depth.push_back(parent < 0 ? 1 : r.group_depth[size_t(parent)] + 1);
    Group group;
    group.parent = parent;
    group.source_file = r.file;
    group.line = line;
    r.scene.groups.push_back(std::move(group));
    return static_cast<int>(r.scene.groups.size()) - 1;
}

namespace {

// 0..255 colour components R, G, B (zero-padded values such as "000" are fine).
glm::vec3 read_rgb(ReaderContext& r, const XMLElement* e, glm::vec3 fallback) {
    r.check_attributes(e, {"R", "G", "B"});
    glm::vec3 rgb = fallback * 255.0f;
    rgb = r.vector(e, rgb, "R", "G", "B");
    if (glm::any(glm::lessThan(rgb, glm::vec3(0.0f)))) {
        r.error(e, std::string("<") + e->Name() + "> R, G and B must be between 0 and 255");
        return fallback;
    }
    if (glm::any(glm::greaterThan(rgb, glm::vec3(255.0f))))
        // GL takes material colours as they are and clamps only the lit sum.
        r.lenient(e, std::string("<") + e->Name() +
                         "> R, G and B must be between 0 and 255; read as GL takes them, "
                         "unclamped (only the lit colour is clamped)");
    return rgb / 255.0f;
}

// The statement's <color> block: <diffuse R= G= B=/>, ..., <shininess value=/>; or, our
// extension, <color R= G= B=/> with attributes: the colour the model is drawn in.
void read_color(ReaderContext& r, const XMLElement* color, Model& model) {
    r.check_attributes(color, {"R", "G", "B", "force"});
    model.force_material = r.boolean(color, "force", model.force_material);
    if (std::optional<glm::vec3> rgb = read_color_attributes(r, color)) model.color = rgb;
    MaterialDesc& m = model.material;
    static const std::initializer_list<const char*> kParts = {"diffuse", "ambient", "specular",
                                                              "emissive", "shininess"};
    for (const XMLElement* e = color->FirstChildElement(); e; e = e->NextSiblingElement()) {
        const std::string_view name = r.element_name(e, kParts);
        model.has_material = true;
        if (name == "diffuse") {
            m.diffuse = read_rgb(r, e, m.diffuse);
        } else if (name == "ambient") {
            m.ambient = read_rgb(r, e, m.ambient);
        } else if (name == "specular") {
            m.specular = read_rgb(r, e, m.specular);
        } else if (name == "emissive") {
            m.emissive = read_rgb(r, e, m.emissive);
        } else if (name == "shininess") {
            r.check_attributes(e, {"value"});
            r.number(e, "value", m.shininess);
            if (!(m.shininess >= 0 && m.shininess <= 128))
                r.error(e, "<shininess> value must be between 0 and 128");
        } else {
            r.unknown_element(e, kParts);
        }
    }
}

void read_texture(ReaderContext& r, const XMLElement* e, Model& model) {
    r.check_attributes(e, {"file"});
    const char* file = r.attribute(e, "file");
    if (!file || !*file) {
        r.error(e, "<texture> needs a 'file' attribute naming an image");
        return;
    }
    model.texture = file;
    model.texture_line = e->GetLineNum();
}

} // namespace

void read_group_color(ReaderContext& r, const XMLElement* e, Group& group) {
    r.check_attributes(e, {"R", "G", "B"});
    if (e->FirstChildElement())
        r.warning(e->FirstChildElement(),
                  "a group's <color> takes R, G and B attributes; the elements inside it are "
                  "ignored (a material belongs in <model><color>...</color></model>)");
    if (std::optional<glm::vec3> rgb = read_color_attributes(r, e))
        group.color = rgb;
    else if (!e->FirstChildElement())
        r.warning(e, "a group's <color> needs R, G and B attributes; this one is ignored");
}

// The colour attribute spellings groups used: diffR, diffuseR; specR; emisR, emissR,
// emissiveR, emissionR; ambR, ambientR.
struct ColourForm {
    const char* prefixes[4];
    glm::vec3 MaterialDesc::*member;
};

static const ColourForm kColourForms[] = {
    {{"diff", "diffuse", nullptr, nullptr}, &MaterialDesc::diffuse},
    {{"spec", "specular", nullptr, nullptr}, &MaterialDesc::specular},
    {{"emis", "emiss", "emissive", "emission"}, &MaterialDesc::emissive},
    {{"amb", "ambient", nullptr, nullptr}, &MaterialDesc::ambient},
};

static void read_model_colours(ReaderContext& r, const XMLElement* e, MaterialDesc& m) {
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

bool read_model_attributes_2017(ReaderContext& r, const XMLElement* e, Model& model) {
    // One look at the attributes the element has (usually only file=), not one search of them
    // per name the 2017 statement allows.
    bool any = false;
    for (const NamedAttribute& a : r.attribute_list(e)) {
        if (any) break;
        const char* written = a.name;
        // Every one of those names starts with a, d, e, s or t (file= does not).
        const unsigned first = static_cast<unsigned char>(written[0]) | 0x20u;
        if (first != 'a' && first != 'd' && first != 'e' && first != 's' && first != 't') continue;
        for (const char* name : kModelAttributes2017)
            if (same_name(written, name)) {
                any = true;
                break;
            }
    }
    if (!any) return false;
    read_model_colours(r, e, model.material);
    for (const char* a : kModelAttributes2017)
        model.has_material = model.has_material || (r.has(e, a) && strcasecmp(a, "texture") != 0);
    if (const char* texture = r.attribute(e, "texture"); texture && *texture) {
        model.texture = texture;
        model.texture_line = model.line;
    }
    return true;
}

bool read_model_part(ReaderContext& r, const XMLElement* e, Model& model) {
    const std::string_view name = r.element_name(e, {"color", "texture", "generator"});
    if (name == "generator") return true; // read with the model's source (read_model_source)
    if (name == "color")
        read_color(r, e, model);
    else if (name == "texture")
        read_texture(r, e, model);
    else
        return false;
    return true;
}

void read_model_list(ReaderContext& r, const XMLElement* models, int group,
                     ModelReader read_model) {
    r.check_attributes(models, {});
    int last = -1; // the model read last from this list, while it was written <model .../>
    const XMLElement* last_element = nullptr;
    for (const XMLElement* e = models->FirstChildElement(); e; e = e->NextSiblingElement()) {
        const std::string_view name = r.element_name(e, {"model", "color", "texture"});
        if (name == "model") {
            const size_t before = r.scene.models.size();
            read_model(r, e, group);
            const bool read = r.scene.models.size() > before;
            last = read && !e->FirstChildElement() ? static_cast<int>(before) : -1;
            last_element = e;
            continue;
        }
        if ((name == "color" || name == "texture") && last >= 0) {
            r.lenient(e,
                      "<" + std::string(name) +
                          "> belongs inside <model>...</model>; applied to the <model/> on line " +
                          std::to_string(last_element->GetLineNum()));
            read_model_part(r, e, r.scene.models[last]);
            continue;
        }
        r.unknown_element(e, {"model"});
    }
}

namespace {

// Our extensions on <model>: r g b, the colour it is drawn in, and lines="true"; and name=,
// which student scenes write and the inspector, picking and the glTF export show.
constexpr const char* kModelExtensions[] = {"r", "g", "b", "lines", "name", "axis"};

bool is_model_extension(const char* name) {
    return std::any_of(std::begin(kModelExtensions), std::end(kModelExtensions),
                       [&](const char* k) { return same_name(k, name); });
}

// Our extension axis="SIZE": the model's local axes drawn SIZE long (in its own units).
bool read_model_axis(ReaderContext& r, const XMLElement* e, Model& model) {
    if (!r.given(e, "axis")) return true;
    if (!r.number(e, "axis", model.axis)) return false;
    if (model.axis > 0) return true;
    r.error(e, "<model> axis must be a length greater than 0");
    return false;
}

} // namespace

bool read_model_source(ReaderContext& r, const XMLElement* e, Model& model,
                       std::initializer_list<const char*> also_known) {
    model.source_file = r.file;
    if (std::optional<glm::vec3> rgb = read_color_attributes(r, e)) model.color = rgb;
    model.lines = r.boolean(e, "lines", false);
    if (const char* name = r.attribute(e, "name")) model.name = name;
    if (!read_model_axis(r, e, model)) return false;
    const char* file = r.attribute(e, "file");
    const char* primitive = r.attribute(e, "primitive");
    if (const XMLElement* g = e->FirstChildElement("generator")) {
        if ((file && *file) || (primitive && *primitive)) {
            r.error(e, "<model> takes either a <generator> or a 'file' (or 'primitive'), not both");
            return false;
        }
        return read_generator(r, g, model);
    }
    if (primitive && *primitive) {
        model.primitive = lowercase(primitive);
        const std::vector<std::string> names = primitive_parameters(model.primitive);
        if (names.empty()) {
            r.error(e, std::string("<model> primitive '") + primitive +
                           "' is not one of: " + kPrimitiveList);
            return false;
        }
        for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
            const std::string name = lowercase(a->Name());
            const bool is_param = std::find(names.begin(), names.end(), name) != names.end();
            const bool known =
                is_param || name == "primitive" || is_model_extension(a->Name()) ||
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
    for (const NamedAttribute& a : r.attribute_list(e)) {
        const char* written = a.name;
        const bool known = same_name(written, "file") || is_model_extension(written) ||
                           std::any_of(also_known.begin(), also_known.end(),
                                       [&](const char* k) { return same_name(k, written); });
        if (!known)
            r.warning(e, std::string("unknown attribute '") + written + "' on <model> is ignored");
    }
    return true;
}

} // namespace orrery::xml
