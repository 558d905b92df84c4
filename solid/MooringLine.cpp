#include "solid/MooringLine.hpp"

#include "core/Error.hpp"

#include <string>

namespace floe {

MooringLine::MooringLine(Field<Index> attachment, const Vec& anchor, Real stiffness,
                         Real restLength)
    : attachment_(std::move(attachment)), anchor_(anchor), stiffness_(stiffness),
      restLength_(restLength) {
    if (attachment_.empty()) throw InputError("mooring line: no attachment particle");
    if (!(stiffness_ >= 0.0))
        throw InputError("mooring line: stiffness " + std::to_string(stiffness_) + " must be >= 0");
    if (!(restLength_ >= 0.0))
        throw InputError("mooring line: rest length " + std::to_string(restLength_) +
                         " must be >= 0");
}

Real MooringLine::tensionAt(Real length) const {
    return length > restLength_ ? stiffness_ * (length - restLength_) : 0.0;
}

Vec MooringLine::attachmentPoint(const SolidParticles& s) const {
    Vec a = Vec::Zero();
    for (Index i : attachment_)
        a += s.position[static_cast<std::size_t>(i)];
    return a / static_cast<Real>(attachment_.size());
}

void MooringLine::addForce(Real, const SolidParticles& s, std::span<Vec> force) {
    const Vec a = attachmentPoint(s);
    const Vec r = anchor_ - a;
    const Real l = r.norm();
    tension_ = tensionAt(l);
    applied_ = (tension_ > 0.0 && l > 0.0) ? Vec(tension_ / l * r) : Vec(Vec::Zero());
    if (tension_ > 0.0) addShared(attachment_, s, applied_, force);
}

} // namespace floe
