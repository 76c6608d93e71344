// light_source's own modifiers (spotlight, cylinder, parallel, area_light and its options,
// looks_like, projected_through, ...) and the light handed to the scene description.
#pragma once

#include <string>

#include "lang/build/builders.h"

namespace nsc::lang {

/// A light's own modifier keyword at `r`; false if `mod` is none.
bool ReadLightModifier(Evaluator& ev, BlockReader& r, const std::string& mod, ObjNode& node);

/// What POV-Ray checks once the light_source is read (a circular area light's grid).
void CheckLight(Evaluator& ev, SourceLoc loc, const scene::Light& light);

/// The light `node` into `scene`: the light, with its projected_through object, and its
/// looks_like object among the scene's objects.
void EmitLight(const ObjNode& node, scene::Description& scene);

}  // namespace nsc::lang
