// Text drawn over the frame (help, stats, reload errors), with stb_easy_font's vector glyphs:
// no font file, no image decoding. Needs a current GL 4.5 context. The text is rebuilt only
// when it changes; drawing it is one call.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace orrery {

class TextOverlay {
  public:
    TextOverlay();
    ~TextOverlay();
    TextOverlay(const TextOverlay&) = delete;
    TextOverlay& operator=(const TextOverlay&) = delete;

    bool valid() const { return program_ != 0; }
    // Sets the text (lines separated by '\n'), top-left at pixel (x, y), scaled `scale` times.
    void set_text(const std::string& text, float x, float y, float scale);
    void draw(int viewport_width, int viewport_height);

  private:
    std::string text_;
    std::vector<uint8_t> quads_; // stb_easy_font output, 16 bytes a vertex
    std::vector<uint32_t> indices_;
    uint32_t program_ = 0, vao_ = 0, vertex_buffer_ = 0, index_buffer_ = 0;
    uint32_t capacity_ = 0; // quads the buffers hold
    uint32_t quad_count_ = 0;
    float scale_ = 1.0f, x_ = 0.0f, y_ = 0.0f;
};

} // namespace orrery
