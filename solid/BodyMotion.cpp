#include "solid/BodyMotion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace floe {

Vec RigidFit::apply(const Vec& X) const {
    const Vec r = X - centroid0;
    if constexpr (kDim == 2) {
        const Real c = std::cos(angle), s = std::sin(angle);
        Vec out;
        out << c * r[0] - s * r[1], s * r[0] + c * r[1];
        return centroid + out;
    } else {
        return centroid + r;
    }
}

RigidFit rigidFit(const SolidParticles& p, const SolidBody& body) {
    RigidFit f;
    for (std::size_t i = body.begin; i < body.end; ++i) {
        f.mass += p.mass[i];
        f.centroid0 += p.mass[i] * p.initialPosition[i];
        f.centroid += p.mass[i] * p.position[i];
    }
    if (!(f.mass > 0.0)) return f;
    f.centroid0 /= f.mass;
    f.centroid /= f.mass;
    if constexpr (kDim == 2) {
        Real cross = 0.0, dot = 0.0;
        for (std::size_t i = body.begin; i < body.end; ++i) {
            const Vec X = p.initialPosition[i] - f.centroid0;
            const Vec x = p.position[i] - f.centroid;
            cross += p.mass[i] * (X[0] * x[1] - X[1] * x[0]);
            dot += p.mass[i] * X.dot(x);
        }
        f.angle = std::atan2(cross, dot);
    }
    return f;
}

Vec bodyVelocity(const SolidParticles& p, const SolidBody& body) {
    Vec momentum = Vec::Zero();
    Real mass = 0.0;
    for (std::size_t i = body.begin; i < body.end; ++i) {
        momentum += p.mass[i] * p.velocity[i];
        mass += p.mass[i];
    }
    return mass > 0.0 ? Vec(momentum / mass) : Vec(Vec::Zero());
}

Real largestDeviation(const SolidParticles& p, const SolidBody& body, const RigidFit& fit) {
    Real d2 = 0.0;
    for (std::size_t i = body.begin; i < body.end; ++i)
        d2 = std::max(d2, (p.position[i] - fit.apply(p.initialPosition[i])).squaredNorm());
    return std::sqrt(d2);
}

void initialBounds(const SolidParticles& p, const SolidBody& body, Vec& lo, Vec& hi) {
    lo = Vec::Constant(std::numeric_limits<Real>::max());
    hi = Vec::Constant(std::numeric_limits<Real>::lowest());
    for (std::size_t i = body.begin; i < body.end; ++i) {
        lo = lo.cwiseMin(p.initialPosition[i]);
        hi = hi.cwiseMax(p.initialPosition[i]);
    }
}

} // namespace floe
