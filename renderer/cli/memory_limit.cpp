#include "renderer/cli/memory_limit.h"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace nsc::cli {

std::int64_t DefaultMemoryBudget() {
    double bytes = double(sysconf(_SC_PHYS_PAGES)) * double(sysconf(_SC_PAGESIZE));
    if (!(bytes > 0)) bytes = double(std::int64_t(8) << 30);
    for (int resource : {RLIMIT_AS, RLIMIT_DATA}) {
        rlimit r{};
        if (getrlimit(resource, &r) == 0 && r.rlim_cur != RLIM_INFINITY)
            bytes = std::min(bytes, double(r.rlim_cur));
    }
    return static_cast<std::int64_t>(bytes * 0.75);
}

std::optional<std::int64_t> ParseByteSize(const std::string& text) {
    if (text.empty()) return std::nullopt;
    char* end = nullptr;
    double v = std::strtod(text.c_str(), &end);
    if (end == text.c_str() || !std::isfinite(v) || v <= 0) return std::nullopt;
    std::string unit(end);
    double scale = 1;
    if (unit == "K" || unit == "k" || unit == "KiB")
        scale = 1024.0;
    else if (unit == "M" || unit == "MiB")
        scale = 1024.0 * 1024;
    else if (unit == "G" || unit == "GiB")
        scale = 1024.0 * 1024 * 1024;
    else if (unit == "T" || unit == "TiB")
        scale = 1024.0 * 1024 * 1024 * 1024;
    else if (!unit.empty())
        return std::nullopt;
    const double bytes = v * scale;
    if (bytes < 1 || bytes > 9.0e18) return std::nullopt;
    return static_cast<std::int64_t>(bytes);
}

}  // namespace nsc::cli
