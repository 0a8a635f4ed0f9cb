#include "geometry/primitives.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace orrery {
namespace {

struct ParamInfo {
    const char* name;
    bool integer;
    double min; // inclusive for integers, exclusive (> min) for lengths
};

struct PrimitiveInfo {
    PrimitiveKind kind;
    const char* name;
    std::vector<ParamInfo> params;
};

// The one place that says which parameters each primitive takes. Integer bounds keep the
// tessellations meaningful; the upper bound stops a typo from asking for billions of vertices.
constexpr int kMaxDivisions = 1 << 14;

const std::vector<PrimitiveInfo>& primitive_table() {
    static const std::vector<PrimitiveInfo> table = {
        {PrimitiveKind::Plane, "plane", {{"length", false, 0}, {"divisions", true, 1}}},
        {PrimitiveKind::Box, "box", {{"length", false, 0}, {"divisions", true, 1}}},
        {PrimitiveKind::Sphere,
         "sphere",
         {{"radius", false, 0}, {"slices", true, 3}, {"stacks", true, 2}}},
        {PrimitiveKind::Cone,
         "cone",
         {{"radius", false, 0}, {"height", false, 0}, {"slices", true, 3}, {"stacks", true, 1}}},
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

} // namespace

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
    for (const PrimitiveInfo& p : primitive_table())
        out += primitive_usage(p.kind) + "\n";
    return out;
}

std::optional<PrimitiveSpec>
parse_primitive(const std::string& name, const std::vector<std::string>& args, std::string& error) {
    const PrimitiveInfo* found = nullptr;
    for (const PrimitiveInfo& p : primitive_table())
        if (name == p.name) found = &p;
    if (!found) {
        error = "unknown primitive '" + name + "'; known primitives are:\n" + primitive_usage_all();
        return std::nullopt;
    }
    if (args.size() != found->params.size()) {
        error = name + " takes " + std::to_string(found->params.size()) + " parameters (" +
                primitive_usage(found->kind) + "), not " + std::to_string(args.size());
        return std::nullopt;
    }
    PrimitiveSpec spec{found->kind, {}};
    for (size_t i = 0; i < args.size(); ++i) {
        const ParamInfo& p = found->params[i];
        double value = 0;
        if (!parse_number(args[i], value)) {
            error = name + " " + p.name + " must be a number, not '" + args[i] + "'";
            return std::nullopt;
        }
        if (p.integer && (value != std::floor(value) || value < p.min || value > kMaxDivisions)) {
            error = name + " " + p.name + " must be a whole number from " + format_number(p.min) +
                    " to " + std::to_string(kMaxDivisions) + ", not '" + args[i] + "'";
            return std::nullopt;
        }
        if (!p.integer && !(value > p.min)) {
            error = name + " " + p.name + " must be greater than 0, not '" + args[i] + "'";
            return std::nullopt;
        }
        spec.params.push_back(value);
    }
    return spec;
}

uint64_t primitive_triangle_count(const PrimitiveSpec& spec) {
    auto n = [&](size_t i) { return static_cast<uint64_t>(spec.params[i]); };
    switch (spec.kind) {
    case PrimitiveKind::Plane:
        return 2 * n(1) * n(1);
    case PrimitiveKind::Box:
        return 12 * n(1) * n(1);
    case PrimitiveKind::Sphere:
        return 2 * n(1) * (n(2) - 1);
    case PrimitiveKind::Cone:
        return 2 * n(2) * n(3);
    }
    return 0;
}

Mesh tessellate(const PrimitiveSpec& spec) {
    auto f = [&](size_t i) { return static_cast<float>(spec.params[i]); };
    auto n = [&](size_t i) { return static_cast<int>(spec.params[i]); };
    switch (spec.kind) {
    case PrimitiveKind::Plane:
        return make_plane(f(0), n(1));
    case PrimitiveKind::Box:
        return make_box(f(0), n(1));
    case PrimitiveKind::Sphere:
        return make_sphere(f(0), n(1), n(2));
    case PrimitiveKind::Cone:
        return make_cone(f(0), f(1), n(2), n(3));
    }
    return {};
}

std::string primitive_key(const PrimitiveSpec& spec) {
    std::string key = primitive_name(spec.kind);
    for (double p : spec.params)
        key += " " + format_number(p);
    return key;
}

} // namespace orrery
