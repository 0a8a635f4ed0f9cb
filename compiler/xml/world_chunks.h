// Internal to xml/: cuts a large <world> document into pieces tinyxml2 parses one at a time.
//
// tinyxml2 builds its whole tree before we read it: about 7 times the text in fresh memory
// (140 MB for a 19 MB scene of 100,000 groups), which the kernel must zero page by page. Read
// a piece at a time, the tree of each piece reuses the memory of the one before. A piece is
// the text before the root's content (so the root and every line number are as in the file),
// newlines standing for the content read before it, a run of the root's children cut between
// two of them, and "</world>". Only plain documents are cut: anything this scan does not
// understand as tinyxml2 would (a DTD subset, a root other than <world>, a stray '<', text
// after the root) gives nothing, and the document is parsed whole. Knows nothing of the scene
// language beyond the root's name.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace orrery::xml {

struct WorldChunks {
    size_t prefix_end = 0; // text[0, prefix_end): up to and including the root's start tag
    struct Piece {
        size_t begin = 0, end = 0;  // a run of the root's content, cut between its children
        size_t newlines_before = 0; // '\n's in text[prefix_end, begin)
    };
    std::vector<Piece> pieces; // in order, tiling the root's content
    // Start tags named group... and model..., for reserving the scene's tables.
    size_t groups = 0, models = 0;
};

// Pieces of at least `piece_bytes` (or of as many bytes as there are lines before them, so
// that the newlines standing in for earlier pieces never outweigh the piece); nothing when the
// document is not a plain <world>...</world> or would be one piece.
std::optional<WorldChunks> cut_world(const std::string& text, size_t piece_bytes);

// The text tinyxml2 parses for `piece`, written into `out`.
void piece_text(const std::string& text, const WorldChunks& chunks, const WorldChunks::Piece& piece,
                std::string& out);

} // namespace orrery::xml
