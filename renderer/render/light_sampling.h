// What the integrator needs of the lights beyond one ray toward each: the geometry of the
// projected_through objects, and area_illumination's lighting sample by sample.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include "renderer/render/finish.h"
#include "renderer/render/scene_geometry.h"

namespace nsc::render {

/// Per light of `scene`, the geometry of its projected_through object (null: none, or one
/// that cannot be built).
std::vector<std::unique_ptr<SceneGeometry>> BuildProjectedThrough(const scene::Description& scene);

/// area_illumination: the diffuse and highlights light `index` gives `at`, each of its grid's
/// size1 x size2 samples lighting from its own place with its own attenuation and a share of
/// `color` (the shadowed light, unattenuated), as POV-Ray's ComputeFullAreaDiffuseLight.
Rgb SampledLight(const scene::Finish& finish, const LitSurface& at, const scene::Light& light,
                 std::size_t index, const Rgb& color);

}  // namespace nsc::render
