// How bytes sit inside the HTML page: base64 text, optionally of a gzip stream (the page
// decodes it with the browser's DecompressionStream("gzip")).
//
// Must not: depend on the time or the machine (a gzip header without a time stamp or name).
#pragma once

#include "result.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace orrery {

// Standard base64 (RFC 4648, with '=' padding, no line breaks).
std::string base64(const uint8_t* data, size_t size);

inline std::string base64(const std::vector<uint8_t>& bytes) {
    return base64(bytes.data(), bytes.size());
}

// `bytes` as a gzip member (RFC 1952) at zlib's best compression; an error only when zlib fails.
Result<std::vector<uint8_t>> gzip(const std::vector<uint8_t>& bytes);

} // namespace orrery
