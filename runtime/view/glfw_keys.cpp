#include "view/glfw_keys.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace orrery {

Key key_from_glfw(int glfw_key) {
    // GLFW numbers the letters, the digits and F1..F12 in order, as Key does.
    if (glfw_key >= GLFW_KEY_A && glfw_key <= GLFW_KEY_Z) return Key::A + (glfw_key - GLFW_KEY_A);
    if (glfw_key >= GLFW_KEY_0 && glfw_key <= GLFW_KEY_9)
        return Key::Num0 + (glfw_key - GLFW_KEY_0);
    if (glfw_key >= GLFW_KEY_F1 && glfw_key <= GLFW_KEY_F12)
        return Key::F1 + (glfw_key - GLFW_KEY_F1);
    switch (glfw_key) {
    case GLFW_KEY_SPACE:
        return Key::Space;
    case GLFW_KEY_TAB:
        return Key::Tab;
    case GLFW_KEY_ESCAPE:
        return Key::Escape;
    case GLFW_KEY_EQUAL:
        return Key::Equal;
    case GLFW_KEY_MINUS:
        return Key::Minus;
    case GLFW_KEY_PERIOD:
        return Key::Period;
    case GLFW_KEY_COMMA:
        return Key::Comma;
    case GLFW_KEY_KP_ADD:
        return Key::KeypadAdd;
    case GLFW_KEY_KP_SUBTRACT:
        return Key::KeypadSubtract;
    case GLFW_KEY_LEFT_SHIFT:
        return Key::LeftShift;
    default:
        return Key::Unknown;
    }
}

} // namespace orrery
