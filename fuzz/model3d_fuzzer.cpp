// Fuzz target `model3d`: a model file's bytes through read_model_text, which detects the
// format (.3d, OBJ, triangle soup, '# Vertexes'/'# Faces', sectioned indexed text, the index
// line format, comma triples, XML model files, the binary float dumps) and reads it with that
// format's reader.
#include "fuzz_input.h"

#include "model_files/model_formats.h"

#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    (void)orrery::detect_model_format(text);
    const orrery::Result<orrery::ModelFile> result = orrery::read_model_text(text);
    if (result) {
        // Every index of a mesh that was read must name one of its vertices.
        for (uint32_t index : result->mesh.indices)
            if (index >= result->mesh.vertices.size()) __builtin_trap();
    }
    return 0;
}
