#include "renderer/methods/seedmap/light_seed_map.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <memory>

#include <glm/geometric.hpp>

#include "renderer/methods/counter_batch.h"
#include "renderer/methods/seedmap/seedmap_method.h"
#include "renderer/nurbs/tessellate.h"

namespace nsc::render {
namespace {

// A root closer than this × the scene diagonal to either end of the segment goes to clip: at
// the ray's origin (a surface touching the one the ray leaves) or at the light, Newton's root
// (converged to 1e-9 of the diagonal) and clip's may fall on different sides of the end.
constexpr double kSegmentMargin = 1e-6;

// Segments per knot span at least of a trimmed patch (as the camera map: a flat patch's two
// triangles would otherwise lie across its holes).
constexpr int kTrimmedPerSpan = 32;

double Since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

glm::dvec3 Corner(const glm::dvec3& lo, const glm::dvec3& hi, int c) {
    return {(c & 1) ? hi.x : lo.x, (c & 2) ? hi.y : lo.y, (c & 4) ? hi.z : lo.z};
}

double MaxScale(const glm::dmat4& m) {
    return std::max({glm::length(glm::dvec3(m[0])), glm::length(glm::dvec3(m[1])),
                     glm::length(glm::dvec3(m[2]))});
}

// The tangent of a face's half-angle: the face's image spans [-s, s] along right and up, with
// kFaceMarginPixels beyond the cube's 90 degrees on each side.
double FaceSpan(int size) {
    const int inner = std::max(size - 2 * LightSeedMap::kFaceMarginPixels, 1);
    return double(size) / double(inner);
}

enum CountIndex {
    kRays,
    kHits,
    kFallbacks,
    kClearProved,
    kStartOnly,
    kNarrowed,
    kSeeds,
    kIterations,
    kCountN
};
const std::string kCountNames[kCountN] = {
    "lightmap.rays",       "lightmap.hits",     "lightmap.fallbacks", "lightmap.clear_proved",
    "lightmap.start_only", "lightmap.narrowed", "lightmap.seeds",     "lightmap.iterations"};

// The sub-pieces whose boxes mark the coverage are cut to about this many face pixels at the
// instance's nearest point: finer is tighter at silhouettes, but costs build time.
constexpr double kCoverPixels = 3.0;
constexpr int kMaxSplit = 8;  // at most 64 sub-pieces per Bézier piece

// A segment's end lies off the light by rounding (its direction is the shading point's, its
// origin offset from it): near the light its points can lie in any direction from it. Boxes
// nearer the light than this × the scene diagonal mark the whole face; a ray whose end is so
// far off that its last part might leave its pixel's cone before that distance is not narrowed.
constexpr double kNearLight = 1e-2;
// Least angle of a face pixel, as a fraction of 2 span / size (the corners' pixels: cos² of
// the angle to the axis, 1 / (1 + 2 span²) with span about 1).
constexpr double kCornerPixelAngle = 0.3;

// Keys for the batched counters (counter_batch.h) that no method object has: theirs count up
// from 1, these down from the top.
std::uint64_t NextKey() {
    static std::atomic<std::uint64_t> next{~std::uint64_t(0)};
    return next.fetch_sub(1);
}

}  // namespace

const std::array<LightSeedMap::Face, 6>& LightSeedMap::Faces() {
    // Any right-and-up pair works: rasterisation and lookup share each face's projection.
    static const std::array<Face, 6> faces = {{
        {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}},
        {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
        {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}},
        {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
        {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},
        {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
    }};
    return faces;
}

int LightSeedMap::FaceOf(const glm::dvec3& d) {
    const double ax = std::abs(d.x), ay = std::abs(d.y), az = std::abs(d.z);
    if (ax >= ay && ax >= az) return d.x >= 0 ? 0 : 1;
    if (ay >= az) return d.y >= 0 ? 2 : 3;
    return d.z >= 0 ? 4 : 5;
}

int LightSeedMap::ChooseSize(const scene::Camera& camera, int width, int height,
                             const glm::dvec3& light, const glm::dvec3& lo, const glm::dvec3& hi) {
    const int largest = std::max({width, height, 32});
    if (!(lo.x <= hi.x && lo.y <= hi.y && lo.z <= hi.z)) return 32;
    const glm::dvec3 centre = 0.5 * (lo + hi);
    const double radius = 0.5 * glm::length(hi - lo);
    const double dirLen = std::max(glm::length(camera.direction), 1e-300);
    // Camera footprint per unit distance (perspective; orthographic: per pixel, absolute).
    const double footprint = std::min(glm::length(camera.right) / std::max(width, 1),
                                      glm::length(camera.up) / std::max(height, 1)) /
                             (camera.kind == scene::Camera::Kind::Orthographic ? 1.0 : dirLen);
    const double camDist = camera.kind == scene::Camera::Kind::Orthographic
                               ? 1.0
                               : std::max(glm::length(centre - camera.location) - radius,
                                          1e-6 * std::max(radius, 1e-300));
    // The nearest of the instances to the light sets the finest footprint a map pixel has.
    const double lightDist =
        std::max(glm::length(centre - light) - radius, 0.05 * std::max(radius, 1e-300));
    const double surfacePixel = footprint * camDist * kCameraPixelsPerMapPixel;
    if (!(surfacePixel > 0) || !std::isfinite(surfacePixel)) return largest;
    // A face spans tan 45 degrees = 1 on each side of its axis: 2 / size per pixel at distance 1.
    const double size = 2.0 * lightDist / surfacePixel;
    if (!std::isfinite(size)) return largest;
    return std::clamp(int(std::ceil(size)), 32, largest);
}

LightSeedMap::LightSeedMap(const SeedMapMethod& newton, std::span<const NurbsInstance> instances,
                           LightSeedMapOptions options)
    : newton_(newton),
      instances_(instances.begin(), instances.end()),
      options_(options),
      counterKey_(NextKey()) {
    glm::dvec3 allLo(HUGE_VAL), allHi(-HUGE_VAL);
    for (const NurbsInstance& inst : instances_) {
        glm::dvec3 lo(HUGE_VAL), hi(-HUGE_VAL);
        const PieceSet* set = inst.surface ? newton_.Clip().Pieces(inst.surface) : nullptr;
        if (set && set->PieceCount() > 0 && !set->Bounds().Empty()) {
            for (int c = 0; c < 8; ++c) {
                const glm::dvec3 w =
                    glm::dvec3(inst.worldFromObject *
                               glm::dvec4(Corner(set->Bounds().lo, set->Bounds().hi, c), 1.0));
                lo = glm::min(lo, w), hi = glm::max(hi, w);
            }
            allLo = glm::min(allLo, lo), allHi = glm::max(allHi, hi);
        }
        boxLo_.push_back(lo), boxHi_.push_back(hi);
    }
    diagonal_ = allLo.x <= allHi.x ? std::max(glm::length(allHi - allLo), 1e-300) : 1.0;
}

int LightSeedMap::FacesDrawn() const {
    return int(std::count_if(faces_.begin(), faces_.end(),
                             [](const FaceData& f) { return f.state == FaceState::Drawn; }));
}

bool LightSeedMap::Build(const glm::dvec3& position, const glm::dvec3& spotAxis, double spotCos,
                         SeedRasterizer& rasterizer, std::string* error) {
    position_ = position;
    size_ = options_.size > 0 ? options_.size : 256;
    const int n = size_;
    const double span = FaceSpan(n);
    const int count = int(instances_.size());
    tessellateSeconds_ = rasterSeconds_ = 0;
    triangles_ = 0;

    // Which instances each face needs: a box meets the face's pyramid unless one of its planes
    // (through the light) has every corner outside.
    std::array<std::vector<int>, 6> need;
    std::vector<double> nearest(std::size_t(count), HUGE_VAL);  // distance from the light
    for (int k = 0; k < count; ++k) {
        if (boxLo_[k].x > boxHi_[k].x) continue;
        glm::dvec3 rel[8];
        for (int c = 0; c < 8; ++c) rel[c] = Corner(boxLo_[k], boxHi_[k], c) - position;
        const glm::dvec3 closest = glm::clamp(position, boxLo_[k], boxHi_[k]) - position;
        nearest[std::size_t(k)] = glm::length(closest);
        for (int f = 0; f < 6; ++f) {
            const Face& face = Faces()[std::size_t(f)];
            const glm::dvec3 planes[5] = {face.axis, span * face.axis - face.right,
                                          span * face.axis + face.right, span * face.axis - face.up,
                                          span * face.axis + face.up};
            bool meets = true;
            for (const glm::dvec3& pl : planes) {
                bool anyInside = false;
                for (const glm::dvec3& r : rel) anyInside = anyInside || glm::dot(pl, r) >= 0;
                meets = meets && anyInside;
            }
            if (meets) need[std::size_t(f)].push_back(k);
        }
    }

    // A spotlight lights nothing beyond its cone: a face wholly outside it is never asked.
    // The face's pyramid lies within atan(span * sqrt 2) of its axis.
    const double faceHalf = std::atan(span * std::sqrt(2.0));
    const double coneHalf = spotCos > -1 ? std::acos(std::clamp(spotCos, -1.0, 1.0)) : M_PI;
    const glm::dvec3 axis =
        glm::length(spotAxis) > 0 ? glm::normalize(spotAxis) : glm::dvec3(0, 0, 1);

    // Each instance tessellated once, as densely as its nearest point to the light needs (the
    // pixel at the face centre is the widest in angle: 2 span / n).
    const double pixelAngle = 2.0 * span / n;
    std::vector<nurbs::Tessellation> tess(static_cast<std::size_t>(count));
    std::vector<std::unique_ptr<PieceSet>> subPieces(static_cast<std::size_t>(count));
    std::vector<bool> tessellated(std::size_t(count), false);

    for (int f = 0; f < 6; ++f) {
        FaceData& fd = faces_[std::size_t(f)];
        fd = FaceData{};
        const Face& face = Faces()[std::size_t(f)];
        scene::Camera cam;
        cam.kind = scene::Camera::Kind::Perspective;
        cam.location = position;
        cam.direction = face.axis;
        cam.right = 2.0 * span * face.right;
        cam.up = 2.0 * span * face.up;
        fd.projection = CameraProjection(cam);
        if (need[std::size_t(f)].empty()) continue;  // Empty: no instance lies this way
        const double angle = std::acos(std::clamp(glm::dot(face.axis, axis), -1.0, 1.0));
        if (spotCos > -1 && angle - faceHalf > coneHalf) {
            fd.state = FaceState::Skipped;
            continue;
        }

        // Depth range and screen boxes (a box reaching behind the face plane has none).
        double zMin = HUGE_VAL, zMax = -HUGE_VAL;
        PixelRect rect{n, n, 0, 0};
        bool whole = false;
        std::vector<std::array<int, 4>> boxes;  // per needed instance: pixel rectangle
        for (int k : need[std::size_t(f)]) {
            double lo = HUGE_VAL, hi = -HUGE_VAL, x0 = HUGE_VAL, y0 = HUGE_VAL, x1 = -HUGE_VAL,
                   y1 = -HUGE_VAL;
            bool front = true;
            for (int c = 0; c < 8; ++c) {
                const glm::dvec3 q = fd.projection.ToCamera(Corner(boxLo_[k], boxHi_[k], c));
                lo = std::min(lo, q.z), hi = std::max(hi, q.z);
                if (!(q.z > 1e-9 * diagonal_)) {
                    front = false;
                    continue;
                }
                const glm::dvec2 p = fd.projection.ImageOf(q, n, n);
                x0 = std::min(x0, p.x), y0 = std::min(y0, p.y);
                x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
            }
            zMin = std::min(zMin, lo), zMax = std::max(zMax, hi);
            constexpr int kMargin = 3;  // the 3x3 ring and float rounding
            std::array<int, 4> b{0, 0, n, n};
            if (front) {
                auto px = [n](double v) { return int(std::floor(std::clamp(v, -8.0, n + 8.0))); };
                b = {std::max(px(x0) - kMargin, 0), std::max(px(y0) - kMargin, 0),
                     std::min(px(x1) + 1 + kMargin, n), std::min(px(y1) + 1 + kMargin, n)};
            } else {
                whole = true;
            }
            boxes.push_back(b);
            rect.x0 = std::min(rect.x0, b[0]), rect.y0 = std::min(rect.y0, b[1]);
            rect.x1 = std::max(rect.x1, b[2]), rect.y1 = std::max(rect.y1, b[3]);
        }
        if (whole) rect = {0, 0, n, n};
        if (rect.x1 <= rect.x0 || rect.y1 <= rect.y0) continue;  // all boxes off this face
        fd.cover = rect;
        fd.covered.assign(std::size_t(rect.Width()) * std::size_t(rect.Height()),
                          FaceData::Cover{});
        for (int k : need[std::size_t(f)]) {
            std::unique_ptr<PieceSet>& sub = subPieces[std::size_t(k)];
            if (!sub) {
                // Sub-pieces of about kCoverPixels on the face at the instance's nearest point.
                const PieceSet& set = *newton_.Clip().Pieces(instances_[std::size_t(k)].surface);
                const double pieces = std::max(set.PiecesU(), set.PiecesV());
                const double dist = std::max(nearest[std::size_t(k)], 1e-6 * diagonal_);
                const double pixels =
                    glm::length(boxHi_[k] - boxLo_[k]) / pieces / (dist * pixelAngle);
                const int split = std::clamp(int(std::ceil(pixels / kCoverPixels)), 1, kMaxSplit);
                sub = std::make_unique<PieceSet>(set.Surface(), split);
            }
            MarkCoverage(fd, k, *sub, n);
        }
        if (!(zMax > 0)) continue;
        const double zNear = std::max(zMin * 0.99, zMax * 1e-5), zFar = zMax * 1.01;

        const auto tTess = std::chrono::steady_clock::now();
        SeedMesh mesh;
        for (int k : need[std::size_t(f)]) {
            const NurbsInstance& inst = instances_[std::size_t(k)];
            if (!tessellated[std::size_t(k)]) {
                tessellated[std::size_t(k)] = true;
                const double dist = std::max(nearest[std::size_t(k)], 1e-6 * diagonal_);
                const double scale = std::max(MaxScale(inst.worldFromObject), 1e-300);
                const double tolObject = options_.seedTolerancePixels * pixelAngle * dist / scale;
                nurbs::Resolution res =
                    nurbs::ChooseResolution(*inst.surface, tolObject, options_.maxPerSpan);
                if (inst.surface->TrimRegion()) {
                    const int m = std::min(kTrimmedPerSpan, options_.maxPerSpan);
                    res.perSpanU = std::max(res.perSpanU, m);
                    res.perSpanV = std::max(res.perSpanV, m);
                }
                tess[std::size_t(k)] = nurbs::Tessellate(*inst.surface, res, std::size_t(1) << 20);
            }
            const nurbs::Tessellation& t = tess[std::size_t(k)];
            const std::uint32_t base = std::uint32_t(mesh.vertices.size());
            for (std::size_t i = 0; i < t.points.size(); ++i) {
                const glm::dvec3 w =
                    glm::dvec3(inst.worldFromObject * glm::dvec4(t.points[i], 1.0));
                const glm::dvec3 q = fd.projection.ToCamera(w);
                const glm::dvec4 c = fd.projection.ClipOf(q, zNear, zFar);
                SeedVertex v;
                v.clip[0] = float(c.x), v.clip[1] = float(c.y), v.clip[2] = float(c.z),
                v.clip[3] = float(c.w);
                v.params[0] = float(t.uv[i].x), v.params[1] = float(t.uv[i].y);
                v.params[2] = float(q.z), v.params[3] = 1.0f;
                v.id = std::uint32_t(k) + 1;
                mesh.vertices.push_back(v);
            }
            const nurbs::Trim* trim = inst.surface->TrimRegion();
            for (std::size_t i = 0; i + 2 < t.indices.size(); i += 3) {
                if (trim) {
                    // Wholly in a hole (its (u, v) box widened by its own size): not drawn.
                    const glm::dvec2 a = t.uv[t.indices[i]], b = t.uv[t.indices[i + 1]],
                                     c = t.uv[t.indices[i + 2]];
                    const glm::dvec2 lo = glm::min(a, glm::min(b, c)),
                                     hi = glm::max(a, glm::max(b, c));
                    if (trim->BoxOutside(lo - (hi - lo), hi + (hi - lo))) continue;
                }
                for (int j = 0; j < 3; ++j) mesh.indices.push_back(base + t.indices[i + j]);
            }
        }
        tessellateSeconds_ += Since(tTess);
        triangles_ += mesh.indices.size() / 3;
        if (!rasterizer.Render(mesh, n, n, rect, &fd.map, error)) {
            for (FaceData& g : faces_) g = FaceData{};
            return false;
        }
        rasterSeconds_ += rasterizer.RenderSeconds();
        fd.state = FaceState::Drawn;
    }
    return true;
}

void LightSeedMap::MarkCoverage(FaceData& fd, int k, const PieceSet& sub, int n) const {
    const NurbsInstance& inst = instances_[std::size_t(k)];
    const PixelRect& r = fd.cover;
    const std::uint32_t id = std::uint32_t(k) + 1;
    auto mark = [&](int x0, int y0, int x1, int y1, double depth) {
        x0 = std::max(x0, r.x0), y0 = std::max(y0, r.y0);
        x1 = std::min(x1, r.x1), y1 = std::min(y1, r.y1);
        // Rounded down: the stored depth must not exceed the box's.
        float d = float(depth);
        if (double(d) > depth) d = std::nextafter(d, -HUGE_VALF);
        for (int y = y0; y < y1; ++y)
            for (int x = x0; x < x1; ++x) {
                FaceData::Cover& c = fd.covered[std::size_t(y - r.y0) * r.Width() + (x - r.x0)];
                int slot = -1;
                if (c.id[0] == 0 || c.id[0] == id)
                    slot = 0;
                else if (c.id[1] == 0 || c.id[1] == id)
                    slot = 1;
                if (slot < 0) {
                    c.id[1] = kMany;
                    continue;
                }
                c.id[slot] = id;
                c.depth[slot] = std::min(c.depth[slot], d);
            }
    };
    auto px = [n](double v) { return int(std::floor(std::clamp(v, -8.0, n + 8.0))); };
    for (int i = 0; i < sub.PieceCount(); ++i) {
        const nurbs::Bounds3 b = sub.Piece(i).HullBounds();
        // The convex hull holds the piece only for positive weights; otherwise the whole face.
        bool front = !b.Empty() && sub.MinWeight(i) > 0;
        double x0 = HUGE_VAL, y0 = HUGE_VAL, x1 = -HUGE_VAL, y1 = -HUGE_VAL, z0 = HUGE_VAL;
        glm::dvec3 wLo(HUGE_VAL), wHi(-HUGE_VAL);
        for (int c = 0; c < 8 && front; ++c) {
            const glm::dvec3 w =
                glm::dvec3(inst.worldFromObject * glm::dvec4(Corner(b.lo, b.hi, c), 1.0));
            wLo = glm::min(wLo, w), wHi = glm::max(wHi, w);
            const glm::dvec3 q = fd.projection.ToCamera(w);
            if (!(q.z > 1e-9 * diagonal_)) {
                front = false;  // reaches behind the face plane: its projection is unbounded
                break;
            }
            const glm::dvec2 p = fd.projection.ImageOf(q, n, n);
            x0 = std::min(x0, p.x), y0 = std::min(y0, p.y);
            x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
            z0 = std::min(z0, q.z);  // depth is linear: a box's least is at a corner
        }
        if (front &&
            glm::length(glm::clamp(position_, wLo, wHi) - position_) < kNearLight * diagonal_)
            front = false;
        if (!front) {
            mark(r.x0, r.y0, r.x1, r.y1, -HUGE_VAL);
            continue;
        }
        // A pixel of margin: rounding, and the shadow ray's origin lying off the surface.
        mark(px(x0) - 1, px(y0) - 1, px(x1) + 2, px(y1) + 2, z0);
    }
}

CubeLookup LightSeedMap::Lookup(const glm::dvec3& p) const {
    CubeLookup out;
    const glm::dvec3 d = p - position_;
    if (!(glm::dot(d, d) > 0) || !std::isfinite(glm::dot(d, d))) return out;
    out.face = FaceOf(d);
    const CameraProjection& proj = faces_[std::size_t(out.face)].projection;
    const glm::dvec3 q = proj.ToCamera(p);
    if (!(q.z > 0)) {
        out.face = -1;
        return out;
    }
    const glm::dvec2 xy = proj.ImageOf(q, size_, size_);
    out.x = xy.x, out.y = xy.y, out.depth = q.z;
    out.px = int(std::clamp(xy.x, 0.0, size_ - 1.0));
    out.py = int(std::clamp(xy.y, 0.0, size_ - 1.0));
    return out;
}

LightAnswer LightSeedMap::Query(const WorldRay& ray, double tMin, double tMax, int startInstance,
                                int* instance, NurbsHit* hit, LightKeep* keep,
                                MethodCounters& counters) const {
    Tally<kCountN> tally;
    tally.v[kRays] = 1;
    *keep = LightKeep{};
    auto finish = [&](LightAnswer a) {
        if (a == LightAnswer::Blocked)
            tally.v[kHits] = 1;
        else if (a == LightAnswer::Narrowed && keep->count == 0)
            tally.v[kClearProved] = 1;
        else
            tally.v[kFallbacks] = 1;
        if (a == LightAnswer::Narrowed && keep->count > 0)
            tally.v[keep->count == 1 && keep->index[0] == startInstance ? kStartOnly : kNarrowed] =
                1;
        TallyBatch<kCountN>::Record(counterKey_, options_.batchCounters, tally, kCountNames,
                                    counters);
        return a;
    };
    const CubeLookup at = Lookup(ray.origin);
    if (at.face < 0) return finish(LightAnswer::Unknown);
    const FaceData& fd = faces_[std::size_t(at.face)];
    if (fd.state == FaceState::Empty) return finish(LightAnswer::Narrowed);
    if (fd.state != FaceState::Drawn) return finish(LightAnswer::Unknown);

    // The instances whose sub-piece boxes project to this pixel: the only ones the segment can
    // meet, and the one it leaves (which may shadow itself).
    const PixelRect& cr = fd.cover;
    FaceData::Cover cover;
    if (at.px >= cr.x0 && at.py >= cr.y0 && at.px < cr.x1 && at.py < cr.y1)
        cover = fd.covered[std::size_t(at.py - cr.y0) * cr.Width() + (at.px - cr.x0)];
    // How far the segment's end lies off the light, and whether its last part can then leave
    // the pixel's widened cone farther from the light than kNearLight (see there).
    const double endOff = glm::length(ray.origin + tMax * ray.direction - position_);
    const double pixelAngle = kCornerPixelAngle * 2.0 * FaceSpan(size_) / size_;
    const bool many = cover.id[1] == kMany || !(endOff < pixelAngle * kNearLight * diagonal_);
    bool others = false;  // a covering instance other than the start
    if (!many) {
        // The segment's depth runs from the origin's down to 0 at the light (the margin: the
        // ray's direction is the shading point's, its origin offset from it).
        const double beyond = at.depth + kSegmentMargin * diagonal_ + endOff;
        for (int i = 0; i < 2; ++i) {
            const std::uint32_t id = cover.id[i];
            if (id == 0 || double(cover.depth[i]) > beyond) continue;
            keep->index[keep->count++] = int(id) - 1;
            others = others || int(id) - 1 != startInstance;
        }
        if (startInstance >= 0 && startInstance < int(instances_.size()) &&
            !keep->Holds(startInstance))
            keep->index[keep->count++] = startInstance;
        if (!others) return finish(LightAnswer::Narrowed);
    }

    // The ring's distinct instances, each seeded from its pixel nearest the ray's position.
    struct Candidate {
        std::uint32_t id;
        int qx, qy;
        double dist;
    };
    Candidate cand[9];
    int nc = 0;
    const SeedMap& map = fd.map;
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
            const int qx = at.px + dx, qy = at.py + dy;
            if (!map.Holds(qx, qy)) continue;
            const std::uint32_t id = map.Id(qx, qy);
            if (id == 0 || int(id) - 1 == startInstance) continue;
            const double ex = qx + 0.5 - at.x, ey = qy + 0.5 - at.y, dist = ex * ex + ey * ey;
            int j = 0;
            while (j < nc && cand[j].id != id) ++j;
            if (j == nc)
                cand[nc++] = {id, qx, qy, dist};
            else if (dist < cand[j].dist)
                cand[j] = {id, qx, qy, dist};
        }
    std::sort(cand, cand + nc,
              [](const Candidate& a, const Candidate& b) { return a.dist < b.dist; });

    const double margin = kSegmentMargin * diagonal_;
    const double lo = tMin + margin, hi = tMax - margin;
    if (!(lo < hi)) return finish(many ? LightAnswer::Unknown : LightAnswer::Narrowed);
    SeedMapMethod::Counts counts;
    LightAnswer answer = LightAnswer::Unknown;
    for (int j = 0; j < nc && answer == LightAnswer::Unknown; ++j) {
        const float* p = map.Params(cand[j].qx, cand[j].qy);
        const int k = int(cand[j].id) - 1;
        NurbsHit h;
        SeedMapMethod::NewtonDetail nd;
        nd.wantCosine = true;
        // Seed depth 0: the tolerance is the method's relative one (1e-9 of its diagonal),
        // not a camera pixel's footprint.
        if (!newton_.NewtonFromSeed(k, ray, p[0], p[1], 0.0, lo, hi, &h, &counts, nullptr, &nd))
            continue;
        if (!(nd.cosine >= options_.minCosine)) continue;
        *instance = instances_[std::size_t(k)].instanceIndex >= 0
                        ? instances_[std::size_t(k)].instanceIndex
                        : k;
        *hit = h;
        answer = LightAnswer::Blocked;
    }
    tally.v[kSeeds] = counts.seeds, tally.v[kIterations] = counts.iterations;
    if (answer == LightAnswer::Blocked) return finish(answer);
    if (many) {
        *keep = LightKeep{};
        return finish(LightAnswer::Unknown);
    }
    return finish(LightAnswer::Narrowed);
}

void LightSeedMap::FlushCounters(MethodCounters& counters) const {
    TallyBatch<kCountN>::Flush(counterKey_, counters);
}

LightSeedMap::~LightSeedMap() {
    TallyBatch<kCountN>::Discard(counterKey_);
}

}  // namespace nsc::render
