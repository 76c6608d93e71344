// What the image stores for a computed colour: POV-Ray's gamma handling, applied once per pixel
// by the renderer and by `nsc probe` alike.
#pragma once

#include "renderer/render/shading.h"
#include "renderer/scene/description.h"

namespace nsc::render {

/// The linear light the image writers encode for `computed`, a colour in the scene's working
/// gamma: computed^assumed_gamma (assumed_gamma 1: itself); in POV-Ray's legacy mode for a
/// pre-3.7 scene without assumed_gamma, the light the writers' sRGB encoding turns back into
/// the computed value itself.
Rgb ImageLight(const Rgb& computed, const scene::Settings& settings);

}  // namespace nsc::render
