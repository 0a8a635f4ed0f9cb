// The node hierarchy. Every blob node becomes a chain of glTF TRS nodes whose last one (its
// "world" node, extras.orrery.world) has the blob node's world matrix: a static node's local
// matrix (its world under its parent's inverse), an animated node's ops one after another
// (a Matrix op as one or two static nodes, each Spin and Curve op as one node the animation
// drives). Draws hang on the world node as meshes; lights and the camera are nodes of their own.
#include "blob/blob.h"
#include "export/gltf_internal.h"
#include "info/blob_info.h"
#include "text/utf8_text.h"

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtx/quaternion.hpp>

#include <cmath>
#include <set>
#include <utility>

namespace orrery::gltf {
namespace {

class NodeBuilder {
  public:
    explicit NodeBuilder(Builder& b) : b_(b) {}

    int add(int parent, tinygltf::Node node) {
        b_.model.nodes.push_back(std::move(node));
        const int index = int(b_.model.nodes.size() - 1);
        if (parent >= 0)
            b_.model.nodes[parent].children.push_back(index);
        else
            roots_.push_back(index);
        return index;
    }

    // One or two TRS nodes under `parent` whose product is `m`; the last one's index.
    Result<int> add_matrix(int parent, const glm::dmat4& m, const std::string& name,
                           const tinygltf::Value& extras) {
        std::vector<Trs> parts;
        if (!decompose(m, parts))
            return Error{name + ": its matrix is not affine, which glTF cannot hold"};
        for (size_t k = 0; k < parts.size(); ++k) {
            tinygltf::Node node;
            node.name = parts.size() > 1 ? name + " part " + std::to_string(k) : name;
            node.extras = extras;
            set_trs(node, parts[k]);
            parent = add(parent, std::move(node));
        }
        return parent;
    }

    const std::vector<int>& roots() const { return roots_; }

  private:
    Builder& b_;
    std::vector<int> roots_;
};

tinygltf::Value tag(uint32_t blob_node, const char* part, int op = -1) {
    tinygltf::Value::Object o;
    o["node"] = tinygltf::Value(int(blob_node));
    o["part"] = tinygltf::Value(std::string(part));
    if (op >= 0) o["op"] = tinygltf::Value(op);
    tinygltf::Value::Object extras;
    extras["orrery"] = tinygltf::Value(std::move(o));
    return tinygltf::Value(std::move(extras));
}

void mark_world(tinygltf::Node& node, uint32_t blob_node) {
    tinygltf::Value::Object o = node.extras.Get("orrery").Get<tinygltf::Value::Object>();
    o["world"] = tinygltf::Value(true);
    o["node"] = tinygltf::Value(int(blob_node));
    tinygltf::Value::Object extras;
    extras["orrery"] = tinygltf::Value(std::move(o));
    node.extras = tinygltf::Value(std::move(extras));
}

// "Earth (line 12)" for a group with name="Earth", "node 3 (line 12)" for one without.
std::string gltf_node_name(const fb::Scene& scene, uint32_t index) {
    const std::string written = node_name(scene, index);
    std::string name = written.empty() ? "node " + std::to_string(index) : utf8_text(written);
    const uint32_t line = scene.nodes()->Get(index)->source_line();
    if (line > 0) name += " (line " + std::to_string(line) + ")";
    return name;
}

// The glTF node of each blob node's world, built parent-first.
Result<void> add_blob_nodes(NodeBuilder& nb, const fb::Scene& scene, std::vector<int>& world_of,
                            std::vector<OpNode>& animated) {
    const auto& nodes = *scene.nodes();
    for (uint32_t i = 0; i < nodes.size(); ++i) {
        const fb::Node& node = *nodes.Get(i);
        const std::string name = gltf_node_name(scene, i);
        const int parent = node.parent() >= 0 ? world_of[node.parent()] : -1;
        int last = parent;
        if (node.op_count() == 0) {
            glm::dmat4 local = to_dmat4(node.world());
            bool under_parent = node.parent() >= 0;
            if (under_parent) {
                const glm::dmat4 pw = to_dmat4(nodes.Get(node.parent())->world());
                // A parent scaled to nothing has no inverse: the child then hangs at the root.
                under_parent = std::fabs(glm::determinant(glm::dmat3(pw))) > 1e-18;
                if (under_parent) local = glm::inverse(pw) * local;
            }
            const Result<int> added =
                nb.add_matrix(under_parent ? parent : -1, local, name, tag(i, "matrix"));
            if (!added) return added.error();
            last = *added;
        }
        for (uint32_t k = 0; k < node.op_count(); ++k) {
            const fb::AnimOp& op = *scene.anim_ops()->Get(node.first_op() + k);
            const std::string op_name = name + " op " + std::to_string(k);
            if (op.kind() == fb::AnimOpKind::Matrix) {
                const glm::dmat4 m = to_dmat4(*scene.matrices()->Get(op.index()));
                const Result<int> added = nb.add_matrix(last, m, op_name, tag(i, "matrix", int(k)));
                if (!added) return added.error();
                last = *added;
                continue;
            }
            tinygltf::Node op_node;
            const bool spin = op.kind() == fb::AnimOpKind::Spin;
            op_node.name = op_name + (spin ? " spin" : " curve");
            op_node.extras = tag(i, spin ? "spin" : "curve", int(k));
            last = nb.add(last, std::move(op_node));
            animated.push_back({i, k, last});
        }
        world_of.push_back(last);
    }
    return {};
}

// A (mesh, material) pair drawn on a node, and the first draw of it (for its model's name).
struct NodeDraw {
    uint32_t mesh = 0;
    uint32_t material = 0;
    uint32_t draw = 0;
};

// The distinct (mesh, material) pairs drawn on each node, in draw order.
std::vector<std::vector<NodeDraw>> draws_per_node(const fb::Scene& scene) {
    std::vector<std::vector<NodeDraw>> out(scene.nodes()->size());
    std::set<std::tuple<uint32_t, uint32_t, uint32_t>> seen;
    for (uint32_t i = 0; i < scene.draws()->size(); ++i) {
        const fb::Draw* d = scene.draws()->Get(i);
        if (seen.insert({d->node(), d->mesh(), d->material()}).second)
            out[d->node()].push_back({d->mesh(), d->material(), i});
    }
    return out;
}

void add_draws(Builder& b, NodeBuilder& nb, const fb::Scene& scene, const BlobView& blob,
               const std::vector<int>& world_of) {
    MeshTable meshes(b, blob);
    const auto per_node = draws_per_node(scene);
    for (uint32_t i = 0; i < per_node.size(); ++i) {
        const auto& pairs = per_node[i];
        if (pairs.size() == 1) {
            b.model.nodes[world_of[i]].mesh = meshes.mesh_for(pairs[0].mesh, pairs[0].material);
            continue;
        }
        for (size_t k = 0; k < pairs.size(); ++k) {
            tinygltf::Node model;
            const std::string written = draw_name(scene, pairs[k].draw);
            model.name =
                written.empty()
                    ? b.model.nodes[world_of[i]].name + " model " + std::to_string(k)
                    : utf8_text(written) + " (line " +
                          std::to_string(scene.draws()->Get(pairs[k].draw)->source_line()) + ")";
            model.extras = tag(i, "model");
            model.mesh = meshes.mesh_for(pairs[k].mesh, pairs[k].material);
            nb.add(world_of[i], std::move(model));
        }
    }
}

// The rotation that turns -Z (where glTF lights and cameras look) towards `direction`.
glm::dquat facing(const glm::dvec3& direction) {
    const double length = glm::length(direction);
    if (!(length > 0)) return glm::dquat(1, 0, 0, 0);
    return glm::rotation(glm::dvec3(0, 0, -1), direction / length);
}

glm::dvec3 colour(const fb::Vec3& c) {
    return {c.x(), c.y(), c.z()};
}

tinygltf::Value light_extras(const fb::Light& l, const fb::LightSpot& spot) {
    tinygltf::Value::Object o;
    o["diffuse"] = number_array({l.diffuse().x(), l.diffuse().y(), l.diffuse().z()});
    o["specular"] = number_array({l.specular().x(), l.specular().y(), l.specular().z()});
    o["ambient"] = number_array({l.ambient().x(), l.ambient().y(), l.ambient().z()});
    o["attenuation"] =
        number_array({l.constant_attenuation(), l.linear_attenuation(), l.quadratic_attenuation()});
    o["cutoff_degrees"] = tinygltf::Value(double(l.cutoff_degrees()));
    // Only where they change the light, as the blob keeps them: the page reads their absence
    // as GL's hard spot.
    if (spot.exponent() != 0.0f) o["spot_exponent"] = tinygltf::Value(double(spot.exponent()));
    if (spot.outer_cutoff_degrees() != l.cutoff_degrees())
        o["outer_cutoff_degrees"] = tinygltf::Value(double(spot.outer_cutoff_degrees()));
    tinygltf::Value::Object extras;
    extras["orrery"] = tinygltf::Value(std::move(o));
    return tinygltf::Value(std::move(extras));
}

// glTF's point and spot lights fall off as 1 / d^2 (candela); GL's as 1 / (kc + kl d + kq d^2).
// A purely quadratic GL light is exact (I = 1 / kq); otherwise the two agree at `reference`.
double punctual_intensity(const fb::Light& l, double reference) {
    const double kc = l.constant_attenuation(), kl = l.linear_attenuation(),
                 kq = l.quadratic_attenuation();
    if (kc == 0 && kl == 0 && kq > 0) return 1.0 / kq;
    return reference * reference / (kc + kl * reference + kq * reference * reference);
}

tinygltf::Light light(const fb::Light& l, const fb::LightSpot& spot, uint32_t index,
                      double reference) {
    tinygltf::Light out;
    out.name = "light " + std::to_string(index);
    const glm::dvec3 diffuse = colour(l.diffuse());
    const double peak = std::max({diffuse.x, diffuse.y, diffuse.z, 0.0});
    const glm::dvec3 rgb = peak > 0 ? diffuse / peak : glm::dvec3(0.0);
    out.color = {rgb.x, rgb.y, rgb.z};
    if (l.type() == fb::LightType::Directional) {
        out.type = "directional";
        out.intensity = peak;
    } else {
        out.type = l.type() == fb::LightType::Spot ? "spot" : "point";
        out.intensity = peak * punctual_intensity(l, reference);
    }
    if (l.type() == fb::LightType::Spot) {
        // GL's spot cuts off hard: the inner cone is all but the outer one. A soft edge fades
        // from the cutoff to its outer cutoff, as glTF's cone angles do.
        const bool soft = spot.outer_cutoff_degrees() != l.cutoff_degrees();
        const double outer =
            std::clamp(glm::radians(double(spot.outer_cutoff_degrees())), 1e-4, M_PI / 2);
        out.spot.outerConeAngle = outer;
        out.spot.innerConeAngle =
            soft ? std::min(glm::radians(double(l.cutoff_degrees())), outer * 0.999)
                 : outer * 0.999;
    }
    out.extras = light_extras(l, spot);
    return out;
}

void add_lights(Builder& b, NodeBuilder& nb, const fb::Scene& scene,
                const std::vector<int>& world_of) {
    const fb::Bounds& bounds = *scene.scene_bounds();
    const double diagonal = glm::length(to_dvec3(bounds.max()) - to_dvec3(bounds.min()));
    const double reference = std::max(diagonal / 4.0, 1e-6);
    for (uint32_t i = 0; i < scene.lights()->size(); ++i) {
        const fb::Light& l = *scene.lights()->Get(i);
        b.model.lights.push_back(light(l, light_spot(scene, i), i, reference));
        tinygltf::Node node;
        node.name = "light " + std::to_string(i);
        if (l.source_line() > 0) node.name += " (line " + std::to_string(l.source_line()) + ")";
        Trs trs;
        const glm::dvec3 direction = to_dvec3(l.direction());
        if (l.type() == fb::LightType::Directional) {
            trs.rotation = facing(-direction); // the blob's points towards the light
        } else {
            trs.translation = to_dvec3(l.position());
            trs.rotation = facing(direction);
        }
        set_trs(node, trs);
        tinygltf::Value::Object ext;
        ext["light"] = tinygltf::Value(int(i));
        node.extensions["KHR_lights_punctual"] = tinygltf::Value(std::move(ext));
        nb.add(l.node() >= 0 ? world_of[l.node()] : -1, std::move(node));
    }
}

// gluLookAt's orientation: -Z towards the lookAt point, +Y as near `up` as it can be; where
// the two are parallel (or the eye is on the point) some other up (or -Z), never NaN.
glm::dquat camera_rotation(const glm::dvec3& eye, const glm::dvec3& at, glm::dvec3 up) {
    glm::dvec3 f = at - eye;
    f = glm::length(f) > 0 ? glm::normalize(f) : glm::dvec3(0, 0, -1);
    if (!(glm::length(glm::cross(f, up)) > 1e-9 * glm::length(up)))
        up = std::fabs(f.y) < 0.9 ? glm::dvec3(0, 1, 0) : glm::dvec3(0, 0, 1);
    const glm::dvec3 side = glm::normalize(glm::cross(f, up));
    return glm::normalize(glm::quat_cast(glm::dmat3(side, glm::cross(side, f), -f)));
}

void add_camera(Builder& b, NodeBuilder& nb, const fb::Scene& scene) {
    const fb::Camera& c = *scene.camera();
    tinygltf::Camera camera;
    camera.name = "camera";
    camera.type = "perspective";
    camera.perspective.yfov = glm::radians(double(c.fov_y_degrees()));
    camera.perspective.aspectRatio = double(scene.window()->width()) / scene.window()->height();
    camera.perspective.znear = c.near();
    camera.perspective.zfar = c.far();
    b.model.cameras.push_back(camera);
    tinygltf::Node node;
    node.name = "camera";
    node.camera = 0;
    Trs trs;
    trs.translation = to_dvec3(c.position());
    trs.rotation = camera_rotation(trs.translation, to_dvec3(c.look_at()), to_dvec3(c.up()));
    set_trs(node, trs);
    // glTF keeps only the camera's pose; the web page's orbit camera turns about the lookAt
    // point with the scene's up, as orrery view's does, so both travel as data.
    tinygltf::Value::Object o;
    o["look_at"] = number_array({c.look_at().x(), c.look_at().y(), c.look_at().z()});
    o["up"] = number_array({c.up().x(), c.up().y(), c.up().z()});
    tinygltf::Value::Object extras;
    extras["orrery"] = tinygltf::Value(std::move(o));
    node.extras = tinygltf::Value(std::move(extras));
    nb.add(-1, std::move(node));
}

} // namespace

Result<void> add_nodes(Builder& b, const fb::Scene& scene, const BlobView& blob,
                       std::vector<OpNode>& animated, GltfExportStats& stats) {
    NodeBuilder nb(b);
    std::vector<int> world_of;
    if (Result<void> added = add_blob_nodes(nb, scene, world_of, animated); !added) return added;
    for (uint32_t i = 0; i < world_of.size(); ++i)
        mark_world(b.model.nodes[world_of[i]], i);
    add_draws(b, nb, scene, blob, world_of);
    add_lights(b, nb, scene, world_of);
    add_camera(b, nb, scene);
    tinygltf::Scene out;
    out.name = "scene";
    out.nodes = nb.roots();
    b.model.scenes.push_back(std::move(out));
    b.model.defaultScene = 0;
    stats.nodes = b.model.nodes.size();
    stats.meshes = b.model.meshes.size();
    stats.lights = b.model.lights.size();
    return {};
}

} // namespace orrery::gltf
