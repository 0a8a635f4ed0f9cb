#include "xml/tag_balance.h"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <vector>

namespace orrery::xml {
namespace {

struct OpenTag {
    std::string name;
    int line;
};

bool is_name_char(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' ||
           c == ':' || (static_cast<unsigned char>(c) >= 0x80);
}

// Walks the text, counting lines as it skips.
struct Scanner {
    const std::string& text;
    size_t at = 0;
    int line = 1;

    void advance_to(size_t to) {
        to = std::min(to, text.size());
        line += static_cast<int>(std::count(text.begin() + at, text.begin() + to, '\n'));
        at = to;
    }
    // Skips past `end`, or to the end of the text when it never comes.
    void skip_past(const char* end) {
        const size_t found = text.find(end, at);
        advance_to(found == std::string::npos ? text.size() : found + std::strlen(end));
    }
    std::string name() {
        const size_t begin = at;
        while (at < text.size() && is_name_char(text[at]))
            ++at;
        return text.substr(begin, at - begin);
    }
    // Skips a tag's attributes up to and including '>'; true when it ended with "/>".
    bool skip_attributes() {
        char quote = 0;
        bool self_closing = false;
        while (at < text.size()) {
            const char c = text[at];
            if (c == '\n') ++line;
            ++at;
            if (quote) {
                if (c == quote) quote = 0;
                continue;
            }
            if (c == '"' || c == '\'') quote = c;
            if (c == '>') return self_closing;
            self_closing = c == '/';
        }
        return false;
    }
};

} // namespace

TagProblem find_unbalanced_tag(const std::string& text) {
    Scanner s{text};
    std::vector<OpenTag> open;
    while (true) {
        const size_t lt = text.find('<', s.at);
        if (lt == std::string::npos) break;
        s.advance_to(lt);
        if (text.compare(s.at, 4, "<!--") == 0) {
            s.skip_past("-->");
        } else if (text.compare(s.at, 9, "<![CDATA[") == 0) {
            s.skip_past("]]>");
        } else if (text.compare(s.at, 2, "<?") == 0 || text.compare(s.at, 2, "<!") == 0) {
            s.skip_past(">");
        } else if (text.compare(s.at, 2, "</") == 0) {
            const int line = s.line;
            s.advance_to(s.at + 2);
            const std::string name = s.name();
            s.skip_attributes();
            if (open.empty())
                return {line, "</" + name + "> closes an element that was never opened"};
            if (open.back().name != name) {
                const OpenTag& top = open.back();
                return {line, "</" + name + "> closes <" + top.name + ">, opened on line " +
                                  std::to_string(top.line) + " (is </" + top.name +
                                  "> missing, or a '/>' at the end of <" + top.name + " ...>?)"};
            }
            open.pop_back();
        } else {
            const int line = s.line;
            s.advance_to(s.at + 1);
            const std::string name = s.name();
            if (name.empty()) continue; // a stray '<': tinyxml2's own message says more
            if (!s.skip_attributes()) open.push_back({name, line});
        }
    }
    if (open.empty()) return {};
    const OpenTag& top = open.back();
    return {top.line, "<" + top.name + "> opened on line " + std::to_string(top.line) +
                          " is never closed (add </" + top.name + ">, or end the tag with '/>')"};
}

} // namespace orrery::xml
