// trace(), inside(), min_extent() and max_extent(): questions a scene asks of its own
// geometry, answered by the renderer through Options::sceneQueries (scene/queries.h).
#include <string>

#include "lang/eval/evaluator.h"

namespace nsc::lang {

void FlattenObject(const ObjNode& node, scene::Object& out);  // build/objects.cpp

scene::SceneQueries& Evaluator::Queries(SourceLoc at, const std::string& asker) {
    if (!queries_) {
        if (!options_.sceneQueries)
            Fail(at, asker +
                         " needs the renderer's geometry and textures, which this program does "
                         "not have (nsc check, render and dump answer it)");
        queries_ = options_.sceneQueries();
    }
    return *queries_;
}

scene::SceneQueries::Handle Evaluator::QueryObject(const Expr& arg, const std::string& function) {
    Value v = Eval(arg);
    if (v.kind != ValueKind::Object || v.Obj().isLight)
        Fail(arg.loc,
             function + "() needs an object, got " +
                 (v.kind == ValueKind::Object ? std::string("a light") : KindName(v.kind)));
    const auto& node = std::get<std::shared_ptr<const ObjNode>>(v.ref);
    if (auto it = queried_.find(node.get()); it != queried_.end()) return it->second.second;
    Queries(arg.loc, function + "()");
    CheckCopy(arg.loc, *node);
    scene::Object object;
    FlattenObject(*node, object);
    const scene::SceneQueries::Handle h = queries_->Add(object);
    queried_.emplace(node.get(), std::make_pair(node, h));
    return h;
}

Value Evaluator::EvalSceneQuery(const Expr& e) {
    const std::string function = Name(e.sym);
    const scene::SceneQueries::Handle object = QueryObject(*e.args[0], function);
    switch (e.builtin) {
        case Builtin::Trace: {
            // trace(OBJECT, START, DIRECTION [, NORMAL]): the first crossing, or <0,0,0>;
            // NORMAL (an identifier) is declared with the surface normal, <0,0,0> for a miss.
            const glm::dvec3 origin = ToVec3(Eval(*e.args[1]), e.args[1]->loc);
            const glm::dvec3 direction = ToVec3(Eval(*e.args[2]), e.args[2]->loc);
            const scene::SceneQueries::TraceHit hit = queries_->Trace(object, origin, direction);
            if (e.args.size() == 4) {
                const Expr& target = *e.args[3];
                if (target.kind != Expr::Kind::Ident)
                    Fail(target.loc,
                         "trace(): the fourth argument must be an identifier, which "
                         "receives the normal");
                Assign(target.sym, Value::Vec3(hit.normal), false, target.loc);
            }
            return Value::Vec3(hit.point);
        }
        case Builtin::Inside:
            return Value::Float(
                queries_->Inside(object, ToVec3(Eval(*e.args[1]), e.args[1]->loc)) ? 1 : 0);
        default: {
            glm::dvec3 lo, hi;
            queries_->Extent(object, &lo, &hi);
            return Value::Vec3(e.builtin == Builtin::MinExtent ? lo : hi);
        }
    }
}

}  // namespace nsc::lang
