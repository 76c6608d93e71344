// POV-Ray's height_field: a grid of heights over the unit square, two triangles a cell.
//
// Design note. The shape works in POV-Ray's grid units (x and z count grid points, y counts
// 1/65536 of the unit height), where its object space is the unit square: POV-Ray puts that
// scale into the object's transform, nsc applies it here, so the triangles, their tolerances
// and the smooth normals' 16-bit storage are POV-Ray's to the bit. Cell (x, z) has the
// triangles (x, z) (x+1, z) (x, z+1) and (x+1, z+1) (x, z+1) (x+1, z) (the diagonal from
// (x+1, z) to (x, z+1)); a crossing counts within 1e-4 of a triangle's edges, as POV-Ray's.
// A ray walks a coarse grid of 16 x 16-cell blocks, each with its lowest and highest height,
// and inside a block it crosses only the cells its path passes over (a 2-D DDA), testing a
// cell only when the ray's height over it meets the cell's: no per-triangle acceleration
// structure, and memory of two bytes a grid point (eight with `smooth`). Below water_level
// the bounding box cuts the surface away. Inside is below the surface (POV-Ray's test).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "renderer/shapes/shape.h"

namespace nsc::shapes {

/// The 16-bit heights POV-Ray computes from an image's pixels (image_height_at): grey images
/// their value, 8-bit colour images red as the high byte and green as the low one, deeper
/// colour images their greyscale; z = 0 the image's bottom row. `png`: the image is a PNG
/// file, whose 8-bit grey codes POV-Ray's reader lowers in part.
std::vector<std::uint16_t> HeightsOfImage(const scene::ImagePixels& image, bool png = false);

class HeightFieldShape : public Shape {
  public:
    static std::unique_ptr<Shape> Create(const scene::HeightField& s);
    HeightFieldShape(int width, int depth, std::vector<std::uint16_t> heights, double waterLevel,
                     bool smooth);
    Bounds3 ObjectBounds() const override;
    int Hits(const Ray& ray, double tMin, double tMax, LocalHit* out, int maxHits) const override;
    bool Nearest(const Ray& ray, double tMin, double tMax, LocalHit* hit) const override;
    bool Inside(const glm::dvec3& p) const override;
    void SetWorldNormalMatrix(const glm::dmat3& m) override { worldNormals_ = m; }

  private:
    struct Block {
        double ymin, ymax;
    };
    double H(int x, int z) const { return heights_[static_cast<std::size_t>(z) * width_ + x]; }
    /// Visits the crossings of the ray (grid units) in cell order; `visit(t, normal)` returns
    /// false to stop the walk. `stopAfter`: the walk may end once a cell starts beyond it.
    template <class Visit>
    void Walk(const Ray& grid, double tMin, double tMax, Visit&& visit) const;
    template <class Visit>
    bool Cell(int x, int z, const Ray& grid, double t0, double t1, Visit&& visit) const;
    glm::dvec3 SmoothNormal(const glm::dvec3& gridPoint) const;
    glm::dvec3 ToObjectNormal(const glm::dvec3& gridNormal) const;

    int width_, depth_;
    std::vector<std::uint16_t> heights_;
    std::vector<std::int16_t> normals_;  ///< smooth: three a grid point, POV-Ray's storage
    std::vector<Block> blocks_;
    int blocksX_ = 0, blocksZ_ = 0;
    glm::dvec3 scale_;  ///< grid units per object unit
    double yLo_, yHi_;  ///< the bounding box's heights (grid units)
    double water_;      ///< POV-Ray's bounding_corner1[Y]
    bool smooth_;
    glm::dmat3 worldNormals_{1.0};  ///< object -> world for normals (SetWorldNormalMatrix)
};

}  // namespace nsc::shapes
