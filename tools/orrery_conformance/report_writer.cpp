// The reports: summary.json for machines, index.html for people, a table for the terminal.
#include "conformance.h"

#include "html_text.h"
#include "text/utf8_text.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

namespace orrery::conformance {
namespace {

std::string number(double value, int digits = 4) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.*f", digits, value);
    return buf;
}

const char* kind_name(TestKind kind) {
    return kind == TestKind::Lit ? "lit" : "wireframe";
}

std::string optional_number(const std::optional<LineScore>& s, double LineScore::*field,
                            const char* absent) {
    return s ? number((*s).*field, 3) : absent;
}

std::string status(const TestResult& r) {
    if (!r.compiled) return "COMPILE FAILED";
    if (!r.rendered) return "RENDER FAILED";
    if (r.reference.empty()) return "ok (no reference)";
    return "ok";
}

struct Column {
    std::string title;
    std::string (*cell)(const TestResult&);
};

const std::vector<Column>& columns() {
    static const std::vector<Column> kColumns{
        {"test", [](const TestResult& r) { return r.name; }},
        {"phase", [](const TestResult& r) { return std::to_string(r.phase); }},
        {"kind", [](const TestResult& r) { return std::string(kind_name(r.kind)); }},
        {"geometry_f1",
         [](const TestResult& r) { return optional_number(r.geometry, &LineScore::f1, "-"); }},
        {"axes_f1",
         [](const TestResult& r) { return optional_number(r.axes, &LineScore::f1, "-"); }},
        {"block_error",
         [](const TestResult& r) { return r.block ? number(r.block->error, 2) : "-"; }},
        {"block_score",
         [](const TestResult& r) { return r.block ? number(r.block->score, 3) : "-"; }},
        {"silhouette_f1",
         [](const TestResult& r) { return optional_number(r.silhouette, &LineScore::f1, "-"); }},
        {"time", [](const TestResult& r) { return r.time ? number(*r.time, 3) : "-"; }},
        {"status", status},
    };
    return kColumns;
}

using Json = nlohmann::ordered_json; // keys in the order written

// A score as the table shows it, rounded to `digits` decimals.
double rounded(double value, int digits = 4) {
    return std::strtod(number(value, digits).c_str(), nullptr);
}

void json_line_score(Json& out, const std::string& name, const std::optional<LineScore>& s) {
    out[name + "_f1"] = s ? Json(rounded(s->f1)) : Json(nullptr);
    out[name + "_precision"] = s ? Json(rounded(s->precision)) : Json(nullptr);
    out[name + "_recall"] = s ? Json(rounded(s->recall)) : Json(nullptr);
}

Json text_or_null(const std::string& text) {
    return text.empty() ? Json(nullptr) : Json(utf8_text(text));
}

Json test_json(const TestResult& r) {
    Json out;
    out["name"] = utf8_text(r.name);
    out["phase"] = r.phase;
    out["kind"] = kind_name(r.kind);
    json_line_score(out, "geometry", r.geometry);
    json_line_score(out, "axes", r.axes);
    out["block_error"] = r.block ? Json(rounded(r.block->error)) : Json(nullptr);
    out["block_black_error"] = r.block ? Json(rounded(r.block->black_error)) : Json(nullptr);
    out["block_score"] = r.block ? Json(rounded(r.block->score)) : Json(nullptr);
    json_line_score(out, "silhouette", r.silhouette);
    out["time"] = r.time ? Json(rounded(*r.time)) : Json(nullptr);
    out["compiled"] = r.compiled;
    out["rendered"] = r.rendered;
    out["xml"] = utf8_text(r.xml);
    out["reference"] = text_or_null(r.reference);
    out["reference_client_area"] =
        r.reference.empty()
            ? Json(nullptr)
            : Json::array({r.client.x, r.client.y, r.client.width, r.client.height});
    out["image"] = text_or_null(r.image);
    out["error"] = text_or_null(r.error);
    return out;
}

} // namespace

int test_phase(const std::string& xml_path) {
    namespace fs = std::filesystem;
    std::smatch m;
    const std::string stem = fs::path(xml_path).stem().string();
    static const std::regex by_name(R"(^test_(\d+)_.*)");
    if (std::regex_match(stem, m, by_name)) return std::stoi(m[1]);
    const std::string folder = fs::path(xml_path).parent_path().filename().string();
    static const std::regex by_folder(R"(.*phase_?(\d+).*)");
    if (std::regex_match(folder, m, by_folder)) return std::stoi(m[1]);
    return 0;
}

std::string summary_json(const std::vector<TestResult>& results) {
    Json tests = Json::array();
    for (const TestResult& r : results)
        tests.push_back(test_json(r));
    return Json{{"tests", std::move(tests)}}.dump(2) + "\n";
}

std::string index_html(const std::vector<TestResult>& results, const std::string& summary_png) {
    std::ostringstream out;
    out << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>Orrery conformance"
           "</title>\n<style>body{font-family:sans-serif;background:#222;color:#ddd}"
           "table{border-collapse:collapse}td,th{border:1px solid #555;padding:4px 8px;"
           "text-align:right;vertical-align:top}td:first-child{text-align:left}"
           "img{max-width:100%}.bad{color:#f66}</style></head><body>\n"
           "<h1>Orrery conformance</h1>\n<p>Each image: reference | ours | |difference| &times; 2."
           " Wireframe tests: F1 of line pixels matched within 2 px, white geometry and coloured "
           "axes apart. Lit tests: mean absolute error of 8&times;8 block averages (0&ndash;255), "
           "the score against an all-black frame (1 identical, 0 no better than black), and the "
           "silhouette F1.</p>\n<table>\n<tr>";
    for (const Column& c : columns())
        out << "<th>" << c.title << "</th>";
    out << "<th>image</th></tr>\n";
    for (const TestResult& r : results) {
        out << "<tr>";
        for (const Column& c : columns()) {
            const std::string cell = c.cell(r);
            const bool bad = &c == &columns().back() && (!r.compiled || !r.rendered);
            out << "<td" << (bad ? " class=\"bad\"" : "") << ">" << html_escape(cell);
            if (bad && !r.error.empty()) out << "<br><small>" << html_escape(r.error) << "</small>";
            out << "</td>";
        }
        out << "<td>";
        if (!r.image.empty())
            out << "<a href=\"" << html_escape(r.image) << "\"><img src=\"" << html_escape(r.image)
                << "\" width=\"780\"></a>";
        out << "</td></tr>\n";
    }
    out << "</table>\n";
    if (!summary_png.empty())
        out << "<h2>All tests</h2>\n<p><img src=\"" << html_escape(summary_png) << "\"></p>\n";
    out << "</body></html>\n";
    return out.str();
}

std::string score_table(const std::vector<TestResult>& results) {
    std::vector<std::vector<std::string>> rows;
    std::vector<std::string> header;
    for (const Column& c : columns())
        header.push_back(c.title);
    rows.push_back(header);
    for (const TestResult& r : results) {
        std::vector<std::string> row;
        for (const Column& c : columns())
            row.push_back(c.cell(r));
        rows.push_back(row);
    }
    std::vector<size_t> width(header.size(), 0);
    for (const auto& row : rows)
        for (size_t i = 0; i < row.size(); ++i)
            width[i] = std::max(width[i], row[i].size());
    std::ostringstream out;
    for (const auto& row : rows) {
        for (size_t i = 0; i < row.size(); ++i) {
            out << row[i];
            if (i + 1 < row.size()) out << std::string(width[i] - row[i].size() + 2, ' ');
        }
        out << "\n";
    }

    size_t compiled = 0, rendered = 0;
    double geometry = 0, axes = 0, block = 0, silhouette = 0;
    int wireframe_n = 0, lit_n = 0;
    for (const TestResult& r : results) {
        compiled += r.compiled;
        rendered += r.rendered;
        if (r.geometry && r.axes) {
            geometry += r.geometry->f1;
            axes += r.axes->f1;
            ++wireframe_n;
        }
        if (r.block && r.silhouette) {
            block += r.block->score;
            silhouette += r.silhouette->f1;
            ++lit_n;
        }
    }
    out << results.size() << " tests: " << compiled << " compiled, " << rendered << " rendered";
    if (wireframe_n)
        out << "; wireframe mean geometry_f1 " << number(geometry / wireframe_n, 3) << ", axes_f1 "
            << number(axes / wireframe_n, 3);
    if (lit_n)
        out << "; lit mean block_score " << number(block / lit_n, 3) << ", silhouette_f1 "
            << number(silhouette / lit_n, 3);
    out << "\n";
    return out.str();
}

} // namespace orrery::conformance
