// The animation: each Spin op's node gets a rotation channel, each Curve op's node a
// translation channel (and a rotation channel when it aligns the object to the curve), all
// LINEAR, keyed at evenly spaced times: `s` keys per spin period, `s` per Catmull-Rom segment
// (so the curve's points are keys), repeated over the exported duration. The keys are the
// runtime's own values (schema/animation.h) at those times; `s` is the smallest power of two
// whose error between keys stays within the op's share of the tolerance, the error measured
// as a viewer that interpolates quaternions component-wise (nlerp, the coarser of the two
// readings of LINEAR rotation) would show it.
#include "anim/curve_op.h"
#include "export/gltf_internal.h"

#include "animation.h"

#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <tuple>

namespace orrery::gltf {
namespace {

// Bounds on the work and the output an untrusted or extreme blob can ask for.
constexpr uint32_t kMaxKeysPerPeriod = 1u << 20;
constexpr double kMaxKeyframes = 2e7; // over all channels: about 300 MB of floats

// The compressed export's key precision (the quaternion filter's bits per component, the
// exponential filter's mantissa bits).
constexpr int kRotationBits = 16;
constexpr int kTranslationBits = 16;

struct Pose {
    glm::dvec3 translation;
    glm::dquat rotation;
};

struct OpSampling {
    const fb::AnimOp* op = nullptr;
    uint32_t samples = 0; // keys per period (spin) or per segment (curve)
    double error = 0.0;   // estimated, scene units
    uint32_t keys_per_period() const {
        return op->kind() == fb::AnimOpKind::Spin ? samples : samples * op->count();
    }
};

Pose pose(const fb::Scene& scene, const fb::AnimOp& op, double time) {
    glm::mat4 m;
    if (op.kind() == fb::AnimOpKind::Spin) {
        const fb::Vec3& a = op.axis();
        m = anim::spin_matrix({a.x(), a.y(), a.z()}, op.period(), time);
    } else {
        // `op` lies in the scene's op table: its place there names its course frames.
        const auto index = static_cast<uint32_t>(&op - scene.anim_ops()->Get(0));
        m = curve_op_matrix(scene, op, course_frames_of(scene, index), time);
    }
    const glm::dmat4 d(m);
    return {glm::dvec3(d[3]), glm::normalize(glm::quat_cast(glm::dmat3(d)))};
}

double angle_between(const glm::dquat& a, const glm::dquat& b) {
    return 2.0 * std::acos(std::min(1.0, std::fabs(glm::dot(a, b))));
}

// The largest error over one period with `keys` keys, in scene units: translation scaled by
// `scale` (what the transforms above can stretch it by), rotation by `reach`.
double sampling_error(const fb::Scene& scene, const fb::AnimOp& op, uint32_t keys, double scale,
                      double reach) {
    const double step = op.period() / keys;
    double worst = 0.0;
    Pose a = pose(scene, op, 0.0);
    for (uint32_t j = 0; j < keys; ++j) {
        const Pose b = pose(scene, op, (j + 1) * step);
        const glm::dquat qb = glm::dot(a.rotation, b.rotation) < 0 ? -b.rotation : b.rotation;
        for (double u : {0.25, 0.5, 0.75}) {
            const Pose truth = pose(scene, op, (j + u) * step);
            const glm::dvec3 t = glm::mix(a.translation, b.translation, u);
            const glm::dquat q = glm::normalize(a.rotation * (1 - u) + qb * u);
            worst = std::max(worst, scale * glm::length(t - truth.translation) +
                                        reach * angle_between(q, truth.rotation));
        }
        a = b;
    }
    return worst;
}

double frobenius(const glm::dmat4& m) {
    double sum = 0;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r)
            sum += m[c][r] * m[c][r];
    return std::sqrt(sum);
}

// Per blob node: a bound on how much its world matrix can stretch a length (static nodes
// their own; animated ones their parent's times their Matrix ops': spins and curves are rigid)
// and the number of Spin and Curve ops above and at it.
void node_bounds(const fb::Scene& scene, std::vector<double>& stretch, std::vector<int>& depth) {
    const auto& nodes = *scene.nodes();
    stretch.resize(nodes.size());
    depth.resize(nodes.size());
    for (uint32_t i = 0; i < nodes.size(); ++i) {
        const fb::Node& n = *nodes.Get(i);
        double s = n.op_count() == 0 || n.parent() < 0 ? 1.0 : stretch[n.parent()];
        int d = n.parent() >= 0 ? depth[n.parent()] : 0;
        if (n.op_count() == 0) s = frobenius(to_dmat4(n.world()));
        for (uint32_t k = 0; k < n.op_count(); ++k) {
            const fb::AnimOp& op = *scene.anim_ops()->Get(n.first_op() + k);
            if (op.kind() == fb::AnimOpKind::Matrix)
                s *= frobenius(to_dmat4(*scene.matrices()->Get(op.index())));
            else
                ++d;
        }
        stretch[i] = s, depth[i] = d;
    }
}

// The stretch applied to op `k` of `node`: the parent's and the Matrix ops before it.
double stretch_before(const fb::Scene& scene, uint32_t node, uint32_t k,
                      const std::vector<double>& stretch) {
    const fb::Node& n = *scene.nodes()->Get(node);
    double s = n.parent() >= 0 ? stretch[n.parent()] : 1.0;
    for (uint32_t j = 0; j < k; ++j) {
        const fb::AnimOp& op = *scene.anim_ops()->Get(n.first_op() + j);
        if (op.kind() == fb::AnimOpKind::Matrix)
            s *= frobenius(to_dmat4(*scene.matrices()->Get(op.index())));
    }
    return s;
}

std::vector<OpSampling> choose_samples(const fb::Scene& scene, const std::vector<OpNode>& ops,
                                       const GltfExportOptions& options, double tolerance,
                                       double reach) {
    std::vector<double> stretch;
    std::vector<int> depth;
    node_bounds(scene, stretch, depth);
    const int deepest = std::max(1, *std::max_element(depth.begin(), depth.end()));
    const double budget = tolerance / deepest;
    std::vector<OpSampling> out;
    for (const OpNode& o : ops) {
        const fb::Node& n = *scene.nodes()->Get(o.blob_node);
        OpSampling s;
        s.op = scene.anim_ops()->Get(n.first_op() + o.op);
        const bool spin = s.op->kind() == fb::AnimOpKind::Spin;
        const double scale = stretch_before(scene, o.blob_node, o.op, stretch);
        s.samples = options.samples_per_segment > 0 ? options.samples_per_segment : 1;
        if (spin) s.samples = std::max(s.samples, 4u); // keys under 180 degrees apart
        s.error = sampling_error(scene, *s.op, s.keys_per_period(), scale, reach);
        while (options.samples_per_segment == 0 && s.error > budget && s.samples < 4096 &&
               s.keys_per_period() < kMaxKeysPerPeriod) {
            s.samples *= 2;
            s.error = sampling_error(scene, *s.op, s.keys_per_period(), scale, reach);
        }
        out.push_back(s);
    }
    return out;
}

// The scene's loop: the least common multiple of the periods when that is at most ten times
// the longest, else the longest.
double scene_duration(const std::vector<OpSampling>& ops) {
    double longest = 0;
    for (const OpSampling& s : ops)
        longest = std::max(longest, double(s.op->period()));
    for (int m = 1; m <= 10; ++m) {
        const double d = longest * m;
        bool all = true;
        for (const OpSampling& s : ops) {
            const double cycles = d / s.op->period();
            all = all && std::fabs(cycles - std::round(cycles)) < 1e-6 * cycles;
        }
        if (all) return d;
    }
    return longest;
}

// Key times over [0, duration]: every period / keys, and the duration itself; as floats,
// strictly increasing.
std::vector<float> key_times(double period, uint32_t keys, double duration) {
    std::vector<float> out;
    const double step = period / keys;
    const uint64_t count = uint64_t(std::floor(duration / step + 1e-6));
    for (uint64_t j = 0; j <= count; ++j) {
        const float t = float(std::min(j * step, duration));
        if (out.empty() || t > out.back()) out.push_back(t);
    }
    if (float(duration) > out.back()) out.push_back(float(duration));
    return out;
}

int add_times(Builder& b, const std::vector<float>& times) {
    const int index =
        b.compress
            ? add_meshopt_accessor(b, times.data(), times.size(), 4, TINYGLTF_COMPONENT_TYPE_FLOAT,
                                   TINYGLTF_TYPE_SCALAR, MeshoptFilter::None, 0)
            : add_accessor(b, times.data(), times.size(), TINYGLTF_COMPONENT_TYPE_FLOAT,
                           TINYGLTF_TYPE_SCALAR, 0);
    b.model.accessors[index].minValues = {times.front()};
    b.model.accessors[index].maxValues = {times.back()};
    return index;
}

// Rotations as 16-bit normalised shorts through the quaternion filter (the decoder rebuilds
// the largest component as positive, so neighbouring keys may lie in opposite hemispheres:
// glTF's LINEAR rotation is a slerp, which takes the shorter way between them); translations
// as floats through the exponential filter, a mantissa of kTranslationBits bits shared by x,
// y and z (an error of at most 2^(1 - kTranslationBits) of the largest of the three).
int add_compressed_keys(Builder& b, const std::vector<float>& values, int type) {
    if (type == TINYGLTF_TYPE_VEC4) {
        const std::vector<int16_t> q = quaternions(values, kRotationBits);
        const int index =
            add_meshopt_accessor(b, q.data(), values.size() / 4, 8, TINYGLTF_COMPONENT_TYPE_SHORT,
                                 type, MeshoptFilter::Quaternion, 0);
        b.model.accessors[index].normalized = true;
        return index;
    }
    const std::vector<uint32_t> e = exponential3(values, kTranslationBits);
    return add_meshopt_accessor(b, e.data(), values.size() / 3, 12, TINYGLTF_COMPONENT_TYPE_FLOAT,
                                type, MeshoptFilter::Exponential, 0);
}

void add_channel(Builder& b, tinygltf::Animation& animation, int node, const char* path, int input,
                 const std::vector<float>& values, int type) {
    const int components = type == TINYGLTF_TYPE_VEC4 ? 4 : 3;
    tinygltf::AnimationSampler sampler;
    sampler.input = input;
    sampler.output = b.compress ? add_compressed_keys(b, values, type)
                                : add_accessor(b, values.data(), values.size() / components,
                                               TINYGLTF_COMPONENT_TYPE_FLOAT, type, 0);
    sampler.interpolation = "LINEAR";
    animation.samplers.push_back(sampler);
    tinygltf::AnimationChannel channel;
    channel.sampler = int(animation.samplers.size() - 1);
    channel.target_node = node;
    channel.target_path = path;
    animation.channels.push_back(channel);
}

// The op's channels, keyed at `times`; sets the node's own TRS to the pose at t = 0.
void add_op_channels(Builder& b, const fb::Scene& scene, tinygltf::Animation& animation,
                     const OpNode& target, const fb::AnimOp& op, int input,
                     const std::vector<float>& times) {
    std::vector<float> translations, rotations;
    glm::dquat previous(1, 0, 0, 0);
    for (float t : times) {
        const Pose p = pose(scene, op, t);
        const glm::dquat q = glm::dot(previous, p.rotation) < 0 ? -p.rotation : p.rotation;
        previous = q;
        translations.insert(translations.end(), {float(p.translation.x), float(p.translation.y),
                                                 float(p.translation.z)});
        rotations.insert(rotations.end(), {float(q.x), float(q.y), float(q.z), float(q.w)});
    }
    tinygltf::Node& node = b.model.nodes[target.gltf];
    const bool rotates = op.kind() == fb::AnimOpKind::Spin || op.align();
    const bool moves = op.kind() == fb::AnimOpKind::Curve;
    if (moves) {
        node.translation = {translations[0], translations[1], translations[2]};
        add_channel(b, animation, target.gltf, "translation", input, translations,
                    TINYGLTF_TYPE_VEC3);
    }
    if (rotates) {
        node.rotation = {rotations[0], rotations[1], rotations[2], rotations[3]};
        add_channel(b, animation, target.gltf, "rotation", input, rotations, TINYGLTF_TYPE_VEC4);
    }
}

// An estimate of the largest error of any blob node: the sum of its ops' and its ancestors'.
double chain_error(const fb::Scene& scene, const std::vector<OpNode>& ops,
                   const std::vector<OpSampling>& sampling) {
    std::vector<double> own(scene.nodes()->size(), 0.0), total(own.size(), 0.0);
    for (size_t k = 0; k < ops.size(); ++k)
        own[ops[k].blob_node] += sampling[k].error;
    double worst = 0;
    for (uint32_t i = 0; i < own.size(); ++i) {
        const int parent = scene.nodes()->Get(i)->parent();
        total[i] = own[i] + (parent >= 0 ? total[parent] : 0.0);
        worst = std::max(worst, total[i]);
    }
    return worst;
}

// The keyframes the channels would take, or an error naming the op that takes the most.
Result<void> check_size(const fb::Scene& scene, const std::vector<OpNode>& animated,
                        const std::vector<OpSampling>& sampling, double duration) {
    double total = 0, most = 0;
    size_t worst = 0;
    for (size_t k = 0; k < sampling.size(); ++k) {
        const double keys = duration / sampling[k].op->period() * sampling[k].keys_per_period();
        total +=
            keys *
            (sampling[k].op->kind() == fb::AnimOpKind::Curve && sampling[k].op->align() ? 2 : 1);
        if (keys > most) most = keys, worst = k;
    }
    if (total <= kMaxKeyframes) return {};
    const fb::Node& node = *scene.nodes()->Get(animated[worst].blob_node);
    // As a double: a period of 1e-30 s asks for more keyframes than any integer type holds.
    char keyframes[32];
    std::snprintf(keyframes, sizeof keyframes, "%.4g", total);
    return Error{std::string("the animation would take ") + keyframes + " keyframes over " +
                 std::to_string(duration) + " s (the most for the op with a period of " +
                 std::to_string(sampling[worst].op->period()) + " s on the group at line " +
                 std::to_string(node.source_line()) + "); give a shorter --duration, a larger " +
                 "--tolerance or fewer --samples"};
}

} // namespace

Result<void> add_animation(Builder& b, const fb::Scene& scene, const std::vector<OpNode>& animated,
                           const GltfExportOptions& options, GltfExportStats& stats) {
    const fb::Bounds& bounds = *scene.scene_bounds();
    const double diagonal =
        std::max(glm::length(to_dvec3(bounds.max()) - to_dvec3(bounds.min())), 1e-9);
    stats.tolerance = options.tolerance * diagonal;
    if (animated.empty()) return {};
    const std::vector<OpSampling> sampling =
        choose_samples(scene, animated, options, stats.tolerance, diagonal);
    const double duration = options.duration > 0 ? options.duration : scene_duration(sampling);
    if (Result<void> fits = check_size(scene, animated, sampling, duration); !fits) return fits;
    tinygltf::Animation animation;
    animation.name = "orrery";
    std::map<std::tuple<float, uint32_t>, std::pair<int, std::vector<float>>> inputs;
    stats.min_samples = UINT32_MAX;
    for (size_t k = 0; k < animated.size(); ++k) {
        const OpSampling& s = sampling[k];
        auto key = std::make_tuple(s.op->period(), s.keys_per_period());
        auto found = inputs.find(key);
        if (found == inputs.end()) {
            std::vector<float> times = key_times(s.op->period(), s.keys_per_period(), duration);
            const int input = add_times(b, times);
            found = inputs.emplace(key, std::make_pair(input, std::move(times))).first;
        }
        const size_t before = animation.channels.size();
        add_op_channels(b, scene, animation, animated[k], *s.op, found->second.first,
                        found->second.second);
        stats.keyframes += found->second.second.size() * (animation.channels.size() - before);
        stats.min_samples = std::min(stats.min_samples, s.samples);
        stats.max_samples = std::max(stats.max_samples, s.samples);
    }
    stats.channels = animation.channels.size();
    stats.duration = duration;
    stats.max_error = chain_error(scene, animated, sampling);
    b.model.animations.push_back(std::move(animation));
    return {};
}

} // namespace orrery::gltf
