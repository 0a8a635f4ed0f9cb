#include "xml/reader_context.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cfloat>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace orrery::xml {
namespace {

size_t edit_distance(const std::string& a, const std::string& b) {
    std::vector<size_t> row(b.size() + 1);
    for (size_t j = 0; j <= b.size(); ++j)
        row[j] = j;
    for (size_t i = 1; i <= a.size(); ++i) {
        size_t diagonal = row[0];
        row[0] = i;
        for (size_t j = 1; j <= b.size(); ++j) {
            const size_t up = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
            diagonal = up;
        }
    }
    return row[b.size()];
}

std::string trimmed(const std::string& text) {
    const size_t begin = text.find_first_not_of(" \t\r\n");
    const size_t end = text.find_last_not_of(" \t\r\n");
    std::string out = text.substr(begin, end - begin + 1);
    return out.size() > 20 ? out.substr(0, 20) + "..." : out;
}

std::string suggestion(const std::string& name, std::initializer_list<const char*> known) {
    const std::string close = closest_name(name, known);
    return close.empty() ? "" : " (did you mean '" + close + "'?)";
}

} // namespace

std::string lowercase(std::string s) {
    for (char& c : s)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

std::string closest_name(const std::string& name, const std::vector<std::string>& known) {
    std::string best;
    size_t best_distance = std::string::npos;
    const std::string needle = lowercase(name);
    for (const std::string& k : known) {
        const size_t d = edit_distance(needle, lowercase(k));
        if (d < best_distance) {
            best_distance = d;
            best = k;
        }
    }
    // A third of the name may be wrong: "trnaslate" is translate, "colour" is color.
    const size_t allowed = std::max<size_t>(1, needle.size() / 3);
    return best_distance <= allowed ? best : "";
}

std::string closest_name(const std::string& name, std::initializer_list<const char*> known) {
    return closest_name(name, std::vector<std::string>(known.begin(), known.end()));
}

void ReaderContext::error(const XMLElement* e, const std::string& message) {
    diagnostics.error(path(), e->GetLineNum(), message);
}

void ReaderContext::warning(const XMLElement* e, const std::string& message) {
    diagnostics.warning(path(), e->GetLineNum(), message);
}

void ReaderContext::note(const XMLElement* e, const std::string& message) {
    diagnostics.note(path(), e->GetLineNum(), message);
}

void ReaderContext::lenient(const XMLElement* e, const std::string& message) {
    if (options.strict)
        error(e, message + " [--strict]");
    else
        warning(e, message);
}

std::string_view ReaderContext::element_name(const XMLElement* e,
                                             std::initializer_list<const char*> known) {
    const char* written = e->Name();
    for (const char* k : known) {
        // Inline: most names differ from most known ones in their first letter.
        if (!same_name(written, k)) continue;
        if (std::strcmp(written, k) == 0) return k;
        if (case_warned.insert(path() + "\n" + written).second)
            lenient(e, std::string("<") + written + "> is read as <" + k +
                           "> (the course's element names are case-sensitive)");
        return k;
    }
    return written;
}

const std::vector<NamedAttribute>& ReaderContext::attribute_list(const XMLElement* e) const {
    if (e == listed) return listed_attributes;
    listed = e;
    listed_attributes.clear();
    for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a; a = a->Next())
        listed_attributes.push_back({a->Name(), a});
    return listed_attributes;
}

const char* ReaderContext::attribute(const XMLElement* e, const char* name) const {
    for (const NamedAttribute& a : attribute_list(e))
        if (same_name(a.name, name)) return a.attribute->Value();
    return nullptr;
}

void ReaderContext::attributes(const XMLElement* e, const char* const (&names)[3],
                               const char* (&values)[3]) const {
    values[0] = values[1] = values[2] = nullptr;
    for (const NamedAttribute& a : attribute_list(e))
        for (int i = 0; i < 3; ++i)
            if (!values[i] && same_name(a.name, names[i])) {
                values[i] = a.attribute->Value();
                break;
            }
}

bool ReaderContext::given_text(const char* text) {
    if (!text) return false;
    for (; *text; ++text)
        if (*text != ' ' && *text != '\t' && *text != '\r' && *text != '\n') return true;
    return false;
}

bool ReaderContext::given(const XMLElement* e, const char* name) const {
    return given_text(attribute(e, name));
}

namespace {

// Digits, '.' and digits, with an optional '-' (12, -0.5, 3.25): `value` exactly as strtod
// rounds it. With at most 15 significant digits both the integer they form and the power of
// ten are exact doubles, and one IEEE division rounds their quotient correctly (Clinger's
// fast path). False for anything else.
bool short_decimal(const char* text, double& value) {
    static constexpr double kPowers[] = {1e0, 1e1, 1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                         1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15};
    const char* c = text;
    const bool negative = *c == '-';
    if (negative) ++c;
    int64_t digits = 0;
    int count = 0, after_point = -1;
    for (;; ++c) {
        if (*c >= '0' && *c <= '9') {
            if (++count > 15) return false;
            digits = digits * 10 + (*c - '0');
            if (after_point >= 0) ++after_point;
        } else if (*c == '.' && after_point < 0) {
            after_point = 0;
        } else {
            break;
        }
    }
    // strtod wants a digit before or after the point; the rest (an exponent, a space) is not
    // this form.
    if (*c != '\0' || count == 0) return false;
    const double magnitude =
        static_cast<double>(digits) / kPowers[after_point > 0 ? after_point : 0];
    value = negative ? -magnitude : magnitude;
    return true;
}

// The plain decimal numbers scenes are written in (-1.5, 200, 3e2), read by std::from_chars,
// which gives the same double as strtod, without its locale and multi-precision machinery
// (strtod is costly on a scene of many numbers). False for anything else (white space
// around it, '+', hexadecimal, inf, a number too large or too small): strtod reads those.
bool plain_number(const char* text, double& value) {
    if (short_decimal(text, value)) return true;
    const char* end = text + std::strlen(text);
    const std::from_chars_result read = std::from_chars(text, end, value);
    if (read.ec != std::errc() || read.ptr != end || !std::isfinite(value)) return false;
    if (std::fabs(value) >= DBL_MIN) return true;
    if (value != 0.0) return false; // subnormal: strtod says ERANGE
    // Zero: only if written as one (an underflow to zero is ERANGE for strtod).
    for (const char* c = text; c != end && *c != 'e' && *c != 'E'; ++c)
        if (*c >= '1' && *c <= '9') return false;
    return true;
}

} // namespace

bool ReaderContext::number(const XMLElement* e, const char* name, float& out) {
    return number_text(e, name, attribute(e, name), out);
}

bool ReaderContext::number_text(const XMLElement* e, const char* name, const char* text,
                                float& out) {
    if (!text) return true;
    double value = 0.0;
    if (plain_number(text, value)) {
        out = static_cast<float>(value);
        return true;
    }
    const char* first = text;
    while (*first == ' ' || *first == '\t' || *first == '\r' || *first == '\n')
        ++first;
    if (*first == '\0') {
        lenient(e, std::string("<") + e->Name() + "> attribute '" + name +
                       "' is empty; read as if it were absent");
        return !options.strict;
    }
    errno = 0;
    char* end = nullptr;
    value = std::strtod(text, &end);
    while (end && std::isspace(static_cast<unsigned char>(*end)))
        ++end;
    if (end != text && errno != ERANGE && *end == '\0' && std::isfinite(value)) {
        out = static_cast<float>(value);
        return true;
    }
    std::string hint;
    std::string dotted = text;
    std::replace(dotted.begin(), dotted.end(), ',', '.');
    char* dotted_end = nullptr;
    std::strtod(dotted.c_str(), &dotted_end);
    if (dotted != text && dotted_end && *dotted_end == '\0')
        hint = " (write '" + dotted + "': a decimal point, not a comma)";
    error(e, std::string("<") + e->Name() + "> attribute '" + name + "' must be a number, not '" +
                 text + "'" + hint);
    return false;
}

glm::vec3 ReaderContext::vector(const XMLElement* e, glm::vec3 fallback, const char* x,
                                const char* y, const char* z) {
    const char* text[3];
    attributes(e, {x, y, z}, text);
    number_text(e, x, text[0], fallback.x);
    number_text(e, y, text[1], fallback.y);
    number_text(e, z, text[2], fallback.z);
    return fallback;
}

bool is_boolean_text(const char* text) {
    const std::string value = lowercase(text);
    return value == "true" || value == "yes" || value == "1" || value == "false" || value == "no" ||
           value == "0";
}

bool ReaderContext::boolean(const XMLElement* e, const char* name, bool fallback) {
    const char* text = attribute(e, name);
    if (!text) return fallback;
    const std::string value = lowercase(text);
    if (value == "true" || value == "yes" || value == "1") return true;
    if (value == "false" || value == "no" || value == "0") return false;
    error(e, std::string("<") + e->Name() + "> attribute '" + name +
                 "' must be true or false, not '" + text + "'");
    return fallback;
}

void ReaderContext::check_attributes(const XMLElement* e,
                                     std::initializer_list<const char*> known) {
    for (const NamedAttribute& a : attribute_list(e)) {
        const bool found = std::any_of(known.begin(), known.end(),
                                       [&](const char* k) { return same_name(a.name, k); });
        if (!found)
            warning(e, std::string("unknown attribute '") + a.name + "' on <" + e->Name() +
                           "> is ignored" + suggestion(a.name, known));
    }
}

void ReaderContext::unknown_element(const XMLElement* e, std::initializer_list<const char*> known) {
    const XMLElement* parent = e->Parent() ? e->Parent()->ToElement() : nullptr;
    warning(e, std::string("unknown element <") + e->Name() + ">" +
                   (parent ? std::string(" inside <") + parent->Name() + ">" : "") + " is ignored" +
                   suggestion(e->Name(), known));
}

void ReaderContext::check_text(const XMLElement* parent) {
    for (const tinyxml2::XMLNode* n = parent->FirstChild(); n; n = n->NextSibling()) {
        const tinyxml2::XMLText* text = n->ToText();
        if (!text) continue;
        const std::string value = text->Value();
        if (value.find_first_not_of(" \t\r\n") == std::string::npos) continue;
        diagnostics.warning(path(), n->GetLineNum(),
                            "unexpected text '" + trimmed(value) + "' inside <" + parent->Name() +
                                "> is ignored");
    }
}

} // namespace orrery::xml
