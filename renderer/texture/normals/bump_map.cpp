// bump_map: the image's brightness is a height field, and the normal is that of the small
// triangle through three of its texels, as POV-Ray 3.7's bump_map (imageutil.cpp) computes it.
//
// The texel at the point and the two one pixel left and right of it, one row down (wrapped
// round the image), are lifted by bump_size times their grey; the triangle's normal, in a
// frame whose y is the surface normal, replaces the normal. Off the image (`once`, or a
// point a spherical map has no place for) the normal stays. nsc reads images as colours, so
// `use_index` reads the grey too (POV-Ray's palette index needs a palette image).
#include <cmath>

#include <glm/geometric.hpp>

#include "renderer/scene/description.h"
#include "renderer/texture/image_map.h"
#include "renderer/texture/normals/normals.h"

namespace nsc::texture::normals {

namespace {

constexpr double kEpsilon = 1e-10;  // POV-Ray's EPSILON

double Wrap(double v, double size) {
    if (v < 0.0) return v + size;
    if (v >= size) return v - size;
    return v;
}

glm::dvec3 Unit(const glm::dvec3& v) {
    const double length = std::sqrt(glm::dot(v, v));
    return length > 0.0 ? v / length : v;
}

}  // namespace

void BumpMap(const scene::Normal& normal, const glm::dvec3& p, const NormalNoise&, glm::dvec3& n) {
    const scene::ImageMap& map = normal.image;
    if (!map.file || !map.file->pixels) return;
    const scene::ImagePixels& image = *map.file->pixels;
    ImageCoordinates at;
    if (!MapToImage(map, image.width, image.height, p, &at)) return;
    const double w = image.width, h = image.height;
    const double amount = normal.amount;
    const double h1 = amount * scene::GreyscaleSingle(ImageColorAt(map, image, at));
    ImageCoordinates left{Wrap(at.x - 1.0, w), Wrap(at.y + 1.0, h)};
    const double h2 = amount * scene::GreyscaleSingle(ImageColorAt(map, image, left));
    ImageCoordinates right{Wrap(left.x + 2.0, w), left.y};
    const double h3 = amount * scene::GreyscaleSingle(ImageColorAt(map, image, right));

    // The triangle (0, h1, 0), (-1, h2, 1), (1, h3, 1) and its normal.
    const glm::dvec3 p1{0.0, h1, 0.0}, p2{-1.0, h2, 1.0}, p3{1.0, h3, 1.0};
    const glm::dvec3 bump = Unit(glm::cross(p3 - p2, p1 - p2));

    // A frame round the surface normal: y along it, x across it and the world's y.
    glm::dvec3 y = n;
    glm::dvec3 x = glm::cross(y, glm::dvec3(0.0, 1.0, 0.0));
    double length = std::sqrt(glm::dot(x, x));
    if (length < kEpsilon) {
        y = std::fabs(n.y - 1.0) < kEpsilon ? glm::dvec3(0.0, 1.0, 0.0)
                                            : glm::dvec3(0.0, -1.0, 0.0);
        x = glm::dvec3(1.0, 0.0, 0.0);
        length = 1.0;
    }
    x /= length;
    const glm::dvec3 z = Unit(glm::cross(x, y));
    n = x * bump.x + y * bump.y - z * bump.z;
}

}  // namespace nsc::texture::normals
