#include "view/xml_elements.h"

#include <algorithm>
#include <cctype>

namespace orrery {
namespace {

bool name_char(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' ||
           c == ':' || static_cast<unsigned char>(c) >= 0x80;
}

bool space(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\n';
}

class Scanner {
  public:
    explicit Scanner(std::string_view text) : text_(text) {}

    Result<std::vector<XmlElement>> run() {
        while (advance_to('<')) {
            const Result<void> step = markup();
            if (!step) return step.error();
        }
        if (!open_.empty())
            return Error{"<" + elements_[open_.back()].name + "> is not closed",
                         elements_[open_.back()].line};
        if (elements_.empty()) return Error{"no XML element", line_};
        return std::move(elements_);
    }

  private:
    // Moves to the next `c`, counting lines; false at the end of the text.
    bool advance_to(char c) {
        while (pos_ < text_.size() && text_[pos_] != c)
            step();
        return pos_ < text_.size();
    }
    void step() {
        if (text_[pos_] == '\n') ++line_;
        ++pos_;
    }
    bool starts(std::string_view s) const { return text_.substr(pos_, s.size()) == s; }
    // Skips past `end`; false when the text ends first.
    bool skip_past(std::string_view end) {
        while (pos_ < text_.size() && !starts(end))
            step();
        if (pos_ >= text_.size()) return false;
        pos_ += end.size();
        return true;
    }
    void skip_space() {
        while (pos_ < text_.size() && space(text_[pos_]))
            step();
    }
    std::string name() {
        const size_t start = pos_;
        while (pos_ < text_.size() && name_char(text_[pos_]))
            ++pos_;
        return std::string(text_.substr(start, pos_ - start));
    }

    // At a '<': a comment, declaration, CDATA, closing tag or element.
    Result<void> markup() {
        const int line = line_;
        const auto skipped = [&](std::string_view end, const char* what) -> Result<void> {
            if (skip_past(end)) return {};
            return Error{std::string(what) + " is not closed", line};
        };
        if (starts("<!--")) return skipped("-->", "a comment");
        if (starts("<![CDATA[")) return skipped("]]>", "a CDATA section");
        if (starts("<?")) return skipped("?>", "a processing instruction");
        if (starts("<!")) return skipped(">", "a declaration");
        ++pos_;
        if (pos_ < text_.size() && text_[pos_] == '/') return closing(line);
        return element(line);
    }

    Result<void> closing(int line) {
        ++pos_;
        const std::string closed = name();
        skip_space();
        if (pos_ >= text_.size() || text_[pos_] != '>')
            return Error{"</" + closed + " is not closed with '>'", line};
        ++pos_;
        if (open_.empty()) return Error{"</" + closed + "> closes no element", line};
        const XmlElement& open = elements_[open_.back()];
        if (open.name != closed)
            return Error{"</" + closed + "> closes <" + open.name + "> of line " +
                             std::to_string(open.line),
                         line};
        open_.pop_back();
        return {};
    }

    Result<void> element(int line) {
        XmlElement e;
        e.name = name();
        e.line = line;
        if (e.name.empty()) return Error{"'<' starts no element name", line};
        if (open_.empty() && !elements_.empty())
            return Error{"<" + e.name + "> is a second root element", line};
        e.parent = open_.empty() ? -1 : open_.back();
        for (;;) {
            skip_space();
            if (pos_ >= text_.size()) return Error{"<" + e.name + "> is not closed with '>'", line};
            if (starts("/>") || text_[pos_] == '>') break;
            const Result<void> read = attribute(e);
            if (!read) return read;
        }
        const bool empty = text_[pos_] == '/';
        pos_ += empty ? 2 : 1;
        elements_.push_back(std::move(e));
        if (!empty) open_.push_back(static_cast<int>(elements_.size()) - 1);
        return {};
    }

    Result<void> attribute(XmlElement& e) {
        const int line = line_;
        std::string key = name();
        if (key.empty())
            return Error{"<" + e.name + "> has '" + std::string(1, text_[pos_]) +
                             "' where an attribute's name should be",
                         line};
        skip_space();
        if (pos_ >= text_.size() || text_[pos_] != '=')
            return Error{"<" + e.name + "> attribute '" + key + "' has no '=' and value", line};
        ++pos_;
        skip_space();
        const char quote = pos_ < text_.size() ? text_[pos_] : '\0';
        if (quote != '"' && quote != '\'')
            return Error{"<" + e.name + "> attribute '" + key + "' needs a quoted value", line};
        ++pos_;
        const size_t start = pos_;
        if (!advance_to(quote))
            return Error{"<" + e.name + "> attribute '" + key + "' has no closing quote", line};
        const bool repeated = std::any_of(e.attributes.begin(), e.attributes.end(),
                                          [&](const auto& a) { return a.first == key; });
        if (repeated) return Error{"<" + e.name + "> has attribute '" + key + "' twice", line};
        e.attributes.emplace_back(std::move(key), std::string(text_.substr(start, pos_ - start)));
        ++pos_;
        return {};
    }

    std::string_view text_;
    size_t pos_ = 0;
    int line_ = 1;
    std::vector<XmlElement> elements_;
    std::vector<int> open_; // the elements not yet closed, innermost last
};

} // namespace

Result<std::vector<XmlElement>> scan_xml_elements(std::string_view text) {
    return Scanner(text).run();
}

} // namespace orrery
