#pragma once
// The value of a metric a run did not compute.
#include <limits>

namespace sdgfrac {

inline constexpr double not_computed = std::numeric_limits<double>::quiet_NaN();

}  // namespace sdgfrac
