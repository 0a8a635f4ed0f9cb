#include "xml/world_chunks.h"

#include <algorithm>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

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

// The first of `a`, `b` or `c` in [p, end), or end: 16 bytes at a time. Tags are short and
// mostly attribute values, so this and not memchr (callgrind: the byte-at-a-time scan was 9%
// of the compile's instructions).
const char* find_any(const char* p, const char* end, char a, char b, char c) {
#if defined(__SSE2__)
    const __m128i va = _mm_set1_epi8(a), vb = _mm_set1_epi8(b), vc = _mm_set1_epi8(c);
    for (; end - p >= 16; p += 16) {
        const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p));
        const __m128i hit = _mm_or_si128(_mm_or_si128(_mm_cmpeq_epi8(v, va), _mm_cmpeq_epi8(v, vb)),
                                         _mm_cmpeq_epi8(v, vc));
        if (const int mask = _mm_movemask_epi8(hit)) return p + __builtin_ctz(mask);
    }
#endif
    while (p < end && *p != a && *p != b && *p != c)
        ++p;
    return p;
}

size_t count_newlines(const char* p, const char* end) {
    size_t n = 0;
#if defined(__SSE2__)
    // Byte counters, summed every 255 blocks (before they wrap): no popcount instruction is
    // needed.
    const __m128i newline = _mm_set1_epi8('\n');
    while (end - p >= 16) {
        __m128i counts = _mm_setzero_si128();
        for (int i = 0; i < 255 && end - p >= 16; ++i, p += 16) {
            const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p));
            counts = _mm_sub_epi8(counts, _mm_cmpeq_epi8(v, newline));
        }
        const __m128i sums = _mm_sad_epu8(counts, _mm_setzero_si128());
        n += static_cast<size_t>(_mm_cvtsi128_si32(sums)) +
             static_cast<size_t>(_mm_extract_epi16(sums, 4));
    }
#endif
    return n + static_cast<size_t>(std::count(p, end, '\n'));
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
    // `self_closing` for "/>"; false when the tag never ends. The quotes and '>'s of 16 bytes
    // are found at once and taken in order (callgrind: a search per quote was 6% of the
    // compile).
    bool skip_tag(bool& self_closing) {
        const char* const base = text.data();
        const char* const end = base + text.size();
        char quote = 0; // the quote of the value we are in, or 0
        const auto take = [&](const char* c) {
            if (quote) {
                if (*c == quote) quote = 0;
                return false;
            }
            if (*c != '>') {
                quote = *c;
                return false;
            }
            self_closing = c > base + at && c[-1] == '/';
            at = static_cast<size_t>(c + 1 - base);
            return true;
        };
        const char* p = base + at;
#if defined(__SSE2__)
        const __m128i dq = _mm_set1_epi8('"'), sq = _mm_set1_epi8('\''), gt = _mm_set1_epi8('>');
        for (; end - p >= 16; p += 16) {
            const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p));
            unsigned mask = static_cast<unsigned>(_mm_movemask_epi8(
                _mm_or_si128(_mm_or_si128(_mm_cmpeq_epi8(v, dq), _mm_cmpeq_epi8(v, sq)),
                             _mm_cmpeq_epi8(v, gt))));
            for (; mask; mask &= mask - 1)
                if (take(p + __builtin_ctz(mask))) return true;
        }
#endif
        for (; p < end; ++p)
            if ((*p == '"' || *p == '\'' || *p == '>') && take(p)) return true;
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
        // A DOCTYPE with an internal subset holds '>'s of its own.
        const size_t close = text.find('>', at);
        ok = close != std::string::npos &&
             std::find(text.begin() + at, text.begin() + close, '[') == text.begin() + close;
        at = close + 1;
        return true;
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
        newlines += count_newlines(text.data() + begin, text.data() + s.at);
        begin = s.at;
    };
    const char* const base = text.data();
    const char* const last = base + text.size();
    while (true) {
        const char* lt = find_any(base + s.at, last, '<', '<', '<');
        if (lt == last) return std::nullopt; // the root is never closed
        s.at = static_cast<size_t>(lt - base);
        const char second = lt + 1 < last ? lt[1] : 0;
        bool ok = true;
        if (s.skip_markup(ok)) {
            if (!ok) return std::nullopt;
            continue;
        }
        if (second == '/') {
            if (depth == 0) break; // the root's end tag
            const char* gt = find_any(lt, last, '>', '>', '>');
            if (gt == last) return std::nullopt;
            s.at = static_cast<size_t>(gt + 1 - base);
            if (--depth == 0) cut_here();
            continue;
        }
        if (!is_name_start(second)) return std::nullopt;
        if (last - lt > 6) {
            chunks.groups += std::memcmp(lt + 1, "group", 5) == 0;
            chunks.models += std::memcmp(lt + 1, "model", 5) == 0;
        }
        s.at += 1;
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
