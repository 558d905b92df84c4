#pragma once
/// \file Rotation.hpp
/// Test helper: the rotation matrix about the out-of-plane axis (2-D) or z (3-D).

#include "core/Types.hpp"

#include <cmath>

namespace floe::test {

inline Mat rotation(Real angle) {
    Mat R = Mat::Identity();
    R(0, 0) = std::cos(angle);
    R(0, 1) = -std::sin(angle);
    R(1, 0) = std::sin(angle);
    R(1, 1) = std::cos(angle);
    return R;
}

} // namespace floe::test
