// The renderer's answers to a scene's questions about its geometry (scene/queries.h).
#pragma once

#include <memory>

#include "renderer/scene/queries.h"

namespace nsc::render {

/// Answers trace(), inside(), min_extent() and max_extent() with the renderer's own
/// intersection code: each added object becomes a one-object SceneGeometry (NURBS by
/// Bezier clipping, exact and without a camera).
std::unique_ptr<scene::SceneQueries> MakeSceneQueries();

}  // namespace nsc::render
