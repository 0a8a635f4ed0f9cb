#include "xml/scene_reader.h"

#include "xml/dialects.h"
#include "xml/tag_balance.h"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <filesystem>

namespace orrery {
namespace {

// tinyxml2's ErrorStr() is "Error=XML_ERROR_X ErrorID=N (0xN) Line number=L: detail"; a
// student needs the reason in words and the detail, not the enum.
std::string xml_error_reason(const tinyxml2::XMLDocument& doc) {
    std::string reason;
    switch (doc.ErrorID()) {
    case tinyxml2::XML_ERROR_MISMATCHED_ELEMENT:
        reason = "an element is closed by the wrong end tag";
        break;
    case tinyxml2::XML_ERROR_PARSING_ELEMENT:
        reason = "an element is not closed or is badly formed";
        break;
    case tinyxml2::XML_ERROR_PARSING_ATTRIBUTE:
        reason = "an attribute is badly formed (write name=\"value\")";
        break;
    case tinyxml2::XML_ERROR_PARSING_TEXT:
        reason = "stray text cannot be read";
        break;
    case tinyxml2::XML_ERROR_PARSING_COMMENT:
        reason = "a comment is not closed with -->";
        break;
    case tinyxml2::XML_ERROR_EMPTY_DOCUMENT:
        reason = "the file is empty";
        break;
    case tinyxml2::XML_ERROR_PARSING_DECLARATION:
        reason = "the <?xml ...?> declaration is badly formed";
        break;
    case tinyxml2::XML_ERROR_PARSING_CDATA:
        reason = "a <![CDATA[ section is not closed";
        break;
    case tinyxml2::XML_ERROR_PARSING_UNKNOWN:
        reason = "unreadable markup (a '<' that starts no element?)";
        break;
    case tinyxml2::XML_ERROR_PARSING:
        reason = "the XML is not well formed (an element left open?)";
        break;
    case tinyxml2::XML_ELEMENT_DEPTH_EXCEEDED:
        reason = "elements are nested more than " + std::to_string(TINYXML2_MAX_ELEMENT_DEPTH) +
                 " deep, more than the XML reader takes (split the scene with <group "
                 "file=\"...\"/>)";
        break;
    default:
        reason = "the XML cannot be read";
        break;
    }
    const std::string full = doc.ErrorStr() ? doc.ErrorStr() : "";
    const size_t colon = full.find(": ");
    if (colon == std::string::npos) return reason;
    // "XMLElement name=model" is tinyxml2's way of naming the element: say it in the scene's.
    static const std::string kElement = "XMLElement name=";
    const std::string detail = full.substr(colon + 2);
    if (detail.rfind(kElement, 0) == 0)
        return reason + " in <" + detail.substr(kElement.size()) + ">";
    return reason + " (" + detail + ")";
}

// Puts quotes around the unquoted attribute values of one tag (X=5 -> X="5"), leaving quoted
// values as they are. A hand-written scan rather than std::regex, whose backtracking recurses
// once per character matched and overflows the stack on a long word inside a tag.
std::string quote_bare_values(const std::string& tag) {
    const auto is_space = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
    const auto ends_value = [&](char c) {
        return is_space(c) || c == '"' || c == '\'' || c == '<' || c == '>' || c == '/' || c == '=';
    };
    std::string out;
    out.reserve(tag.size() + 16);
    size_t i = 0;
    while (i < tag.size()) {
        const char c = tag[i];
        if (c == '"' || c == '\'') {
            const size_t close = tag.find(c, i + 1);
            const size_t end = close == std::string::npos ? tag.size() : close + 1;
            out.append(tag, i, end - i);
            i = end;
            continue;
        }
        out += c;
        ++i;
        if (c != '=') continue;
        while (i < tag.size() && is_space(tag[i]))
            out += tag[i++];
        size_t end = i;
        while (end < tag.size() && !ends_value(tag[end]))
            ++end;
        if (end == i) continue;
        out += '"';
        out.append(tag, i, end - i);
        out += '"';
        i = end;
    }
    return out;
}

// The 2017 statement writes attributes unquoted (X=5) and with typographic quotes (”...”),
// and scenes copied from it are written that way. This quotes such values without moving
// anything to another line, so diagnostics keep their line numbers. Returns the text
// unchanged when there was nothing to mend.
std::string mend_statement_quotes(const std::string& text) {
    // In one pass: replacing in place would move the rest of the text once per quote.
    std::string out;
    out.reserve(text.size());
    for (size_t i = 0; i < text.size(); ++i) {
        const bool curly = text.compare(i, 3, "\u201d") == 0 || text.compare(i, 3, "\u201c") == 0 ||
                           text.compare(i, 3, "\u2033") == 0;
        out += curly ? '"' : text[i];
        if (curly) i += 2;
    }
    std::string mended;
    // Only inside tags, and not in comments, declarations or CDATA: split on '<' and mend each
    // tag's attribute part.
    size_t start = 0;
    while (start < out.size()) {
        const size_t open = out.find('<', start);
        if (open == std::string::npos) {
            mended.append(out, start, std::string::npos);
            break;
        }
        mended.append(out, start, open - start);
        const size_t close = out.find('>', open);
        const size_t end = close == std::string::npos ? out.size() : close + 1;
        const std::string tag = out.substr(open, end - open);
        const bool markup = tag.size() > 1 && (tag[1] == '!' || tag[1] == '?');
        mended += markup ? tag : quote_bare_values(tag);
        start = end;
    }
    return mended;
}

// Whether tinyxml2 must translate entities (&amp; ...): only where the text has an '&'. Without
// that, it scans every name and value it hands us for one.
bool has_entities(const std::string& text) {
    return std::memchr(text.data(), '&', text.size()) != nullptr;
}

// tinyxml2's Parse, timed into `milliseconds` where it is given.
tinyxml2::XMLError timed_parse(tinyxml2::XMLDocument& doc, const char* text, size_t size,
                               double* milliseconds) {
    if (!milliseconds) return doc.Parse(text, size);
    const auto start = std::chrono::steady_clock::now();
    const tinyxml2::XMLError result = doc.Parse(text, size);
    *milliseconds +=
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return result;
}

// Parses `text` into `doc`, reading statement-style quotes with a warning. Returns false after
// reporting why the document cannot be read.
bool parse_document(const std::string& text, const std::string& path, tinyxml2::XMLDocument& doc,
                    Diagnostics& diagnostics, double* milliseconds = nullptr) {
    if (timed_parse(doc, text.data(), text.size(), milliseconds) == tinyxml2::XML_SUCCESS)
        return true;
    const tinyxml2::XMLError id = doc.ErrorID();
    const int line = doc.ErrorLineNum();
    const std::string reason = xml_error_reason(doc);
    const std::string mended = mend_statement_quotes(text);
    if (mended != text && doc.Parse(mended.data(), mended.size()) == tinyxml2::XML_SUCCESS) {
        diagnostics.warning(path, line,
                            "attribute values should be in straight quotes (X=\"5\"); read as "
                            "if they were");
        return true;
    }
    // tinyxml2 names the element it gave up in, often at the end of the file; our own scan
    // names the element that was left open and where it began.
    const bool nesting = id == tinyxml2::XML_ERROR_MISMATCHED_ELEMENT ||
                         id == tinyxml2::XML_ERROR_PARSING_ELEMENT ||
                         id == tinyxml2::XML_ERROR_PARSING;
    const xml::TagProblem problem = nesting ? xml::find_unbalanced_tag(text) : xml::TagProblem{};
    if (problem.line > 0)
        diagnostics.error(path, problem.line, "malformed XML: " + problem.message);
    else
        diagnostics.error(path, line, "malformed XML: " + reason);
    return false;
}

// Reads a parsed file's root element into the scene, under `parent` (-1: the scene itself).
void read_root(xml::ReaderContext& r, const tinyxml2::XMLElement* root, int parent) {
    const std::string_view name = r.element_name(root, {"world", "scene", "group"});
    if (name == "world") {
        r.world_dialect = true;
        xml::read_world(r, root, parent);
    } else if (name == "scene") {
        r.world_dialect = false;
        xml::read_scene2017(r, root, parent);
    } else if (name == "group" && parent >= 0) {
        // An included file that is one group: read in the including file's dialect.
        if (r.world_dialect)
            xml::read_world_group(r, root, parent);
        else
            xml::read_scene2017_group(r, root, parent);
    } else {
        r.error(root, "the root element is <" + std::string(root->Name()) +
                          ">; expected <world> (2021 onwards) or <scene> (2017)" +
                          (parent >= 0 ? " (or <group>, in an included file)" : ""));
    }
}

// Upper bounds on the <group> and <model> elements to come (<models> counts as a model), for
// reserving; a miscount only costs a reallocation. One pass that stops at each '<', not one
// search per name.
struct TagCounts {
    size_t groups = 0, models = 0;
};
TagCounts count_tags(const std::string& text) {
    TagCounts n;
    const char* p = text.data();
    const char* const end = p + text.size();
    while ((p = static_cast<const char*>(std::memchr(p, '<', static_cast<size_t>(end - p))))) {
        ++p;
        if (end - p < 5) break;
        n.groups += std::memcmp(p, "group", 5) == 0;
        n.models += std::memcmp(p, "model", 5) == 0;
    }
    return n;
}

// The chain as the user would write it: each file relative to the current directory (the
// chain holds canonical paths, so that one file reached two ways is recognised).
std::string chain_text(const std::vector<std::string>& chain, const std::string& last) {
    auto shown = [](const std::string& canonical) {
        std::error_code ec;
        const std::string relative = std::filesystem::relative(canonical, ec).string();
        return ec || relative.empty() ? canonical : relative;
    };
    std::string out;
    for (const std::string& c : chain)
        out += shown(c) + " -> ";
    return out + shown(last);
}

// Finds the file a <group file="..."> names, looked up once per folder and name as model names
// are. Null after reporting when it is not found or would be read inside itself or too deep.
const xml::ReaderContext::IncludeLookup* find_include(xml::ReaderContext& r,
                                                      const xml::XMLElement* e, const char* file) {
    auto [lookup, first_lookup] = r.include_lookups.try_emplace(folder_of(r.path()) + "\n" + file);
    const FoundFile& where = lookup->second.where;
    if (first_lookup) {
        lookup->second.where = find_file(file, r.path(), r.options.search);
        // Found past the first place: a file created in an earlier one would take its place,
        // so --watch waits for those too, as it does for models. Not found: it waits for all.
        const size_t waited = where.found() ? size_t(where.place) : where.tried.size();
        r.scene.missing_files.insert(r.scene.missing_files.end(), where.tried.begin(),
                                     where.tried.begin() + static_cast<std::ptrdiff_t>(waited));
        std::error_code ec;
        if (where.found())
            lookup->second.canonical = std::filesystem::weakly_canonical(where.path, ec).string();
    }
    const std::string& canonical = lookup->second.canonical;
    if (!where.found()) {
        r.error(e, std::string("cannot find the included scene '") + file + "' (looked for " +
                       list_tried(where) + ")");
        return nullptr;
    }
    if (std::find(r.include_chain.begin(), r.include_chain.end(), canonical) !=
        r.include_chain.end()) {
        r.error(e, "include cycle: " + chain_text(r.include_chain, canonical));
        return nullptr;
    }
    if (r.include_chain.size() >= size_t(kMaxIncludeDepth)) {
        r.error(e, "scene files nested " + std::to_string(r.include_chain.size() + 1) +
                       " deep (the scene and the files it includes) are more than the " +
                       std::to_string(kMaxIncludeDepth) + " orreryc allows");
        return nullptr;
    }
    if (first_lookup)
        report_found(r.diagnostics, r.path(), e->GetLineNum(), "included scene", file, where);
    return &lookup->second;
}

// Reads and parses an included file the first time it is named, listing it in Scene::files.
// Its problems are reported here, once; `included.file` stays -1 when it cannot be read.
void load_included(xml::ReaderContext& r, const xml::XMLElement* e, const std::string& path,
                   xml::ReaderContext::IncludedFile& included) {
    std::string text;
    uint64_t size = 0;
    const FileRead read = read_file_within(path, kMaxSceneFileBytes, text, size);
    if (read != FileRead::Ok) {
        r.error(e, read == FileRead::TooLarge
                       ? too_large_text(("the included scene " + path).c_str(), size,
                                        kMaxSceneFileBytes)
                       : "cannot read the included scene " + path);
        return;
    }
    auto doc = std::make_unique<tinyxml2::XMLDocument>(has_entities(text));
    if (!parse_document(text, path, *doc, r.diagnostics, r.options.parse_milliseconds)) return;
    if (!doc->RootElement()) {
        r.diagnostics.error(path, 0, "the included file has no root element");
        return;
    }
    included.doc = std::move(doc);
    r.scene.files.push_back(path);
    included.file = static_cast<int>(r.scene.files.size()) - 1;
}

// Reads an included file's root under `group`. Its problems are reported once, not once per
// <group file> that names it: the first reading records them, later ones drop those recorded.
// (Those of the files it includes were kept or dropped by their own reading, and any that
// differ, when a <group> root is read in another dialect, are kept.)
void read_included_root(xml::ReaderContext& r, xml::ReaderContext::IncludedFile& included,
                        const std::string& canonical, int group, bool first_read) {
    const int saved_file = r.file;
    const bool saved_dialect = r.world_dialect;
    r.file = included.file;
    r.include_chain.push_back(canonical);
    const size_t before = r.diagnostics.items.size();
    read_root(r, included.doc->RootElement(), group);
    const std::string& path = r.path();
    auto& items = r.diagnostics.items;
    if (first_read) {
        for (size_t i = before; i < items.size(); ++i)
            if (items[i].file == path) included.reported.insert(format_diagnostic(items[i]));
    } else {
        items.erase(std::remove_if(items.begin() + static_cast<std::ptrdiff_t>(before), items.end(),
                                   [&](const Diagnostic& d) {
                                       return d.file == path &&
                                              included.reported.count(format_diagnostic(d));
                                   }),
                    items.end());
    }
    r.include_chain.pop_back();
    r.file = saved_file;
    r.world_dialect = saved_dialect;
}

} // namespace

namespace xml {

void read_included_file(ReaderContext& r, const XMLElement* e, const char* file, int group) {
    if (!*file) {
        r.error(e, "<group> attribute 'file' is empty; name the scene file to include");
        return;
    }
    const ReaderContext::IncludeLookup* lookup = find_include(r, e, file);
    if (!lookup) return;
    auto [entry, first_read] = r.included.try_emplace(lookup->canonical);
    ReaderContext::IncludedFile& included = entry->second;
    if (first_read) load_included(r, e, lookup->where.path, included);
    if (included.file < 0) return; // unreadable or malformed: reported at its first use
    read_included_root(r, included, lookup->canonical, group, first_read);
}

} // namespace xml

namespace {

Scene empty_scene(const std::string& path) {
    Scene scene;
    scene.path = path;
    scene.files.push_back(path);
    return scene;
}

// Reads `text`. tinyxml2 parses a copy of it: where `release` is given (it is `text`, the
// caller's to give up), it is freed once the copy is made and nothing more needs it, so that
// the text, tinyxml2's copy and the tree many times their size are not all held while the tree
// is read.
Scene read_text(const std::string& text, std::string* release, const std::string& path,
                Diagnostics& diagnostics, const ReadOptions& options) {
    Scene scene = empty_scene(path);
    tinyxml2::XMLDocument doc(has_entities(text));
    if (!parse_document(text, path, doc, diagnostics, options.parse_milliseconds)) return scene;
    const tinyxml2::XMLElement* root = doc.RootElement();
    if (!root) {
        diagnostics.error(path, 0, "the file has no root element; expected <world> or <scene>");
        return scene;
    }
    // Room for every group and model at once: a scene of many groups otherwise moves its
    // tables many times as they grow.
    const TagCounts tags = count_tags(text);
    scene.groups.reserve(tags.groups);
    scene.models.reserve(tags.models);
    if (release) std::string().swap(*release); // `text` is gone from here on
    xml::ReaderContext r(scene, diagnostics, options);
    std::error_code ec;
    r.include_chain.push_back(std::filesystem::weakly_canonical(path, ec).string());
    read_root(r, root, -1);
    return scene;
}

} // namespace

Scene read_scene_text(const std::string& text, const std::string& path, Diagnostics& diagnostics,
                      const ReadOptions& options) {
    return read_text(text, nullptr, path, diagnostics, options);
}

Scene read_scene_file(const std::string& path, Diagnostics& diagnostics,
                      const ReadOptions& options) {
    std::string text;
    uint64_t size = 0;
    const FileRead read = read_file_within(path, kMaxSceneFileBytes, text, size);
    if (read != FileRead::Ok) {
        diagnostics.error(path, 0,
                          read == FileRead::TooLarge
                              ? too_large_text("the scene file", size, kMaxSceneFileBytes)
                              : "cannot open the scene file");
        return empty_scene(path);
    }
    return read_text(text, &text, path, diagnostics, options);
}

} // namespace orrery
