#include "gl/gpu_timer.h"

#include <epoxy/gl.h>

namespace orrery {

GpuTimer::GpuTimer() {
    for (gl::Query& query : queries_)
        query = gl::make_query();
}

void GpuTimer::begin() {
    // All queries in flight: drop the oldest result rather than wait for it.
    if (issued_ - read_ >= kQueries) ++read_;
    glBeginQuery(GL_TIME_ELAPSED, queries_[issued_ % kQueries].get());
    running_ = true;
}

void GpuTimer::end() {
    if (!running_) return;
    glEndQuery(GL_TIME_ELAPSED);
    running_ = false;
    ++issued_;
}

std::optional<double> GpuTimer::poll() {
    if (read_ == issued_) return std::nullopt;
    const GLuint query = queries_[read_ % kQueries].get();
    GLint ready = GL_FALSE;
    glGetQueryObjectiv(query, GL_QUERY_RESULT_AVAILABLE, &ready);
    if (!ready) return std::nullopt;
    GLuint64 nanoseconds = 0;
    glGetQueryObjectui64v(query, GL_QUERY_RESULT, &nanoseconds);
    ++read_;
    return double(nanoseconds) * 1e-6;
}

} // namespace orrery
