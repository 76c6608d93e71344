// isosurface { function { ... } [contained_by { box | sphere }] [threshold] [accuracy]
// [max_gradient] [evaluate P0, P1, P2] [open] [max_trace N | all_intersections] }, read in
// POV-Ray's order: the function first, then its options in any order.
#include <cmath>

#include "lang/build/geometry_limits.h"
#include "lang/build/shape_table.h"

namespace nsc::lang {

namespace {

constexpr int kAllIntersections = 10;  // POV-Ray's ISOSURFACE_MAXTRACE

// contained_by { box { C1, C2 } } or { sphere { C, R } }: the block's one object.
}  // namespace

void ReadContainedBy(Evaluator& ev, BlockReader& r, const char* what, scene::ContainedBy& c) {
    const SourceLoc at = r.HereLoc();
    const Value& v = r.NextValue("the contained_by { } block");
    const auto* list =
        v.kind == ValueKind::Array ? std::get<std::shared_ptr<ArrayValue>>(v.ref).get() : nullptr;
    if (!list || list->elems.size() != 1 || list->elems[0].kind != ValueKind::Object)
        ev.Fail(at, std::string(what) + ": contained_by takes one box { } or sphere { }");
    const ObjNode& node = list->elems[0].Obj();
    --ev.objectCount_;  // a container, not an object of the scene
    if (node.obj.worldFromObject != glm::dmat4(1.0))
        ev.Fail(at,
                "isosurface: a contained_by shape takes no transforms (POV-Ray reads its "
                "parameters only)");
    if (const auto* box = std::get_if<scene::Box>(&node.obj.shape)) {
        c.kind = scene::ContainedBy::Kind::Box;
        c.corner1 = glm::min(box->corner1, box->corner2);  // POV-Ray orders each coordinate
        c.corner2 = glm::max(box->corner1, box->corner2);
    } else if (const auto* sphere = std::get_if<scene::Sphere>(&node.obj.shape)) {
        c.kind = scene::ContainedBy::Kind::Sphere;
        c.center = sphere->center;
        c.radius = sphere->radius;
    } else {
        ev.Fail(at, std::string(what) + ": contained_by takes a box { } or a sphere { }, got " +
                        std::string(ShapeKeyword(node.obj.shape)));
    }
}

scene::Shape BuildIsosurface(Evaluator& ev, BlockReader& r, SourceLoc loc) {
    scene::Isosurface s;
    const SourceLoc at = r.HereLoc();
    if (r.PeekValue(ValueKind::Object)) {
        // isosurface { ISO ... }: a declared isosurface, its options changed by those after.
        const ObjNode& node = r.Next().value.Obj();
        const auto* iso = std::get_if<scene::Isosurface>(&node.obj.shape);
        if (!iso) ev.Fail(at, "isosurface: the object named first is no isosurface");
        s = *iso;
    } else {
        if (!r.PeekValue(ValueKind::Function))
            ev.Fail(r.AtEnd() ? loc : at, "isosurface: expected function { ... } first");
        const Elem& el = r.Next();
        const auto& program = std::get<std::shared_ptr<const scene::FunctionProgram>>(el.value.ref);
        if (program->pigment)
            ev.Fail(el.loc,
                    "isosurface: a pigment function (function { pigment { } }) has no "
                    "float value to draw");
        if (program->parameterCount > 3)
            ev.Fail(el.loc, "isosurface: the function is one of x, y, z; this one takes " +
                                std::to_string(program->parameterCount) + " parameters");
        if (!program->unevaluated.empty())
            ev.Unsupported(el.loc, program->unevaluated + "{function}",
                           program->unevaluated +
                               " is not evaluated by nsc yet: the isosurface's function gives 0 "
                               "there");
        s.function = program;
        s.functionAt = ev.diags_.Where(el.loc);
    }
    for (bool more = true; more && !r.AtEnd();) {
        more = true;
        if (r.AcceptKeyword("contained_by")) {
            ReadContainedBy(ev, r, "isosurface", s.container);
        } else if (r.AcceptKeyword("threshold")) {
            s.threshold = ReadCheckedFloat(ev, r, "the threshold", "isosurface: the threshold");
        } else if (r.AcceptKeyword("accuracy")) {
            s.accuracy = ReadCheckedFloat(ev, r, "the accuracy", "isosurface: the accuracy");
        } else if (r.AcceptKeyword("max_gradient")) {
            s.maxGradient =
                ReadCheckedFloat(ev, r, "the max_gradient", "isosurface: the max_gradient");
        } else if (r.PeekKeyword("max_trace")) {
            r.Next();
            const SourceLoc nAt = r.HereLoc();
            const double n = r.NextFloat("the max_trace count");
            // POV-Ray's Parse_Int_With_Range(1, ISOSURFACE_MAXTRACE)
            if (!(n >= 1 && n <= kAllIntersections))
                ev.Fail(nAt, "isosurface: max_trace must be 1 to " +
                                 std::to_string(kAllIntersections) + ", got " + Num(n));
            s.maxTrace = static_cast<int>(n);
        } else if (r.AcceptKeyword("all_intersections")) {
            s.maxTrace = kAllIntersections;
        } else if (r.AcceptKeyword("evaluate")) {
            s.evaluate = true;
            for (int i = 0; i < 3; ++i)
                s.evaluateParams[i] =
                    ReadCheckedFloat(ev, r, "the evaluate parameters", "isosurface: evaluate");
        } else if (r.AcceptKeyword("open")) {
            s.open = true;
        } else {
            more = false;
        }
    }
    if (!(s.accuracy > 0)) {
        ev.Warn(loc, "isosurface: 'accuracy' is not positive; using 0.001 (POV-Ray's default)");
        s.accuracy = 0.001;
    }
    if (!(s.maxGradient > 0)) {
        ev.Warn(loc, "isosurface: 'max_gradient' is not positive; using 1.1 (POV-Ray's default)");
        s.maxGradient = 1.1;
    }
    s.noiseGenerator = ev.Scene().settings.noiseGenerator;
    return s;
}

}  // namespace nsc::lang
