#include "gl/textures.h"

#include <epoxy/gl.h>

namespace orrery {
namespace {

// GL's internal format for a blob's texture format. BC1 is uploaded as RGB DXT1: the
// compiler writes it only for opaque chains, so no block means "transparent black".
GLenum internal_format(fb::TextureFormat format) {
    switch (format) {
    case fb::TextureFormat::BC1:
        return GL_COMPRESSED_RGB_S3TC_DXT1_EXT;
    case fb::TextureFormat::BC3:
        return GL_COMPRESSED_RGBA_S3TC_DXT5_EXT;
    case fb::TextureFormat::RGBA8:
        break;
    }
    return GL_RGBA8;
}

// One level (of a cube map: one face of it, `layer`), straight from the mapping: RGBA8 texels
// or S3TC blocks of the byte size the verifier checked.
void upload_level(GLuint texture, bool cube, GLint layer, GLint level, fb::TextureFormat format,
                  const fb::TextureLevel& l, const uint8_t* texels) {
    const GLsizei w = static_cast<GLsizei>(l.width()), h = static_cast<GLsizei>(l.height());
    const uint8_t* data = texels + l.offset();
    if (format == fb::TextureFormat::RGBA8) {
        if (cube)
            glTextureSubImage3D(texture, level, 0, 0, layer, w, h, 1, GL_RGBA, GL_UNSIGNED_BYTE,
                                data);
        else
            glTextureSubImage2D(texture, level, 0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, data);
        return;
    }
    const GLenum gl_format = internal_format(format);
    const GLsizei bytes = static_cast<GLsizei>(l.size());
    if (cube)
        glCompressedTextureSubImage3D(texture, level, 0, 0, layer, w, h, 1, gl_format, bytes, data);
    else
        glCompressedTextureSubImage2D(texture, level, 0, 0, w, h, gl_format, bytes, data);
}

} // namespace

// Verified: six square faces of one size and format, complete chains, inside the texel
// section.
gl::Texture upload_skybox(const BlobView& blob, const fb::Skybox& sky) {
    gl::Texture texture = gl::make_texture(GL_TEXTURE_CUBE_MAP);
    const GLuint name = texture.get();
    const GLsizei size = static_cast<GLsizei>(sky.face_size());
    glTextureStorage2D(name, static_cast<GLsizei>(sky.level_count()), internal_format(sky.format()),
                       size, size);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (uint32_t face = 0; face < 6; ++face) {
        for (uint32_t k = 0; k < sky.level_count(); ++k) {
            const fb::TextureLevel& l = *sky.levels()->Get(face * sky.level_count() + k);
            // With direct state access a cube map's faces are the layers (z) of its levels.
            upload_level(name, true, static_cast<GLint>(face), static_cast<GLint>(k), sky.format(),
                         l, blob.texels.data);
        }
    }
    glTextureParameteri(name, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTextureParameteri(name, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(name, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(name, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTextureParameteri(name, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
    return texture;
}

gl::Texture upload_texture(const BlobView& blob, const fb::Texture& t) {
    const fb::Scene& scene = *blob.scene;
    const fb::TextureLevel& base = *scene.texture_levels()->Get(t.first_level());
    gl::Texture texture = gl::make_texture(GL_TEXTURE_2D);
    const GLuint name = texture.get();
    glTextureStorage2D(name, static_cast<GLsizei>(t.level_count()), internal_format(t.format()),
                       static_cast<GLsizei>(base.width()), static_cast<GLsizei>(base.height()));
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (uint32_t k = 0; k < t.level_count(); ++k)
        upload_level(name, false, 0, static_cast<GLint>(k), t.format(),
                     *scene.texture_levels()->Get(t.first_level() + k), blob.texels.data);
    glTextureParameteri(name, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTextureParameteri(name, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(name, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTextureParameteri(name, GL_TEXTURE_WRAP_T, GL_REPEAT);
    return texture;
}

bool uses_s3tc(const fb::Scene& scene) {
    for (const fb::Texture* t : *scene.textures())
        if (t->format() != fb::TextureFormat::RGBA8) return true;
    return scene.skybox() && scene.skybox()->format() != fb::TextureFormat::RGBA8;
}

} // namespace orrery
