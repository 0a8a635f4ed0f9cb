#include "xml/scene_reader.h"

#include "xml/dialects.h"

#include <fstream>
#include <regex>
#include <sstream>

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
    default:
        reason = "the XML cannot be read";
        break;
    }
    const std::string full = doc.ErrorStr() ? doc.ErrorStr() : "";
    const size_t colon = full.find(": ");
    if (colon != std::string::npos) reason += " (" + full.substr(colon + 2) + ")";
    return reason;
}

// The 2017 statement writes attributes unquoted (X=5) and with typographic quotes (”...”),
// and scenes copied from it are written that way. This quotes such values without moving
// anything to another line, so diagnostics keep their line numbers. Returns the text
// unchanged when there was nothing to mend.
std::string mend_statement_quotes(const std::string& text) {
    std::string out = text;
    for (const char* curly : {"\u201d", "\u201c", "\u2033"}) {
        for (size_t at = out.find(curly); at != std::string::npos; at = out.find(curly, at))
            out.replace(at, std::string(curly).size(), "\"");
    }
    static const std::regex bare(R"((\s[A-Za-z_][\w.-]*)\s*=\s*([^\s"'<>/=]+))");
    std::string mended;
    // Only inside tags: split on '<' and mend each tag's attribute part.
    size_t start = 0;
    while (start < out.size()) {
        const size_t open = out.find('<', start);
        if (open == std::string::npos) {
            mended += out.substr(start);
            break;
        }
        mended += out.substr(start, open - start);
        const size_t close = out.find('>', open);
        const size_t end = close == std::string::npos ? out.size() : close + 1;
        std::string tag = out.substr(open, end - open);
        if (tag.rfind("<!--", 0) != 0) tag = std::regex_replace(tag, bare, "$1=\"$2\"");
        mended += tag;
        start = end;
    }
    return mended;
}

} // namespace

Scene read_scene_text(const std::string& text, const std::string& path, Diagnostics& diagnostics) {
    Scene scene;
    scene.path = path;
    tinyxml2::XMLDocument doc;
    if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS) {
        const int line = doc.ErrorLineNum();
        const std::string reason = xml_error_reason(doc);
        const std::string mended = mend_statement_quotes(text);
        tinyxml2::XMLDocument retry;
        if (mended == text || retry.Parse(mended.data(), mended.size()) != tinyxml2::XML_SUCCESS) {
            diagnostics.error(path, line, "malformed XML: " + reason);
            return scene;
        }
        diagnostics.warning(path, line,
                            "attribute values should be in straight quotes (X=\"5\"); read as "
                            "if they were");
        doc.Parse(mended.data(), mended.size());
    }
    const tinyxml2::XMLElement* root = doc.RootElement();
    if (!root) {
        diagnostics.error(path, 0, "the file has no root element; expected <world> or <scene>");
        return scene;
    }
    xml::ReaderContext r{scene, diagnostics};
    const std::string name = root->Name();
    if (name == "world")
        xml::read_world(r, root);
    else if (name == "scene")
        xml::read_scene2017(r, root);
    else
        r.error(root, "the root element is <" + name +
                          ">; expected <world> (2021 onwards) or <scene> (2017)");
    return scene;
}

Scene read_scene_file(const std::string& path, Diagnostics& diagnostics) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        diagnostics.error(path, 0, "cannot open the scene file");
        Scene scene;
        scene.path = path;
        return scene;
    }
    std::ostringstream text;
    text << in.rdbuf();
    return read_scene_text(text.str(), path, diagnostics);
}

} // namespace orrery
