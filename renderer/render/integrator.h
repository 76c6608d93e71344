// Whitted-style ray tracing with POV-Ray 3.7's finish model.
//
// Design note. Trace() follows POV-Ray's Trace::TraceRay / ComputeLightedTexture. Shade picks
// the texture (interior_texture from inside) and walks its tree (ShadeTexture: a pattern of
// textures mixes its entries' shaded colours, texture_tree.h); a plain texture's layers are
// composed top to bottom (ShadeLayers): each layer lit by LightLayer — ambient and lights
// scaled by the layer's opacity, highlights unscaled — and filtered by the layers above it
// (their filter * colour + transmit), then the transmitted ray (straight through when the IOR does
// not change, which does not count as a trace level, as in POV-Ray), filtered by filter*colour +
// transmit, then reflection. Shadow rays pass through transparent objects and are coloured by every
// surface they cross. Secondary rays start on the surface, moved off it along the geometric normal
// by an amount relative to the hit's coordinates, so acne does not depend on the scene's scale.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "renderer/atmosphere/atmosphere.h"
#include "renderer/lights/lights.h"
#include "renderer/math/ray.h"
#include "renderer/render/dispersion.h"
#include "renderer/render/finish.h"
#include "renderer/render/scene_geometry.h"
#include "renderer/render/shading.h"
#include "renderer/texture/pattern.h"

namespace nsc::render {

/// \brief Per-thread ray counters (summed after the render).
struct RayCounters {
    std::uint64_t camera = 0, shadow = 0, reflection = 0, refraction = 0;
};

/// \brief The camera-ray result, including what the AOVs need.
struct PrimaryResult {
    Rgb color{0.0};
    double alpha = 0.0;  ///< 0 where the camera ray missed everything
    bool hit = false;
    shapes::SurfaceHit surface{};
};

/// Moves a secondary ray origin off a surface to the side `towards` points to.
glm::dvec3 OffsetOrigin(const glm::dvec3& p, const glm::dvec3& ng, const glm::dvec3& towards,
                        double errorBound = 0.0);

class Integrator {
  public:
    Integrator(const SceneGeometry& geometry, const scene::Description& scene);

    /// A camera ray through image position (x, y) in pixels (for the camera NURBS method).
    PrimaryResult TracePrimary(const math::Ray& ray, double x, double y,
                               RayCounters& counters) const;

    /// The camera ray's nearest hit without shading (AOVs, probes).
    bool PrimaryHit(const math::Ray& ray, double x, double y, shapes::SurfaceHit* hit) const;

  private:
    /// \brief What every layer of one hit shares: the hit, the ray, the raw normal (facing
    /// the viewer) and the ray's trace state.
    struct SurfaceContext {
        const shapes::SurfaceHit& hit;
        const shapes::Material& material;
        glm::dvec3 d;      ///< the ray's unit direction
        glm::dvec3 n;      ///< the unperturbed normal, turned to face the viewer
        double rayLength;  ///< |ray.direction|: hit.t times it is the distance travelled
        int level;
        double weight;
        int continued;
        RayCounters& counters;
        SpectralBand band;  ///< the band a dispersed ray carries (white light by default)
        /// What the shaded ray is (no_image, no_reflection): the rays it spawns inherit it.
        shapes::RayKind kind = shapes::RayKind::Image;
    };

    /// `from` is the hit a secondary ray leaves (null for none).
    /// `band`: the spectral band a dispersed ray carries (white light by default); `kind`:
    /// what the ray is, for the objects some rays do not see.
    Rgb Trace(const math::Ray& ray, int level, double weight, int continued, RayCounters& counters,
              const shapes::SurfaceHit* from = nullptr, bool* hitOut = nullptr,
              const SpectralBand& band = {}, shapes::RayKind kind = shapes::RayKind::Image) const;
    Rgb Shade(const shapes::SurfaceHit& hit, const math::Ray& ray, int level, double weight,
              int continued, RayCounters& counters, const SpectralBand& band = {},
              shapes::RayKind kind = shapes::RayKind::Image) const;
    /// The colour the texture tree `t` gives the hit; `at` is where its pigments are read.
    Rgb ShadeTexture(const scene::Texture& t, const texture::TexturePoint& at,
                     const SurfaceContext& s) const;
    /// A plain texture: its layers lit and composed top to bottom, then the ray transmitted
    /// through all of them and each layer's reflection (POV-Ray's ComputeLightedTexture).
    Rgb ShadeLayers(const scene::Texture& top, const texture::TexturePoint& at,
                    const SurfaceContext& s) const;
    /// One plain layer's own light at normal `n`: its ambient and every light's diffuse and
    /// highlights, for its pigment colour `pigment` (before the layers above filter it).
    Rgb LightLayer(const scene::Texture& layer, const scene::Color& pigment, const glm::dvec3& n,
                   const SurfaceContext& s) const;
    /// The layer's shading normal at `at` from the raw normal (no normal patterns yet: the
    /// raw normal).
    glm::dvec3 LayerNormal(const scene::Texture& layer, const texture::TexturePoint& at,
                           const glm::dvec3& rawNormal) const;
    /// What arrives at the hit point of `color` (the light's attenuated colour) from light
    /// `index` along `ray`, after shadows (black when blocked); an area light's grid of shadow
    /// rays averaged (renderer/lights/). `inside` is the material whose interior the shaded
    /// ray travels in at the hit (null for none): the shadow ray starts in it, as POV-Ray's
    /// copies the viewing ray's interiors.
    Rgb LightArriving(const scene::Light& light, std::size_t index, const shapes::SurfaceHit& at,
                      const lights::LightRay& ray, Rgb color, int level, RayCounters& counters,
                      const shapes::Material* inside = nullptr) const;
    /// One shadow ray toward the light along `ray`: what it lets through of `color`
    /// (projected_through first, then every surface on the way).
    Rgb ShadowRay(const scene::Light& light, std::size_t index, const shapes::SurfaceHit& at,
                  const lights::LightRay& ray, Rgb color, RayCounters& counters,
                  const shapes::Material* inside) const;

    /// The colour of a ray that hits nothing: the sky sphere over the background.
    atmosphere::RayColor MissColor(const glm::dvec3& direction) const;
    /// `color` after the rainbows and fogs along `ray` up to its parameter `t`
    /// (atmosphere::kMissDepth for a ray that hit nothing).
    atmosphere::RayColor AtmosphereOf(const math::Ray& ray, double t,
                                      atmosphere::RayColor color) const;

    const SceneGeometry& geometry_;
    const scene::Description& scene_;
    /// Per light, its projected_through object's geometry (null: none).
    std::vector<std::unique_ptr<SceneGeometry>> projected_;
};

}  // namespace nsc::render
