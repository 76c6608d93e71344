// POV-Ray 3.7's sky_sphere: the colour of a ray that misses every object, from its direction.
#pragma once

#include <glm/vec3.hpp>

#include "renderer/atmosphere/atmosphere.h"
#include "renderer/scene/description.h"

namespace nsc::atmosphere {

/// The point the sky's pigments are evaluated at for the unit direction `direction`: the
/// direction, taken as a point, mapped by the inverse of the sky sphere's transforms.
glm::dvec3 SkyPoint(const scene::SkySphere& sky, const glm::dvec3& direction);

/// The sky in the unit direction `direction` over `background` (`sky` null: the background
/// alone). As POV-Ray 3.7 composes it (the way a sphere with layered textures would be): from
/// the last pigment to the first, each adds its colour times its opacity and its emission,
/// seen through the filter and transmit of those above it; then the background shows through
/// what is left, as an opaque colour (its own filter and transmit count only for POV-Ray's
/// alpha output). The transmit returned is what the sky lets through to a transparent
/// background: 1 without a sky sphere.
RayColor SkyColor(const scene::SkySphere* sky, const scene::Color& background,
                  const glm::dvec3& direction, int noiseGenerator);

/// The same for a scene of #version before 3.7 (sky.legacyLayers), as POV-Ray 3.7 keeps 3.6's
/// composition for them: from the last pigment, each adds its colour times its opacity times
/// the summed filter and transmit of the product of the layers above; emission scales the sum;
/// the background shows through that product's filter * colour + transmit.
RayColor LegacySkyColor(const scene::SkySphere& sky, const scene::Color& background,
                        const glm::dvec3& direction, int noiseGenerator);

}  // namespace nsc::atmosphere
