// XML model files: <model type="4" size="N"> (type the GL primitive, 4 = GL_TRIANGLES; size the
// number of vertices), N <point x y z/> children, then optional <normals> and <texture> lists
// (either may be empty or absent) lining up with the points by order. Not indexed: every three
// points are a triangle. Parsed with tinyxml2, which gives each element's line.
#include "model_files/model_readers.h"

#include <tinyxml2.h>

namespace orrery {
namespace {

constexpr int kGlTriangles = 4;

constexpr const char* kXyz[] = {"x", "y", "z"};

// Reads the first `count` of x, y, z of every <point> child of `parent` into `out`. In the
// <model> itself (`in_model`), its <normals> and <texture> lists are passed over; in
// <normals>, a zero one is refused at its line.
Result<void> read_points(const tinyxml2::XMLElement* parent, int count, bool in_model,
                         std::vector<double>& out) {
    const bool normals = std::string_view(parent->Name()) == "normals";
    const char* const* names = kXyz;
    for (const tinyxml2::XMLElement* p = parent->FirstChildElement(); p;
         p = p->NextSiblingElement()) {
        if (std::string_view(p->Name()) != "point") {
            const std::string_view name = p->Name();
            if (in_model && (name == "normals" || name == "texture")) continue;
            return Error{"<" + std::string(name) + "> inside <" + parent->Name() +
                             ">: only <point> elements belong there",
                         p->GetLineNum()};
        }
        for (int k = 0; k < count; ++k) {
            const char* text = p->Attribute(names[k]);
            double value = 0.0;
            if (!text || !parse_number(text, value))
                return Error{std::string("a <point> needs ") + names[k] + "=, a finite number" +
                                 (text ? std::string(", not '") + text + "'" : ""),
                             p->GetLineNum()};
            out.push_back(value);
        }
        if (out.size() > kMaxModelCount * 3)
            return Error{"more than the " + std::to_string(kMaxModelCount) +
                             " points orreryc allows",
                         p->GetLineNum()};
        const double* last = &out[out.size() - count];
        if (normals && last[0] == 0.0 && last[1] == 0.0 && last[2] == 0.0)
            return Error{"a normal is zero", p->GetLineNum()};
    }
    return {};
}

// The <model> element's type and size, checked.
Result<uint64_t> read_header(const tinyxml2::XMLElement* model) {
    const char* type = model->Attribute("type");
    if (type && std::string_view(type) != std::to_string(kGlTriangles))
        return Error{std::string("type=\"") + type +
                         "\" is not 4 (GL_TRIANGLES), the only primitive orreryc reads",
                     model->GetLineNum()};
    uint64_t size = UINT64_MAX;
    const char* text = model->Attribute("size");
    if (text && !parse_whole(text, kMaxModelCount, size))
        return Error{std::string("size=\"") + text + "\" is not a number of points up to " +
                         std::to_string(kMaxModelCount),
                     model->GetLineNum()};
    return size;
}

} // namespace

Result<Mesh> read_xml_model(const std::string& text, ReadNotes& notes) {
    tinyxml2::XMLDocument doc;
    if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS) {
        // An element left open is what a file cut short (or a generator that never closed
        // <model>) gives; tinyxml2 reports it at the element's line.
        const bool open = doc.ErrorID() == tinyxml2::XML_ERROR_PARSING ||
                          doc.ErrorID() == tinyxml2::XML_ERROR_PARSING_ELEMENT ||
                          doc.ErrorID() == tinyxml2::XML_ERROR_MISMATCHED_ELEMENT;
        return Error{std::string("the XML is not well formed") +
                         (open ? ": an element is not closed, or closed by the wrong tag (cut "
                                 "short?)"
                               : "") +
                         " (tinyxml2: " + doc.ErrorName() + ")",
                     doc.ErrorLineNum()};
    }
    const tinyxml2::XMLElement* model = doc.RootElement();
    if (!model || std::string_view(model->Name()) != "model")
        return Error{"the root element is not <model>", model ? model->GetLineNum() : 0};
    Result<uint64_t> size = read_header(model);
    if (!size) return size.error();

    std::vector<double> numbers[3];
    if (Result<void> r = read_points(model, 3, true, numbers[0]); !r) return r.error();
    const size_t vertex_count = numbers[0].size() / 3;
    if (*size != UINT64_MAX && *size != vertex_count)
        return Error{"size=\"" + std::to_string(*size) + "\" but " + std::to_string(vertex_count) +
                         " <point> elements follow",
                     model->GetLineNum()};
    if (vertex_count == 0)
        return Error{"no <point> elements: nothing to draw", model->GetLineNum()};
    if (vertex_count % 3 != 0)
        return Error{std::to_string(vertex_count) +
                         " points do not make whole triangles (three each)",
                     model->GetLineNum()};
    const char* lists[] = {"normals", "texture"};
    for (int l = 0; l < 2; ++l) {
        const tinyxml2::XMLElement* list = model->FirstChildElement(lists[l]);
        if (!list) continue;
        if (Result<void> r = read_points(list, l == 0 ? 3 : 2, false, numbers[l + 1]); !r)
            return r.error();
        const size_t items = numbers[l + 1].size() / (l == 0 ? 3 : 2);
        if (items != 0 && items != vertex_count)
            return Error{"<" + std::string(lists[l]) + "> has " + std::to_string(items) +
                             " points for " + std::to_string(vertex_count) +
                             ": there must be one each (or none)",
                         list->GetLineNum()};
    }

    std::vector<glm::vec3> positions(vertex_count), normals(numbers[1].size() / 3);
    std::vector<glm::vec2> uvs(numbers[2].size() / 2);
    for (size_t i = 0; i < vertex_count; ++i)
        positions[i] = glm::vec3(numbers[0][3 * i], numbers[0][3 * i + 1], numbers[0][3 * i + 2]);
    for (size_t i = 0; i < normals.size(); ++i)
        normals[i] = glm::vec3(numbers[1][3 * i], numbers[1][3 * i + 1], numbers[1][3 * i + 2]);
    for (size_t i = 0; i < uvs.size(); ++i)
        uvs[i] = glm::vec2(numbers[2][2 * i], numbers[2][2 * i + 1]);
    std::vector<uint32_t> indices(vertex_count);
    for (uint32_t i = 0; i < vertex_count; ++i)
        indices[i] = i;
    return assemble_mesh(positions, normals, uvs, std::move(indices), true, notes);
}

} // namespace orrery
