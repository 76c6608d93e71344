// The one table from the scene description's shapes to the renderer's.
//
// Design note. scene::Shape is a variant; the factory is one overload per alternative, so a
// shape added to the description without a row here does not compile. Each row calls the
// shape's own Create (pbrt-v4's Shape::Create -> Sphere::Create), in the shape's own file.
// NURBS patches and CSG are not Shapes: SceneGeometry makes them primitives of their own.
#pragma once

#include <memory>

#include "renderer/scene/description.h"
#include "renderer/shapes/shape.h"

namespace nsc::shapes {

/// The object-space Shape of `shape`; null for a NURBS patch or CSG.
std::unique_ptr<Shape> CreateShape(const scene::Shape& shape);

}  // namespace nsc::shapes
