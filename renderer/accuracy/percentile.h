// The q-quantile of a sample (nearest rank below), shared by the accuracy reports.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace nsc::accuracy {

/// The value at rank floor(q * (n - 1)) of `values` (reordered in place); 0 when empty.
inline double Percentile(std::vector<double>& values, double q) {
    if (values.empty()) return 0;
    const std::size_t k = static_cast<std::size_t>(std::floor(q * double(values.size() - 1)));
    std::nth_element(values.begin(), values.begin() + static_cast<long>(k), values.end());
    return values[k];
}

}  // namespace nsc::accuracy
