#include "flatten/flatten.h"

#include "animation.h"
#include "course_align.h"

#include <glm/common.hpp>
#include <glm/exponential.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <charconv>
#include <string>

namespace orrery {
namespace {

glm::mat4 static_op_matrix(const TransformOp& op) {
    switch (op.kind) {
    case TransformKind::Translate:
        return glm::translate(glm::mat4(1.0f), op.vector);
    case TransformKind::Rotate:
        return glm::rotate(glm::mat4(1.0f), glm::radians(op.angle_degrees),
                           glm::normalize(op.vector));
    case TransformKind::Scale:
        return glm::scale(glm::mat4(1.0f), op.vector);
    case TransformKind::Spin:
    case TransformKind::Curve:
        break;
    }
    return glm::mat4(1.0f);
}

// A group's transforms as ops: each run of static ones folded into one matrix (identity runs
// dropped), each animated one kept.
std::vector<AnimOp> group_ops(const std::vector<TransformOp>& transforms) {
    std::vector<AnimOp> ops;
    glm::mat4 run(1.0f);
    auto flush = [&]() {
        if (run != glm::mat4(1.0f))
            ops.push_back({AnimKind::Matrix, run, {}, 0.0f, false, 0, {}, {}});
        run = glm::mat4(1.0f);
    };
    for (const TransformOp& t : transforms) {
        if (!t.animated()) {
            run = run * static_op_matrix(t);
            continue;
        }
        flush();
        AnimOp op;
        op.period = t.period;
        if (t.kind == TransformKind::Spin) {
            op.kind = AnimKind::Spin;
            op.axis = t.vector;
        } else {
            op.kind = AnimKind::Curve;
            op.align = t.align;
            op.path_segments = static_cast<uint32_t>(t.path_segments);
            op.points = t.points;
            if (t.align && t.course_align)
                op.course_up = anim::bake_course_up(op.points.data(), op.points.size(), op.period);
        }
        ops.push_back(op);
    }
    flush();
    return ops;
}

glm::mat4 op_matrix(const AnimOp& op, double time) {
    switch (op.kind) {
    case AnimKind::Matrix:
        return op.matrix;
    case AnimKind::Spin:
        return anim::spin_matrix(op.axis, op.period, time);
    case AnimKind::Curve:
        if (!op.course_up.empty())
            return anim::course_curve_matrix(op.points.data(), op.points.size(), op.period,
                                             op.course_up.data(), op.course_up.size(), time);
        return anim::curve_matrix(op.points.data(), op.points.size(), op.period, op.align, time);
    }
    return glm::mat4(1.0f);
}

} // namespace

namespace {

// Appends `value` as printf's "%g" writes it. std::to_chars with the general format and a
// precision is specified to give printf's characters, without printf's locale and format
// parsing: this runs for every op of every group, and large scenes have 100,000s of them.
void append_g(std::string& out, double value) {
    char text[32];
    const std::to_chars_result r =
        std::to_chars(text, text + sizeof text, value, std::chars_format::general, 6);
    out.append(text, r.ptr);
}

void append_vector(std::string& out, const glm::vec3& v) {
    for (int i = 0; i < 3; ++i) {
        out += ' ';
        append_g(out, v[i]);
    }
}

void append_transform(std::string& out, const TransformOp& t) {
    switch (t.kind) {
    case TransformKind::Translate:
        out += "translate";
        append_vector(out, t.vector);
        return;
    case TransformKind::Rotate:
        out += "rotate ";
        append_g(out, t.angle_degrees);
        out += " about";
        append_vector(out, t.vector);
        return;
    case TransformKind::Scale:
        out += "scale";
        append_vector(out, t.vector);
        return;
    case TransformKind::Spin:
        out += "rotate time=";
        append_g(out, t.period);
        out += " about";
        append_vector(out, t.vector);
        return;
    case TransformKind::Curve:
        out += "translate time=";
        append_g(out, t.period);
        out += t.align ? (t.course_align ? " align=course" : " align") : "";
        out += " through " + std::to_string(t.points.size()) + " points";
        return;
    }
}

} // namespace

std::string describe_transforms(const std::vector<TransformOp>& transforms) {
    std::string out;
    for (const TransformOp& t : transforms) {
        if (!out.empty()) out += '\n';
        append_transform(out, t);
    }
    return out;
}

glm::mat4 local_matrix(const std::vector<TransformOp>& transforms) {
    glm::mat4 m(1.0f);
    for (const TransformOp& op : transforms)
        m = m * static_op_matrix(op);
    return m;
}

glm::mat4 evaluate_node(const FlatNode& node, const std::vector<glm::mat4>& worlds, double time) {
    if (node.ops.empty()) return node.world;
    glm::mat4 m = node.parent >= 0 ? worlds[node.parent] : glm::mat4(1.0f);
    for (const AnimOp& op : node.ops)
        m = m * op_matrix(op, time);
    return m;
}

FlatScene flatten_groups(const std::vector<Group>& groups) {
    // Which groups move: those with an animated transform, and everything below them.
    std::vector<bool> animated(groups.size(), false);
    for (size_t i = 0; i < groups.size(); ++i) {
        const Group& g = groups[i];
        animated[i] = (g.parent >= 0 && animated[g.parent]) ||
                      std::any_of(g.transforms.begin(), g.transforms.end(),
                                  [](const TransformOp& t) { return t.animated(); });
    }
    // Static groups first, then animated ones; the IR's parent-first order holds within each
    // part, and no static group has an animated parent.
    // Every table sized once: grown by doubling, the node table of a large scene would be moved,
    // and its new pages zeroed by the kernel, again and again.
    std::vector<size_t> order;
    order.reserve(groups.size());
    for (size_t i = 0; i < groups.size(); ++i)
        if (!animated[i]) order.push_back(i);
    FlatScene flat;
    flat.first_animated = static_cast<uint32_t>(order.size());
    for (size_t i = 0; i < groups.size(); ++i)
        if (animated[i]) order.push_back(i);

    flat.group_node.assign(groups.size(), -1);
    flat.nodes.reserve(groups.size());
    std::vector<glm::mat4> worlds;
    worlds.reserve(groups.size());
    for (size_t g : order) {
        FlatNode node;
        node.parent = groups[g].parent >= 0 ? flat.group_node[groups[g].parent] : -1;
        node.line = groups[g].line;
        node.source_file = groups[g].source_file;
        node.transforms = describe_transforms(groups[g].transforms);
        node.name = groups[g].name;
        if (animated[g]) {
            node.ops = group_ops(groups[g].transforms);
            // An animated node with no ops of its own (a static child of a moving group)
            // still needs one so that the runtime recomputes it from its parent.
            if (node.ops.empty()) node.ops.push_back({});
        }
        const glm::mat4 parent = node.parent >= 0 ? worlds[node.parent] : glm::mat4(1.0f);
        node.world = animated[g] ? glm::mat4(1.0f) : parent * local_matrix(groups[g].transforms);
        flat.group_node[g] = static_cast<int>(flat.nodes.size());
        flat.nodes.push_back(std::move(node));
        worlds.push_back(evaluate_node(flat.nodes.back(), worlds, 0.0));
        flat.nodes.back().world = worlds.back();
    }
    return flat;
}

std::vector<FlatDraw> make_draws(const std::vector<Model>& models, const FlatScene& flat,
                                 const std::vector<int>& model_mesh,
                                 const std::vector<int>& model_material) {
    std::vector<FlatDraw> draws;
    draws.reserve(models.size());
    for (size_t i = 0; i < models.size(); ++i) {
        if (model_mesh[i] < 0) continue;
        draws.push_back({static_cast<uint32_t>(flat.group_node[models[i].group]),
                         static_cast<uint32_t>(model_mesh[i]),
                         static_cast<uint32_t>(model_material[i]), models[i].line, models[i].lines,
                         models[i].source_file, models[i].name, models[i].axis});
    }
    return draws;
}

std::vector<FlatLight> flatten_lights(const std::vector<Light>& lights, const FlatScene& flat) {
    std::vector<FlatLight> out;
    for (const Light& l : lights) {
        FlatLight f{l.type,
                    -1,
                    l.position,
                    l.direction,
                    l.cutoff_degrees,
                    l.line,
                    l.diffuse,
                    l.specular,
                    l.ambient,
                    l.constant_attenuation,
                    l.linear_attenuation,
                    l.quadratic_attenuation,
                    l.spot_exponent,
                    l.outer_cutoff_degrees};
        const int node = l.group >= 0 ? flat.group_node[l.group] : -1;
        if (node >= 0 && flat.nodes[node].ops.empty()) {
            const glm::mat4& world = flat.nodes[node].world;
            f.position = glm::vec3(world * glm::vec4(l.position, 1.0f));
            f.direction = glm::mat3(world) * l.direction;
        } else {
            f.node = node;
        }
        out.push_back(f);
    }
    return out;
}

namespace {

struct BoundsBuilder {
    SceneBounds out;
    void add(const glm::vec3& p) {
        out.bounds.min = out.valid ? glm::min(out.bounds.min, p) : p;
        out.bounds.max = out.valid ? glm::max(out.bounds.max, p) : p;
        out.valid = true;
    }
};

glm::vec3 corner(const Bounds& b, int i) {
    return {i & 1 ? b.max.x : b.min.x, i & 2 ? b.max.y : b.min.y, i & 4 ? b.max.z : b.min.z};
}

// The world-space box of every point of `b` under `m`, corner by corner.
void add_box(BoundsBuilder& builder, const glm::mat4& m, const Bounds& b) {
    for (int c = 0; c < 8; ++c)
        builder.add(glm::vec3(m * glm::vec4(corner(b, c), 1.0f)));
}

// A node whose only motion is one spin, under a static parent: world(t) = before · R(t) ·
// after. Each corner p of a box (after `after`) runs round a circle about the axis; under the
// affine `before` the circle is an ellipse with centre c and radius vectors u, v, whose box is
// c ± sqrt(u² + v²) per coordinate: exact for the whole turn, at the cost of one static node.
bool add_spinning_box(BoundsBuilder& builder, const FlatNode& node, const glm::mat4& parent,
                      const Bounds& b) {
    glm::mat4 before = parent, after(1.0f);
    const AnimOp* spin = nullptr;
    for (const AnimOp& op : node.ops) {
        if (op.kind == AnimKind::Curve || (op.kind == AnimKind::Spin && spin)) return false;
        if (op.kind == AnimKind::Spin)
            spin = &op;
        else
            (spin ? after : before) = (spin ? after : before) * op.matrix;
    }
    if (!spin) return false;
    const glm::vec3 axis = glm::normalize(spin->axis);
    const glm::mat3 linear(before);
    for (int c = 0; c < 8; ++c) {
        const glm::vec3 p = glm::vec3(after * glm::vec4(corner(b, c), 1.0f));
        const glm::vec3 centre = glm::dot(p, axis) * axis;
        const glm::vec3 u = linear * (p - centre);
        const glm::vec3 v = linear * glm::cross(axis, p - centre);
        const glm::vec3 mid = glm::vec3(before * glm::vec4(centre, 1.0f));
        const glm::vec3 half = glm::sqrt(u * u + v * v);
        builder.add(mid - half);
        builder.add(mid + half);
    }
    return true;
}

} // namespace

SceneBounds scene_bounds(const FlatScene& flat, const std::vector<FlatDraw>& draws,
                         const std::vector<Bounds>& mesh_bounds) {
    // Each node's distinct meshes: a model drawn twice on one node is bounded once. One table
    // for all nodes, in the draws' order, not a vector per node (100,000 allocations).
    const size_t nodes = flat.nodes.size();
    std::vector<uint32_t> first(nodes + 1, 0), mesh_list(draws.size());
    for (const FlatDraw& d : draws)
        ++first[d.node + 1];
    for (size_t i = 0; i < nodes; ++i)
        first[i + 1] += first[i];
    std::vector<uint32_t> filled(first.begin(), first.end() - 1); // each node's end so far
    for (const FlatDraw& d : draws) {
        const auto begin = mesh_list.begin() + first[d.node];
        const auto end = mesh_list.begin() + filled[d.node];
        if (std::find(begin, end, d.mesh) == end) mesh_list[filled[d.node]++] = d.mesh;
    }
    struct MeshesOf {
        const uint32_t* b;
        const uint32_t* e;
        const uint32_t* begin() const { return b; }
        const uint32_t* end() const { return e; }
        bool empty() const { return b == e; }
    };
    const auto node_meshes = [&](size_t node) {
        return MeshesOf{mesh_list.data() + first[node], mesh_list.data() + filled[node]};
    };
    BoundsBuilder builder;
    std::vector<glm::mat4> worlds(flat.nodes.size());
    for (size_t i = 0; i < flat.nodes.size(); ++i)
        worlds[i] = flat.nodes[i].world;
    // Static nodes once; single spins under a static parent exactly, in one pass; the rest
    // (curves, spins within spins) sampled along their motion.
    std::vector<uint32_t> sampled;
    for (uint32_t i = 0; i < flat.nodes.size(); ++i) {
        const FlatNode& node = flat.nodes[i];
        if (node_meshes(i).empty()) continue; // its children are reached on their own
        if (node.ops.empty()) {
            for (uint32_t m : node_meshes(i))
                add_box(builder, node.world, mesh_bounds[m]);
            continue;
        }
        const bool static_parent = node.parent < 0 || flat.nodes[node.parent].ops.empty();
        const glm::mat4 parent = node.parent >= 0 ? worlds[node.parent] : glm::mat4(1.0f);
        bool exact = static_parent;
        for (uint32_t m : node_meshes(i))
            exact = exact && add_spinning_box(builder, node, parent, mesh_bounds[m]);
        if (!exact) sampled.push_back(i);
    }
    // Sampled nodes are evaluated with their animated ancestors (parents come first, so a
    // node's parent is ready when it is reached), over the longest period in the scene: every
    // motion then shows all of its path at least once.
    std::vector<bool> needed(flat.nodes.size(), false);
    for (uint32_t i : sampled)
        for (int n = static_cast<int>(i); n >= 0 && !flat.nodes[n].ops.empty() && !needed[n];
             n = flat.nodes[n].parent)
            needed[n] = true;
    std::vector<uint32_t> chain;
    for (uint32_t i = flat.first_animated; i < flat.nodes.size(); ++i)
        if (needed[i]) chain.push_back(i);
    float longest = 0.0f;
    for (const FlatNode& n : flat.nodes)
        for (const AnimOp& op : n.ops)
            longest = std::max(longest, op.period);
    const int samples = longest > 0 ? 256 : 1;
    for (int s = 0; s < samples && !chain.empty(); ++s) {
        const double time = longest * s / samples;
        for (uint32_t i : chain) {
            worlds[i] = evaluate_node(flat.nodes[i], worlds, time);
            for (uint32_t m : node_meshes(i))
                add_box(builder, worlds[i], mesh_bounds[m]);
        }
    }
    return builder.out;
}

} // namespace orrery
