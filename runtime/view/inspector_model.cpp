#include "view/inspector_model.h"

#include "anim/curve_op.h"
#include "info/blob_info.h"

#include <cstdio>
#include <map>
#include <tuple>

namespace orrery {
namespace {

glm::vec3 to_glm(const fb::Vec3& v) {
    return {v.x(), v.y(), v.z()};
}

glm::vec4 to_glm(const fb::Vec4& v) {
    return {v.x(), v.y(), v.z(), v.w()};
}

// The scene file an entry of node_files or draw_files names; the blob's source without them.
std::string file_of(const fb::Scene& s, const flatbuffers::Vector<uint32_t>* files, size_t i) {
    if (files && i < files->size()) {
        const std::string file = string_at(s.source_files(), files->Get(static_cast<uint32_t>(i)));
        if (!file.empty()) return file;
    }
    return s.source() ? s.source()->str() : std::string();
}

std::vector<std::string> split_lines(const std::string& text) {
    std::vector<std::string> lines;
    size_t start = 0;
    while (start < text.size()) {
        size_t end = text.find('\n', start);
        if (end == std::string::npos) end = text.size();
        lines.push_back(text.substr(start, end - start));
        start = end + 1;
    }
    return lines;
}

// `course`: the op bakes the course's carried frame (align="course").
std::string describe_op(const fb::AnimOp& op, bool course) {
    char text[128];
    switch (op.kind()) {
    case fb::AnimOpKind::Spin:
        std::snprintf(text, sizeof text, "spin 360 deg / %g s about %g %g %g", op.period(),
                      op.axis().x(), op.axis().y(), op.axis().z());
        break;
    case fb::AnimOpKind::Curve:
        std::snprintf(text, sizeof text, "Catmull-Rom loop, %u points, %g s%s", op.count(),
                      op.period(),
                      course       ? ", aligned as the course"
                      : op.align() ? ", aligned"
                                   : "");
        break;
    default:
        std::snprintf(text, sizeof text, "static matrix");
        break;
    }
    return text;
}

InspectorNode make_node(const fb::Scene& s, uint32_t i, const std::vector<InspectorNode>& done) {
    const fb::Node& n = *s.nodes()->Get(i);
    InspectorNode node;
    node.parent = n.parent();
    node.file = file_of(s, s.node_files(), i);
    node.line = n.source_line();
    node.name = node_name(s, i);
    node.animated = n.op_count() > 0 || (n.parent() >= 0 && done[n.parent()].animated);
    node.transforms = split_lines(string_at(s.node_transforms(), i));
    for (uint32_t k = 0; k < n.op_count(); ++k)
        node.ops.push_back(describe_op(*s.anim_ops()->Get(n.first_op() + k),
                                       course_frames_of(s, n.first_op() + k) >= 0));
    const auto& m = *n.world().m();
    node.world_position = {m[12], m[13], m[14]};
    return node;
}

void fill_mesh(const fb::Scene& s, InspectorModel& model) {
    const fb::Mesh& mesh = *s.meshes()->Get(model.mesh);
    model.mesh_source = string_at(s.mesh_sources(), model.mesh);
    model.vertices = mesh.vertex_count();
    model.triangles = mesh.index_count() / 3;
    model.quantized = mesh.format() == fb::VertexFormat::Quantized16;
}

void fill_material(const fb::Scene& s, InspectorModel& model) {
    const fb::Material& m = *s.materials()->Get(model.material);
    model.diffuse = to_glm(m.diffuse());
    model.ambient = to_glm(m.ambient());
    model.specular = to_glm(m.specular());
    model.emissive = to_glm(m.emissive());
    model.color = to_glm(m.color());
    model.shininess = m.shininess();
    model.texture = m.texture();
    if (model.texture < 0) return;
    const fb::Texture& t = *s.textures()->Get(static_cast<uint32_t>(model.texture));
    const fb::TextureLevel& base = *s.texture_levels()->Get(t.first_level());
    model.texture_source = string_at(s.texture_sources(), static_cast<size_t>(model.texture));
    model.texture_width = base.width();
    model.texture_height = base.height();
    model.texture_format = texture_format_name(t.format());
}

void add_models(const fb::Scene& s, InspectorScene& out) {
    // One model per (node, mesh, material, file, line): a mesh's chunks are one model.
    std::map<std::tuple<uint32_t, uint32_t, uint32_t, std::string, uint32_t>, uint32_t> index;
    const auto& draws = *s.draws();
    out.draw_model.resize(draws.size());
    for (uint32_t i = 0; i < draws.size(); ++i) {
        const fb::Draw& d = *draws.Get(i);
        const std::string file = file_of(s, s.draw_files(), i);
        const auto key = std::make_tuple(d.node(), d.mesh(), d.material(), file, d.source_line());
        auto [it, fresh] = index.emplace(key, static_cast<uint32_t>(out.models.size()));
        if (fresh) {
            InspectorModel model;
            model.node = d.node();
            model.mesh = d.mesh();
            model.material = d.material();
            model.file = file;
            model.line = d.source_line();
            model.name = draw_name(s, i);
            fill_mesh(s, model);
            fill_material(s, model);
            out.models.push_back(std::move(model));
            out.nodes[d.node()].models.push_back(it->second);
        }
        out.models[it->second].draws.push_back(i);
        out.draw_model[i] = it->second;
    }
}

InspectorLight make_light(const fb::Light& l) {
    static const char* const kTypes[] = {"point", "directional", "spot"};
    InspectorLight light;
    light.type = kTypes[size_t(l.type()) < 3 ? size_t(l.type()) : 0];
    light.node = l.node();
    light.position = to_glm(l.position());
    light.direction = to_glm(l.direction());
    light.cutoff_degrees = l.cutoff_degrees();
    light.line = l.source_line();
    light.diffuse = to_glm(l.diffuse());
    light.specular = to_glm(l.specular());
    light.ambient = to_glm(l.ambient());
    light.attenuation = {l.constant_attenuation(), l.linear_attenuation(),
                         l.quadratic_attenuation()};
    return light;
}

InspectorCamera make_camera(const fb::Camera& c) {
    InspectorCamera camera;
    camera.position = to_glm(c.position());
    camera.look_at = to_glm(c.look_at());
    camera.up = to_glm(c.up());
    camera.fov_y_degrees = c.fov_y_degrees();
    camera.near_plane = c.near();
    camera.far_plane = c.far();
    return camera;
}

} // namespace

std::string InspectorModel::location() const {
    return file + ":" + std::to_string(line);
}

std::string InspectorScene::picked_text(uint32_t model) const {
    const InspectorModel& m = models[model];
    std::string text = m.location() + " (model " + std::to_string(model);
    if (!m.name.empty()) text += " \"" + m.name + "\"";
    for (int n = static_cast<int>(m.node); n >= 0; n = nodes[size_t(n)].parent) {
        if (nodes[size_t(n)].name.empty()) continue;
        text += " in \"" + nodes[size_t(n)].name + "\"";
        break;
    }
    return text + ", " + m.mesh_source + ")";
}

std::optional<uint32_t> InspectorScene::model_of_draw(uint32_t draw) const {
    if (draw >= draw_model.size()) return std::nullopt;
    return draw_model[draw];
}

std::vector<uint32_t> InspectorScene::path_to(uint32_t node) const {
    std::vector<uint32_t> path;
    for (int n = static_cast<int>(node); n >= 0 && size_t(n) < nodes.size(); n = nodes[n].parent)
        path.insert(path.begin(), static_cast<uint32_t>(n));
    return path;
}

InspectorScene build_inspector_scene(const BlobView& blob) {
    const fb::Scene& s = *blob.scene;
    InspectorScene out;
    out.source = s.source() ? s.source()->str() : std::string();
    const auto& nodes = *s.nodes();
    out.nodes.reserve(nodes.size());
    for (uint32_t i = 0; i < nodes.size(); ++i) {
        out.nodes.push_back(make_node(s, i, out.nodes));
        // Parents come first (verified), so the parent is already in place.
        const int parent = out.nodes.back().parent;
        if (parent >= 0)
            out.nodes[parent].children.push_back(i);
        else
            out.roots.push_back(i);
    }
    add_models(s, out);
    for (const fb::Light* l : *s.lights())
        out.lights.push_back(make_light(*l));
    out.camera = make_camera(*s.camera());
    out.window_width = s.window()->width();
    out.window_height = s.window()->height();
    for (const fb::DrawCommand* c : *s.commands())
        out.triangles += c->count() / 3;
    return out;
}

FrameHistory::FrameHistory(size_t window) {
    cpu_.values.assign(window ? window : 1, 0.0);
    gpu_.values.assign(window ? window : 1, 0.0);
}

void FrameHistory::Ring::add(double v) {
    if (count == values.size()) sum -= values[next];
    values[next] = v;
    sum += v;
    next = (next + 1) % values.size();
    if (count < values.size()) ++count;
}

void FrameHistory::add_cpu(double cpu_ms, uint32_t draw_calls, uint64_t triangles) {
    cpu_.add(cpu_ms);
    draw_calls_ = draw_calls;
    triangles_ = triangles;
    ++frames_;
}

void FrameHistory::add_gpu(double gpu_ms) {
    gpu_.add(gpu_ms);
}

double FrameHistory::cpu_ms() const {
    return cpu_.mean();
}

std::optional<double> FrameHistory::gpu_ms() const {
    if (!gpu_.count) return std::nullopt;
    return gpu_.mean();
}

double FrameHistory::cpu_at(size_t k) const {
    if (k >= cpu_.count) return 0.0;
    const size_t start = (cpu_.next + cpu_.values.size() - cpu_.count) % cpu_.values.size();
    return cpu_.values[(start + k) % cpu_.values.size()];
}

} // namespace orrery
