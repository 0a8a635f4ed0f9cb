// GPU frame time from GL timer queries (GL_TIME_ELAPSED), read frames after they were issued
// so that asking never stalls the pipeline: a ring of queries, one per frame in flight.
//
// Needs a current GL 3.3+ context for its whole life. Must not wait on the GPU: a query whose
// result is not ready is simply read on a later frame.
#pragma once

#include "gl/gl_handles.h"

#include <array>
#include <cstdint>
#include <optional>

namespace orrery {

class GpuTimer {
  public:
    GpuTimer();

    // Bracket one frame's GL work. Nested timers are not allowed by GL.
    void begin();
    void end();
    // The oldest finished frame's GPU milliseconds not yet returned, if one is ready.
    std::optional<double> poll();

  private:
    static constexpr int kQueries = 4;
    std::array<gl::Query, kQueries> queries_;
    uint64_t issued_ = 0, read_ = 0; // frames begun and results returned
    bool running_ = false;
};

} // namespace orrery
