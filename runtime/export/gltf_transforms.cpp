// Matrices as glTF TRS nodes: one node when the matrix's columns are orthogonal (a rotation
// times a scale), else two from a singular value decomposition (glTF nodes cannot shear, and
// the validator refuses a `matrix` that is not a TRS).
#include "export/gltf_internal.h"

#include <glm/gtc/matrix_access.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>

#include <algorithm>
#include <array>
#include <cmath>

namespace orrery::gltf {
namespace {

constexpr double kOrthogonal = 1e-6; // relative: |ci . cj| <= this * |ci| |cj|

bool is_affine(const glm::dmat4& m) {
    return std::fabs(m[0][3]) < 1e-9 && std::fabs(m[1][3]) < 1e-9 && std::fabs(m[2][3]) < 1e-9 &&
           std::fabs(m[3][3] - 1.0) < 1e-9;
}

bool orthogonal_columns(const glm::dmat3& a) {
    for (int i = 0; i < 3; ++i)
        for (int j = i + 1; j < 3; ++j) {
            const double limit = kOrthogonal * glm::length(a[i]) * glm::length(a[j]);
            if (std::fabs(glm::dot(a[i], a[j])) > limit) return false;
        }
    for (int i = 0; i < 3; ++i)
        if (!(glm::length(a[i]) > 0.0)) return false;
    return true;
}

// A proper rotation (det +1) as a unit quaternion, w >= 0.
glm::dquat rotation_of(const glm::dmat3& r) {
    glm::dquat q = glm::normalize(glm::quat_cast(r));
    if (q.w < 0) q = -q;
    return q;
}

// Eigen decomposition of a symmetric 3x3 matrix by cyclic Jacobi rotations: s = v diag(e) v^T.
void symmetric_eigen(glm::dmat3 s, glm::dmat3& v, glm::dvec3& e) {
    v = glm::dmat3(1.0);
    for (int sweep = 0; sweep < 64; ++sweep) {
        const double off = s[1][0] * s[1][0] + s[2][0] * s[2][0] + s[2][1] * s[2][1];
        if (off < 1e-30 * (s[0][0] * s[0][0] + s[1][1] * s[1][1] + s[2][2] * s[2][2]) + 1e-300)
            break;
        for (int p = 0; p < 2; ++p)
            for (int q = p + 1; q < 3; ++q) {
                if (s[q][p] == 0.0) continue;
                const double theta = (s[q][q] - s[p][p]) / (2.0 * s[q][p]);
                const double t =
                    (theta >= 0 ? 1.0 : -1.0) / (std::fabs(theta) + std::sqrt(theta * theta + 1.0));
                const double c = 1.0 / std::sqrt(t * t + 1.0), sn = t * c;
                glm::dmat3 j(1.0);
                j[p][p] = c, j[q][q] = c, j[q][p] = sn, j[p][q] = -sn;
                s = glm::transpose(j) * s * j;
                v = v * j;
            }
    }
    e = {s[0][0], s[1][1], s[2][2]};
}

// Any unit vector orthogonal to `u`.
glm::dvec3 orthogonal_to(const glm::dvec3& u) {
    const glm::dvec3 axis = std::fabs(u.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    return glm::normalize(glm::cross(u, axis));
}

// a = u diag(sigma) v^T with u, v proper rotations (sigma may have one negative entry).
void svd(const glm::dmat3& a, glm::dmat3& u, glm::dvec3& sigma, glm::dmat3& v) {
    glm::dvec3 e;
    symmetric_eigen(glm::transpose(a) * a, v, e);
    std::array<int, 3> order{0, 1, 2};
    std::sort(order.begin(), order.end(), [&](int x, int y) { return e[x] > e[y]; });
    const glm::dmat3 unsorted = v;
    for (int i = 0; i < 3; ++i)
        v[i] = unsorted[order[i]];
    if (glm::determinant(v) < 0) v[2] = -v[2];
    const double largest = std::sqrt(std::max(e[order[0]], 0.0));
    int rank = 0;
    for (int i = 0; i < 3; ++i) {
        const glm::dvec3 av = a * v[i];
        sigma[i] = glm::length(av);
        if (sigma[i] > 1e-12 * largest && sigma[i] > 0) u[i] = av / sigma[i], rank = i + 1;
    }
    if (rank == 0) u[0] = glm::dvec3(1, 0, 0);
    if (rank <= 1) u[1] = orthogonal_to(u[0]);
    if (rank <= 2) u[2] = glm::cross(u[0], u[1]);
    if (glm::determinant(u) < 0) u[2] = -u[2], sigma[2] = -sigma[2];
}

} // namespace

bool decompose(const glm::dmat4& m, std::vector<Trs>& out) {
    if (!is_affine(m)) return false;
    const glm::dmat3 a(m);
    Trs first;
    first.translation = glm::dvec3(m[3]);
    if (orthogonal_columns(a)) {
        glm::dmat3 r;
        for (int i = 0; i < 3; ++i)
            first.scale[i] = glm::length(a[i]), r[i] = a[i] / first.scale[i];
        if (glm::determinant(r) < 0) first.scale.x = -first.scale.x, r[0] = -r[0];
        first.rotation = rotation_of(r);
        out.push_back(first);
        return true;
    }
    glm::dmat3 u, v;
    svd(a, u, first.scale, v);
    first.rotation = rotation_of(u);
    Trs second;
    second.rotation = rotation_of(glm::transpose(v));
    out.push_back(first);
    out.push_back(second);
    return true;
}

void set_trs(tinygltf::Node& node, const Trs& trs) {
    if (trs.translation != glm::dvec3(0.0))
        node.translation = {trs.translation.x, trs.translation.y, trs.translation.z};
    if (trs.rotation != glm::dquat(1.0, 0.0, 0.0, 0.0))
        node.rotation = {trs.rotation.x, trs.rotation.y, trs.rotation.z, trs.rotation.w};
    if (trs.scale != glm::dvec3(1.0)) node.scale = {trs.scale.x, trs.scale.y, trs.scale.z};
}

glm::dmat4 to_dmat4(const fb::Mat4& m) {
    glm::dmat4 out;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            out[c][r] = m.m()->Get(c * 4 + r);
    return out;
}

glm::dvec3 to_dvec3(const fb::Vec3& v) {
    return {v.x(), v.y(), v.z()};
}

tinygltf::Value number_array(std::initializer_list<double> values) {
    tinygltf::Value::Array array;
    for (double v : values)
        array.emplace_back(v);
    return tinygltf::Value(std::move(array));
}

} // namespace orrery::gltf
