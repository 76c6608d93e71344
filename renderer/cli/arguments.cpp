#include "renderer/cli/arguments.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace nsc::cli {

Arguments::Arguments(const std::vector<std::string>& args, const std::vector<std::string>& valued,
                     const std::vector<std::string>& flags,
                     const std::map<std::string, std::string>& aliases) {
    auto isIn = [](const std::vector<std::string>& v, const std::string& s) {
        return std::find(v.begin(), v.end(), s) != v.end();
    };
    for (size_t i = 0; i < args.size(); ++i) {
        std::string a = args[i];
        if (a.size() < 2 || a[0] != '-' || a == "--") {
            if (a == "--") {
                for (++i; i < args.size(); ++i) positionals_.push_back(args[i]);
                break;
            }
            positionals_.push_back(a);
            continue;
        }
        std::optional<std::string> inlineValue;
        // -DNAME=VALUE and -IDIR, as compilers and POV-Ray users write them.
        if (a.size() > 2 && a[1] != '-' && aliases.count(a.substr(0, 2)) &&
            isIn(valued, aliases.at(a.substr(0, 2)))) {
            inlineValue = a.substr(2);
            a = a.substr(0, 2);
        } else if (auto eq = a.find('='); a.rfind("--", 0) == 0 && eq != std::string::npos) {
            inlineValue = a.substr(eq + 1);
            a = a.substr(0, eq);
        }
        if (auto al = aliases.find(a); al != aliases.end()) a = al->second;
        if (isIn(flags, a)) {
            if (inlineValue) throw UsageError{"option " + a + " takes no value"};
            values_[a].push_back("");
        } else if (isIn(valued, a)) {
            if (inlineValue) {
                values_[a].push_back(*inlineValue);
            } else {
                if (i + 1 >= args.size()) throw UsageError{"option " + a + " needs a value"};
                values_[a].push_back(args[++i]);
            }
        } else {
            throw UsageError{"unknown option '" + args[i] + "'"};
        }
    }
}

std::optional<std::string> Arguments::Value(const std::string& name) const {
    auto it = values_.find(name);
    if (it == values_.end() || it->second.empty()) return std::nullopt;
    return it->second.back();
}

std::vector<std::string> Arguments::Values(const std::string& name) const {
    auto it = values_.find(name);
    return it == values_.end() ? std::vector<std::string>{} : it->second;
}

std::optional<int> Arguments::Int(const std::string& name, int min, int max) const {
    auto v = Value(name);
    if (!v) return std::nullopt;
    errno = 0;
    char* end = nullptr;
    long n = std::strtol(v->c_str(), &end, 10);
    if (v->empty() || *end != '\0' || errno == ERANGE)
        throw UsageError{"option " + name + " needs a whole number, not '" + *v + "'"};
    if (n < min || n > max)
        throw UsageError{"option " + name + " must be between " + std::to_string(min) + " and " +
                         std::to_string(max) + ", not " + *v};
    return static_cast<int>(n);
}

std::optional<double> Arguments::Double(const std::string& name) const {
    auto v = Value(name);
    if (!v) return std::nullopt;
    char* end = nullptr;
    double d = std::strtod(v->c_str(), &end);
    if (v->empty() || *end != '\0' || !std::isfinite(d))
        throw UsageError{"option " + name + " needs a number, not '" + *v + "'"};
    return d;
}

}  // namespace nsc::cli
