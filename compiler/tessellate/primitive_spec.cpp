#include "tessellate/primitives.h"

#include "ir/limits.h"
#include "tessellate/grid_primitives.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace orrery {
namespace {

enum class ParamType {
    Length, // a number > 0
    Offset, // a number >= 0
    Count,  // a whole number from `min` to kMaxDivisions
    File    // a path
};

struct ParamInfo {
    const char* name;
    ParamType type;
    double min = 0; // for counts
};

struct PrimitiveInfo {
    PrimitiveKind kind;
    const char* name;
    std::vector<ParamInfo> params;
};

// The one place that says which parameters each primitive takes. Integer bounds keep the
// tessellations meaningful; the upper bound (ir/limits.h) stops a typo from asking for
// billions of vertices.

const std::vector<PrimitiveInfo>& primitive_table() {
    constexpr ParamType L = ParamType::Length, O = ParamType::Offset, C = ParamType::Count,
                        F = ParamType::File;
    static const std::vector<PrimitiveInfo> table = {
        {PrimitiveKind::Plane, "plane", {{"length", L}, {"divisions", C, 1}}},
        {PrimitiveKind::Box, "box", {{"length", L}, {"divisions", C, 1}}},
        {PrimitiveKind::Sphere, "sphere", {{"radius", L}, {"slices", C, 3}, {"stacks", C, 2}}},
        {PrimitiveKind::Cone,
         "cone",
         {{"radius", L}, {"height", L}, {"slices", C, 3}, {"stacks", C, 1}}},
        {PrimitiveKind::Torus,
         "torus",
         {{"radius", L}, {"tube", L}, {"slices", C, 3}, {"stacks", C, 3}}},
        {PrimitiveKind::Cylinder,
         "cylinder",
         {{"radius", L}, {"height", L}, {"slices", C, 3}, {"stacks", C, 1}}},
        {PrimitiveKind::Ring, "ring", {{"inner", O}, {"outer", L}, {"slices", C, 3}}},
        {PrimitiveKind::Disc, "disc", {{"radius", L}, {"slices", C, 3}}},
        {PrimitiveKind::Patch, "patch", {{"file", F}, {"tessellation", C, 1}}},
        // The 2021/22 tests spell it this way.
        {PrimitiveKind::Patch, "bezier", {{"file", F}, {"tessellation", C, 1}}},
    };
    return table;
}

const PrimitiveInfo& info(PrimitiveKind kind) {
    for (const PrimitiveInfo& p : primitive_table())
        if (p.kind == kind) return p;
    return primitive_table().front();
}

bool parse_number(const std::string& text, double& out) {
    errno = 0;
    char* end = nullptr;
    out = std::strtod(text.c_str(), &end);
    return !text.empty() && end == text.c_str() + text.size() && errno != ERANGE &&
           std::isfinite(out);
}

std::string format_number(double value) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.9g", value);
    return buffer;
}

// The patch file's control points. Its errors name the file (and the line), since they are
// reported where the primitive is named.
Result<PatchSet> load_patch_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return Error{"cannot open the patch file '" + path + "'"};
    std::error_code ec;
    const uint64_t size = std::filesystem::file_size(path, ec);
    if (!ec && size > kMaxPatchFileBytes)
        return Error{path + ": the patch file is " + std::to_string(size) +
                     " bytes, more than the " + byte_size_text(kMaxPatchFileBytes) +
                     " orreryc allows"};
    std::ostringstream text;
    text << in.rdbuf();
    Result<PatchSet> set = parse_patch_file(text.str());
    if (!set) return Error{path + ":" + std::to_string(set.error().line) + ": " + set.error().what};
    return set;
}

} // namespace

std::vector<std::string> primitive_parameters(const std::string& name) {
    for (const PrimitiveInfo& p : primitive_table()) {
        if (name != p.name) continue;
        std::vector<std::string> names;
        for (const ParamInfo& param : p.params)
            names.push_back(param.name);
        return names;
    }
    return {};
}

const char* primitive_name(PrimitiveKind kind) {
    return info(kind).name;
}

std::string primitive_usage(PrimitiveKind kind) {
    std::string usage = info(kind).name;
    for (const ParamInfo& p : info(kind).params)
        usage += std::string(" ") + p.name;
    return usage;
}

std::string primitive_usage_all() {
    std::string out;
    for (const PrimitiveInfo& p : primitive_table()) {
        out += p.name;
        for (const ParamInfo& param : p.params)
            out += std::string(" ") + param.name;
        out += "\n";
    }
    return out;
}

Result<PrimitiveSpec> parse_primitive(const std::string& name,
                                      const std::vector<std::string>& args) {
    const PrimitiveInfo* found = nullptr;
    for (const PrimitiveInfo& p : primitive_table())
        if (name == p.name) found = &p;
    if (!found)
        return Error{"unknown primitive '" + name + "'; known primitives are:\n" +
                     primitive_usage_all()};
    if (args.size() != found->params.size())
        return Error{name + " takes " + std::to_string(found->params.size()) + " parameters (" +
                     primitive_usage(found->kind) + "), not " + std::to_string(args.size())};
    PrimitiveSpec spec{found->kind, {}, {}, {}};
    for (size_t i = 0; i < args.size(); ++i) {
        const ParamInfo& p = found->params[i];
        if (p.type == ParamType::File) {
            spec.file = args[i];
            continue;
        }
        double value = 0;
        if (!parse_number(args[i], value))
            return Error{name + " " + p.name + " must be a number, not '" + args[i] + "'"};
        if (p.type == ParamType::Count && value == std::floor(value) && value > kMaxDivisions)
            return Error{name + " " + p.name + " " + args[i] + " is more than the " +
                         std::to_string(kMaxDivisions) + " orreryc allows"};
        const bool bad_count =
            p.type == ParamType::Count &&
            (value != std::floor(value) || value < p.min || value > kMaxDivisions);
        if (bad_count)
            return Error{name + " " + p.name + " must be a whole number from " +
                         format_number(p.min) + " to " + std::to_string(kMaxDivisions) + ", not '" +
                         args[i] + "'"};
        if ((p.type == ParamType::Length && !(value > 0)) ||
            (p.type == ParamType::Offset && !(value >= 0)))
            return Error{name + " " + p.name + " must be " +
                         (p.type == ParamType::Length ? "greater than 0" : "0 or more") +
                         ", not '" + args[i] + "'"};
        spec.params.push_back(value);
    }
    if (spec.kind == PrimitiveKind::Ring && !(spec.params[1] > spec.params[0]))
        return Error{"ring outer radius must be greater than its inner radius"};
    if (spec.kind == PrimitiveKind::Patch) {
        Result<PatchSet> patches = load_patch_file(spec.file);
        if (!patches) return patches.error();
        spec.patches = std::move(patches).value();
    }
    return spec;
}

namespace {

// Calls f with the spec's grid (grid_primitives.h); not for a patch.
template <typename F> auto with_grid(const PrimitiveSpec& spec, F&& f) {
    auto x = [&](size_t i) { return static_cast<float>(spec.params[i]); };
    auto n = [&](size_t i) { return static_cast<int>(spec.params[i]); };
    switch (spec.kind) {
    case PrimitiveKind::Plane:
        return f(PlaneGrid{x(0), n(1)});
    case PrimitiveKind::Box:
        return f(BoxGrid{x(0), n(1)});
    case PrimitiveKind::Sphere:
        return f(SphereGrid{x(0), n(1), n(2)});
    case PrimitiveKind::Cone:
        return f(ConeGrid{x(0), x(1), n(2), n(3)});
    case PrimitiveKind::Torus:
        return f(TorusGrid{x(0), x(1), n(2), n(3)});
    case PrimitiveKind::Cylinder:
        return f(CylinderGrid{x(0), x(1), n(2), n(3)});
    case PrimitiveKind::Ring:
        return f(RingGrid{x(0), x(1), n(2)});
    case PrimitiveKind::Disc:
    case PrimitiveKind::Patch:
        break;
    }
    return f(RingGrid{0.0f, x(0), n(1)}); // the disc
}

} // namespace

uint64_t primitive_triangle_count(const PrimitiveSpec& spec) {
    if (spec.kind == PrimitiveKind::Patch)
        return patch_triangle_count(spec.patches, static_cast<int>(spec.params[0]));
    return with_grid(spec, [](const auto& grid) { return grid.triangle_count(); });
}

Mesh tessellate(const PrimitiveSpec& spec) {
    if (spec.kind == PrimitiveKind::Patch)
        return tessellate_patches(spec.patches, static_cast<int>(spec.params[0]));
    return with_grid(spec, [](const auto& grid) { return make_grid_mesh(grid); });
}

TessellationPlan plan_tessellation(const PrimitiveSpec& spec) {
    if (spec.kind == PrimitiveKind::Patch) {
        const int tessellation = static_cast<int>(spec.params[0]);
        const PatchPlan plan = plan_patches(spec.patches, tessellation);
        return {plan.vertex_count, patch_triangle_count(spec.patches, tessellation), plan.bounds};
    }
    return with_grid(spec, [](const auto& grid) {
        return TessellationPlan{grid.vertex_count(), grid.triangle_count(), grid_bounds(grid)};
    });
}

void tessellate_into(const PrimitiveSpec& spec, Vertex* vertices, uint32_t* indices) {
    if (spec.kind == PrimitiveKind::Patch)
        return tessellate_patches_into(spec.patches, static_cast<int>(spec.params[0]), vertices,
                                       indices);
    with_grid(spec, [&](const auto& grid) { grid.tessellate({vertices, indices, nullptr}); });
}

std::string primitive_key(const PrimitiveSpec& spec) {
    std::string key = primitive_name(spec.kind);
    if (!spec.file.empty()) key += " " + spec.file;
    for (double p : spec.params)
        key += " " + format_number(p);
    return key;
}

} // namespace orrery
