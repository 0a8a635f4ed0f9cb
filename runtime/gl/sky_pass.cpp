#include "gl/sky_pass.h"

#include "gl/textures.h"

#include "gpu_contract.h"

#include <epoxy/gl.h>

namespace orrery {

SkyPass SkyPass::upload(const BlobView& blob) {
    SkyPass pass;
    if (const fb::Skybox* sky = blob.scene->skybox()) {
        pass.cube_ = upload_skybox(blob, *sky);
        pass.empty_ = gl::make_vertex_array();
    }
    return pass;
}

uint32_t SkyPass::draw(ProgramCache& programs) const {
    if (!cube_) return 0;
    glDisable(GL_CULL_FACE);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glDepthMask(GL_FALSE);
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    glUseProgram(programs.get(ShaderProgram::Sky));
    glBindTextureUnit(gpu::kSkyTextureUnit, cube_.get());
    glBindVertexArray(empty_.get());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glEnable(GL_DEPTH_TEST);
    glDepthMask(GL_TRUE);
    return 1;
}

} // namespace orrery
