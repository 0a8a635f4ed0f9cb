#include "tessellate/face_grid.h"

namespace orrery {

uint32_t* face_grid_indices(const FaceGrid& face, int divisions, uint32_t base, uint32_t* out) {
    // Cell corners a (i, j), b (i+1, j), c (i+1, j+1), d (i, j+1), counter-clockwise from
    // outside. The course's reference images split every cell along the diagonal that joins
    // its lowest corner to its highest in world coordinates: a–c when u and v run the same
    // way along their axes, b–d otherwise.
    const bool split_ac = face.u_sign == face.v_sign;
    for_each_strip_cell(face_strip_grid(divisions),
                        [&](uint32_t, uint32_t, uint32_t a, uint32_t b, uint32_t c, uint32_t d) {
                            a += base, b += base, c += base, d += base;
                            out = split_ac ? put_indices(out, {a, b, c, a, c, d})
                                           : put_indices(out, {a, b, d, b, c, d});
                        });
    return out;
}

} // namespace orrery
