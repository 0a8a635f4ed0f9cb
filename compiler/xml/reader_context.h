// Internal to xml/: what both dialect readers share. Attribute names are matched without
// regard to case (the course writes posX in its statement and posx in its tests), unknown
// names get a warning with the nearest known one, and numbers are checked as they are read.
#pragma once

#include "ir/diagnostics.h"
#include "ir/scene.h"
#include "xml/scene_reader.h"

#include <tinyxml2.h>

#include <initializer_list>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace orrery::xml {

using tinyxml2::XMLElement;

std::string lowercase(std::string s);

// Whether `text` is one of the words ReaderContext::boolean reads (true/false, yes/no, 1/0, any
// case).
bool is_boolean_text(const char* text);

// The known name nearest to `name` by edit distance, or "" when none is plausibly meant.
std::string closest_name(const std::string& name, std::initializer_list<const char*> known);
std::string closest_name(const std::string& name, const std::vector<std::string>& known);

// Names equal in any letter case, as strcasecmp compares them in the C locale, inline: the
// readers compare every attribute name against several, and a call per comparison shows.
inline bool same_name(const char* a, const char* b) {
    for (;; ++a, ++b) {
        const unsigned char x = static_cast<unsigned char>(*a), y = static_cast<unsigned char>(*b);
        if (x != y) {
            const unsigned lower = x | 0x20u;
            if (lower != (y | 0x20u) || lower < 'a' || lower > 'z') return false;
        } else if (x == 0) {
            return true;
        }
    }
}

struct NamedAttribute {
    const char* name;
    const tinyxml2::XMLAttribute* attribute;
};

struct ReaderContext {
    ReaderContext(Scene& scene_, Diagnostics& diagnostics_, const ReadOptions& options_)
        : scene(scene_), diagnostics(diagnostics_), options(options_) {}

    Scene& scene;
    Diagnostics& diagnostics;
    const ReadOptions& options;
    int file = 0; // the file being read: index into scene.files
    std::vector<std::string>
        include_chain;                 // canonical paths of the files being read, outermost first
    std::set<std::string> case_warned; // element spellings already warned about
    bool world_dialect = true;         // the dialect of the file being read
    // Included files, read again for every <group file="..."> that names them (an asteroid
    // belt includes one rock 2,000 times) but looked up, read from disk, listed in
    // Scene::files and reported once: see read_included_file.
    struct IncludeLookup {
        FoundFile where;
        std::string canonical;
    };
    struct IncludedFile {
        int file = -1; // index into Scene::files; -1: unreadable or malformed, reported once
        std::unique_ptr<tinyxml2::XMLDocument> doc;
        std::set<std::string> reported; // the diagnostics its first reading gave, formatted
    };
    std::map<std::string, IncludeLookup> include_lookups; // "folder\nname as written"
    std::map<std::string, IncludedFile> included;         // by canonical path

    const std::string& path() const { return scene.file_of(file); }
    void error(const XMLElement* e, const std::string& message);
    void warning(const XMLElement* e, const std::string& message);
    void note(const XMLElement* e, const std::string& message);
    // Something the course's statements forbid but students' engines accept: a warning that
    // says what is done instead, or an error under --strict.
    void lenient(const XMLElement* e, const std::string& message);

    // The element's name as spelled in `known` when it matches in any letter case (warning,
    // once per spelling and file, when the case differs); otherwise its name as written.
    // A view, not a string: compared against a few names per element, it is never copied.
    std::string_view element_name(const XMLElement* e, std::initializer_list<const char*> known);

    // The attributes of `e`, in order, with their names: asked of tinyxml2 once per element,
    // not once per name looked for.
    // Valid until it is asked for another element; do not look up another element's
    // attributes while going through it.
    const std::vector<NamedAttribute>& attribute_list(const XMLElement* e) const;

    // The value of attribute `name` in any letter case, or null.
    const char* attribute(const XMLElement* e, const char* name) const;
    // The values of three attributes (each the first written in any letter case, or null), in
    // one look at the element's attributes rather than three.
    void attributes(const XMLElement* e, const char* const (&names)[3],
                    const char* (&values)[3]) const;
    // `text` (an attribute's value) has something other than white space.
    static bool given_text(const char* text);
    bool has(const XMLElement* e, const char* name) const { return attribute(e, name); }
    // Present with a value. An empty one (time="") is read as if it were absent, so a choice
    // made on an attribute's presence (a timed or a static rotate) asks this, not has().
    bool given(const XMLElement* e, const char* name) const;
    // Reads a number into `out` when the attribute is present. Returns false (after reporting
    // an error) when it is present but not a finite number. An empty value (y="") keeps `out`,
    // with a warning.
    bool number(const XMLElement* e, const char* name, float& out);
    // number() for attribute `name` whose value (or null) is already at hand.
    bool number_text(const XMLElement* e, const char* name, const char* text, float& out);
    // x, y, z (or any other three names) with `fallback` for the ones that are absent.
    glm::vec3 vector(const XMLElement* e, glm::vec3 fallback, const char* x = "x",
                     const char* y = "y", const char* z = "z");
    // Reads a boolean: true/false, yes/no, 1/0 in any case.
    bool boolean(const XMLElement* e, const char* name, bool fallback);

    // Warns about every attribute not in `known`, suggesting the closest known name.
    void check_attributes(const XMLElement* e, std::initializer_list<const char*> known);
    // Warns that element `e` is not one of `known` inside its parent and is ignored.
    void unknown_element(const XMLElement* e, std::initializer_list<const char*> known);
    // Warns about non-blank text directly inside `parent` (such as a stray '>').
    void check_text(const XMLElement* parent);

    mutable const XMLElement* listed = nullptr; // attribute_list's element
    mutable std::vector<NamedAttribute> listed_attributes;

    // Each group's nesting depth (1: top level), beside Scene::groups, for kMaxGroupDepth; and
    // whether each count limit (ir/limits.h) has been reported, so it is reported once.
    std::vector<int> group_depth;
    bool depth_limit_reported = false, groups_limit_reported = false, models_limit_reported = false;
};

// Elements both dialects share (shared_elements.cpp; the lights in light_elements.cpp).
void read_light_list(ReaderContext& r, const XMLElement* lights, int group);
// Our colour extension: r g b (or R G B) attributes, all <= 1 read as 0..1, else as 0..255.
// Returns nothing when none of the three is present.
std::optional<glm::vec3> read_color_attributes(ReaderContext& r, const XMLElement* e);
// <group file="part.xml">: the top-level groups (and models) of another scene file, read as
// children of `group` (scene_reader.cpp).
void read_included_file(ReaderContext& r, const XMLElement* e, const char* file, int group);
// The time, align and <point> children of a Catmull-Rom <translate time=...>.
void read_curve(ReaderContext& r, const XMLElement* e, TransformOp& op);
// A <rotate>'s angle (static) or time (a spin); the axis must already be in op.vector.
// Returns false (after reporting) when the rotation is unusable.
bool read_rotation(ReaderContext& r, const XMLElement* e, TransformOp& op);
// A <translate>, <rotate> or <scale> (`name`, as element_name gave it), static or timed, with
// the axis as x y z or the 2017 statement's axisX axisY axisZ. False (after reporting) when it
// is unusable or, for an all-zero axis, read as nothing.
bool read_transform_op(ReaderContext& r, const XMLElement* e, std::string_view name,
                       TransformOp& op);
// Appends an empty group for <group> element `e` under `parent`; returns its index, or -1
// (after an error naming the bound) when it would pass kMaxGroups or kMaxGroupDepth: the
// caller then reads nothing inside it.
int add_group(ReaderContext& r, const XMLElement* e, int parent);
// True when the scene has room for one more model (kMaxModels); false after an error naming
// the bound, reported once.
bool room_for_model(ReaderContext& r, const XMLElement* e);
// Appends an empty group with no element of its own (document-order transforms, models
// written straight into <world> or <scene>) under `parent` at `line`; returns its index. Past
// a bound it still appends (an element makes at most one, so the file bounds them) and reports
// the error, once.
int add_implicit_group(ReaderContext& r, int parent, int line);
// Our extension <color R= G= B=/> directly in a group.
void read_group_color(ReaderContext& r, const XMLElement* e, Group& group);
// The 2017 statement's <model> attributes: texture, shininess and the colours in 0..1 in the
// spellings groups used (diffR/diffuseR, specR/specularR, emisR/emissR/emissiveR/emissionR,
// ambR/ambientR).
inline constexpr std::initializer_list<const char*> kModelAttributes2017 = {
    "texture",   "shininess", "diffR",     "diffG",     "diffB",     "diffuseR",  "diffuseG",
    "diffuseB",  "specR",     "specG",     "specB",     "specularR", "specularG", "specularB",
    "emisR",     "emisG",     "emisB",     "emissR",    "emissG",    "emissB",    "emissiveR",
    "emissiveG", "emissiveB", "emissionR", "emissionG", "emissionB", "ambR",      "ambG",
    "ambB",      "ambientR",  "ambientG",  "ambientB"};
// Reads those attributes of `e` into `model`; false when it has none of them.
bool read_model_attributes_2017(ReaderContext& r, const XMLElement* e, Model& model);
// A <color> or <texture> element of a model; false when `e` is neither.
bool read_model_part(ReaderContext& r, const XMLElement* e, Model& model);
// The <model>s of a <models> block, each read by the dialect's `read_model`. A <color> or
// <texture> written after a self-closed <model/> is applied to it, with a warning.
using ModelReader = void (*)(ReaderContext& r, const XMLElement* model, int group);
void read_model_list(ReaderContext& r, const XMLElement* models, int group, ModelReader read_model);
// A <model>'s file="..." or primitive="..." with its parameters, and our extensions r g b and
// lines; false after reporting when it has neither. Warns about attributes neither form knows,
// except those in `also_known`.
// The primitives a <model primitive> or <generator> may name, for messages.
inline constexpr const char* kPrimitiveList =
    "plane, box, sphere, cone, torus, cylinder, ring, disc, patch";

// <generator> inside <model> (generator_element.cpp): the model becomes the primitive it names;
// false after reporting an error.
bool read_generator(ReaderContext& r, const XMLElement* g, Model& model);

bool read_model_source(ReaderContext& r, const XMLElement* e, Model& model,
                       std::initializer_list<const char*> also_known = {});

} // namespace orrery::xml
