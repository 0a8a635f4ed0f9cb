// GL object handles: one move-only type per kind of GL object the runtime makes, whose
// destructor deletes its name, so that whatever holds them needs no destructor of its own.
//
// A handle must be destroyed (or reset) while the context that made its name is current: the
// owner of the handles is destroyed before the context. A moved-from handle holds 0, which GL
// ignores, so moves are safe in any order. Must not create objects by itself (the make_*
// functions do, under the caller's current context) or include GL headers here.
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>

namespace orrery::gl {

template <typename Kind> class Handle {
  public:
    Handle() = default;
    explicit Handle(uint32_t name) : name_(name) {}
    Handle(Handle&& other) noexcept : name_(std::exchange(other.name_, 0)) {}
    Handle& operator=(Handle&& other) noexcept {
        if (this != &other) {
            reset();
            name_ = std::exchange(other.name_, 0);
        }
        return *this;
    }
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    ~Handle() { reset(); }

    uint32_t get() const { return name_; }
    explicit operator bool() const { return name_ != 0; }
    void reset() {
        if (name_) Kind::destroy(name_);
        name_ = 0;
    }

  private:
    uint32_t name_ = 0;
};

// Each kind's delete call, in gl_handles.cpp.
struct BufferKind {
    static void destroy(uint32_t name);
};
struct VertexArrayKind {
    static void destroy(uint32_t name);
};
struct TextureKind {
    static void destroy(uint32_t name);
};
struct ShaderKind {
    static void destroy(uint32_t name);
};
struct ProgramKind {
    static void destroy(uint32_t name);
};
struct FramebufferKind {
    static void destroy(uint32_t name);
};
struct RenderbufferKind {
    static void destroy(uint32_t name);
};
struct QueryKind {
    static void destroy(uint32_t name);
};

using Buffer = Handle<BufferKind>;
using VertexArray = Handle<VertexArrayKind>;
using Texture = Handle<TextureKind>;
using Shader = Handle<ShaderKind>;
using Program = Handle<ProgramKind>;
using Framebuffer = Handle<FramebufferKind>;
using Renderbuffer = Handle<RenderbufferKind>;
using Query = Handle<QueryKind>;

// Buffer storage of `size` bytes from `data` (zeros when null) with `flags` (glBufferStorage's).
// GL refuses zero-sized storage, so an empty array still gets a valid (unused) buffer.
Buffer make_buffer(const void* data, size_t size, uint32_t flags = 0);
VertexArray make_vertex_array();
// `target` is GL_TEXTURE_2D, GL_TEXTURE_CUBE_MAP, ...
Texture make_texture(uint32_t target);
Framebuffer make_framebuffer();
Renderbuffer make_renderbuffer();
// A query name for glBeginQuery (its target is given there).
Query make_query();

} // namespace orrery::gl
