#include "gl/lights_view.h"

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#include <glm/trigonometric.hpp>

#include <cmath>

namespace orrery {
namespace {

// Edges of a spot's cone drawn from its apex, and segments of its rim.
constexpr int kConeEdges = 8;
constexpr int kRimSegments = 32;

glm::vec3 to_glm(const fb::Vec3& v) {
    return {v.x(), v.y(), v.z()};
}

// Two unit vectors perpendicular to the unit `axis` and to each other.
void perpendiculars(const glm::vec3& axis, glm::vec3& u, glm::vec3& w) {
    const glm::vec3 other = std::abs(axis.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
    u = glm::normalize(glm::cross(axis, other));
    w = glm::cross(axis, u);
}

// A line from `from` to `to` with a head of four short strokes at `to`.
void add_arrow(const glm::vec3& from, const glm::vec3& to, const glm::vec3& color,
               DebugLines& lines) {
    lines.add(from, to, color);
    const glm::vec3 along = to - from;
    const float length = glm::length(along);
    if (!(length > 0.0f)) return;
    glm::vec3 u, w;
    perpendiculars(along / length, u, w);
    const glm::vec3 back = to - 0.2f * along;
    for (const glm::vec3& side : {u, -u, w, -w})
        lines.add(to, back + 0.1f * length * side, color);
}

// The cone of a spot at `apex` around the unit `axis` with half-angle `cutoff_degrees`, each
// edge `length` long.
void add_cone(const glm::vec3& apex, const glm::vec3& axis, float cutoff_degrees, float length,
              const glm::vec3& color, DebugLines& lines) {
    glm::vec3 u, w;
    perpendiculars(axis, u, w);
    const float c = glm::radians(cutoff_degrees);
    const auto rim = [&](float angle) {
        const glm::vec3 out = std::cos(angle) * u + std::sin(angle) * w;
        return apex + length * (std::cos(c) * axis + std::sin(c) * out);
    };
    const float step = glm::two_pi<float>() / kRimSegments;
    for (int i = 0; i < kRimSegments; ++i) {
        lines.add(rim(i * step), rim((i + 1) * step), color);
        if (i % (kRimSegments / kConeEdges) == 0) lines.add(apex, rim(i * step), color);
    }
}

} // namespace

LightsView::LightsView(const fb::Scene& scene) {
    const float extent = scene_extent(scene);
    marker_ = kLightMarkerFraction * extent;
    arrow_ = kLightArrowFraction * extent;
    const fb::Bounds* b = scene.scene_bounds();
    centre_ = 0.5f * (to_glm(b->min()) + to_glm(b->max()));
}

void LightsView::add_lines(const fb::Scene& scene, const std::vector<glm::mat4>& worlds,
                           uint32_t light_mask, DebugLines& lines) const {
    const auto& lights = *scene.lights();
    for (uint32_t i = 0; i < lights.size(); ++i) {
        if (!(light_mask & (1u << i))) continue;
        const fb::Light& l = *lights.Get(i);
        const glm::mat4 world = l.node() >= 0 ? worlds[l.node()] : glm::mat4(1.0f);
        const glm::vec3 color = to_glm(l.diffuse());
        const glm::vec3 direction = glm::normalize(glm::mat3(world) * to_glm(l.direction()));
        if (l.type() == fb::LightType::Directional) {
            // The blob's direction points towards the light, as GL's w = 0 position does.
            add_arrow(centre_ + arrow_ * direction, centre_, color, lines);
            continue;
        }
        const glm::vec3 position = glm::vec3(world * glm::vec4(to_glm(l.position()), 1.0f));
        for (int axis = 0; axis < 3; ++axis) {
            glm::vec3 half(0.0f);
            half[axis] = marker_;
            lines.add(position - half, position + half, color);
        }
        if (l.type() != fb::LightType::Spot) continue;
        add_arrow(position, position + arrow_ * direction, color, lines);
        add_cone(position, direction, l.cutoff_degrees(), arrow_, color, lines);
        // A soft edge's outer cone, dimmer: where the light has faded to nothing.
        const float outer = light_spot(scene, i).outer_cutoff_degrees();
        if (outer != l.cutoff_degrees())
            add_cone(position, direction, outer, arrow_, 0.5f * color, lines);
    }
}

} // namespace orrery
