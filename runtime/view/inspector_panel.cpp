#include "view/inspector_panel.h"

#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <set>
#include <utility>

namespace orrery {
namespace {

constexpr float kPanelWidth = 380.0f;

void text_vec3(const char* label, const glm::vec3& v) {
    ImGui::Text("%s %.3g %.3g %.3g", label, v.x, v.y, v.z);
}

void colour_row(const char* label, const glm::vec4& c) {
    ImGui::ColorButton(label,
                       ImVec4(std::min(c.x, 1.0f), std::min(c.y, 1.0f), std::min(c.z, 1.0f), 1.0f),
                       ImGuiColorEditFlags_NoTooltip, ImVec2(12, 12));
    ImGui::SameLine();
    ImGui::Text("%-9s %.3g %.3g %.3g", label, c.x, c.y, c.z);
}

// The tree: while drawing, which nodes must open to reveal the selection.
struct TreeContext {
    const InspectorScene& scene;
    InspectorSelection& selection;
    std::set<uint32_t> reveal; // nodes on the path to the selection, when asked to reveal
};

void draw_model_leaf(TreeContext& tree, uint32_t m) {
    const InspectorModel& model = tree.scene.models[m];
    ImGuiTreeNodeFlags flags = ImGuiTreeNodeFlags_Leaf | ImGuiTreeNodeFlags_NoTreePushOnOpen |
                               ImGuiTreeNodeFlags_SpanAvailWidth;
    const bool selected = tree.selection.model == m;
    if (selected) flags |= ImGuiTreeNodeFlags_Selected;
    ImGui::TreeNodeEx(&model, flags, "model  %s%s%s  (line %u)", model.name.c_str(),
                      model.name.empty() ? "" : "  ", model.mesh_source.c_str(), model.line);
    if (selected && tree.selection.reveal) ImGui::SetScrollHereY(0.3f);
    if (ImGui::IsItemClicked()) {
        tree.selection.model = m;
        tree.selection.changed = true;
    }
}

void draw_node(TreeContext& tree, uint32_t n) {
    const InspectorNode& node = tree.scene.nodes[n];
    if (tree.reveal.count(n)) ImGui::SetNextItemOpen(true);
    const bool open = ImGui::TreeNodeEx(
        &node, ImGuiTreeNodeFlags_SpanAvailWidth, "group  %s%sline %u%s", node.name.c_str(),
        node.name.empty() ? "" : "  ", node.line, node.animated ? "  [animated]" : "");
    if (!open) return;
    if (node.file != tree.scene.source) ImGui::TextDisabled("in %s", node.file.c_str());
    ImGui::TextDisabled("origin at t = 0: %.3g %.3g %.3g", node.world_position.x,
                        node.world_position.y, node.world_position.z);
    for (const std::string& t : node.transforms)
        ImGui::TextDisabled("%s", t.c_str());
    for (const std::string& op : node.ops)
        ImGui::TextColored(ImVec4(0.5f, 0.8f, 1.0f, 1.0f), "per frame: %s", op.c_str());
    for (uint32_t m : node.models)
        draw_model_leaf(tree, m);
    for (uint32_t child : node.children)
        draw_node(tree, child);
    ImGui::TreePop();
}

void draw_tree(const InspectorScene& scene, InspectorSelection& selection) {
    TreeContext tree{scene, selection, {}};
    if (selection.reveal && selection.model) {
        const std::vector<uint32_t> path = scene.path_to(scene.models[*selection.model].node);
        tree.reveal.insert(path.begin(), path.end());
    }
    if (selection.reveal) ImGui::SetNextItemOpen(true);
    if (!ImGui::CollapsingHeader("Scene tree", ImGuiTreeNodeFlags_DefaultOpen)) return;
    ImGui::BeginChild("tree", ImVec2(0, 220), true);
    for (uint32_t root : scene.roots)
        draw_node(tree, root);
    ImGui::EndChild();
    selection.reveal = false;
}

void draw_selected(const InspectorScene& scene, const InspectorSelection& selection) {
    if (!ImGui::CollapsingHeader("Selected model", ImGuiTreeNodeFlags_DefaultOpen)) return;
    if (!selection.model) {
        ImGui::TextDisabled("click a model in the view or the tree");
        return;
    }
    const InspectorModel& m = scene.models[*selection.model];
    ImGui::Text("%s", m.location().c_str());
    if (!m.name.empty()) ImGui::Text("name: %s", m.name.c_str());
    ImGui::Text("mesh %u: %s", m.mesh, m.mesh_source.c_str());
    ImGui::Text("%u vertices, %llu triangles, %s", m.vertices,
                static_cast<unsigned long long>(m.triangles),
                m.quantized ? "16-bit quantised" : "32-bit float");
    ImGui::Text("drawn by %zu command(s)", m.draws.size());
    ImGui::Text("material %u, shininess %.3g", m.material, m.shininess);
    colour_row("diffuse", m.diffuse);
    colour_row("ambient", m.ambient);
    colour_row("specular", m.specular);
    colour_row("emissive", m.emissive);
    colour_row("unlit", m.color);
    if (m.texture >= 0)
        ImGui::Text("texture %d: %s, %ux%u %s", m.texture, m.texture_source.c_str(),
                    m.texture_width, m.texture_height, m.texture_format.c_str());
    else
        ImGui::TextDisabled("no texture");
}

// The debug views' toggles, as their keys flip them.
void draw_views(ViewToggles& toggles) {
    if (!ImGui::CollapsingHeader("Debug views")) return;
    const std::pair<const char*, bool*> views[] = {
        {"axes (X)", &toggles.axes},           {"normals (N)", &toggles.normals},
        {"paths (K)", &toggles.paths},         {"lights (J)", &toggles.lights},
        {"faces (F)", &toggles.faces},         {"uv (U)", &toggles.uv},
        {"frames (Y)", &toggles.frames},       {"points (M)", &toggles.points},
        {"wireframe (Z)", &toggles.wireframe},
    };
    for (const auto& [label, on] : views)
        ImGui::Checkbox(label, on);
}

// The reference overlay: F3's modes as radio buttons, the blend's opacity, the live score.
void draw_reference(const InspectorReference& reference, ViewToggles& toggles) {
    const bool open_at_first = !reference.path.empty();
    if (!ImGui::CollapsingHeader("Reference", open_at_first ? ImGuiTreeNodeFlags_DefaultOpen : 0))
        return;
    if (reference.path.empty()) {
        ImGui::TextDisabled("none: start with --reference shot.png");
        return;
    }
    ImGui::TextWrapped("%s", reference.path.c_str());
    const std::pair<const char*, std::optional<OverlayMode>> modes[] = {
        {"off", std::nullopt},
        {"blend", OverlayMode::Blend},
        {"difference", OverlayMode::Difference},
        {"flicker", OverlayMode::Flicker},
    };
    for (const auto& [label, mode] : modes) {
        if (mode) ImGui::SameLine();
        if (ImGui::RadioButton(label, toggles.overlay == mode)) toggles.overlay = mode;
    }
    ImGui::SliderFloat("opacity", &toggles.overlay_opacity, 0.0f, 1.0f, "%.2f");
    ImGui::Text("%s", reference.score.c_str());
    ImGui::TextDisabled("readback %.2f ms, scoring %.2f ms", reference.readback_ms,
                        reference.score_ms);
}

void draw_lights(const InspectorScene& scene, ViewToggles& toggles) {
    if (!ImGui::CollapsingHeader("Lights")) return;
    if (scene.lights.empty()) ImGui::TextDisabled("none: the scene draws unlit wireframe");
    for (size_t i = 0; i < scene.lights.size(); ++i) {
        const InspectorLight& l = scene.lights[i];
        ImGui::PushID(static_cast<int>(i));
        bool on = (toggles.light_mask >> i) & 1u;
        if (ImGui::Checkbox("", &on)) toggles.light_mask ^= 1u << i;
        ImGui::SameLine();
        ImGui::Text("%zu: %s, line %u%s", i + 1, l.type.c_str(), l.line,
                    l.node >= 0 ? " (on an animated group)" : "");
        if (l.type != "directional") text_vec3("  position", l.position);
        if (l.type != "point") text_vec3("  direction", l.direction);
        if (l.type == "spot") ImGui::Text("  cutoff %.3g deg", l.cutoff_degrees);
        text_vec3("  diffuse", l.diffuse);
        ImGui::PopID();
    }
}

void draw_camera(const InspectorScene& scene, const std::string& view_camera) {
    if (!ImGui::CollapsingHeader("Camera")) return;
    const InspectorCamera& c = scene.camera;
    text_vec3("position", c.position);
    text_vec3("look at ", c.look_at);
    text_vec3("up      ", c.up);
    ImGui::Text("fov %.3g deg, near %.3g, far %.3g", c.fov_y_degrees, c.near_plane, c.far_plane);
    ImGui::Separator();
    ImGui::TextUnformatted("The view now (F2 prints it):");
    ImGui::SameLine();
    if (ImGui::SmallButton("copy")) ImGui::SetClipboardText(view_camera.c_str());
    ImGui::TextUnformatted(view_camera.c_str(), view_camera.c_str() + view_camera.size());
}

void draw_clock(TimeControl& clock) {
    if (!ImGui::CollapsingHeader("Clock", ImGuiTreeNodeFlags_DefaultOpen)) return;
    float time = static_cast<float>(clock.time);
    if (ImGui::SliderFloat("time (s)", &time, 0.0f, std::max(60.0f, time), "%.2f"))
        clock.time = time;
    ImGui::Checkbox("paused", &clock.paused);
    ImGui::SameLine();
    float rate = static_cast<float>(clock.rate);
    ImGui::SetNextItemWidth(140.0f);
    if (ImGui::SliderFloat("speed", &rate, -8.0f, 8.0f, "x%.2f")) clock.rate = rate;
}

void draw_stats(const InspectorScene& scene, const FrameHistory& history) {
    if (!ImGui::CollapsingHeader("Frame", ImGuiTreeNodeFlags_DefaultOpen)) return;
    const std::optional<double> gpu = history.gpu_ms();
    char gpu_text[32] = "n/a (no timer queries yet)";
    if (gpu) std::snprintf(gpu_text, sizeof gpu_text, "%.2f ms", *gpu);
    ImGui::Text("CPU %.2f ms   GPU %s", history.cpu_ms(), gpu_text);
    ImGui::Text("%u draw calls, %llu triangles", history.draw_calls(),
                static_cast<unsigned long long>(history.triangles()));
    ImGui::Text("%zu nodes, %zu models, blob: %s", scene.nodes.size(), scene.models.size(),
                scene.source.c_str());
    auto value = [](void* data, int k) {
        return static_cast<float>(static_cast<const FrameHistory*>(data)->cpu_at(size_t(k)));
    };
    ImGui::PlotLines("CPU ms", value, const_cast<FrameHistory*>(&history),
                     static_cast<int>(history.cpu_count()), 0, nullptr, 0.0f, FLT_MAX,
                     ImVec2(0, 40));
}

} // namespace

InspectorPanel::InspectorPanel(GLFWwindow* window) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr; // no imgui.ini beside the user's files
    ImGui::StyleColorsDark();
    ImGui_ImplGlfw_InitForOpenGL(window, true);
    ImGui_ImplOpenGL3_Init("#version 450 core");
}

InspectorPanel::~InspectorPanel() {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
}

bool InspectorPanel::wants_mouse() const {
    return ImGui::GetIO().WantCaptureMouse;
}

bool InspectorPanel::wants_keyboard() const {
    return ImGui::GetIO().WantCaptureKeyboard;
}

bool InspectorPanel::covers(double x, double y) const {
    return left_ > 0.0f && x >= left_ && y < bottom_;
}

void InspectorPanel::press_next_frame(double x, double y) {
    press_frames_ = 2;
    press_x_ = static_cast<float>(x);
    press_y_ = static_cast<float>(y);
}

void InspectorPanel::draw(const InspectorScene& scene, const FrameHistory& history,
                          TimeControl& clock, ViewToggles& toggles, InspectorSelection& selection,
                          const std::string& view_camera, const InspectorReference& reference,
                          int width, int height) {
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    if (press_frames_ > 0) {
        // Over what the backend read from the window's real mouse.
        ImGui::GetIO().MousePos = ImVec2(press_x_, press_y_);
        ImGui::GetIO().MouseDown[0] = press_frames_ == 2;
        --press_frames_;
    }
    ImGui::NewFrame();
    const float panel = std::min(kPanelWidth, 0.5f * float(width));
    left_ = float(width) - panel;
    bottom_ = float(height);
    ImGui::SetNextWindowPos(ImVec2(float(width) - panel, 0.0f));
    ImGui::SetNextWindowSize(ImVec2(panel, float(height)));
    ImGui::Begin("Inspector", nullptr,
                 ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
    ImGui::Checkbox("isolate selection (O)", &toggles.isolate);
    draw_tree(scene, selection);
    draw_selected(scene, selection);
    draw_clock(clock);
    draw_stats(scene, history);
    draw_views(toggles);
    draw_reference(reference, toggles);
    draw_lights(scene, toggles);
    draw_camera(scene, view_camera);
    ImGui::End();
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

} // namespace orrery
