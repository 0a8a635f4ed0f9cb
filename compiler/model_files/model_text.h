// Shared by the text model readers (model_formats.h): meaningful lines with their numbers,
// numbers separated by spaces, tabs or commas, whole-number counts, the 0- or 1-based index
// rule, and turning what a reader gathered into a Mesh.
//
// No file access, no format detection and nothing about any one format: each reader decides what
// its lines mean. Nothing here throws on bad input; every check returns false or a message.
#pragma once

#include "ir/mesh.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "ir/limits.h"
#include <cstdint>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace orrery {

// Counts (vertices, triangles, indices) above kMaxModelCount (ir/limits.h) are refused before
// anything is allocated for them, as parse_3d refuses its own.

// What a reader assumed or computed, worth a note to the user beside its mesh ("normals
// computed, smooth within 60 degrees"); notes are joined with "; ".
// What a reader repaired in the file, worth a warning at its line (0: the whole file).
struct ReadWarning {
    int line = 0;
    std::string what;
};

struct ReadNotes {
    std::string text;
    std::vector<ReadWarning> warnings;

    void add(const std::string& note) { text += (text.empty() ? "" : "; ") + note; }
    void warn(int line, std::string what) { warnings.push_back({line, std::move(what)}); }
};

// A line with its leading and trailing blanks (spaces, tabs, CR) removed.
struct TextLine {
    std::string_view text;
    int number = 0; // 1-based
};

// Walks a text line by line ('\n' ends a line; CRLF is fine), giving only lines that are not
// blank. With `skip_hash_comments`, lines whose first character is '#' are skipped too.
struct LineReader {
    std::string_view rest;
    bool skip_hash_comments = true;
    int line = 0; // the number of the line read last

    explicit LineReader(std::string_view text, bool skip_comments = true)
        : rest(text), skip_hash_comments(skip_comments) {}

    bool next(TextLine& out);
};

// Splits a line into words at spaces, tabs and (with `commas`) commas; empty words are dropped.
// The first form reuses `words`' storage, for readers that split millions of lines.
void split_words(std::string_view line, bool commas, std::vector<std::string_view>& words);
inline std::vector<std::string_view> split_words(std::string_view line, bool commas) {
    std::vector<std::string_view> words;
    split_words(line, commas, words);
    return words;
}

// One finite number, the whole word ("1.5", "-2e3"; not "nan", "inf", "1.5x" or an overflow).
bool parse_number(std::string_view word, double& out);

// A whole number >= 0 with nothing else in the word, at most `limit`.
bool parse_whole(std::string_view word, uint64_t limit, uint64_t& out);

// Every word of the line as a finite number, separated by spaces, tabs or commas. On failure
// `bad` is the first word that is not one.
bool parse_number_line(std::string_view line, std::vector<double>& out, std::string_view& bad);

// "'text'" with at most about 60 characters, anything unprintable shown as '?'.
std::string quote_line(std::string_view text);

// Indices written by a student's generator may count from 0 or from 1. The rule: any index 0
// means 0-based; otherwise, if the largest equals the vertex count, 1-based (a 0-based file could
// not name that vertex); otherwise 0-based. Returns the amount to subtract (0 or 1).
uint32_t index_base(const std::vector<uint32_t>& indices, uint64_t vertex_count);

// `n` scaled to unit length, computed in double so that neither a huge nor a subnormal normal
// loses its direction; +Y for a zero one (readers refuse those, with their line).
glm::vec3 unit_normal(glm::vec3 n);

// The mesh from per-vertex arrays and three indices per triangle (all in range: the reader has
// checked them). `normals` empty: computed (vertex_normals.h) and a note says so; otherwise each
// is renormalised (the reader has refused zero ones). `uvs` empty: all zero and a note says so.
// With `weld`, vertices equal in position, normal and UV are stored once (for a triangle soup,
// which repeats every shared corner).
Mesh assemble_mesh(const std::vector<glm::vec3>& positions, const std::vector<glm::vec3>& normals,
                   const std::vector<glm::vec2>& uvs, std::vector<uint32_t> indices, bool weld,
                   ReadNotes& notes);

} // namespace orrery
