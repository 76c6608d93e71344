#include "renderer/render/integrator.h"
#include "renderer/texture/pattern.h"

#include <algorithm>
#include <cmath>

namespace nsc::render {

namespace {

constexpr double kEpsilon = 1e-10;  // POV-Ray's EPSILON
constexpr int kMaxContinued = 64;   // straight-through rays do not add trace levels
constexpr double kRelativeOffset = 1e-9;

double MaxComponent(const Rgb& c) {
    return std::max({std::abs(c.x), std::abs(c.y), std::abs(c.z)});
}

}  // namespace

glm::dvec3 OffsetOrigin(const glm::dvec3& p, const glm::dvec3& ng, const glm::dvec3& towards,
                        double errorBound) {
    // Rounding error of a hit point grows with its coordinates; a few hundred ulps of the
    // largest one clear the closed-form intersectors. Iterative ones (NURBS) converge only to
    // a tolerance, which the hit reports: the origin must clear that too.
    double scale = math::MaxAbs(p);
    double eps = kRelativeOffset * std::max(scale, 1e-300) + 1e-300;
    double side = glm::dot(ng, towards) >= 0 ? 1.0 : -1.0;
    return p + side * std::max(eps * 64.0, errorBound) * ng;
}

Integrator::Integrator(const SceneGeometry& geometry, const scene::Description& scene)
    : geometry_(geometry), scene_(scene) {}

bool Integrator::PrimaryHit(const math::Ray& ray, double x, double y,
                            shapes::SurfaceHit* hit) const {
    bool found = geometry_.Intersect(ray, 0.0, math::kInfinity, hit, true);
    shapes::SurfaceHit nurbsHit;
    if (geometry_.HasCameraNurbs() &&
        geometry_.IntersectCameraNurbs(x, y, ray, 0.0, found ? hit->t : math::kInfinity,
                                       &nurbsHit)) {
        *hit = nurbsHit;
        found = true;
    }
    return found;
}

PrimaryResult Integrator::TracePrimary(const math::Ray& ray, double x, double y,
                                       RayCounters& counters) const {
    PrimaryResult result;
    counters.camera++;
    shapes::SurfaceHit hit;
    bool found = PrimaryHit(ray, x, y, &hit);
    if (!found) {
        result.color = ToRgb(scene_.settings.background);
        result.alpha = 0.0;
        return result;
    }
    result.hit = true;
    result.surface = hit;
    result.alpha = 1.0;
    // Level 0 is the camera ray; shading happens at level 1, as POV-Ray counts.
    if (scene_.settings.maxTraceLevel <= 0) return result;
    result.color = Shade(hit, ray, 1, 1.0, 0, counters);
    return result;
}

namespace {
// The query of a secondary ray leaving `from`.
shapes::RayQuery StartingAt(const shapes::SurfaceHit& from) {
    shapes::RayQuery q;
    q.start = from.primitive;
    q.startUv = from.uv;
    return q;
}
}  // namespace

Rgb Integrator::Trace(const math::Ray& ray, int level, double weight, int continued,
                      RayCounters& counters, const shapes::SurfaceHit* from, bool* hitOut) const {
    // POV-Ray: a ray asked for at the maximum trace level is black.
    if (level >= scene_.settings.maxTraceLevel) return Rgb(0.0);
    if (weight < adcBailout_ || continued > kMaxContinued) return Rgb(0.0);
    shapes::SurfaceHit hit;
    const shapes::RayQuery start = from ? StartingAt(*from) : shapes::RayQuery{};
    if (!geometry_.Intersect(ray, 0.0, math::kInfinity, &hit, false, &start)) {
        if (hitOut) *hitOut = false;
        return ToRgb(scene_.settings.background);
    }
    if (hitOut) *hitOut = true;
    return Shade(hit, ray, continued > 0 ? level : level + 1, weight, continued, counters);
}

Rgb Integrator::LightArriving(const scene::Light& light, const shapes::SurfaceHit& at,
                              const glm::dvec3& toLight, double distance, int level,
                              RayCounters& counters) const {
    Rgb color =
        ToRgb(light.color) * SpotAttenuation(light, -toLight) * FadeAttenuation(light, distance);
    if (MaxComponent(color) < kEpsilon) return Rgb(0.0);
    if (light.shadowless) return color;
    if (level > scene_.settings.maxTraceLevel) return Rgb(0.0);
    math::Ray shadow{OffsetOrigin(at.p, at.ng, toLight, at.errorBound), toLight};
    shapes::RayQuery start = StartingAt(at);
    double tMax = glm::length(light.position - shadow.origin);
    double tMin = 0.0;
    // Any-hit first: one opaque surface anywhere on the segment leaves no light (the walk
    // below would end on it with colour * 0), and an empty segment lets it all through. Only
    // segments with no_shadow or filtering surfaces and no opaque one need the ordered walk.
    const int noiseGenerator = scene_.settings.noiseGenerator;
    const auto occlusion = geometry_.Occluded(
        shadow, tMin, tMax,
        [noiseGenerator](const shapes::SurfaceHit& h) {
            if (!h.material || h.material->noShadow) return false;
            texture::TexturePoint at;
            at.world = h.p;
            at.uv = h.uv;  // uv_mapping and image maps read the surface's (u, v) here too
            at.noiseGenerator = noiseGenerator;
            const Rgb through =
                TransmittedColor(texture::EvaluatePigment(h.material->texture.pigment, at));
            return through.x == 0.0 && through.y == 0.0 && through.z == 0.0;
        },
        &start);
    if (occlusion != SceneGeometry::Occlusion::Undecided) {
        counters.shadow++;
        return occlusion == SceneGeometry::Occlusion::Clear ? color : Rgb(0.0);
    }
    // Walk to the light through every surface; transparent ones colour the light.
    for (int crossings = 0; crossings < 256; ++crossings) {
        counters.shadow++;
        shapes::SurfaceHit hit;
        bool found = false;
        // no_shadow objects are transparent to shadow rays: step past them.
        double from = tMin;
        for (int skipped = 0;
             skipped < 256 && geometry_.Intersect(shadow, from, tMax, &hit, false, &start);
             ++skipped) {
            if (!hit.material || !hit.material->noShadow) {
                found = true;
                break;
            }
            // Step past the no_shadow surface; always forward, even at t = 0 or p = 0.
            double step = kRelativeOffset * 64.0 * math::MaxAbs(hit.p);
            from = std::max(hit.t + step, std::nextafter(hit.t, math::kInfinity));
        }
        if (!found) return color;
        texture::TexturePoint through;
        through.world = hit.p;
        through.uv = hit.uv;
        through.noiseGenerator = scene_.settings.noiseGenerator;
        scene::Color pig = texture::EvaluatePigment(hit.material->texture.pigment, through);
        color *= TransmittedColor(pig);
        if (MaxComponent(color) < kEpsilon) return Rgb(0.0);
        // Continue from just past this surface.
        shadow.origin = OffsetOrigin(hit.p, hit.ng, toLight, hit.errorBound);
        start = StartingAt(hit);
        tMax = glm::length(light.position - shadow.origin);
        tMin = 0.0;
    }
    return color;
}

Rgb Integrator::Shade(const shapes::SurfaceHit& hit, const math::Ray& ray, int level, double weight,
                      int continued, RayCounters& counters) const {
    const shapes::Material* material = hit.material;
    static const shapes::Material kDefault{};
    if (!material) material = &kDefault;
    const scene::Finish& finish = material->texture.finish;
    glm::dvec3 d = glm::normalize(ray.direction);

    // The shading normal faces the viewer (POV-Ray flips it the same way).
    glm::dvec3 n = hit.ns;
    if (glm::dot(n, d) > 0.0) n = -n;
    const glm::dvec3 p = hit.p;

    texture::TexturePoint at;
    at.world = p;
    at.normal = n;
    at.rayDirection = d;
    at.uv = hit.uv;
    at.noiseGenerator = scene_.settings.noiseGenerator;
    scene::Color pig = texture::EvaluatePigment(material->texture.pigment, at);
    Rgb layer = ToRgb(pig);
    double att = Opacity(pig);

    Rgb result = layer * ToRgb(finish.ambient) * ToRgb(scene_.settings.ambientLight) * att;

    if (finish.diffuse != 0.0 || finish.specular != 0.0 || finish.phong != 0.0) {
        for (const scene::Light& light : scene_.lights) {
            glm::dvec3 toLight = light.position - p;
            double dist = glm::length(toLight);
            if (!(dist > 0)) continue;
            toLight /= dist;
            double cosNL = glm::dot(n, toLight);
            if (cosNL < kEpsilon) continue;  // light behind the surface
            Rgb lightColor = LightArriving(light, hit, toLight, dist, level, counters);
            if (MaxComponent(lightColor) < kEpsilon) continue;
            result += DiffuseIntensity(cosNL, finish.brilliance) * finish.diffuse * att * layer *
                      lightColor;
            // POV-Ray treats shadowless lights as fill lights: they give no highlights.
            if (light.shadowless) continue;
            Rgb highlight = HighlightColor(lightColor, layer, finish.metallic, cosNL);
            if (finish.phong > 0.0)
                result += highlight * PhongIntensity(d, n, toLight, finish.phong, finish.phongSize);
            if (finish.specular > 0.0)
                result +=
                    highlight * SpecularIntensity(d, n, toLight, finish.specular, finish.roughness);
        }
    }

    // Transmitted light, filtered by the surface.
    Rgb filter = TransmittedColor(pig);
    double trans = std::min(1.0, std::abs(Greyscale(filter)));
    bool tir = false;
    if (trans > adcBailout_) {
        double w1 = MaxComponent(filter);
        // Entering when the ray opposes the outward normal.
        bool entering = glm::dot(d, hit.ng) < 0.0;
        double ior = material->interior.ior > 0 ? material->interior.ior : 1.0;
        double ratio = entering ? 1.0 / ior : ior;
        Rgb transmitted(0.0);
        if (std::abs(ratio - 1.0) < kEpsilon) {
            counters.refraction++;
            math::Ray next{OffsetOrigin(p, hit.ng, d, hit.errorBound), d};
            transmitted = Trace(next, level, weight * w1, continued + 1, counters, &hit);
        } else {
            double cosI = -glm::dot(d, n);
            double k = 1.0 + ratio * ratio * (cosI * cosI - 1.0);
            if (k < 0.0) {
                tir = true;
                counters.reflection++;
                glm::dvec3 r = glm::normalize(d + 2.0 * cosI * n);
                math::Ray next{OffsetOrigin(p, hit.ng, r, hit.errorBound), r};
                transmitted = Trace(next, level, weight * w1, 0, counters, &hit);
            } else {
                counters.refraction++;
                glm::dvec3 t = glm::normalize(ratio * d + (ratio * cosI - std::sqrt(k)) * n);
                math::Ray next{OffsetOrigin(p, hit.ng, t, hit.errorBound), t};
                transmitted = Trace(next, level, weight * w1, 0, counters, &hit);
            }
        }
        result += tir ? transmitted : transmitted * filter;
    }

    // Reflection (skipped after total internal reflection, which already traced it).
    Rgb reflection = ToRgb(finish.reflection);
    if (!tir && MaxComponent(reflection) > 0.0) {
        counters.reflection++;
        glm::dvec3 r = d - 2.0 * glm::dot(d, n) * n;
        // A shading normal can mirror the ray into the surface; POV-Ray then reflects about
        // the geometric normal instead.
        glm::dvec3 ngv = glm::dot(hit.ng, d) > 0 ? -hit.ng : hit.ng;
        if (glm::dot(r, ngv) < 0.0) r = d - 2.0 * glm::dot(d, ngv) * ngv;
        r = glm::normalize(r);
        math::Ray next{OffsetOrigin(p, hit.ng, r, hit.errorBound), r};
        result +=
            reflection * Trace(next, level, weight * MaxComponent(reflection), 0, counters, &hit);
    }
    return result;
}

}  // namespace nsc::render
