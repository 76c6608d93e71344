// julia_fractal { <c> [quaternion | hypercomplex] [sqr | cube | exp | reciprocal | sin | ... |
// pwr(X, Y)] [max_iteration N] [precision P] [slice <4-D normal>, distance] }: POV-Ray's
// julia_fractal, read as POV-Ray's parser reads it.
#include <cmath>
#include <string>

#include "lang/build/geometry_limits.h"
#include "lang/build/shape_table.h"

namespace nsc::lang {

namespace {

using Julia = scene::JuliaFractal;

constexpr struct {
    const char* keyword;
    Julia::Function function;
} kFunctions[] = {
    {"sqr", Julia::Function::Sqr},   {"cube", Julia::Function::Cube},
    {"exp", Julia::Function::Exp},   {"reciprocal", Julia::Function::Reciprocal},
    {"sin", Julia::Function::Sin},   {"asin", Julia::Function::Asin},
    {"sinh", Julia::Function::Sinh}, {"asinh", Julia::Function::Asinh},
    {"cos", Julia::Function::Cos},   {"acos", Julia::Function::Acos},
    {"cosh", Julia::Function::Cosh}, {"acosh", Julia::Function::Acosh},
    {"tan", Julia::Function::Tan},   {"atan", Julia::Function::Atan},
    {"tanh", Julia::Function::Tanh}, {"atanh", Julia::Function::Atanh},
    {"ln", Julia::Function::Ln},
};

// POV-Ray's EPSILON: a slice vector (or its t component) below it cannot be normalised.
constexpr double kEpsilon = 1e-10;
// The deepest iteration nsc runs (renderer/shapes/julia_fractal.h).
constexpr double kMaxIteration = 10000;
// The finest precision: inside the set the march steps 1/precision, so a ray through it takes
// up to 8 * precision steps of max_iteration iterations each.
constexpr double kMaxPrecision = 1e5;

glm::dvec4 ReadVec4(Evaluator& ev, BlockReader& r, const char* field) {
    const SourceLoc at = r.HereLoc();
    const Value& v = r.NextValue(field);
    if (!v.IsNumeric())
        ev.Fail(at, std::string("julia_fractal: ") + field + " must be a 4-D vector, got " +
                        KindName(v.kind));
    glm::dvec4 q(v.num[0]);  // a float is promoted to all four components
    if (v.n > 1)
        q = glm::dvec4(v.num[0], v.num[1], v.n > 2 ? v.num[2] : 0.0, v.n > 3 ? v.num[3] : 0.0);
    for (int i = 0; i < 4; ++i)
        CheckMagnitude(ev, at, std::string("julia_fractal: ") + field, q[i]);
    return q;
}

}  // namespace

scene::Shape BuildJuliaFractal(Evaluator& ev, BlockReader& r, SourceLoc loc) {
    Julia j;
    if (r.AtEnd()) ev.Fail(loc, "julia_fractal: expected the 4-D Julia parameter");
    j.c = ReadVec4(ev, r, "the Julia parameter");
    bool functionGiven = false;
    SourceLoc functionAt = loc;
    for (bool more = true; more && !r.AtEnd();) {
        more = true;
        const SourceLoc at = r.HereLoc();
        if (r.AcceptKeyword("quaternion")) {
            j.algebra = Julia::Algebra::Quaternion;
        } else if (r.AcceptKeyword("hypercomplex")) {
            j.algebra = Julia::Algebra::Hypercomplex;
        } else if (r.AcceptKeyword("max_iteration")) {
            const double n = r.NextFloat("the number of iterations");
            if (n > kMaxIteration)
                ev.Fail(at, "julia_fractal: max_iteration " + Num(n) + " is above nsc's limit " +
                                Num(kMaxIteration));
            j.maxIteration = std::floor(n) <= 0 ? 1 : static_cast<int>(std::floor(n));
        } else if (r.AcceptKeyword("precision")) {
            const double p = r.NextFloat("the precision");
            if (p > kMaxPrecision)
                ev.Fail(at, "julia_fractal: precision " + Num(p) + " is above nsc's limit " +
                                Num(kMaxPrecision) + " (the march steps 1/precision)");
            j.precision = p < 1.0 ? 1.0 : p;
        } else if (r.AcceptKeyword("slice")) {
            glm::dvec4 s = ReadVec4(ev, r, "the slice normal");
            j.distance =
                ReadCheckedFloat(ev, r, "the slice distance", "julia_fractal: the slice distance");
            const double len2 = glm::dot(s, s);
            if (std::fabs(len2) < kEpsilon) ev.Fail(at, "julia_fractal: the slice vector is zero");
            if (std::fabs(s.w) < kEpsilon)
                ev.Fail(at, "julia_fractal: the slice vector's t component is zero");
            j.slice = s / std::sqrt(len2);
        } else if (r.AcceptKeyword("pwr")) {
            j.function = Julia::Function::Pwr;
            functionGiven = true;
            functionAt = at;
            const SourceLoc vat = r.HereLoc();
            const Value& v = r.NextValue("pwr's exponent (X, Y)");
            if (!v.IsNumeric() || v.n < 2)
                ev.Fail(vat, "julia_fractal: pwr takes two numbers, pwr(X, Y)");
            j.exponent = glm::dvec2(v.num[0], v.num[1]);
        } else {
            more = false;
            for (const auto& f : kFunctions)
                if (r.AcceptKeyword(f.keyword)) {
                    j.function = f.function;
                    functionGiven = true;
                    functionAt = at;
                    more = true;
                    break;
                }
        }
    }
    if (j.algebra == Julia::Algebra::Quaternion && j.function != Julia::Function::Sqr &&
        j.function != Julia::Function::Cube)
        ev.Fail(functionGiven ? functionAt : loc,
                "julia_fractal: quaternion supports only sqr and cube");
    return j;
}

}  // namespace nsc::lang
