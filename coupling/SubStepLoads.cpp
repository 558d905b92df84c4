#include "coupling/SubStepLoads.hpp"

namespace floe {

void SubStepLoads::begin(const SolidParticles& s, int count, Real t0, Real dts,
                         std::span<const Vec> load, ExternalLoads* external,
                         const Springs& springs) {
    s_ = &s;
    count_ = count;
    t0_ = t0;
    dts_ = dts;
    load_ = load;
    external_ = external;
    springs_ = springs;
    hasExternal_ = external && !external->empty();
    hasSprings_ = !springs.stiffness.empty();
    externalSum_ = Vec::Zero();
    externalWork_ = 0.0;
    if (!hasExternal_ && !hasSprings_) return; // force() is the load itself
    const std::size_t n = s.size();
    subStart_.resize(n);
    for (Field<Vec>& total : total_)
        total.resize(n);
    if (hasSprings_) {
        springForce_.resize(n);
        springSum_.assign(n, Vec::Zero());
        springWork_.assign(n, 0.0);
        if (hasExternal_) external_->evaluateLoaded(t0_, s, externalForce_);
        springForces(0, 0, n);
        return;
    }
    // Without the springs only the loaded particles' force changes from one sub-step to the
    // next (a mooring line holds a few particles of 1600): the others keep load + (+0), which
    // is what a pass over all particles gave them, and their +0 terms left the sums of the
    // external force and its work unchanged (a sum that starts at +0 never becomes −0). So the
    // passes run over the loaded particles only, bit for bit as over all.
    for (Field<Vec>& total : total_)
        for (std::size_t i = 0; i < n; ++i)
            total[i] = load_[i] + Vec::Zero();
    if (hasExternal_) loadedForces(0);
}

void SubStepLoads::loadedForces(int k) {
    const SolidParticles& s = *s_;
    external_->evaluateLoaded(t0_ + k * dts_, s, externalForce_);
    Field<Vec>& total = total_[k & 1];
    for (const Index li : external_->particles()) {
        const auto i = static_cast<std::size_t>(li);
        total[i] = load_[i] + externalForce_[i];
        externalSum_ += externalForce_[i];
        subStart_[i] = s.position[i];
    }
}

void SubStepLoads::springForces(int k, std::size_t begin, std::size_t end) {
    // The springs act on the solid's departure from the path the dummy layer was given in this
    // fluid step (x0 + t v_layer; v_layer is renewed only after the sub-steps), which the water
    // has not yet answered.
    const SolidParticles& s = *s_;
    const Real t = k * dts_;
    Field<Vec>& total = total_[k & 1];
    for (std::size_t i = begin; i < end; ++i) {
        Vec f = load_[i];
        if (hasExternal_) {
            f += externalForce_[i];
            externalSum_ += externalForce_[i];
        }
        const Vec spring = -springs_.stiffness[i] *
                           (s.position[i] - springs_.start[i] - t * springs_.layerVelocity[i]);
        springForce_[i] = spring;
        springSum_[i] += spring;
        f += spring;
        total[i] = f;
        subStart_[i] = s.position[i];
    }
}

void SubStepLoads::springWorks(std::size_t begin, std::size_t end) {
    const SolidParticles& s = *s_;
    for (std::size_t i = begin; i < end; ++i) {
        if (s.clamped[i]) continue;
        const Vec dx = s.position[i] - subStart_[i];
        if (hasExternal_) externalWork_ += externalForce_[i].dot(dx);
        springWork_[i] += springForce_[i].dot(dx);
    }
}

void SubStepLoads::stepped(int k) {
    if (!hasExternal_) return;
    const SolidParticles& s = *s_;
    if (hasSprings_) {
        // external loads and springs: every particle, on this thread (the sums in order)
        const std::size_t n = s.size();
        springWorks(0, n);
        if (k + 1 >= count_) return;
        external_->evaluateLoaded(t0_ + (k + 1) * dts_, s, externalForce_);
        springForces(k + 1, 0, n);
        return;
    }
    for (const Index li : external_->particles()) {
        const auto i = static_cast<std::size_t>(li);
        if (!s.clamped[i]) externalWork_ += externalForce_[i].dot(s.position[i] - subStart_[i]);
    }
    if (k + 1 < count_) loadedForces(k + 1);
}

void SubStepLoads::steppedChunk(int k, std::size_t begin, std::size_t end) {
    if (!hasSprings_ || hasExternal_) return;
    springWorks(begin, end);
    if (k + 1 < count_) springForces(k + 1, begin, end);
}

} // namespace floe
