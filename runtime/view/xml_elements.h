// A small XML scanner: a document's elements with their attributes and lines, for the few
// elements the runtime reads from text (`orrery render --camera`'s <camera>).
//
// The runtime links no XML library (ctest runtime_links_no_compiler_code): this reads
// well-formed XML's elements, attributes in single or double quotes, comments, processing
// instructions, a DOCTYPE and CDATA, and checks that tags nest. It keeps attribute values as
// written (entities are not expanded: every value it is used for is a number) and ignores text.
//
// Must not: read files or know any element's meaning.
#pragma once

#include "result.h"

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace orrery {

struct XmlElement {
    std::string name;
    std::vector<std::pair<std::string, std::string>> attributes; // in document order
    int line = 0;
    int parent = -1; // index in the list; -1 for the root
};

// Every element of `text` in document order (parents before their children), or the first
// thing that is not well formed, with its line.
Result<std::vector<XmlElement>> scan_xml_elements(std::string_view text);

} // namespace orrery
