#include "lang/memory_budget.h"

#include <unistd.h>

#include <cstdio>

namespace nsc::lang {

std::size_t ResidentBytes() {
    std::FILE* f = std::fopen("/proc/self/statm", "r");
    if (!f) return 0;
    unsigned long long size = 0, resident = 0;
    const int n = std::fscanf(f, "%llu %llu", &size, &resident);
    std::fclose(f);
    if (n != 2) return 0;
    return static_cast<std::size_t>(resident) * static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
}

std::string FormatBytes(double bytes) {
    const char* units[] = {"bytes", "KiB", "MiB", "GiB", "TiB"};
    int u = 0;
    while (bytes >= 1024 && u < 4) bytes /= 1024, ++u;
    char buf[32];
    std::snprintf(buf, sizeof buf, u == 0 ? "%.0f %s" : "%.1f %s", bytes, units[u]);
    return buf;
}

std::string MemoryBudget::Check(const std::string& what, std::size_t moreBytes) const {
    if (limit_ <= 0) return {};
    const double used = static_cast<double>(ResidentBytes());
    const double need = used + static_cast<double>(moreBytes);
    if (need <= static_cast<double>(limit_)) return {};
    std::string reason = moreBytes > 0
                             ? what + " needs " + FormatBytes(double(moreBytes)) + " with " +
                                   FormatBytes(used) + " in use"
                             : "the memory in use reached " + FormatBytes(used) + " " + what;
    return reason + ", over the memory budget of " + FormatBytes(double(limit_)) +
           " (--max-memory)";
}

}  // namespace nsc::lang
