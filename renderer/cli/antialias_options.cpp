#include "renderer/cli/antialias_options.h"

namespace nsc::cli {

std::vector<std::string> AntialiasOptionNames() {
    return {"--aa", "--aa-method", "--aa-depth", "--jitter", "--aa-gamma"};
}

namespace {

// A number in [0, 1], or `otherwise` when the option is not given.
double Fraction(const Arguments& args, const std::string& name, double otherwise) {
    const auto v = args.Double(name);
    if (!v) return otherwise;
    if (!(*v >= 0 && *v <= 1))
        throw UsageError{"option " + name + " must be between 0 and 1, not " + *args.Value(name)};
    return *v;
}

}  // namespace

render::AntialiasOptions ReadAntialias(const Arguments& args) {
    render::AntialiasOptions o;
    if (!args.Has("--aa")) {
        for (const std::string& name : AntialiasOptionNames())
            if (args.Has(name)) throw UsageError{"option " + name + " needs --aa THRESHOLD"};
        return o;
    }
    if (args.Has("--spp"))
        throw UsageError{
            "options --aa and --spp exclude each other: --aa supersamples only "
            "where neighbours differ, --spp every pixel"};
    // POV-Ray's ranges: a threshold and a jitter of 0 to 1, depth 1 to 9.
    o.threshold = Fraction(args, "--aa", 0.3);
    o.method = args.Int("--aa-method", 1, 2).value_or(1);
    o.depth = args.Int("--aa-depth", 1, 9).value_or(3);
    o.jitter = Fraction(args, "--jitter", 1.0);
    const double gamma = args.Double("--aa-gamma").value_or(2.5);
    if (!(gamma > 0) || gamma > 10)
        throw UsageError{"option --aa-gamma must be above 0 and at most 10, not " +
                         *args.Value("--aa-gamma")};
    o.gamma = gamma;
    return o;
}

}  // namespace nsc::cli
