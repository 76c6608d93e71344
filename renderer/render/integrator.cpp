#include "renderer/render/integrator.h"
#include "renderer/atmosphere/atmosphere.h"
#include "renderer/render/light_sampling.h"
#include "renderer/texture/normal.h"
#include "renderer/texture/pattern.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <vector>

#include "renderer/render/texture_tree.h"
#include "renderer/texture/pattern.h"

namespace nsc::render {

namespace {

constexpr double kEpsilon = 1e-10;  // POV-Ray's EPSILON
constexpr int kMaxContinued = 64;   // straight-through rays do not add trace levels
constexpr double kRelativeOffset = 1e-9;

// The mirror direction of d about the shading normal n. A tilted normal can send it below
// the untilted surface (normal `raw`); POV-Ray then reflects about the untilted normal (the
// ray met the tilt's far side) or mirrors the ray back above it.
glm::dvec3 Mirror(const glm::dvec3& d, const glm::dvec3& n, const glm::dvec3& raw) {
    glm::dvec3 r = d - 2.0 * glm::dot(d, n) * n;
    if (glm::dot(r, raw) < 0.0) {
        if (glm::dot(r, n) < 0.0)
            r = d - 2.0 * glm::dot(d, raw) * raw;
        else
            r -= 2.0 * glm::dot(r, raw) * raw;
    }
    return r;
}

double MaxComponent(const Rgb& c) {
    return std::max({std::abs(c.x), std::abs(c.y), std::abs(c.z)});
}

// What a shadow ray along `dir` keeps crossing the surface `h`: seen from inside (along the
// raw normal) through the interior_texture, if any, as POV-Ray's ComputeShadowColour.
Rgb ShadowThrough(const shapes::SurfaceHit& h, const glm::dvec3& dir,
                  const scene::Settings& settings, bool withCaustics) {
    const shapes::Material& m = *h.material;
    const bool along = glm::dot(h.ns, dir) > 0.0;
    const bool inside = m.interiorTexture && along;
    texture::TexturePoint at;
    at.world = h.p;
    at.onSurface = true;
    at.normal = along ? -h.ns : h.ns;  // against the shadow ray, as POV-Ray turns it
    at.rayDirection = dir;
    at.uv = h.uv;
    if (m.uvMapping) at.world = glm::dvec3(h.uv, 0.0);  // the object's uv_mapping
    at.noiseGenerator = settings.noiseGenerator;
    at.waveCount = settings.numberOfWaves;
    ShadowCaustics caustics;
    if (withCaustics) caustics = {m.interior.caustics, at.normal};
    if (!inside && h.cornerMaterial[0]) {
        // A face mixing its corners' textures filters by their mix, as it shades.
        Rgb mixed(0.0);
        for (int k = 0; k < 3; ++k)
            mixed += static_cast<double>(h.cornerWeight[k]) *
                     ShadowFilter(h.cornerMaterial[k]->texture, at, caustics);
        return mixed;
    }
    return ShadowFilter(inside ? *m.interiorTexture : m.texture, at, caustics);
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
    : geometry_(geometry), scene_(scene) {
    texture::RegisterPigmentFunctions();
    projected_ = BuildProjectedThrough(scene);
}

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
    // A camera inside an object that is not hollow sees no atmosphere (POV-Ray starts the
    // camera rays inside the objects around the camera).
    const bool inSolid = atmosphere::HasAtmosphere(scene_) && geometry_.InsideSolid(ray.origin);
    if (!found) {
        const atmosphere::RayColor c =
            inSolid ? MissColor(ray.direction)
                    : AtmosphereOf(ray, atmosphere::kMissDepth, MissColor(ray.direction));
        result.color = c.rgb;
        result.alpha = 1.0 - c.transmit;
        return result;
    }
    result.hit = true;
    result.surface = hit;
    result.alpha = 1.0;
    // Level 0 is the camera ray; shading happens at level 1, as POV-Ray counts.
    if (scene_.settings.maxTraceLevel <= 0) return result;
    result.color = Shade(hit, ray, 1, 1.0, 0, counters);
    if (atmosphere::HasAtmosphere(scene_) && !inSolid) {
        const atmosphere::RayColor c = AtmosphereOf(ray, hit.t, {result.color, 0.0});
        result.color = c.rgb;
        result.alpha = 1.0 - c.transmit;
    }
    return result;
}

atmosphere::RayColor Integrator::MissColor(const glm::dvec3& direction) const {
    return atmosphere::MissColor(scene_, glm::normalize(direction));
}

atmosphere::RayColor Integrator::AtmosphereOf(const math::Ray& ray, double t,
                                              atmosphere::RayColor color) const {
    if (!atmosphere::HasAtmosphere(scene_)) return color;
    // The atmosphere measures the ray in world units along a unit direction.
    const double length = glm::length(ray.direction);
    const double depth = t == atmosphere::kMissDepth ? t : t * length;
    return atmosphere::ApplyAtmosphere(scene_, ray.origin, ray.direction / length, depth, color);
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
                      RayCounters& counters, const shapes::SurfaceHit* from, bool* hitOut,
                      const SpectralBand& band, shapes::RayKind kind) const {
    // POV-Ray: a ray asked for at the maximum trace level is black.
    if (level >= scene_.settings.maxTraceLevel) return Rgb(0.0);
    if (weight < scene_.settings.adcBailout || continued > kMaxContinued) return Rgb(0.0);
    shapes::SurfaceHit hit;
    shapes::RayQuery start = from ? StartingAt(*from) : shapes::RayQuery{};
    start.kind = kind;
    // A ray that leaves a surface against its outward normal travels inside the object, which
    // POV-Ray's objects keep free of atmosphere unless hollow; so does one inside another
    // object that is not hollow (InsideSolid).
    const bool inside = (from && glm::dot(ray.direction, from->ng) < 0.0 &&
                         !(from->material && from->material->hollow)) ||
                        (atmosphere::HasAtmosphere(scene_) && geometry_.InsideSolid(ray.origin));
    if (!geometry_.Intersect(ray, 0.0, math::kInfinity, &hit, false, &start)) {
        if (hitOut) *hitOut = false;
        const atmosphere::RayColor sky = MissColor(ray.direction);
        return inside ? sky.rgb : AtmosphereOf(ray, atmosphere::kMissDepth, sky).rgb;
    }
    if (hitOut) *hitOut = true;
    const Rgb c =
        Shade(hit, ray, continued > 0 ? level : level + 1, weight, continued, counters, band, kind);
    return inside ? c : AtmosphereOf(ray, hit.t, {c, 0.0}).rgb;
}

Rgb Integrator::LightArriving(const scene::Light& light, std::size_t index,
                              const shapes::SurfaceHit& at, const lights::LightRay& ray, Rgb color,
                              int level, RayCounters& counters,
                              const shapes::Material* inside) const {
    if (MaxComponent(color) < kEpsilon) return Rgb(0.0);
    // A shadowless light casts no shadows, but projected_through still limits it.
    if (light.shadowless && !light.projectedThrough) return color;
    if (level > scene_.settings.maxTraceLevel) return Rgb(0.0);
    auto shadow = [&](const lights::LightRay& r, const Rgb& c) {
        return ShadowRay(light, index, at, r, c, counters, inside);
    };
    if (light.area)
        return lights::AreaShadow(light, at.p, color, lights::JitterSeed(at.p, index), shadow);
    return shadow(ray, color);
}

Rgb Integrator::ShadowRay(const scene::Light& light, std::size_t index,
                          const shapes::SurfaceHit& at, const lights::LightRay& ray, Rgb color,
                          RayCounters& counters, const shapes::Material* inside) const {
    const glm::dvec3 toLight = ray.direction;
    math::Ray shadow{OffsetOrigin(at.p, at.ng, toLight, at.errorBound), toLight};
    // How far the ray still runs to the light from `origin` (a parallel light's plane: the
    // depth is measured along the ray, not to a point).
    auto remaining = [&](const glm::dvec3& origin) {
        return ray.depth - glm::dot(origin - at.p, toLight);
    };
    // A point beyond a parallel light's plane is lit with nothing to block it (POV-Ray).
    if (!(ray.depth > 0.0)) return color;
    shapes::RayQuery start = StartingAt(at);
    start.kind = shapes::RayKind::Other;
    double tMax = remaining(shadow.origin);
    double limit = 0.0;  // the last part of the way, where shadows are not looked for
    if (index < projected_.size() && projected_[index]) {
        // projected_through: only light that crossed the object arrives, and only what lies
        // between the point and the object casts shadows.
        shapes::SurfaceHit through;
        if (!projected_[index]->Intersect(shadow, 0.0, tMax, &through)) return Rgb(0.0);
        if (light.shadowless) return color;
        limit = tMax - through.t;
        tMax = through.t;
    }
    double tMin = 0.0;
    // Any-hit first: one opaque surface anywhere on the segment leaves no light (the walk
    // below would end on it with colour * 0), and an empty segment lets it all through. Only
    // segments with no_shadow or filtering surfaces and no opaque one need the ordered walk.
    const scene::Settings& settings = scene_.settings;
    auto opaque = [&settings, toLight](const shapes::SurfaceHit& h) {
        if (!h.material || h.material->noShadow) return false;
        // Fake caustics only brighten: they cannot make a surface opaque.
        const Rgb through = ShadowThrough(h, toLight, settings, false);
        return through.x == 0.0 && through.y == 0.0 && through.z == 0.0;
    };
    // A point light's seed map may find an opaque NURBS occluder first (any-hit: the answer
    // Occluded gives then too), or say which NURBS alone can lie on the segment.
    SceneGeometry::LightMapVerdict verdict;
    if (!light.area && limit == 0.0 && geometry_.HasLightMap(index))
        verdict = geometry_.AskLightMap(index, shadow, tMin, tMax, opaque, &start);
    if (verdict.blocked) {
        counters.shadow++;
        return Rgb(0.0);
    }
    const auto occlusion = geometry_.Occluded(shadow, tMin, tMax, opaque, &start, &verdict);
    if (occlusion != SceneGeometry::Occlusion::Undecided) {
        counters.shadow++;
        return occlusion == SceneGeometry::Occlusion::Clear ? color : Rgb(0.0);
    }
    // Walk to the light through every surface; transparent ones colour the light. The
    // interiors the shadow ray is in, toggled at each crossing, say where it fades.
    std::vector<const shapes::Material*> interiors;
    if (inside) interiors.push_back(inside);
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
        color *= ShadowThrough(hit, toLight, scene_.settings, true);
        if (auto in = std::find(interiors.begin(), interiors.end(), hit.material);
            in != interiors.end()) {
            color *= ShadowFade(hit.material->interior, hit.t);
            interiors.erase(in);
        } else {
            interiors.push_back(hit.material);
        }
        if (MaxComponent(color) < kEpsilon) return Rgb(0.0);
        // Continue from just past this surface.
        shadow.origin = OffsetOrigin(hit.p, hit.ng, toLight, hit.errorBound);
        start = StartingAt(hit);
        start.kind = shapes::RayKind::Other;
        tMax = remaining(shadow.origin) - limit;
        tMin = 0.0;
    }
    return color;
}

Rgb Integrator::Shade(const shapes::SurfaceHit& hit, const math::Ray& ray, int level, double weight,
                      int continued, RayCounters& counters, const SpectralBand& band,
                      shapes::RayKind kind) const {
    const shapes::Material* material = hit.material;
    static const shapes::Material kDefault{};
    if (!material) material = &kDefault;
    const glm::dvec3 d = glm::normalize(ray.direction);

    // A ray running along the raw normal sees the inside: interior_texture, if given.
    const bool inside = glm::dot(hit.ns, d) > 0.0;
    const scene::Texture& texture =
        inside && material->interiorTexture ? *material->interiorTexture : material->texture;

    // The shading normal faces the viewer (POV-Ray flips it the same way).
    glm::dvec3 n = hit.ns;
    if (inside) n = -n;

    texture::TexturePoint at;
    at.world = hit.p;
    at.onSurface = true;
    at.normal = n;
    at.rayDirection = d;
    at.uv = hit.uv;
    // The object's uv_mapping: every texture of it lies on the surface's (u, v) plane.
    if (material->uvMapping) at.world = glm::dvec3(hit.uv, 0.0);
    at.noiseGenerator = scene_.settings.noiseGenerator;
    at.waveCount = scene_.settings.numberOfWaves;
    const SurfaceContext s{hit,   *material, d,         n,        glm::length(ray.direction),
                           level, weight,    continued, counters, band,
                           kind};
    if (!(inside && material->interiorTexture) && hit.cornerMaterial[0]) {
        // A face mixing its corners' textures: each shaded whole, then weighted.
        Rgb mixed(0.0);
        for (int k = 0; k < 3; ++k)
            mixed += static_cast<double>(hit.cornerWeight[k]) *
                     ShadeTexture(hit.cornerMaterial[k]->texture, at, s);
        return mixed;
    }
    return ShadeTexture(texture, at, s);
}

Rgb Integrator::ShadeTexture(const scene::Texture& t, const texture::TexturePoint& at,
                             const SurfaceContext& s) const {
    if (t.textureMap.empty()) return ShadeLayers(t, at, s);
    // Each entry shaded whole (its own layers, reflection and transmission), then mixed.
    texture::TexturePoint entryPoint;
    Rgb mixed(0.0);
    for (const WeightedTexture& w : TextureMapEntries(t, at, &entryPoint))
        mixed += w.weight * ShadeTexture(*w.texture, entryPoint, s);
    return mixed;
}

glm::dvec3 Integrator::LayerNormal(const scene::Texture& layer, const texture::TexturePoint& at,
                                   const glm::dvec3& rawNormal) const {
    // The layer's normal tilts the shading normal before lighting, refraction and reflection
    // (POV-Ray's Perturb_Normal); the pigment still sees the untilted one.
    return layer.normal ? texture::PerturbNormal(*layer.normal, at, rawNormal) : rawNormal;
}

Rgb Integrator::LightLayer(const scene::Texture& layer, const scene::Color& pigment,
                           const glm::dvec3& n, const SurfaceContext& s) const {
    const scene::Finish& finish = layer.finish;
    const Rgb color = ToRgb(pigment);
    const double att = scene_.settings.legacyOpacity ? LegacyOpacity(pigment) : Opacity(pigment);
    Rgb result = color * ToRgb(finish.ambient) * ToRgb(scene_.settings.ambientLight) * att;
    result += color * ToRgb(finish.emission) * att;
    if (finish.diffuse == 0.0 && finish.diffuseBack == 0.0 && finish.specular == 0.0 &&
        finish.phong == 0.0)
        return result;
    const glm::dvec3& p = s.hit.p;
    // The ray arrives from outside when it opposes the outward normal; a shadow ray from an
    // exit point starts inside the object's interior.
    const bool entering = glm::dot(s.d, s.hit.ng) < 0.0;
    LitSurface surface;
    surface.p = p;
    surface.n = n;
    surface.view = s.d;
    surface.pigment = color;
    surface.opacity = att;
    surface.iridWavelengths = ToRgb(scene_.settings.iridWavelength);
    surface.noiseGenerator = scene_.settings.noiseGenerator;
    surface.doubleIlluminate = s.material.doubleIlluminate;
    for (std::size_t li = 0; li < scene_.lights.size(); ++li) {
        const scene::Light& light = scene_.lights[li];
        const lights::LightRay ray = lights::RayToLight(light, p);
        if (ray.depth == 0.0) continue;  // the point is the light itself
        // area_illumination: each sample of the grid lights the surface from its own place.
        const bool perSample = light.area && light.area->fullIllumination;
        // A light behind the surface gives only the backside diffuse, if any; a double
        // illuminated surface is lit from both sides alike.
        const bool backside = glm::dot(n, ray.direction) < kEpsilon && !s.material.doubleIlluminate;
        if (!perSample && backside && finish.diffuseBack == 0.0) continue;
        const double attenuation = perSample ? 1.0 : lights::Attenuation(light, ray, p);
        Rgb lightColor = LightArriving(light, li, s.hit, ray, ToRgb(light.color) * attenuation,
                                       s.level, s.counters, entering ? nullptr : &s.material);
        if (MaxComponent(lightColor) < kEpsilon) continue;
        if (perSample) {
            result += SampledLight(finish, surface, light, li, lightColor);
            continue;
        }
        result += FinishLight(finish, surface,
                              {lightColor, ray.direction, static_cast<int>(li), light.shadowless});
    }
    return result;
}

Rgb Integrator::ShadeLayers(const scene::Texture& top, const texture::TexturePoint& at,
                            const SurfaceContext& s) const {
    const shapes::SurfaceHit& hit = s.hit;
    const glm::dvec3& d = s.d;
    const glm::dvec3& p = hit.p;
    const std::size_t count = 1 + top.layersBelow.size();
    auto layerAt = [&top](std::size_t i) -> const scene::Texture& {
        return i == 0 ? top : top.layersBelow[i - 1];
    };
    // Each layer's normal and share of the ray, for its reflection below.
    struct Visited {
        glm::dvec3 n;
        double trans;
        ReflectionAmount reflectivity;
    };
    Visited few[4];
    std::vector<Visited> many;
    Visited* visited = few;
    if (count > std::size(few)) {
        many.resize(count);
        visited = many.data();
    }

    // POV-Ray's layer loop: a layer's own light is filtered by the layers above it (filCol,
    // their filter * colour + transmit); a layer under nearly opaque ones is not visited.
    Rgb result(0.0);
    Rgb filter(1.0);
    double trans = 1.0;
    std::size_t layers = 0;
    const scene::Interior& interior = s.material.interior;
    const bool entering = glm::dot(d, hit.ng) < 0.0;
    for (; layers < count && trans > scene_.settings.adcBailout; ++layers) {
        const scene::Texture& layer = layerAt(layers);
        const glm::dvec3 n = LayerNormal(layer, at, s.n);
        const scene::Color pig = texture::EvaluatePigment(layer.pigment, at);
        const ReflectionAmount reflectivity = Reflectivity(
            layer.finish, -glm::dot(d, n), RelativeIor(interior, entering), ToRgb(pig));
        visited[layers] = {n, trans, reflectivity};
        result += filter * LightLayer(layer, pig, n, s);
        // What the layer lets through, less what it reflects for conserve_energy.
        Rgb through = TransmittedColor(pig);
        if (layer.finish.conserveEnergy) through = ConserveEnergy(through, reflectivity.amount);
        filter *= through;
        trans = std::min(1.0, std::abs(Greyscale(filter)));
    }
    const glm::dvec3 topNormal = visited[0].n;

    // Transmitted light, filtered by every layer, refracted at the top layer's normal.
    const scene::Finish& topFinish = top.finish;
    const Rgb wavelengths = ToRgb(scene_.settings.iridWavelength);
    bool tir = false;
    if (trans > scene_.settings.adcBailout) {
        double w1 = MaxComponent(filter);
        double ior = interior.ior > 0 ? interior.ior : 1.0;
        double ratio = entering ? 1.0 / ior : ior;
        // The dispersion ratio, like the ior's: across the surface over before it.
        const double dispersion = interior.dispersion > 0 ? interior.dispersion : 1.0;
        const double dispersionRatio = entering ? 1.0 / dispersion : dispersion;
        const bool dispersed = std::abs(dispersionRatio - 1.0) >= kEpsilon;
        const glm::dvec3& n = topNormal;
        // One refracted ray of ior ratio `r` for light of `b`; true on total internal
        // reflection, which traces the mirrored ray instead. A tilted normal may face away
        // from the ray: POV-Ray refracts about its reverse.
        auto refract = [&](double r, const SpectralBand& b, Rgb* out) {
            double cosI = -glm::dot(d, n);
            const glm::dvec3 towards = cosI < 0.0 ? -n : n;
            cosI = std::abs(cosI);
            const double k = 1.0 + r * r * (cosI * cosI - 1.0);
            if (k < 0.0) {
                s.counters.reflection++;
                glm::dvec3 m = glm::normalize(Mirror(d, n, s.n));
                math::Ray next{OffsetOrigin(p, hit.ng, m, hit.errorBound), m};
                *out = Trace(next, s.level, s.weight * w1, 0, s.counters, &hit, nullptr, b,
                             shapes::RayKind::Reflected);
                if (topFinish.irid > 0.0)
                    *out *= IridescenceFactor(topFinish, wavelengths, m, d, n, p,
                                              scene_.settings.noiseGenerator);
                return true;
            }
            s.counters.refraction++;
            glm::dvec3 t = glm::normalize(r * d + (r * cosI - std::sqrt(k)) * towards);
            math::Ray next{OffsetOrigin(p, hit.ng, t, hit.errorBound), t};
            *out = Trace(next, s.level, s.weight * w1, 0, s.counters, &hit, nullptr, b, s.kind);
            return false;
        };
        Rgb transmitted(0.0);
        if (std::abs(ratio - 1.0) < kEpsilon && !dispersed) {
            s.counters.refraction++;
            math::Ray next{OffsetOrigin(p, hit.ng, d, hit.errorBound), d};
            transmitted = Trace(next, s.level, s.weight * w1, s.continued + 1, s.counters, &hit,
                                nullptr, s.band, s.kind);
        } else if (!dispersed || s.band.Monochromatic()) {
            // White light through a plain surface, or one band already split off.
            tir = refract(dispersed ? DispersedRatio(ratio, dispersionRatio, s.band) : ratio,
                          s.band, &transmitted);
        } else {
            // Split into bands, each refracted by its ior and weighted by its hue; a band's
            // total reflection counts as transmitted light, as in POV-Ray.
            const int bands = interior.dispersionSamples;
            for (int i = 0; i < bands; ++i) {
                const SpectralBand b = BandOf(i, bands);
                Rgb c(0.0);
                refract(DispersedRatio(ratio, dispersionRatio, b), b, &c);
                transmitted += c * BandHue(b);
            }
            transmitted /= static_cast<double>(bands);
        }
        // Light from beyond an exit surface travelled inside: it fades with that distance.
        if (!entering) transmitted *= InteriorFade(interior, hit.t * s.rayLength);
        result += tir ? transmitted : transmitted * filter;
    }

    // Each visited layer's reflection, unfiltered by the layers above (POV-Ray adds them as
    // they are); after total internal reflection, which already traced the top normal's.
    for (std::size_t i = 0; i < layers; ++i) {
        const glm::dvec3& n = visited[i].n;
        if (tir && n == topNormal) continue;
        const scene::Finish& finish = layerAt(i).finish;
        const ReflectionAmount& reflectivity = visited[i].reflectivity;
        const Rgb& amount = reflectivity.amount;
        if (amount.x == 0.0 && amount.y == 0.0 && amount.z == 0.0) continue;
        s.counters.reflection++;
        glm::dvec3 r = Mirror(d, n, s.n);
        // A shading normal can mirror the ray into the surface; POV-Ray then reflects about
        // the geometric normal instead.
        glm::dvec3 ngv = glm::dot(hit.ng, d) > 0 ? -hit.ng : hit.ng;
        if (glm::dot(r, ngv) < 0.0) r = d - 2.0 * glm::dot(d, ngv) * ngv;
        r = glm::normalize(r);
        math::Ray next{OffsetOrigin(p, hit.ng, r, hit.errorBound), r};
        Rgb traced = Trace(next, s.level, s.weight * visited[i].trans * reflectivity.weight, 0,
                           s.counters, &hit, nullptr, s.band, shapes::RayKind::Reflected);
        if (finish.irid > 0.0)
            traced *=
                IridescenceFactor(finish, wavelengths, r, d, n, p, scene_.settings.noiseGenerator);
        result += ReflectedLight(amount, traced, finish.reflectionExponent);
    }
    return result;
}

}  // namespace nsc::render
