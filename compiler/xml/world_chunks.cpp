#include "xml/world_chunks.h"

#include <algorithm>
#include <cstring>

namespace orrery::xml {
namespace {

constexpr char kRoot[] = "world";
constexpr size_t kRootLength = sizeof(kRoot) - 1;
// A prefix this long (a comment as big as a scene) is copied into every piece: parse whole.
constexpr size_t kMaxPrefix = 64 << 10;

bool is_space(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\n';
}

// tinyxml2's XMLUtil::IsNameStartChar.
bool is_name_start(char c) {
    const unsigned char u = static_cast<unsigned char>(c);
    return u >= 0x80 || (u >= 'a' && u <= 'z') || (u >= 'A' && u <= 'Z') || c == '_' || c == ':';
}

struct Scan {
    const std::string& text;
    size_t at = 0;

    bool starts(const char* s) const { return text.compare(at, std::strlen(s), s) == 0; }
    // Moves past `end`; false when it never comes.
    bool skip_past(const char* end) {
        const size_t found = text.find(end, at);
        if (found == std::string::npos) return false;
        at = found + std::strlen(end);
        return true;
    }
    // From just after a start tag's '<': past its '>', quoted values skipped. Sets
    // `self_closing` for "/>"; false when the tag never ends.
    bool skip_tag(bool& self_closing) {
        char before = 0;
        while (at < text.size()) {
            const char c = text[at++];
            if (c == '"' || c == '\'') {
                const size_t close = text.find(c, at);
                if (close == std::string::npos) return false;
                at = close + 1;
                before = c;
                continue;
            }
            if (c == '>') {
                self_closing = before == '/';
                return true;
            }
            before = c;
        }
        return false;
    }
    // Comments, CDATA, declarations, processing instructions: true when one was skipped (or
    // `ok` false when it never ends).
    bool skip_markup(bool& ok) {
        ok = true;
        const char second = at + 1 < text.size() ? text[at + 1] : 0;
        if (second != '!' && second != '?') return false; // most tags: no string compared
        if (starts("<!--")) return (ok = skip_past("-->")), true;
        if (starts("<![CDATA[")) return (ok = skip_past("]]>")), true;
        if (starts("<?")) return (ok = skip_past("?>")), true;
        if (starts("<!")) {
            // A DOCTYPE with an internal subset holds '>'s of its own.
            const size_t close = text.find('>', at);
            ok = close != std::string::npos &&
                 std::find(text.begin() + at, text.begin() + close, '[') == text.begin() + close;
            at = close + 1;
            return true;
        }
        return false;
    }
};

} // namespace

std::optional<WorldChunks> cut_world(const std::string& text, size_t piece_bytes) {
    Scan s{text};
    if (s.starts("\xEF\xBB\xBF")) s.at = 3;
    // The prolog, then <world ...>.
    while (true) {
        while (s.at < text.size() && is_space(text[s.at]))
            ++s.at;
        if (s.at >= text.size() || text[s.at] != '<') return std::nullopt;
        bool ok = true;
        if (s.skip_markup(ok)) {
            if (!ok) return std::nullopt;
            continue;
        }
        break;
    }
    if (text.compare(s.at + 1, kRootLength, kRoot) != 0) return std::nullopt;
    s.at += 1 + kRootLength;
    if (s.at >= text.size() || !(is_space(text[s.at]) || text[s.at] == '>')) return std::nullopt;
    bool self_closing = false;
    if (!s.skip_tag(self_closing) || self_closing) return std::nullopt;
    WorldChunks chunks;
    chunks.prefix_end = s.at;
    if (chunks.prefix_end > kMaxPrefix) return std::nullopt;

    size_t begin = s.at, newlines = 0, depth = 0;
    const auto cut_here = [&] {
        const size_t wanted = std::max(piece_bytes, newlines);
        if (s.at - begin < wanted) return;
        chunks.pieces.push_back({begin, s.at, newlines});
        newlines +=
            static_cast<size_t>(std::count(text.begin() + begin, text.begin() + s.at, '\n'));
        begin = s.at;
    };
    while (true) {
        const size_t lt = text.find('<', s.at);
        if (lt == std::string::npos) return std::nullopt; // the root is never closed
        s.at = lt;
        bool ok = true;
        if (s.skip_markup(ok)) {
            if (!ok) return std::nullopt;
            continue;
        }
        if (s.at + 1 < text.size() && text[s.at + 1] == '/') {
            if (depth == 0) break; // the root's end tag
            if (!s.skip_past(">")) return std::nullopt;
            if (--depth == 0) cut_here();
            continue;
        }
        ++s.at;
        if (s.at >= text.size() || !is_name_start(text[s.at])) return std::nullopt;
        if (!s.skip_tag(self_closing)) return std::nullopt;
        if (!self_closing)
            ++depth;
        else if (depth == 0)
            cut_here();
    }
    // </world>, optionally spaced, then nothing but white space.
    const size_t end = s.at;
    s.at += 2;
    if (text.compare(s.at, kRootLength, kRoot) != 0) return std::nullopt;
    s.at += kRootLength;
    while (s.at < text.size() && is_space(text[s.at]))
        ++s.at;
    if (s.at >= text.size() || text[s.at] != '>') return std::nullopt;
    for (++s.at; s.at < text.size(); ++s.at)
        if (!is_space(text[s.at])) return std::nullopt;
    if (end > begin || chunks.pieces.empty()) chunks.pieces.push_back({begin, end, newlines});
    if (chunks.pieces.size() < 2) return std::nullopt;
    return chunks;
}

void piece_text(const std::string& text, const WorldChunks& chunks, const WorldChunks::Piece& piece,
                std::string& out) {
    out.assign(text, 0, chunks.prefix_end);
    out.append(piece.newlines_before, '\n');
    out.append(text, piece.begin, piece.end - piece.begin);
    out.append("</world>");
}

} // namespace orrery::xml
