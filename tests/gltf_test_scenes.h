// The scenes the glTF export tests compile (static, animated, lit, textured) and the compiler
// call they share: gltf_export_test and gltf_compression_test export the same ones.
#pragma once

#include "blob/blob.h"
#include "compile.h"
#include "test_util.h"

#include <gtest/gtest.h>
#include <stb_image_write.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace orrery::test {

inline const std::string kTextures = std::string(ORRERY_SOURCE_DIR) + "/textures/";

inline std::string camera() {
    return "<camera><position x=\"10\" y=\"8\" z=\"12\"/><lookAt x=\"0\" y=\"0\" z=\"0\"/>"
           "<up x=\"0\" y=\"1\" z=\"0\"/><projection fov=\"60\" near=\"1\" far=\"100\"/></camera>";
}

inline const std::string kStatic = "<world>" + camera() + R"(
<group>
  <transform><translate x="1" y="2" z="3"/><rotate angle="30" x="0" y="1" z="0"/><scale x="2" y="1" z="1"/></transform>
  <models><model file="box_2_3.3d"/></models>
  <group>
    <transform><rotate angle="45" x="1" y="0" z="0"/><translate x="0" y="3" z="0"/></transform>
    <models><model file="sphere_1_10_8.3d"/><model file="cone_1_2_8_3.3d"/></models>
  </group>
</group>
<group> <!-- a shear: scale, then rotate, in one group -->
  <transform><scale x="3" y="1" z="0.5"/><rotate angle="40" x="0" y="0" z="1"/><translate x="2" y="0" z="0"/></transform>
  <models><model file="box_1_2.3d"/></models>
  <group><transform><rotate angle="-25" x="1" y="0" z="0"/><scale x="1" y="-2" z="1"/></transform><models><model file="box_1_2.3d"/></models></group>
</group>
<group><transform><scale x="0" y="1" z="1"/></transform>
  <group><transform><translate x="4" y="0" z="0"/></transform><models><model file="plane_2_2.3d"/></models></group>
</group>
</world>)";

inline const std::string kAnimated = "<world>" + camera() + R"(
<group>
  <transform><rotate time="8" x="0" y="1" z="0"/><translate x="5" y="0" z="0"/></transform>
  <models><model file="sphere_1_8_6.3d"/></models>
  <group>
    <transform><rotate time="3" x="1" y="1" z="0"/><translate x="1.5" y="0" z="0"/><scale x="0.5" y="0.5" z="0.5"/></transform>
    <models><model file="sphere_1_8_6.3d"/></models>
  </group>
</group>
<group>
  <transform>
    <translate time="4" align="true">
      <point x="6" y="0" z="0"/><point x="0" y="2" z="-6"/><point x="-6" y="0" z="0"/><point x="0" y="-1" z="6"/>
    </translate>
    <scale x="1" y="2" z="1"/>
  </transform>
  <models><model file="box_1_2.3d"/></models>
  <group><transform><translate x="1" y="0.5" z="0"/></transform><models><model file="sphere_0.5_6_6.3d"/></models></group>
</group>
<group> <!-- a sheared Matrix op between a spin and a curve -->
  <transform><rotate time="5" x="0" y="1" z="0"/><scale x="1" y="3" z="1"/><rotate angle="40" x="0" y="0" z="1"/>
    <translate time="2"><point x="1" y="0" z="0"/><point x="0" y="0" z="-1"/><point x="-1" y="0" z="0"/><point x="0" y="0" z="1"/></translate>
  </transform>
  <models><model file="box_1_2.3d"/></models>
</group>
<group>
  <transform>
    <translate time="6"><point x="3" y="0" z="0"/><point x="0" y="0" z="-3"/><point x="-3" y="0" z="0"/><point x="0" y="0" z="3"/><point x="1" y="3" z="1"/></translate>
  </transform>
  <models><model file="cone_1_2_6_2.3d"/></models>
</group>
</world>)";

inline const std::string kLit = "<world>" + camera() + R"(
<lights>
  <light type="point" posX="0" posY="5" posZ="0"/>
  <light type="directional" dirX="1" dirY="1" dirZ="0"/>
  <light type="spotlight" posX="0" posY="10" posZ="0" dirX="0" dirY="-1" dirZ="0" cutoff="25"/>
</lights>
<group>
  <models><model file="sphere_2_16_12.3d"><color><diffuse R="51" G="102" B="153"/><specular R="255" G="255" B="255"/><emissive R="10" G="0" B="700"/><shininess value="64"/></color></model></models>
  <group><transform><rotate time="5" x="0" y="1" z="0"/><translate x="4" y="0" z="0"/></transform>
    <lights><light type="spotlight" posX="0" posY="1" posZ="0" dirX="1" dirY="-1" dirZ="0" cutoff="30"/></lights>
    <models><model file="box_1_2.3d"/></models></group>
</group>
</world>)";

inline const std::string kTextured = "<world>" + camera() + R"(
<lights><light type="directional" dirX="0" dirY="1" dirZ="1"/></lights>
<group>
  <models>
    <model file="sphere_2_24_16.3d"><texture file=")" +
                                     kTextures + R"(earth.png"/></model>
    <model file="plane_6_2.3d"><texture file=")" +
                                     kTextures + R"(ring.png"/></model>
    <model file="box_1_2.3d"><texture file="gltf_alpha.png"/></model>
  </models>
</group>
</world>)";

inline const std::string kEmpty = "<world>" + camera() + "</world>";

// A camera looking down its own up vector.
inline const std::string kCameraDown =
    "<world><camera><position x=\"0\" y=\"10\" z=\"0\"/><lookAt x=\"0\" y=\"0\" z=\"0\"/>"
    "<up x=\"0\" y=\"1\" z=\"0\"/></camera>"
    "<group><models><model file=\"box_1_2.3d\"/></models></group></world>";

// A 48x20 RGBA image whose alpha varies (BC3 when compressed), beside the test scenes.
inline void write_alpha_png() {
    std::vector<uint8_t> rgba(48 * 20 * 4);
    for (size_t i = 0; i < rgba.size(); ++i)
        rgba[i] = uint8_t((i * 37 + i / 192 * 11) & 0xFF);
    stbi_write_png(tmp_path("gltf_alpha.png").c_str(), 48, 20, 4, rgba.data(), 48 * 4);
}

// The blob of scene `xml`, compiled beside the other test files as gltf_NAME.orb.
inline std::optional<Blob> compile_blob(const std::string& name, const std::string& xml,
                                        const CompileOptions& options = {}) {
    const std::string scene_path = tmp_path("gltf_" + name + ".xml");
    const std::string blob_path = tmp_path("gltf_" + name + ".orb");
    test::write_text(scene_path, xml);
    write_alpha_png();
    Diagnostics diagnostics;
    CompileResult compiled = compile_scene(scene_path, diagnostics, options);
    if (diagnostics.has_errors() || compiled.blob.empty()) {
        ADD_FAILURE() << name << " does not compile:\n" << diagnostics.to_string();
        return std::nullopt;
    }
    test::write_text(blob_path, std::string(compiled.blob.begin(), compiled.blob.end()));
    Result<Blob> blob = load_blob(blob_path);
    if (!blob) {
        ADD_FAILURE() << name << ": " << blob.error().what;
        return std::nullopt;
    }
    return std::move(*blob);
}

// The course's phase 3 and 4 test scenes (curves, timed rotations, lights, textures), sorted;
// none when the course material is not beside the checkout.
inline std::vector<std::filesystem::path> course_phase_3_and_4_scenes() {
    namespace fs = std::filesystem;
    const fs::path root = fs::path(ORRERY_SHARED_DIR) / "uminho" / "2022-23";
    std::vector<fs::path> scenes;
    if (!fs::exists(root / "test_files_phase_3")) return scenes;
    for (const char* phase : {"test_files_phase_3", "test_files_phase_4"})
        for (const auto& entry : fs::directory_iterator(root / phase))
            if (entry.path().extension() == ".xml") scenes.push_back(entry.path());
    std::sort(scenes.begin(), scenes.end());
    return scenes;
}

// Calls visit(view) for every blob of the blob fuzzer's corpus and regressions that verifies,
// each copied to 64-byte-aligned memory as a mapping would hold it; returns how many verified.
template <typename Visit> int for_each_fuzz_blob(Visit visit) {
    namespace fs = std::filesystem;
    const fs::path root = fs::path(ORRERY_SOURCE_DIR) / "tests" / "fuzz";
    int verified = 0;
    for (const char* dir : {"corpus/blob", "regressions/blob"}) {
        if (!fs::exists(root / dir)) continue;
        for (const auto& entry : fs::directory_iterator(root / dir)) {
            SCOPED_TRACE(entry.path().string());
            const std::string bytes = test::read_text(entry.path().string());
            test::AlignedBytes copy(bytes.data(), bytes.size());
            const Result<BlobView> view = view_blob(copy.data(), copy.size());
            if (!view) continue;
            ++verified;
            visit(*view);
        }
    }
    return verified;
}

} // namespace orrery::test
