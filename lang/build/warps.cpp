// warp { ... }: one of POV-Ray 3.7's warps read into a scene::Warp (renderer/texture/warps/
// computes them), with POV-Ray's defaults, limits and black-hole adjustments; and its place in
// a pattern's warp list.
#include <cmath>
#include <cstdio>
#include <string>

#include "lang/build/builders.h"

namespace nsc::lang {

namespace {

using WarpKind = scene::Warp::Kind;

glm::dvec3 NextVector(Evaluator& ev, BlockReader& r, const char* what) {
    const SourceLoc at = r.HereLoc();
    const Value& v = r.NextValue(what);
    if (!v.IsNumeric()) ev.Fail(at, std::string("warp: ") + what + " must be a vector");
    return v.n == 1 ? glm::dvec3(v.num[0]) : ev.ToVec3(v, at);
}

// POV-Ray 3.7.0 normalises by multiplying with the reciprocal of the length (not dividing by
// it: the last bits differ, and show at far points).
glm::dvec3 Normalised(const glm::dvec3& v) {
    const double len = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
    return len == 0.0 ? v : v * (1.0 / len);
}

std::string General(double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

// POV-Ray's Check_BH_Parameters: with repeat, each repeated axis keeps the hole inside its
// block (the centre at least the radius from the block's edge, the block at least the hole's
// width and turbulence), warning when it widens the block.
void CheckBlackHole(Evaluator& ev, SourceLoc at, scene::Warp& w) {
    if (!w.repeat) return;
    const char* axes = "XYZ";
    for (int i = 0; i < 3; ++i) {
        if (!(w.repeatVector[i] > 0.0)) continue;
        if (w.center[i] < w.radius) w.center[i] = w.radius;
        const double least = w.center[i] + w.radius + w.uncertainty[i];
        if (w.repeatVector[i] < least) {
            w.repeatVector[i] = least;
            ev.Warn(at, std::string("warp: black_hole repeat vector ") + axes[i] +
                            " too small; increased to " + General(least) + " (as POV-Ray does)");
        }
        if (w.repeatVector[i] < 1.0e-10) {
            ev.Warn(at, std::string("warp: black_hole repeat vector ") + axes[i] +
                            " is less than 1e-10; ignored");
            w.repeatVector[i] = 0.0;
        }
    }
}

void ReadTurbulence(Evaluator& ev, BlockReader& r, scene::Warp& w) {
    w.kind = WarpKind::Turbulence;
    w.turbulence = NextVector(ev, r, "the turbulence");
    while (!r.AtEnd()) {
        if (r.AcceptKeyword("octaves")) {
            // POV-Ray clamps the octaves to 1..10.
            const int n = static_cast<int>(r.NextFloat("the octaves value"));
            w.octaves = n < 1 ? 1 : n > 10 ? 10 : n;
        } else if (r.AcceptKeyword("omega")) {
            w.omega = r.NextFloat("the omega value");
        } else if (r.AcceptKeyword("lambda")) {
            w.lambda = r.NextFloat("the lambda value");
        } else {
            break;
        }
    }
}

void ReadRepeat(Evaluator& ev, BlockReader& r, scene::Warp& w) {
    w.kind = WarpKind::Repeat;
    const SourceLoc at = r.HereLoc();
    const glm::dvec3 v = NextVector(ev, r, "the repeat vector");
    int axis = -1;
    for (int i = 0; i < 3; ++i) {
        if (v[i] == 0.0) continue;
        if (axis >= 0)
            ev.Fail(at,
                    "warp: repeat along one axis only (POV-Ray: \"Can only repeat along 1 "
                    "axis.\")");
        axis = i;
    }
    if (axis < 0)
        ev.Fail(at,
                "warp: the repeat vector names no axis (POV-Ray: \"No axis specified in "
                "repeat.\")");
    w.axis = axis;
    w.width = v[axis];
    while (!r.AtEnd()) {
        if (r.AcceptKeyword("offset")) {
            w.offset = NextVector(ev, r, "the repeat offset");
        } else if (r.AcceptKeyword("flip")) {
            const glm::dvec3 f = NextVector(ev, r, "the repeat flip");
            for (int i = 0; i < 3; ++i) w.flip[i] = f[i] != 0.0 ? -1.0 : 1.0;
        } else {
            break;
        }
    }
}

void ReadBlackHole(Evaluator& ev, BlockReader& r, scene::Warp& w) {
    w.kind = WarpKind::BlackHole;
    w.center = NextVector(ev, r, "the black_hole centre");
    const SourceLoc radiusAt = r.HereLoc();
    w.radius = r.NextFloat("the black_hole radius");
    if (w.radius == 0.0) ev.Fail(radiusAt, "warp: the black_hole radius must not be 0");
    while (!r.AtEnd()) {
        const SourceLoc at = r.HereLoc();
        if (r.AcceptKeyword("strength")) {
            w.strength = r.NextFloat("the black_hole strength");
        } else if (r.AcceptKeyword("falloff")) {
            w.falloff = r.NextFloat("the black_hole falloff");
        } else if (r.AcceptKeyword("inverse")) {
            w.inverse = true;
        } else if (r.AcceptKeyword("type")) {
            w.type = static_cast<int>(r.NextFloat("the black_hole type"));
        } else if (r.AcceptKeyword("repeat")) {
            w.repeatVector = NextVector(ev, r, "the black_hole repeat vector");
            w.repeat = true;
            CheckBlackHole(ev, at, w);
        } else if (r.AcceptKeyword("turbulence")) {
            w.uncertainty = NextVector(ev, r, "the black_hole turbulence");
            w.uncertain = true;
            CheckBlackHole(ev, at, w);
        } else {
            break;
        }
    }
}

// cylindrical, spherical, toroidal: orientation, dist_exp (and toroidal's major_radius).
void ReadMapWarp(Evaluator& ev, BlockReader& r, scene::Warp& w, WarpKind kind) {
    w.kind = kind;
    while (!r.AtEnd()) {
        if (r.AcceptKeyword("orientation")) {
            w.orientation = Normalised(NextVector(ev, r, "the orientation"));
        } else if (r.AcceptKeyword("dist_exp")) {
            w.distExp = r.NextFloat("the dist_exp value");
        } else if (kind == WarpKind::Toroidal && r.AcceptKeyword("major_radius")) {
            w.majorRadius = r.NextFloat("the major_radius");
        } else {
            break;
        }
    }
}

}  // namespace

Value Evaluator::BuildWarp(std::vector<Elem>& elems, SourceLoc loc) {
    BlockReader r(*this, elems, loc, "warp");
    scene::Warp w;
    if (r.AtEnd()) Fail(loc, "warp: empty (POV-Ray: \"Empty warp statement.\")");
    if (r.AcceptKeyword("turbulence")) {
        ReadTurbulence(*this, r, w);
    } else if (r.AcceptKeyword("repeat")) {
        ReadRepeat(*this, r, w);
    } else if (r.AcceptKeyword("black_hole")) {
        ReadBlackHole(*this, r, w);
    } else if (r.AcceptKeyword("cylindrical")) {
        ReadMapWarp(*this, r, w, WarpKind::Cylindrical);
    } else if (r.AcceptKeyword("spherical")) {
        ReadMapWarp(*this, r, w, WarpKind::Spherical);
    } else if (r.AcceptKeyword("toroidal")) {
        ReadMapWarp(*this, r, w, WarpKind::Toroidal);
    } else if (r.AcceptKeyword("planar")) {
        w.kind = WarpKind::Planar;
        if (r.PeekNumeric()) {
            w.orientation = Normalised(NextVector(*this, r, "the planar orientation"));
            w.planeOffset = r.NextFloat("the planar distance");
        }
    } else if (r.AcceptKeyword("cubic")) {
        w.kind = WarpKind::Cubic;
    } else {
        Fail(r.HereLoc(),
             "warp: expected a warp type (turbulence, repeat, black_hole, cylindrical, "
             "spherical, toroidal, planar or cubic)");
    }
    if (!r.AtEnd()) r.Unexpected();
    Value v;
    v.kind = ValueKind::Warp;
    v.ref = std::make_shared<const scene::Warp>(w);
    return v;
}

bool ReadWarp(BlockReader& r, scene::Pattern& p, glm::dmat4& headFromPoint) {
    if (!r.PeekValue(ValueKind::Warp)) return false;
    const scene::Warp& w = *std::get<std::shared_ptr<const scene::Warp>>(r.Next().value.ref);
    // POV-Ray puts each new warp at the head of the list, a transform written after it in a
    // transform at the head again: so the transforms since the last warp act first, then this
    // warp, then the rest.
    std::vector<scene::Warp> front;
    if (headFromPoint != glm::dmat4(1.0)) {
        scene::Warp t;
        t.kind = WarpKind::Transform;
        t.transform = headFromPoint;
        front.push_back(t);
        headFromPoint = glm::dmat4(1.0);
    }
    // The pending transforms were written before the warp, so they act after it.
    front.insert(front.begin(), w);
    p.warps.insert(p.warps.begin(), front.begin(), front.end());
    return true;
}

}  // namespace nsc::lang
