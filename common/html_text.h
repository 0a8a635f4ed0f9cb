// Text put into an HTML page: the web page export's title and the conformance report's cells.
//
// Does: escapes the characters HTML gives a meaning (& < > "), so that any text reads back as
// itself inside an element or a quoted attribute.
// Must not: escape for a <script> element's content (HTML has no escape there; its writers keep
// "</script" out themselves), or know anything of the pages that use it.
#pragma once

#include <string>

namespace orrery {

std::string html_escape(const std::string& text);

} // namespace orrery
