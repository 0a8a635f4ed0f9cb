// Text read from a blob as valid UTF-8, for the outputs that require it (JSON: `orrery info
// --json`, glTF export). Blob strings are file names as the compiler met them, in whatever
// bytes the student's system wrote (an ISO-8859-1 name is not UTF-8).
//
// Does: keep well-formed UTF-8 (RFC 3629) as it is, read any other byte as Latin-1. Must not:
// fail, or depend on the locale.
#pragma once

#include <string>
#include <string_view>

namespace orrery {

std::string utf8_text(std::string_view bytes);

} // namespace orrery
