// Fuzz target `course_name`: a model file name through parse_course_model_name, the course
// convention (sphere_1_10_10.3d, cone_1_2_4_3.3d, bezier_10.3d, teapot_10.3d).
#include "fuzz_input.h"

#include "resolve/model_resolver.h"

#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string name(reinterpret_cast<const char*>(data), size);
    // Written in a scene in a folder that does not exist, with no -I: bezier_N.3d and
    // teapot_N.3d look for .patch files there, above it and in the current directory.
    const std::string referencing = "/nonexistent-orrery-fuzz/scene.xml";
    (void)orrery::parse_course_model_name(name, referencing, orrery::SearchPaths{});
    return 0;
}
