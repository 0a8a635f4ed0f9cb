// GL debug output (KHR_debug, core since GL 4.3): the driver's own messages about what the
// program asked of it, errors first among them. `orrery view --debug-gl` and `orrery render
// --debug-gl` print them; every test that draws collects them and fails on an error.
//
// A debug context costs time (the driver checks more and reports synchronously), so it is off
// unless asked for.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

namespace orrery {

struct GlDebugMessage {
    uint32_t source = 0; // GL_DEBUG_SOURCE_*
    uint32_t type = 0;   // GL_DEBUG_TYPE_*
    uint32_t severity = 0;
    uint32_t id = 0;
    std::string text;

    bool is_error() const; // GL_DEBUG_TYPE_ERROR
    // "GL debug: error, high, api: GL_INVALID_ENUM in glEnable(...)"
    std::string describe() const;
};

// Receives the current context's debug messages while it lives; made after the context is
// current, destroyed before it goes. Writes each message to `echo` as it comes when one is
// given (stderr for the viewer); otherwise keeps the errors (the tests) and counts the rest, so
// that a context that lives for thousands of frames does not grow a log. The callback's user
// pointer is this object: no global state.
class GlDebugLog {
  public:
    explicit GlDebugLog(std::ostream* echo = nullptr);
    ~GlDebugLog();
    GlDebugLog(const GlDebugLog&) = delete;
    GlDebugLog& operator=(const GlDebugLog&) = delete;

    // Whether the context delivers messages: false without KHR_debug or a debug context.
    bool active() const { return active_; }
    // The error-type messages kept since the last call, taken out of the log.
    std::vector<GlDebugMessage> take_errors();
    uint64_t other_messages() const { return other_messages_; } // not errors, not echoed

    void receive(GlDebugMessage message);

  private:
    std::ostream* echo_ = nullptr;
    bool active_ = false;
    std::vector<GlDebugMessage> errors_;
    uint64_t other_messages_ = 0;
};

} // namespace orrery
