// Object builders: each shape's parameters, then the modifiers every object takes.
// nurbs_patch and bicubic_patch are validated here so nothing invalid reaches the renderer.
#include <cmath>

#include "lang/builders.h"

namespace nsc::lang {

namespace {

std::string Num(double d) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", d);
    return buf;
}

bool AllFinite(glm::dvec3 v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// The flat list of values a points/knots field was given (a `{...}` list or a declared array).
const std::vector<Value>& ListOf(Evaluator& ev, const Value& v, SourceLoc at, const char* field) {
    if (v.kind != ValueKind::Array)
        ev.Fail(at, std::string("nurbs_patch: ") + field + " expects '{ ... }' or an array, got " +
                        KindName(v.kind));
    for (const Value& e : v.Arr()->elems)
        if (e.kind == ValueKind::None)
            ev.Fail(at, std::string("nurbs_patch: ") + field +
                            " uses an array with uninitialised elements");
    return v.Arr()->elems;
}

void ReadKnots(Evaluator& ev, BlockReader& r, std::vector<double>& knots, const char* field) {
    SourceLoc at = r.HereLoc();
    const Value& v = r.NextValue(std::string("the ") + field + " values");
    knots.clear();
    for (const Value& e : ListOf(ev, v, at, field)) {
        if (e.kind != ValueKind::Float)
            ev.Fail(at, std::string("nurbs_patch: ") + field + " values must be floats, got " +
                            KindName(e.kind));
        knots.push_back(e.v[0]);
    }
}

void ValidateKnots(Evaluator& ev, SourceLoc loc, const char* field, std::vector<double>& knots,
                   int count, int order, glm::dvec2& range, bool rangeGiven,
                   const char* rangeField) {
    std::size_t want = static_cast<std::size_t>(count + order);
    if (knots.empty()) {
        // Default: clamped uniform on [0,1].
        for (int i = 0; i < order; ++i) knots.push_back(0);
        int interior = count - order;
        for (int i = 1; i <= interior; ++i) knots.push_back(double(i) / (interior + 1));
        for (int i = 0; i < order; ++i) knots.push_back(1);
    }
    if (knots.size() != want)
        ev.Fail(loc, std::string("nurbs_patch: ") + field + " has " + std::to_string(knots.size()) +
                         " values, expected " + std::to_string(want) + " (size + order)");
    for (std::size_t i = 0; i < knots.size(); ++i) {
        if (!std::isfinite(knots[i]))
            ev.Fail(loc, std::string("nurbs_patch: ") + field + " value " + std::to_string(i + 1) +
                             " is not a finite number");
        if (i > 0 && knots[i] < knots[i - 1])
            ev.Fail(loc, std::string("nurbs_patch: ") + field + " must be non-decreasing (value " +
                             std::to_string(i + 1) + " is " + Num(knots[i]) + " after " +
                             Num(knots[i - 1]) + ")");
    }
    double lo = knots[static_cast<std::size_t>(order - 1)];
    double hi = knots[static_cast<std::size_t>(count)];
    if (!(hi > lo))
        ev.Fail(loc, std::string("nurbs_patch: ") + field + " give a domain of zero width [" +
                         Num(lo) + ", " + Num(hi) + "]");
    if (!rangeGiven) {
        range = {lo, hi};
        return;
    }
    if (!std::isfinite(range.x) || !std::isfinite(range.y))
        ev.Fail(loc, std::string("nurbs_patch: ") + rangeField + " is not finite");
    if (!(range.x < range.y))
        ev.Fail(loc, std::string("nurbs_patch: ") + rangeField + " <" + Num(range.x) + ", " +
                         Num(range.y) + "> is empty or inverted (expected u0 < u1)");
    if (range.x < lo || range.y > hi)
        ev.Fail(loc, std::string("nurbs_patch: ") + rangeField + " <" + Num(range.x) + ", " +
                         Num(range.y) + "> lies outside the knot domain [" + Num(lo) + ", " +
                         Num(hi) + "]");
}

glm::dvec4 PointOf(Evaluator& ev, const Value& e, SourceLoc at, std::size_t index) {
    if (e.kind != ValueKind::Vector || (e.n != 3 && e.n != 4))
        ev.Fail(at, "nurbs_patch: point " + std::to_string(index + 1) +
                        " must be <x, y, z> or <x, y, z, w>, got " +
                        (e.kind == ValueKind::Vector ? std::to_string(e.n) + "-component vector"
                                                     : std::string(KindName(e.kind))));
    glm::dvec4 p(e.v[0], e.v[1], e.v[2], e.n == 4 ? e.v[3] : 1.0);
    for (int c = 0; c < 4; ++c)
        if (!std::isfinite(p[c]))
            ev.Fail(at, "nurbs_patch: point " + std::to_string(index + 1) + " is not finite");
    if (!(p.w > 0))
        ev.Fail(at, "nurbs_patch: point " + std::to_string(index + 1) + " has weight " + Num(p.w) +
                        "; weights must be > 0");
    return p;
}

int ReadOrderLike(Evaluator& ev, BlockReader& r, const char* field, int& a, int& b) {
    SourceLoc at = r.HereLoc();
    glm::dvec2 v = r.NextVec2(std::string("the ") + field + " <u, v>");
    for (double c : {v.x, v.y})
        if (!std::isfinite(c) || c != std::floor(c) || std::fabs(c) > 1e6)
            ev.Fail(at, std::string("nurbs_patch: ") + field + " values must be whole numbers, got <" +
                            Num(v.x) + ", " + Num(v.y) + ">");
    a = static_cast<int>(v.x);
    b = static_cast<int>(v.y);
    return 0;
}

scene::NurbsPatch BuildNurbs(Evaluator& ev, BlockReader& r, SourceLoc loc) {
    scene::NurbsPatch p;
    bool haveOrder = false, haveSize = false, havePoints = false;
    bool haveURange = false, haveVRange = false;
    std::vector<double> uk, vk;
    Value pointsValue;
    SourceLoc pointsLoc = loc;
    while (!r.AtEnd() && r.Peek().isKeyword) {
        const std::string& kw = ev.Name(r.Peek().sym);
        if (kw == "order") {
            r.Next();
            ReadOrderLike(ev, r, "order", p.orderU, p.orderV);
            haveOrder = true;
        } else if (kw == "size") {
            r.Next();
            ReadOrderLike(ev, r, "size", p.countU, p.countV);
            haveSize = true;
        } else if (kw == "u_knots") {
            r.Next();
            ReadKnots(ev, r, uk, "u_knots");
        } else if (kw == "v_knots") {
            r.Next();
            ReadKnots(ev, r, vk, "v_knots");
        } else if (kw == "points") {
            r.Next();
            pointsLoc = r.HereLoc();
            pointsValue = r.NextValue("the control points");
            havePoints = true;
        } else if (kw == "u_range") {
            r.Next();
            p.uRange = r.NextVec2("the u_range <u0, u1>");
            haveURange = true;
        } else if (kw == "v_range") {
            r.Next();
            p.vRange = r.NextVec2("the v_range <v0, v1>");
            haveVRange = true;
        } else {
            break;
        }
    }
    if (!haveOrder) ev.Fail(loc, "nurbs_patch: 'order <OU, OV>' is required");
    if (!haveSize) ev.Fail(loc, "nurbs_patch: 'size <NU, NV>' is required");
    if (!havePoints) ev.Fail(loc, "nurbs_patch: 'points { ... }' is required");
    constexpr int kMaxOrder = scene::NurbsPatch::kMaxOrder;
    if (p.orderU < 2 || p.orderV < 2 || p.orderU > kMaxOrder || p.orderV > kMaxOrder)
        ev.Fail(loc, "nurbs_patch: order <" + std::to_string(p.orderU) + ", " +
                         std::to_string(p.orderV) + "> out of range (each must be 2 to " +
                         std::to_string(kMaxOrder) + ")");
    if (p.countU < p.orderU || p.countV < p.orderV)
        ev.Fail(loc, "nurbs_patch: size <" + std::to_string(p.countU) + ", " +
                         std::to_string(p.countV) + "> must be at least the order <" +
                         std::to_string(p.orderU) + ", " + std::to_string(p.orderV) + ">");
    if (static_cast<double>(p.countU) * p.countV > 4e7)
        ev.Fail(loc, "nurbs_patch: size is too large");
    ValidateKnots(ev, loc, "u_knots", uk, p.countU, p.orderU, p.uRange, haveURange, "u_range");
    ValidateKnots(ev, loc, "v_knots", vk, p.countV, p.orderV, p.vRange, haveVRange, "v_range");
    p.knotsU = std::move(uk);
    p.knotsV = std::move(vk);
    const std::vector<Value>& pts = ListOf(ev, pointsValue, pointsLoc, "points");
    std::vector<const Value*> flat;
    const ArrayValue& arr = *pointsValue.Arr();
    if (arr.dims.size() == 2 && !arr.isList &&
        (arr.dims[0] != p.countV || arr.dims[1] != p.countU))
        ev.Fail(pointsLoc, "nurbs_patch: points array is [" + std::to_string(arr.dims[0]) + "][" +
                               std::to_string(arr.dims[1]) + "], expected [" +
                               std::to_string(p.countV) + "][" + std::to_string(p.countU) +
                               "] ([NV][NU])");
    std::size_t want = static_cast<std::size_t>(p.countU) * static_cast<std::size_t>(p.countV);
    if (pts.size() != want)
        ev.Fail(pointsLoc, "nurbs_patch: points has " + std::to_string(pts.size()) +
                               " entries, expected " + std::to_string(want) + " (" +
                               std::to_string(p.countU) + " x " + std::to_string(p.countV) + ")");
    p.points.reserve(want);
    for (std::size_t i = 0; i < pts.size(); ++i) p.points.push_back(PointOf(ev, pts[i], pointsLoc, i));
    return p;
}

scene::NurbsPatch BuildBicubic(Evaluator& ev, BlockReader& r, SourceLoc loc) {
    bool haveType = false;
    while (!r.AtEnd() && r.Peek().isKeyword) {
        const std::string& kw = ev.Name(r.Peek().sym);
        if (kw == "type") {
            r.Next();
            double t = r.NextFloat("the patch type");
            if (t != 0 && t != 1) ev.Fail(loc, "bicubic_patch: type must be 0 or 1");
            haveType = true;
        } else if (kw == "flatness" || kw == "accuracy") {
            r.Next();
            r.NextFloat("the " + kw + " value");
        } else if (kw == "u_steps" || kw == "v_steps") {
            r.Next();
            r.NextFloat("the " + kw + " value");
        } else if (kw == "uv_vectors") {
            r.Next();
            for (int i = 0; i < 4; ++i) r.NextVec2("a uv_vectors corner");
        } else {
            break;
        }
    }
    if (!haveType) ev.Fail(loc, "bicubic_patch: 'type 0|1' is required");
    scene::NurbsPatch p;
    p.orderU = p.orderV = 4;
    p.countU = p.countV = 4;
    p.knotsU = {0, 0, 0, 0, 1, 1, 1, 1};
    p.knotsV = p.knotsU;
    p.points.resize(16);
    // POV-Ray stores P1..P16 as Control_Points[i][j] (i = k / 4, j = k % 4) and evaluates
    // sum B_i(u) B_j(v) P[i][j]; so u runs down the rows: P(i, j) = P_{4i+j+1}.
    for (int k = 0; k < 16; ++k) {
        SourceLoc at = r.HereLoc();
        if (r.AtEnd() || !r.PeekNumeric())
            ev.Fail(r.AtEnd() ? loc : at, "bicubic_patch: expected 16 control points, got " +
                                              std::to_string(k));
        glm::dvec3 q = r.NextVec3("control point " + std::to_string(k + 1));
        if (!AllFinite(q))
            ev.Fail(at, "bicubic_patch: control point " + std::to_string(k + 1) + " is not finite");
        int i = k / 4, j = k % 4;
        p.points[static_cast<std::size_t>(i + 4 * j)] = glm::dvec4(q, 1.0);
    }
    return p;
}

}  // namespace

Value Evaluator::BuildObject(Sym keyword, std::vector<Elem>& elems, SourceLoc loc) {
    const std::string& kw = Name(keyword);
    BlockReader r(*this, elems, loc, kw == "light_source" ? "light_source" : "object");
    auto node = std::make_shared<ObjNode>();
    node->obj.source = scene::SourceRef{loc.file >= 0 ? sources_.File(loc.file).name : "",
                                        loc.line, loc.column};
    if (++objectCount_ > options_.limits.maxObjects)
        Fail(loc, "more than " + std::to_string(options_.limits.maxObjects) +
                      " objects (Limits::maxObjects)");
    if (kw == "object") {
        if (!r.PeekValue(ValueKind::Object))
            Fail(r.HereLoc(), "object { ... } must start with an object or object identifier");
        *node = r.Next().value.Obj();
    } else if (kw == "light_source") {
        node->isLight = true;
        node->light.source = node->obj.source;
        node->light.position = r.NextVec3("the light position");
        node->light.color = r.NextColor("the light colour");
    } else if (kw == "sphere") {
        scene::Sphere s;
        s.center = r.NextVec3("the sphere centre");
        s.radius = r.NextFloat("the sphere radius");
        node->obj.shape = s;
    } else if (kw == "box") {
        scene::Box b;
        b.corner1 = r.NextVec3("the first box corner");
        b.corner2 = r.NextVec3("the second box corner");
        node->obj.shape = b;
    } else if (kw == "plane") {
        scene::Plane p;
        SourceLoc at = r.HereLoc();
        glm::dvec3 n = r.NextVec3("the plane normal");
        double len = glm::length(n);
        if (len < 1e-10) Fail(at, "plane: degenerate (zero-length) normal");
        p.normal = n / len;
        p.distance = r.NextFloat("the plane distance");
        node->obj.shape = p;
    } else if (kw == "cylinder") {
        scene::Cylinder c;
        c.base = r.NextVec3("the cylinder base point");
        c.cap = r.NextVec3("the cylinder cap point");
        c.radius = r.NextFloat("the cylinder radius");
        if (glm::length(c.cap - c.base) < 1e-10) Fail(loc, "cylinder: base and cap are the same point");
        c.open = r.AcceptKeyword("open");
        node->obj.shape = c;
    } else if (kw == "cone") {
        scene::Cone c;
        c.base = r.NextVec3("the cone base point");
        c.baseRadius = r.NextFloat("the cone base radius");
        c.cap = r.NextVec3("the cone cap point");
        c.capRadius = r.NextFloat("the cone cap radius");
        if (glm::length(c.cap - c.base) < 1e-10) Fail(loc, "cone: base and cap are the same point");
        c.open = r.AcceptKeyword("open");
        node->obj.shape = c;
    } else if (kw == "torus") {
        scene::Torus t;
        t.major = r.NextFloat("the torus major radius");
        t.minor = r.NextFloat("the torus minor radius");
        r.AcceptKeyword("sturm");
        node->obj.shape = t;
    } else if (kw == "triangle") {
        scene::Triangle t;
        for (int i = 0; i < 3; ++i) t.p[i] = r.NextVec3("triangle corner " + std::to_string(i + 1));
        node->obj.shape = t;
    } else if (kw == "smooth_triangle") {
        scene::SmoothTriangle t;
        for (int i = 0; i < 3; ++i) {
            t.p[i] = r.NextVec3("smooth_triangle corner " + std::to_string(i + 1));
            t.n[i] = r.NextVec3("smooth_triangle normal " + std::to_string(i + 1));
        }
        node->obj.shape = t;
    } else if (kw == "mesh") {
        scene::Mesh m;
        bool smooth = false;
        std::vector<glm::dvec3> normals;
        while (r.PeekValue(ValueKind::Object)) {
            SourceLoc at = r.HereLoc();
            const ObjNode& tri = r.Next().value.Obj();
            glm::dvec3 p[3], n[3];
            if (auto* t = std::get_if<scene::Triangle>(&tri.obj.shape)) {
                for (int i = 0; i < 3; ++i) p[i] = t->p[i];
                glm::dvec3 fn = glm::cross(p[1] - p[0], p[2] - p[0]);
                double l = glm::length(fn);
                for (int i = 0; i < 3; ++i) n[i] = l > 0 ? fn / l : glm::dvec3(0, 1, 0);
            } else if (auto* s = std::get_if<scene::SmoothTriangle>(&tri.obj.shape)) {
                for (int i = 0; i < 3; ++i) {
                    p[i] = s->p[i];
                    n[i] = s->n[i];
                }
                smooth = true;
            } else {
                Fail(at, "mesh: only triangle and smooth_triangle are allowed inside a mesh");
            }
            for (int i = 0; i < 3; ++i) {
                p[i] = glm::dvec3(tri.obj.worldFromObject * glm::dvec4(p[i], 1.0));
                m.indices.push_back(static_cast<std::uint32_t>(m.vertices.size()));
                m.vertices.push_back(p[i]);
                normals.push_back(n[i]);
            }
            --objectCount_;
        }
        if (m.vertices.empty()) Fail(loc, "mesh: needs at least one triangle");
        if (smooth) m.normals = std::move(normals);
        SkipIgnored(*this, r, {"inside_vector", "hierarchy"});
        node->obj.shape = std::move(m);
    } else if (kw == "bicubic_patch") {
        node->obj.shape = BuildBicubic(*this, r, loc);
    } else if (kw == "nurbs_patch") {
        node->obj.shape = BuildNurbs(*this, r, loc);
    } else {
        scene::Csg csg;
        csg.op = kw == "union" ? scene::Csg::Op::Union
                 : kw == "merge" ? scene::Csg::Op::Merge
                 : kw == "intersection" ? scene::Csg::Op::Intersection
                                        : scene::Csg::Op::Difference;
        while (r.PeekValue(ValueKind::Object)) node->children.push_back(r.Next().value.Obj());
        if (node->children.empty() && !placeholderObject_)
            Fail(loc, kw + ": needs at least one object");
        --objectCount_;
        node->obj.shape = std::move(csg);
    }
    // Object modifiers, in order: each transform also moves any texture already given.
    bool isCsg = std::holds_alternative<scene::Csg>(node->obj.shape) && !node->isLight;
    while (!r.AtEnd()) {
        glm::dmat4 m;
        Elem& el = r.Peek();
        if (ReadTransform(*this, r, m)) {
            ApplyTransform(*node, m, false);
            continue;
        }
        if (!el.isKeyword) {
            const Value& v = el.value;
            bool textureChange = true;
            if (node->isLight && v.kind != ValueKind::Object) {
                r.Unexpected();
            } else if (v.kind == ValueKind::Texture) {
                node->obj.texture = *std::get<std::shared_ptr<const scene::Texture>>(v.ref);
            } else if (v.kind == ValueKind::Pigment) {
                node->obj.texture.pigment = *std::get<std::shared_ptr<const scene::Pigment>>(v.ref);
            } else if (v.kind == ValueKind::Finish) {
                node->obj.texture.finish = *std::get<std::shared_ptr<const scene::Finish>>(v.ref);
            } else if (v.kind == ValueKind::Interior) {
                node->obj.interior = *std::get<std::shared_ptr<const scene::Interior>>(v.ref);
                textureChange = false;
            } else if (v.IsNumeric() && node->isLight) {
                r.Unexpected();
            } else {
                r.Unexpected();
            }
            r.Next();
            if (textureChange) {
                node->textured = true;
                node->inheritsTexture = false;
                if (isCsg) PropagateTexture(*node);
            }
            continue;
        }
        const std::string& mod = Name(el.sym);
        if (node->isLight) {
            scene::Light& L = node->light;
            if (mod == "spotlight") { r.Next(); L.kind = scene::Light::Kind::Spot; continue; }
            if (mod == "point_at") { r.Next(); L.pointAt = r.NextVec3("the point_at vector"); continue; }
            if (mod == "radius") { r.Next(); L.radius = r.NextFloat("the spotlight radius"); continue; }
            if (mod == "falloff") { r.Next(); L.falloff = r.NextFloat("the spotlight falloff"); continue; }
            if (mod == "tightness") { r.Next(); L.tightness = r.NextFloat("the spotlight tightness"); continue; }
            if (mod == "shadowless") { r.Next(); L.shadowless = true; continue; }
            if (mod == "fade_distance") { r.Next(); L.fadeDistance = r.NextFloat("the fade_distance"); continue; }
            if (mod == "fade_power") { r.Next(); L.fadePower = r.NextFloat("the fade_power"); continue; }
            if (mod == "area_light") {
                SourceLoc at = el.loc;
                r.Next();
                if (WarnedOnce().insert("area_light").second)
                    Warn(at, "'area_light' is not supported by nsc: the light is a point light");
                for (int i = 0; i < 4 && r.PeekNumeric(); ++i) r.Next();
                continue;
            }
            if (SkipIgnored(*this, r, {"parallel", "jitter", "adaptive", "circular", "orient",
                                       "media_interaction", "media_attenuation"}))
                continue;
            r.Unexpected();
        }
        if (mod == "inverse") { r.Next(); node->obj.inverse = !node->obj.inverse; continue; }
        if (mod == "no_shadow") { r.Next(); node->obj.noShadow = true; continue; }
        if (SkipIgnored(*this, r, {"hollow", "double_illuminate", "no_image", "no_reflection",
                                   "no_radiosity", "sturm", "uv_mapping", "split_union",
                                   "cutaway_textures"}))
            continue;
        r.Unexpected();
    }
    Value v;
    v.kind = ValueKind::Object;
    v.ref = std::shared_ptr<const ObjNode>(std::move(node));
    return v;
}

}  // namespace nsc::lang
