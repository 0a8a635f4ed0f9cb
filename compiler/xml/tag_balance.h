// Internal to xml/: says in a student's terms why a document does not nest.
//
// tinyxml2 reports a malformed document as "XML_ERROR_PARSING_ELEMENT (XMLElement name=group)"
// at the line where it gave up, which is often the end of the file. This scans the tags
// itself, keeping a stack of the elements open and the lines they began on, and names the
// element that was left open or closed by the wrong end tag. Knows nothing of the scene
// language.
#pragma once

#include <string>

namespace orrery::xml {

struct TagProblem {
    int line = 0;        // where to point the user; 0: none found
    std::string message; // e.g. "<group> opened on line 4 is never closed"
};

TagProblem find_unbalanced_tag(const std::string& text);

} // namespace orrery::xml
