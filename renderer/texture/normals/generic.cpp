// The generic normal of every pattern without its own: the pattern's value, through the
// slope_map, at four points `accuracy` from p on the corners of a regular tetrahedron; each
// pushes the normal along its corner's direction by -5 * amount * 0.02 / accuracy times the
// value (POV-Ray's two fudge factors), so the normal leans away from where the value is high.
#include <functional>
#include <span>

#include "renderer/function/vm.h"
#include "renderer/texture/blend_map.h"
#include "renderer/texture/normals/normals.h"
#include "renderer/texture/pattern_value.h"

namespace nsc::texture::normals {

namespace {

// POV-Ray's Pyramid_Vect: the corners of a tetrahedron, unit vectors.
constexpr glm::dvec3 kPyramid[4] = {{0.942809041, -0.333333333, 0.0},
                                    {-0.471404521, -0.333333333, 0.816496581},
                                    {-0.471404521, -0.333333333, -0.816496581},
                                    {0.0, 1.0, 0.0}};

double F(double v) {
    return static_cast<double>(static_cast<float>(v));
}

// The slope_map at a value: POV-Ray's Do_Slope_Map. The entries are searched as every map is
// (values in single precision); between two entries a Hermite cubic runs from the first's
// height with its slope to the second's height with its slope.
double SlopeMapValue(std::span<const scene::SlopeMapEntry> map, double value) {
    if (map.empty()) return value;
    const BlendPick pick = SearchBlendMap(map, value);
    const std::size_t prev = pick.prev, cur = pick.cur;
    if (prev == cur) return map[cur].height;
    const double t = (value - F(map[prev].value)) / (F(map[cur].value) - F(map[prev].value));
    const scene::SlopeMapEntry& a = map[prev];
    const scene::SlopeMapEntry& b = map[cur];
    const double tt = t * t;
    const double ttt = tt * t;
    double rv = ttt * (a.slope + b.slope + 2.0 * (a.height - b.height));
    rv += -tt * (2.0 * a.slope + b.slope + 3.0 * (a.height - b.height));
    rv += t * a.slope + a.height;
    return rv;
}

}  // namespace

scene::Pattern SamplePattern(const scene::Pattern& pattern) {
    // POV-Ray's Perturb_Normal warps the centre point alone (Warp_EPoint) and evaluates the
    // pattern at the samples around it without warping them again. Marble and wood keep their
    // turbulence, which acts inside their formula at the point itself.
    scene::Pattern sample = pattern;
    sample.warps.clear();
    sample.patternFromPoint = glm::dmat4(1.0);
    const bool folds =
        pattern.kind == scene::Pattern::Kind::Marble || pattern.kind == scene::Pattern::Kind::Wood;
    if (!folds) sample.hasTurbulence = false;
    return sample;
}

double WarpedPatternValue(const scene::Pattern& pattern, const glm::dvec3& p, int generator) {
    return PatternValue(SamplePattern(pattern), p, generator, &function::RunPatternFunction);
}

void GenericSampled(const scene::Normal& normal, const glm::dvec3& p,
                    const std::function<double(const glm::dvec3&)>& valueAt, glm::dvec3& n) {
    const double delta = Single(normal.accuracy);
    const double amount = Single(normal.amount) * -5.0 * (0.02 / delta);
    for (const glm::dvec3& corner : kPyramid) {
        const double value = SlopeMapValue(normal.slopeMap, valueAt(p + delta * corner));
        n += (value * amount) * corner;
    }
}

void Generic(const scene::Normal& normal, const glm::dvec3& p, const NormalNoise& noise,
             glm::dvec3& n) {
    const scene::Pattern pattern = SamplePattern(normal.pattern);
    GenericSampled(
        normal, p,
        [&](const glm::dvec3& at) {
            return PatternValue(pattern, at, noise.generator, &function::RunPatternFunction);
        },
        n);
}

}  // namespace nsc::texture::normals
