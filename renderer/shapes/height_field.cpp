#include "renderer/shapes/height_field.h"

#include <algorithm>
#include <cmath>

namespace nsc::shapes {

namespace {

// POV-Ray's constants (heightfield.cpp): the bounding box's margin above and below the
// heights, the nearest crossing, the triangles' edge tolerance and the parallel-ray test.
constexpr double kOffset = 0.001;
constexpr double kNearest = 1e-6;
constexpr double kEdge = 1e-4;
constexpr double kParallel = 1e-10;
constexpr int kBlock = 16;  ///< cells a block has along x and z

// Visits the cells [x0, x1] x [z0, z1] (of side `side`) that the ray's x-z path crosses for t
// in [ta, tb], in order: visit(x, z, tEnter, tExit) returns false to stop.
template <class Visit>
bool Dda(const Ray& r, double ta, double tb, double side, int x0, int x1, int z0, int z1,
         Visit&& visit) {
    const double px = r.origin.x + ta * r.direction.x, pz = r.origin.z + ta * r.direction.z;
    int x = std::clamp(static_cast<int>(std::floor(px / side)), x0, x1);
    int z = std::clamp(static_cast<int>(std::floor(pz / side)), z0, z1);
    const double dx = r.direction.x, dz = r.direction.z;
    const int sx = dx > 0 ? 1 : -1, sz = dz > 0 ? 1 : -1;
    double nextX = dx != 0 ? ((x + (dx > 0)) * side - r.origin.x) / dx : math::kInfinity;
    double nextZ = dz != 0 ? ((z + (dz > 0)) * side - r.origin.z) / dz : math::kInfinity;
    const double stepX = dx != 0 ? side / std::fabs(dx) : math::kInfinity;
    const double stepZ = dz != 0 ? side / std::fabs(dz) : math::kInfinity;
    double t = ta;
    for (;;) {
        const double exit = std::min({nextX, nextZ, tb});
        if (!visit(x, z, t, std::max(t, exit))) return false;
        if (exit >= tb) return true;
        if (nextX < nextZ) {
            x += sx;
            t = nextX;
            nextX += stepX;
        } else {
            z += sz;
            t = nextZ;
            nextZ += stepZ;
        }
        if (x < x0 || x > x1 || z < z0 || z > z1) return true;
    }
}

}  // namespace

// POV-Ray 3.7's PNG reader stores 84 of the 256 codes of an 8-bit grey PNG one lower (its
// decoding path rounds them down; PGM's does not). Measured with povray 3.7.0.10: trace()
// onto a height field of a 256-code ramp; bit v set when code v is read as v - 1.
constexpr std::uint64_t kPngGreyLowered[4] = {0x64ad6908a3901468ull, 0x9630e65194610840ull,
                                              0x4912140120421000ull, 0x41962d88761c91a1ull};

std::vector<std::uint16_t> HeightsOfImage(const scene::ImagePixels& image, bool png) {
    const int w = image.width, h = image.height;
    std::vector<std::uint16_t> out(static_cast<std::size_t>(w) * h);
    const bool grey = image.channels <= 2;
    const bool deep = image.bitsPerSample > 8 && !image.isFloat;
    for (int z = 0; z < h; ++z)
        for (int x = 0; x < w; ++x) {
            const float* p = image.At(x, h - 1 - z);
            double v;
            if (grey && png && image.bitsPerSample == 8 && !image.isFloat) {
                int code = static_cast<int>(std::lround(p[0] * 255.0f));
                if (code > 0 && code < 256 && ((kPngGreyLowered[code >> 6] >> (code & 63)) & 1))
                    --code;
                v = static_cast<double>(static_cast<float>(code) / 255.0f * 65535.0f);
            } else if (grey) {
                v = static_cast<double>(p[0] * 65535.0f);
            } else if (deep)
                // POV-Ray's greyscale: weighed in double, kept as a float, scaled in float.
                v = static_cast<float>(0.297 * p[0] + 0.589 * p[1] + 0.114 * p[2]) * 65535.0f;
            else
                v = (p[0] * 256.0 + p[1]) * 255.0;
            out[static_cast<std::size_t>(z) * w + x] =
                static_cast<std::uint16_t>(std::clamp(v, 0.0, 65535.0));
        }
    return out;
}

std::unique_ptr<Shape> HeightFieldShape::Create(const scene::HeightField& s) {
    if (s.image) {
        if (!s.image->pixels)
            return std::make_unique<HeightFieldShape>(0, 0, std::vector<std::uint16_t>{}, 0, false);
        const scene::ImagePixels& px = *s.image->pixels;
        return std::make_unique<HeightFieldShape>(px.width, px.height,
                                                  HeightsOfImage(px, s.image->format == "png"),
                                                  s.waterLevel, s.smooth);
    }
    return std::make_unique<HeightFieldShape>(s.width, s.depth, s.heights, s.waterLevel, s.smooth);
}

HeightFieldShape::HeightFieldShape(int width, int depth, std::vector<std::uint16_t> heights,
                                   double waterLevel, bool smooth)
    : width_(width), depth_(depth), heights_(std::move(heights)), smooth_(smooth) {
    if (width_ < 2 || depth_ < 2 || heights_.size() != static_cast<std::size_t>(width_) * depth_) {
        width_ = depth_ = 0;
        heights_.clear();
        scale_ = glm::dvec3(1.0);
        yLo_ = yHi_ = water_ = 0;
        return;
    }
    scale_ = glm::dvec3(width_ - 1, 65536.0, depth_ - 1);
    const auto [lo, hi] = std::minmax_element(heights_.begin(), heights_.end());
    yLo_ = std::max(static_cast<double>(*lo), 65536.0 * waterLevel) - kOffset;
    yHi_ = static_cast<double>(*hi) + kOffset;
    water_ = yLo_;
    if (smooth_) {
        // POV-Ray's smooth_height_field: at each grid point the mean of the unit normals of
        // the four triangles (this point and two of its neighbours, turned up), stored as
        // 16-bit integers.
        normals_.resize(heights_.size() * 3);
        const int xs = width_ - 1, zs = depth_ - 1;
        auto add = [&](int x0, int z0, int x1, int z1, int x2, int z2, glm::dvec3& sum) {
            if (x1 < 0 || z1 < 0 || x2 < 0 || z2 < 0 || x1 > xs || z1 > zs || x2 > xs || z2 > zs)
                return 0;
            const glm::dvec3 v0(x0, H(x0, z0), z0), v1(x1, H(x1, z1), z1), v2(x2, H(x2, z2), z2);
            glm::dvec3 n = glm::cross(v2 - v0, v1 - v0);
            n /= glm::length(n);
            if (n.y < 0) n = -n;
            sum += n;
            return 1;
        };
        for (int z = 0; z <= zs; ++z)
            for (int x = 0; x <= xs; ++x) {
                glm::dvec3 sum(0.0);
                add(x, z, x + 1, z, x, z + 1, sum);
                add(x, z, x, z + 1, x - 1, z, sum);
                add(x, z, x - 1, z, x, z - 1, sum);
                add(x, z, x, z - 1, x + 1, z, sum);
                sum /= glm::length(sum);
                std::int16_t* n = &normals_[(static_cast<std::size_t>(z) * width_ + x) * 3];
                for (int i = 0; i < 3; ++i) n[i] = static_cast<std::int16_t>(32767 * sum[i]);
            }
    }
    blocksX_ = (width_ - 2) / kBlock + 1;
    blocksZ_ = (depth_ - 2) / kBlock + 1;
    blocks_.resize(static_cast<std::size_t>(blocksX_) * blocksZ_);
    for (int bz = 0; bz < blocksZ_; ++bz)
        for (int bx = 0; bx < blocksX_; ++bx) {
            Block b{math::kInfinity, -math::kInfinity};
            for (int z = bz * kBlock; z <= std::min((bz + 1) * kBlock, depth_ - 1); ++z)
                for (int x = bx * kBlock; x <= std::min((bx + 1) * kBlock, width_ - 1); ++x) {
                    b.ymin = std::min(b.ymin, H(x, z));
                    b.ymax = std::max(b.ymax, H(x, z));
                }
            blocks_[static_cast<std::size_t>(bz) * blocksX_ + bx] = b;
        }
}

Bounds3 HeightFieldShape::ObjectBounds() const {
    if (width_ == 0) return Bounds3(glm::dvec3(0.0), glm::dvec3(1.0, 0.0, 1.0));
    return Bounds3(glm::dvec3(0.0, yLo_ / scale_.y, 0.0), glm::dvec3(1.0, yHi_ / scale_.y, 1.0));
}

glm::dvec3 HeightFieldShape::ToObjectNormal(const glm::dvec3& gridNormal) const {
    return gridNormal * scale_;  // normals go by the inverse transpose of object -> grid
}

glm::dvec3 HeightFieldShape::SmoothNormal(const glm::dvec3& g) const {
    // POV-Ray's Normal: the cell's four vertex normals, each moved to world space and made
    // unit there, blended bilinearly. The blend is returned in object space: divided by each
    // normal's world length, it becomes that blend once moved to world space.
    const int px = std::min(static_cast<int>(g.x), width_ - 2);
    const int pz = std::min(static_cast<int>(g.z), depth_ - 2);
    const double fx = g.x - px, fz = g.z - pz;
    auto at = [&](int x, int z) {
        const std::int16_t* n = &normals_[(static_cast<std::size_t>(z) * width_ + x) * 3];
        const glm::dvec3 object = ToObjectNormal(glm::dvec3(n[0], n[1], n[2]));
        return object / glm::length(worldNormals_ * object);
    };
    const double u = 1 - fx, v = 1 - fz;
    return v * (u * at(px, pz) + fx * at(px + 1, pz)) +
           fz * (u * at(px, pz + 1) + fx * at(px + 1, pz + 1));
}

template <class Visit>
bool HeightFieldShape::Cell(int x, int z, const Ray& r, double t0, double t1, Visit&& visit) const {
    const double y1 = H(x, z), y2 = H(x + 1, z), y3 = H(x, z + 1), y4 = H(x + 1, z + 1);
    // The lower triangle, then the upper: the plane's crossing, then whether it lies on the
    // triangle (within POV-Ray's tolerance).
    for (int tri = 0; tri < 2; ++tri) {
        const glm::dvec3 p = tri == 0 ? glm::dvec3(x, y1, z) : glm::dvec3(x + 1, y4, z + 1);
        const glm::dvec3 n =
            tri == 0 ? glm::dvec3(y1 - y2, 1, y1 - y3) : glm::dvec3(y3 - y4, 1, y2 - y4);
        const double dn = glm::dot(n, r.direction);
        if (!(std::fabs(dn) > kParallel)) continue;
        const double t = glm::dot(n, p - r.origin) / dn;
        if (!(t >= t0 && t <= t1)) continue;
        const double s = r.origin.x + t * r.direction.x - x;
        const double u = r.origin.z + t * r.direction.z - z;
        const bool on = tri == 0 ? s >= -kEdge && u >= -kEdge && s + u <= 1 + kEdge
                                 : s <= 1 + kEdge && u <= 1 + kEdge && s + u >= 1 - kEdge;
        if (on && !visit(t, n)) return false;
    }
    return true;
}

template <class Visit>
void HeightFieldShape::Walk(const Ray& g, double tMin, double tMax, Visit&& visit) const {
    if (width_ == 0) return;
    // The bounding box's chord, as POV-Ray clips every crossing to it.
    double t0 = -math::kInfinity, t1 = math::kInfinity;
    const glm::dvec3 lo(0.0, yLo_, 0.0), hi(width_ - 1, yHi_, depth_ - 1);
    for (int i = 0; i < 3; ++i) {
        if (g.direction[i] == 0) {
            if (g.origin[i] < lo[i] || g.origin[i] > hi[i]) return;
            continue;
        }
        double a = (lo[i] - g.origin[i]) / g.direction[i];
        double b = (hi[i] - g.origin[i]) / g.direction[i];
        if (a > b) std::swap(a, b);
        t0 = std::max(t0, a);
        t1 = std::min(t1, b);
    }
    t0 = std::max(t0, kNearest);
    if (!(t0 <= t1)) return;
    const double first = std::max(t0, tMin), last = std::min(t1, tMax);
    if (!(first <= last)) return;
    // A cell's t-interval widened by the edge tolerance, for the height test.
    const double along = std::max(std::fabs(g.direction.x), std::fabs(g.direction.z));
    const double widen = along > 0 ? 2 * kEdge / along : 0;
    auto rayY = [&](double a, double b, double& ylo, double& yhi) {
        const double ya = g.origin.y + a * g.direction.y, yb = g.origin.y + b * g.direction.y;
        ylo = std::min(ya, yb);
        yhi = std::max(ya, yb);
    };
    Dda(g, first, last, kBlock, 0, blocksX_ - 1, 0, blocksZ_ - 1,
        [&](int bx, int bz, double ba, double bb) {
            const Block& b = blocks_[static_cast<std::size_t>(bz) * blocksX_ + bx];
            double ylo, yhi;
            rayY(std::max(first, ba - widen), std::min(last, bb + widen), ylo, yhi);
            if (yhi < b.ymin - 1e-6 || ylo > b.ymax + 1e-6) return true;
            const int x0 = bx * kBlock, z0 = bz * kBlock;
            const int x1 = std::min(x0 + kBlock - 1, width_ - 2);
            const int z1 = std::min(z0 + kBlock - 1, depth_ - 2);
            return Dda(g, ba, bb, 1.0, x0, x1, z0, z1, [&](int x, int z, double ca, double cb) {
                double cylo, cyhi;
                rayY(std::max(first, ca - widen), std::min(last, cb + widen), cylo, cyhi);
                const double h1 = H(x, z), h2 = H(x + 1, z), h3 = H(x, z + 1), h4 = H(x + 1, z + 1);
                if (cyhi < std::min({h1, h2, h3, h4}) - 1e-6 ||
                    cylo > std::max({h1, h2, h3, h4}) + 1e-6)
                    return true;
                return Cell(x, z, g, t0, t1, [&](double t, const glm::dvec3& n) {
                    if (!(t > tMin && t < tMax)) return true;
                    return visit(t, n, ca);
                });
            });
        });
}

int HeightFieldShape::Hits(const Ray& ray, double tMin, double tMax, LocalHit* out,
                           int maxHits) const {
    const Ray g{ray.origin * scale_, ray.direction * scale_};
    int n = 0;
    double lastT = -math::kInfinity;
    Walk(g, tMin, tMax, [&](double t, const glm::dvec3& normal, double) {
        // A crossing on a shared edge is found from both cells: count it once.
        if (std::fabs(t - lastT) <= 1e-12 * (1 + std::fabs(t))) return true;
        lastT = t;
        LocalHit h{t, ToObjectNormal(normal), glm::dvec3(0.0), glm::dvec2(0.0)};
        if (smooth_) h.ns = SmoothNormal(g.At(t));
        if (n < maxHits) out[n++] = h;
        return n < maxHits;
    });
    return n;
}

bool HeightFieldShape::Nearest(const Ray& ray, double tMin, double tMax, LocalHit* hit) const {
    const Ray g{ray.origin * scale_, ray.direction * scale_};
    double best = math::kInfinity;
    glm::dvec3 bestN(0.0);
    Walk(g, tMin, tMax, [&](double t, const glm::dvec3& normal, double cellEnter) {
        // Cells come in order along the ray; one that starts beyond the best crossing (with
        // the edge tolerance's reach) cannot hold a nearer one.
        if (cellEnter > best) return false;
        if (t < best) {
            best = t;
            bestN = normal;
        }
        return true;
    });
    if (!(best < math::kInfinity)) return false;
    hit->t = best;
    hit->n = ToObjectNormal(bestN);
    hit->ns = smooth_ ? SmoothNormal(g.At(best)) : glm::dvec3(0.0);
    hit->uv = glm::dvec2(0.0);
    return true;
}

bool HeightFieldShape::Inside(const glm::dvec3& p) const {
    if (width_ == 0) return false;
    const glm::dvec3 g = p * scale_;
    if (g.x < 0 || g.x >= width_ - 1 || g.z < 0 || g.z >= depth_ - 1) return false;
    if (g.y >= yHi_) return false;
    if (g.y < water_) return true;
    const int px = std::clamp(static_cast<int>(g.x), 0, width_ - 2);
    const int pz = std::clamp(static_cast<int>(g.z), 0, depth_ - 2);
    const double fx = g.x - px, fz = g.z - pz;
    auto h = [&](int x, int z) { return std::max(H(x, z), water_); };
    glm::dvec3 origin, n;
    if (fx + fz < 1) {
        const double y1 = h(px, pz), y2 = h(px + 1, pz), y3 = h(px, pz + 1);
        origin = glm::dvec3(px, y1, pz);
        n = glm::dvec3(y1 - y2, 1, y1 - y3);
    } else {
        const double y1 = h(px + 1, pz + 1), y2 = h(px, pz + 1), y3 = h(px + 1, pz);
        origin = glm::dvec3(px + 1, y1, pz + 1);
        n = glm::dvec3(y2 - y1, 1, y3 - y1);
    }
    return glm::dot(g, n) < glm::dot(origin, n);
}

}  // namespace nsc::shapes
