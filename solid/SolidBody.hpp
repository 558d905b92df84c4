#pragma once
/// \file SolidBody.hpp
/// A body of the solid store: one floe (or gate) as a contiguous range of particles. The solid
/// solver advances every particle alike; bodies are what the coupling (one interface surface per
/// body), the probes (centroid, rigid fit, flexure) and the run's watchdog see.

#include "core/Types.hpp"

#include <string>
#include <vector>

namespace floe {

struct SolidBody {
    std::string name;      ///< "body_1", … in case order (or a case-given name)
    std::size_t begin = 0; ///< first particle index
    std::size_t end = 0;   ///< one past the last particle index
    std::size_t size() const { return end - begin; }
    bool contains(std::size_t i) const { return i >= begin && i < end; }
};

using SolidBodies = std::vector<SolidBody>;

} // namespace floe
