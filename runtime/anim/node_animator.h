// Animation at run time: the world matrix of every node at a time, recomputed only for the
// animated tail of the node table (the compiler put static nodes first, fully multiplied).
//
// All storage is allocated when the animator is made; evaluate() allocates nothing and depends
// only on the time, so any frame can be computed alone. No GL here.
#pragma once

#include "orrery_generated.h"

#include <glm/mat4x4.hpp>

#include <cstdint>
#include <vector>

namespace orrery {

class NodeAnimator {
  public:
    explicit NodeAnimator(const fb::Scene& scene);

    // Recomputes nodes [first_animated(), node count) for `time` seconds.
    void evaluate(double time);

    // The parent's world times the node's first `op_count` ops at `time` (the matrix a
    // node's op number `op_count` is applied under). Uses the parent's current world matrix.
    glm::mat4 prefix(uint32_t node, uint32_t op_count, double time) const;

    const std::vector<glm::mat4>& worlds() const { return worlds_; }
    uint32_t first_animated() const { return first_animated_; }

  private:
    const fb::Scene& scene_;
    std::vector<int32_t> course_frames_; // per anim op, course_frames_by_op
    std::vector<glm::mat4> worlds_;
    uint32_t first_animated_ = 0;
};

} // namespace orrery
