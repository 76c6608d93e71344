#include "renderer/shapes/shape_factory.h"

#include <variant>

#include "renderer/shapes/blob.h"
#include "renderer/shapes/box.h"
#include "renderer/shapes/cone.h"
#include "renderer/shapes/disc.h"
#include "renderer/shapes/height_field.h"
#include "renderer/shapes/isosurface.h"
#include "renderer/shapes/julia_fractal.h"
#include "renderer/shapes/lathe.h"
#include "renderer/shapes/lemon.h"
#include "renderer/shapes/mesh.h"
#include "renderer/shapes/ovus.h"
#include "renderer/shapes/parametric.h"
#include "renderer/shapes/plane.h"
#include "renderer/shapes/poly.h"
#include "renderer/shapes/polygon.h"
#include "renderer/shapes/prism.h"
#include "renderer/shapes/quadric.h"
#include "renderer/shapes/sor.h"
#include "renderer/shapes/sphere.h"
#include "renderer/shapes/sphere_sweep.h"
#include "renderer/shapes/superellipsoid.h"
#include "renderer/shapes/text.h"
#include "renderer/shapes/torus.h"
#include "renderer/shapes/triangle.h"

namespace nsc::shapes {

namespace {

struct ShapeFactory {
    std::unique_ptr<Shape> operator()(const scene::Sphere& s) const {
        return SphereShape::Create(s);
    }
    std::unique_ptr<Shape> operator()(const scene::Box& s) const { return BoxShape::Create(s); }
    std::unique_ptr<Shape> operator()(const scene::Plane& s) const { return PlaneShape::Create(s); }
    std::unique_ptr<Shape> operator()(const scene::Cylinder& s) const {
        return ConeShape::Create(s);
    }
    std::unique_ptr<Shape> operator()(const scene::Cone& s) const { return ConeShape::Create(s); }
    std::unique_ptr<Shape> operator()(const scene::Torus& s) const { return TorusShape::Create(s); }
    std::unique_ptr<Shape> operator()(const scene::Quadric& s) const {
        return QuadricShape::Create(s);
    }
    std::unique_ptr<Shape> operator()(const scene::Lathe& s) const { return LatheShape::Create(s); }
    std::unique_ptr<Shape> operator()(const scene::Triangle& s) const {
        return TriangleShape::Create(s);
    }
    std::unique_ptr<Shape> operator()(const scene::SmoothTriangle& s) const {
        return TriangleShape::Create(s);
    }
    std::unique_ptr<Shape> operator()(const scene::Mesh& s) const { return MeshShape::Create(s); }
    std::unique_ptr<Shape> operator()(const scene::NurbsPatch&) const { return nullptr; }
    std::unique_ptr<Shape> operator()(const scene::Text& s) const { return TextShape::Create(s); }
    std::unique_ptr<Shape> operator()(const scene::Csg&) const { return nullptr; }
    std::unique_ptr<Shape> operator()(const scene::Poly& s) const { return PolyShape::Create(s); }
    std::unique_ptr<Shape> operator()(const scene::Superellipsoid& s) const {
        return SuperellipsoidShape::Create(s);
    }
    std::unique_ptr<Shape> operator()(const scene::HeightField& s) const {
        return HeightFieldShape::Create(s);
    }
    std::unique_ptr<Shape> operator()(const scene::Blob& s) const { return BlobShape::Create(s); }
    std::unique_ptr<Shape> operator()(const scene::JuliaFractal& s) const {
        return JuliaFractalShape::Create(s);
    }
    std::unique_ptr<Shape> operator()(const scene::Prism& s) const { return PrismShape::Create(s); }
    std::unique_ptr<Shape> operator()(const scene::Disc& s) const { return DiscShape::Create(s); }
    std::unique_ptr<Shape> operator()(const scene::Polygon& s) const {
        return PolygonShape::Create(s);
    }
    std::unique_ptr<Shape> operator()(const scene::Sor& s) const { return SorShape::Create(s); }
    std::unique_ptr<Shape> operator()(const scene::Isosurface& s) const {
        return IsosurfaceShape::Create(s);
    }
    std::unique_ptr<Shape> operator()(const scene::Parametric& s) const {
        return ParametricShape::Create(s);
    }
    std::unique_ptr<Shape> operator()(const scene::Ovus& s) const { return OvusShape::Create(s); }
    std::unique_ptr<Shape> operator()(const scene::Lemon& s) const { return LemonShape::Create(s); }
    std::unique_ptr<Shape> operator()(const scene::SphereSweep& s) const {
        return SphereSweepShape::Create(s);
    }
};

}  // namespace

std::unique_ptr<Shape> CreateShape(const scene::Shape& shape) {
    return std::visit(ShapeFactory{}, shape);
}

}  // namespace nsc::shapes
