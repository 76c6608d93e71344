// parametric { function { X(u, v) }, function { Y(u, v) }, function { Z(u, v) } <u1, v1>,
// <u2, v2> [contained_by { }] [max_gradient] [accuracy] [precompute DEPTH, x, y, z] }.
#include <cmath>

#include "lang/build/geometry_limits.h"
#include "lang/build/shape_table.h"

namespace nsc::lang {

scene::Shape BuildParametric(Evaluator& ev, BlockReader& r, SourceLoc loc) {
    scene::Parametric s;
    if (r.PeekValue(ValueKind::Object)) {
        // parametric { P ... }: a declared parametric, its options changed by those after.
        const SourceLoc at = r.HereLoc();
        const ObjNode& node = r.Next().value.Obj();
        const auto* p = std::get_if<scene::Parametric>(&node.obj.shape);
        if (!p) ev.Fail(at, "parametric: the object named first is no parametric");
        s = *p;
    } else {
        static constexpr const char* kAxes[] = {"x", "y", "z"};
        for (int i = 0; i < 3; ++i) {
            const SourceLoc at = r.HereLoc();
            if (!r.PeekValue(ValueKind::Function))
                ev.Fail(r.AtEnd() ? loc : at, std::string("parametric: expected the function of ") +
                                                  kAxes[i] + ", function { ... }");
            const Elem& el = r.Next();
            const auto& program =
                std::get<std::shared_ptr<const scene::FunctionProgram>>(el.value.ref);
            if (program->pigment)
                ev.Fail(el.loc,
                        "parametric: a pigment function (function { pigment { } }) has "
                        "no float value");
            if (program->parameterCount > 3)
                ev.Fail(el.loc, "parametric: the functions are of u and v; this one takes " +
                                    std::to_string(program->parameterCount) + " parameters");
            if (!program->unevaluated.empty())
                ev.Unsupported(el.loc, program->unevaluated + "{function}",
                               program->unevaluated +
                                   " is not evaluated by nsc yet: the parametric's function "
                                   "gives 0 there");
            s.functions[i] = program;
        }
        const SourceLoc at = r.HereLoc();
        const glm::dvec2 lo = r.NextVec2("the parametric's <u1, v1>");
        const glm::dvec2 hi = r.NextVec2("the parametric's <u2, v2>");
        CheckPoint(ev, at, "parametric: ", "<u1, v1>", glm::dvec3(lo, 0.0));
        CheckPoint(ev, at, "parametric: ", "<u2, v2>", glm::dvec3(hi, 0.0));
        s.uvMin = lo;
        s.uvMax = hi;
    }
    for (bool more = true; more && !r.AtEnd();) {
        if (r.AcceptKeyword("contained_by")) {
            ReadContainedBy(ev, r, "parametric", s.container);
        } else if (r.AcceptKeyword("accuracy")) {
            s.accuracy = ReadCheckedFloat(ev, r, "the accuracy", "parametric: the accuracy");
        } else if (r.AcceptKeyword("max_gradient")) {
            s.maxGradient =
                ReadCheckedFloat(ev, r, "the max_gradient", "parametric: the max_gradient");
        } else if (r.PeekKeyword("precompute")) {
            r.Next();
            const SourceLoc at = r.HereLoc();
            const double depth = r.NextFloat("the precompute depth");
            // POV-Ray: "Precompute: invalid depth" outside 1 to 20.
            if (!(depth >= 1 && depth < 21))
                ev.Fail(at, "parametric: the precompute depth must be 1 to 20, got " + Num(depth));
            s.precomputeDepth = static_cast<int>(depth);
            // The variables are written x, y, z, which the language reads as the unit vectors.
            while (r.PeekValue(ValueKind::Vector)) {
                const SourceLoc vAt = r.HereLoc();
                const glm::dvec3 v = r.NextVec3("a precompute variable");
                int axis = -1;
                for (int i = 0; i < 3; ++i)
                    if (v == glm::dvec3(i == 0, i == 1, i == 2)) axis = i;
                if (axis < 0) ev.Fail(vAt, "parametric: precompute takes x, y and z");
                s.precompute[axis] = true;
            }
        } else {
            more = false;
        }
    }
    if (!(s.accuracy > 0)) ev.Fail(loc, "parametric: the accuracy must be above 0");
    if (!(s.maxGradient > 0)) ev.Fail(loc, "parametric: the max_gradient must be above 0");
    s.noiseGenerator = ev.Scene().settings.noiseGenerator;
    return s;
}

}  // namespace nsc::lang
