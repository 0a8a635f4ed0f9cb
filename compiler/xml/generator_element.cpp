// <generator> inside <model>: the course's generator command line read as a model source.
#include "tessellate/primitives.h"
#include "xml/reader_context.h"

#include <algorithm>
#include <sstream>

namespace orrery::xml {
namespace {

// The words of `text` split at white space.
std::vector<std::string> words_of(const char* text) {
    std::vector<std::string> words;
    std::istringstream in(text ? text : "");
    for (std::string w; in >> w;)
        words.push_back(w);
    return words;
}

} // namespace

// <generator> inside <model>: the generator's command line less its output file, as text
// (<generator>sphere 1 10 10</generator>), or type= with the parameters as text or by name
// (<generator type="sphere" radius="1" slices="10" stacks="10"/>). The model is then the
// primitive it names, tessellated as the generator would write it.
bool read_generator(ReaderContext& r, const XMLElement* g, Model& model) {
    std::vector<std::string> words = words_of(g->GetText());
    if (const char* type = r.attribute(g, "type"); type && *type) {
        model.primitive = lowercase(type);
    } else if (!words.empty()) {
        model.primitive = lowercase(words.front());
        words.erase(words.begin());
    } else {
        r.error(g, "<generator> needs a primitive: type=\"sphere\" or its command line as "
                   "text, e.g. <generator>sphere 1 10 10</generator>");
        return false;
    }
    const std::vector<std::string> names = primitive_parameters(model.primitive);
    if (names.empty()) {
        r.error(g,
                "<generator> primitive '" + model.primitive + "' is not one of: " + kPrimitiveList);
        return false;
    }
    if (!words.empty() && words.size() != names.size()) {
        std::string usage;
        for (const std::string& n : names)
            usage += " " + n;
        r.error(g, "<generator> takes " + model.primitive + usage + " (" +
                       std::to_string(names.size()) + " parameters), not " +
                       std::to_string(words.size()));
        return false;
    }
    for (size_t i = 0; i < words.size(); ++i)
        model.params.emplace_back(names[i], words[i]);
    for (const tinyxml2::XMLAttribute* a = g->FirstAttribute(); a; a = a->Next()) {
        const std::string name = lowercase(a->Name());
        if (name == "type") continue;
        if (std::find(names.begin(), names.end(), name) != names.end() && words.empty()) {
            model.params.emplace_back(name, a->Value());
            continue;
        }
        r.warning(g,
                  std::string("unknown attribute '") + a->Name() + "' on <generator> is ignored");
    }
    return true;
}

} // namespace orrery::xml
