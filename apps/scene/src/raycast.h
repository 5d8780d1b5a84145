// raycast.h - the scene renderer's ray caster: primitives, their ray intersections, procedural textures.
//
// Written by hand because OpenCV has no 3D renderer, and an OpenGL context
// would tie the tests to a GPU/display; a ray caster of a few dozen analytic
// primitives is small, exact (the truth is the same geometry) and fast enough.
#ifndef HOT_SCENE_RAYCAST_H
#define HOT_SCENE_RAYCAST_H

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "scene/scene.h"

namespace hot::scene::detail {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

constexpr double kNoHit = std::numeric_limits<double>::infinity();

// ---------------------------------------------------------------- textures

enum class TextureKind { Plain, Noise, Checker, Stripes, Grain };

/// A surface's look. Albedos are linear RGB in 0..1. The texture lives in the
/// primitive's own coordinates [cm], so both cameras see the same pattern and
/// it moves with the object.
struct Material {
    Vec3 albedo = Vec3(0.5, 0.5, 0.5);
    Vec3 albedo2 = Vec3(0.3, 0.3, 0.3);  ///< second colour of checker / stripes
    TextureKind texture = TextureKind::Noise;
    double scaleCm = 4;                  ///< feature size of the pattern
    double contrast = 0.3;               ///< brightness modulation by noise, 0..1 (keeps chromaticity)
};

/// Integer lattice hash -> [0, 1). (A few multiplies; std::hash would be slower and not portable.)
inline double latticeValue(int x, int y, int z, std::uint32_t seed)
{
    std::uint32_t h = seed ^ (static_cast<std::uint32_t>(x) * 73856093u) ^
                      (static_cast<std::uint32_t>(y) * 19349663u) ^ (static_cast<std::uint32_t>(z) * 83492791u);
    h ^= h >> 16; h *= 0x7feb352du; h ^= h >> 15; h *= 0x846ca68bu; h ^= h >> 16;
    return (h & 0xffffff) * (1.0 / 16777216.0);
}

/// Value noise in 3D (trilinear over a hashed lattice, smoothstep weights), range [0, 1).
inline double valueNoise(const Vec3 &p, std::uint32_t seed)
{
    const double fx = std::floor(p.x()), fy = std::floor(p.y()), fz = std::floor(p.z());
    const int ix = static_cast<int>(fx), iy = static_cast<int>(fy), iz = static_cast<int>(fz);
    double tx = p.x() - fx, ty = p.y() - fy, tz = p.z() - fz;
    tx = tx * tx * (3 - 2 * tx); ty = ty * ty * (3 - 2 * ty); tz = tz * tz * (3 - 2 * tz);
    auto lerp = [](double a, double b, double t) { return a + (b - a) * t; };
    const double c00 = lerp(latticeValue(ix, iy, iz, seed), latticeValue(ix + 1, iy, iz, seed), tx);
    const double c10 = lerp(latticeValue(ix, iy + 1, iz, seed), latticeValue(ix + 1, iy + 1, iz, seed), tx);
    const double c01 = lerp(latticeValue(ix, iy, iz + 1, seed), latticeValue(ix + 1, iy, iz + 1, seed), tx);
    const double c11 = lerp(latticeValue(ix, iy + 1, iz + 1, seed), latticeValue(ix + 1, iy + 1, iz + 1, seed), tx);
    return lerp(lerp(c00, c10, ty), lerp(c01, c11, ty), tz);
}

/// Two octaves of value noise, range about [0, 1).
inline double fractalNoise(const Vec3 &p, std::uint32_t seed)
{
    return 0.65 * valueNoise(p, seed) + 0.35 * valueNoise(p * 2.7 + Vec3(17.1, 3.3, 9.7), seed + 1);
}

/// Albedo of `material` at `local` (the primitive's coordinates, cm).
inline Vec3 albedoAt(const Material &material, const Vec3 &local, std::uint32_t seed)
{
    const Vec3 q = local / material.scaleCm;
    Vec3 base = material.albedo;
    switch (material.texture) {
    case TextureKind::Plain:
        return base;
    case TextureKind::Noise:
        break;
    case TextureKind::Checker: {
        const long parity = static_cast<long>(std::floor(q.x())) + static_cast<long>(std::floor(q.y())) +
                            static_cast<long>(std::floor(q.z()));
        if (parity & 1) base = material.albedo2;
        break;
    }
    case TextureKind::Stripes: {
        const double s = 0.5 + 0.5 * std::sin(2 * M_PI * q.x());
        base = material.albedo2 + (material.albedo - material.albedo2) * (s > 0.5 ? 1.0 : 0.0);
        break;
    }
    case TextureKind::Grain: {
        // wood: rings along y, wobbled by noise; brightness only, so the chromaticity stays
        const double ring = 0.5 + 0.5 * std::sin(2 * M_PI * (q.y() + 1.5 * valueNoise(q * 0.3, seed + 7)));
        base = material.albedo * (0.85 + 0.3 * ring);
        break;
    }
    }
    const double n = fractalNoise(q * 2.0, seed);
    return base * (1.0 + material.contrast * (2.0 * n - 1.0));
}

// -------------------------------------------------------------- primitives

enum class Shape { Rect, Box, Ellipsoid, Capsule };

/// One analytic surface. `axes` columns are the primitive's local x, y, z in
/// the world; `half` is the rectangle's half sizes (x, y), the box's half
/// sizes or the ellipsoid's radii [cm]; a capsule runs from `a` to `b`.
struct Primitive {
    Shape shape = Shape::Ellipsoid;
    ObjectId id = ObjectId::None;
    int material = 0;
    std::uint32_t textureSeed = 0;
    Vec3 centre = Vec3::Zero();
    Mat3 axes = Mat3::Identity();
    Vec3 half = Vec3::Ones();
    Vec3 a = Vec3::Zero(), b = Vec3::Zero();
    double radius = 0;
    /// A head's hair: where inHairCap(local), the surface shows `capMaterial`
    /// and the id map `capId`, so the head keeps its exact ellipsoid outline.
    int capMaterial = -1;
    ObjectId capId = ObjectId::None;
    // derived by finalize()
    Mat3 toUnit = Mat3::Identity();  ///< ellipsoid: world offset -> unit-sphere coordinates
    Vec3 boundCentre = Vec3::Zero();
    double boundRadius = 0;
};

/// The hair region of a head ellipsoid (local coordinates [cm], y up, z away
/// from the camera): above the hairline at 5 cm over the centre, and the back
/// of the head down to 6 cm below it.
inline bool inHairCap(const Vec3 &local)
{
    return local.y() > 5.0 || (local.z() > 1.0 && local.y() > -6.0);
}

/// Computes the derived fields (call after setting the geometry).
inline void finalize(Primitive &p)
{
    switch (p.shape) {
    case Shape::Rect:
        p.boundCentre = p.centre;
        p.boundRadius = std::hypot(p.half.x(), p.half.y());
        break;
    case Shape::Box:
        p.boundCentre = p.centre;
        p.boundRadius = p.half.norm();
        break;
    case Shape::Ellipsoid:
        p.toUnit = p.half.cwiseInverse().asDiagonal() * p.axes.transpose();
        p.boundCentre = p.centre;
        p.boundRadius = p.half.maxCoeff();
        break;
    case Shape::Capsule: {
        p.centre = 0.5 * (p.a + p.b);
        p.boundCentre = p.centre;
        p.boundRadius = 0.5 * (p.b - p.a).norm() + p.radius;
        // a stable local frame along the axis, for the solid texture
        Vec3 w = p.b - p.a;
        w = w.norm() > 1e-9 ? Vec3(w.normalized()) : Vec3(Vec3::UnitY());
        Vec3 u = std::fabs(w.z()) < 0.9 ? Vec3(Vec3::UnitZ().cross(w).normalized()) : Vec3(Vec3::UnitX().cross(w).normalized());
        p.axes.col(0) = u;
        p.axes.col(1) = w;
        p.axes.col(2) = u.cross(w);
        break;
    }
    }
}

/// Distance along the unit ray (o, d) to the first hit in front (t > 1e-6), or kNoHit.
inline double intersect(const Primitive &p, const Vec3 &o, const Vec3 &d)
{
    constexpr double kEps = 1e-6;
    switch (p.shape) {
    case Shape::Rect: {
        const Vec3 n = p.axes.col(2);
        const double denom = n.dot(d);
        if (std::fabs(denom) < 1e-12) return kNoHit;
        const double t = n.dot(p.centre - o) / denom;
        if (t <= kEps) return kNoHit;
        const Vec3 q = o + t * d - p.centre;
        if (std::fabs(q.dot(p.axes.col(0))) > p.half.x() || std::fabs(q.dot(p.axes.col(1))) > p.half.y())
            return kNoHit;
        return t;
    }
    case Shape::Box: {
        const Vec3 ol = p.axes.transpose() * (o - p.centre);
        const Vec3 dl = p.axes.transpose() * d;
        double tNear = -kNoHit, tFar = kNoHit;
        for (int k = 0; k < 3; ++k) {
            if (std::fabs(dl[k]) < 1e-12) {
                if (std::fabs(ol[k]) > p.half[k]) return kNoHit;
                continue;
            }
            double t1 = (-p.half[k] - ol[k]) / dl[k], t2 = (p.half[k] - ol[k]) / dl[k];
            if (t1 > t2) std::swap(t1, t2);
            tNear = std::max(tNear, t1);
            tFar = std::min(tFar, t2);
            if (tNear > tFar) return kNoHit;
        }
        if (tNear > kEps) return tNear;
        return tFar > kEps ? tFar : kNoHit;
    }
    case Shape::Ellipsoid: {
        const Vec3 ou = p.toUnit * (o - p.centre);
        const Vec3 du = p.toUnit * d;
        const double a = du.squaredNorm(), b = ou.dot(du), c = ou.squaredNorm() - 1.0;
        const double disc = b * b - a * c;
        if (disc < 0) return kNoHit;
        const double s = std::sqrt(disc);
        double t = (-b - s) / a;
        if (t <= kEps) t = (-b + s) / a;
        return t > kEps ? t : kNoHit;
    }
    case Shape::Capsule: {
        // Inigo Quilez's capsule intersection (body, then the nearer cap sphere)
        const Vec3 ba = p.b - p.a, oa = o - p.a;
        const double baba = ba.dot(ba), bard = ba.dot(d), baoa = ba.dot(oa);
        const double rdoa = d.dot(oa), oaoa = oa.dot(oa);
        const double qa = baba - bard * bard;
        const double qb = baba * rdoa - baoa * bard;
        const double qc = baba * oaoa - baoa * baoa - p.radius * p.radius * baba;
        const double h = qb * qb - qa * qc;
        if (h < 0) return kNoHit;  // misses the infinite cylinder, so the capsule too
        auto capHit = [&](const Vec3 &oc) {
            const double cb = d.dot(oc), hc = cb * cb - (oc.dot(oc) - p.radius * p.radius);
            if (hc <= 0) return kNoHit;
            const double t = -cb - std::sqrt(hc);
            return t > kEps ? t : kNoHit;
        };
        if (qa < 1e-12)  // ray along the axis: only the caps can be hit first
            return std::min(capHit(oa), capHit(Vec3(o - p.b)));
        const double t = (-qb - std::sqrt(h)) / qa;
        const double y = baoa + t * bard;
        if (y > 0 && y < baba) return t > kEps ? t : kNoHit;
        return capHit(y <= 0 ? oa : Vec3(o - p.b));
    }
    }
    return kNoHit;
}

/// Outward surface normal (unit, world) and texture coordinates at the hit point `x` of `p`.
inline void surfaceAt(const Primitive &p, const Vec3 &x, Vec3 &normal, Vec3 &local)
{
    switch (p.shape) {
    case Shape::Rect:
        normal = p.axes.col(2);
        local = p.axes.transpose() * (x - p.centre);
        return;
    case Shape::Box: {
        local = p.axes.transpose() * (x - p.centre);
        int face = 0;
        double best = -1;
        for (int k = 0; k < 3; ++k) {
            const double closeness = std::fabs(local[k]) / p.half[k];
            if (closeness > best) { best = closeness; face = k; }
        }
        normal = p.axes.col(face) * (local[face] > 0 ? 1.0 : -1.0);
        return;
    }
    case Shape::Ellipsoid: {
        const Vec3 u = p.toUnit * (x - p.centre);
        normal = (p.toUnit.transpose() * u).normalized();
        local = p.axes.transpose() * (x - p.centre);
        return;
    }
    case Shape::Capsule: {
        const Vec3 ba = p.b - p.a;
        const double s = std::clamp((x - p.a).dot(ba) / std::max(ba.squaredNorm(), 1e-12), 0.0, 1.0);
        normal = (x - (p.a + s * ba)).normalized();
        local = p.axes.transpose() * (x - p.a);
        return;
    }
    }
}

}  // namespace hot::scene::detail

#endif  // HOT_SCENE_RAYCAST_H
