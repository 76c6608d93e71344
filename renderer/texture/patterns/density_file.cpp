// density_file df3 "F": the voxels of a POV-Ray density file over the unit cube, none, trilinear
// or tricubic interpolated, as POV-Ray 3.7's density pattern computes them.
//
// The cube [0, 1)³ holds the sizeX × sizeY × sizeZ voxels; outside it the value is 0. The
// interpolations wrap round the grid's edges as POV-Ray's do: trilinear takes the next voxel
// modulo the size; tricubic takes the four voxels from one before to two after, with POV-Ray's
// unsigned arithmetic, so the one "before" voxel 0 is (2^64 - 1) mod size, not size - 1. The
// tricubic steps are in single precision, as POV-Ray's intp3 is.
#include <cmath>
#include <cstdint>

#include "renderer/texture/patterns/values.h"

namespace nsc::texture::patterns {

namespace {

double Scale(int bytes) {
    return bytes == 4 ? 4294967295.0 : bytes == 2 ? 65535.0 : 255.0;
}

// POV-Ray's intp3: the Catmull-Rom cubic through fb (t = 0) and fc (t = 1), in floats.
float Cubic(float t, float fa, float fb, float fc, float fd) {
    const float b = static_cast<float>((fc - fa) * 0.5);
    const float d = static_cast<float>((fd - fb) * 0.5);
    const float e = static_cast<float>(2.0 * (fb - fc) + b + d);
    const float f = static_cast<float>(-3.0 * (fb - fc) - 2.0 * b - d);
    return ((e * t + f) * t + b) * t + fb;
}

// POV-Ray's zmax on size_t: i is never negative there, so a wrapped "minus one" is taken modulo
// the size as the huge unsigned number it is.
std::uint64_t Wrap(std::uint64_t i, std::uint64_t size) {
    return i % size;
}

}  // namespace

double DensityFileValue(const glm::dvec3& p, const scene::Pattern& pattern) {
    if (!pattern.densityFile) return 0.0;
    const scene::DensityFile& d = *pattern.densityFile;
    if (d.sizeX <= 0 || d.sizeY <= 0 || d.sizeZ <= 0) return 0.0;
    if (!(p.x >= 0.0 && p.x < 1.0 && p.y >= 0.0 && p.y < 1.0 && p.z >= 0.0 && p.z < 1.0))
        return 0.0;
    const double scale = Scale(d.bytes);
    const std::uint64_t sx = d.sizeX, sy = d.sizeY, sz = d.sizeZ;
    auto at = [&](std::uint64_t x, std::uint64_t y, std::uint64_t z) {
        return static_cast<double>(d.voxels[(z * sy + y) * sx + x]) / scale;
    };
    const double xx = p.x * static_cast<double>(sx);
    const double yy = p.y * static_cast<double>(sy);
    const double zz = p.z * static_cast<double>(sz);
    // The cell's corner; a point just below 1 can round up to the size, which POV-Ray's
    // nearest-voxel case calls 0 and its interpolations read past; here it is the last voxel.
    const std::uint64_t x1 = static_cast<std::uint64_t>(xx);
    const std::uint64_t y1 = static_cast<std::uint64_t>(yy);
    const std::uint64_t z1 = static_cast<std::uint64_t>(zz);
    double density = 0.0;
    switch (pattern.densityInterpolate % 10) {
        case 0:
            if (x1 >= sx || y1 >= sy || z1 >= sz) return 0.0;
            density = at(x1, y1, z1);
            break;
        case 1: {
            const std::uint64_t cx = x1 < sx ? x1 : sx - 1, cy = y1 < sy ? y1 : sy - 1,
                                cz = z1 < sz ? z1 : sz - 1;
            const std::uint64_t x2 = (cx + 1) % sx, y2 = (cy + 1) % sy, z2 = (cz + 1) % sz;
            const double fx = xx - std::floor(xx), fy = yy - std::floor(yy),
                         fz = zz - std::floor(zz);
            const double ix = 1.0 - fx, iy = 1.0 - fy;
            density = ((at(cx, cy, cz) * ix + at(x2, cy, cz) * fx) * iy +
                       (at(cx, y2, cz) * ix + at(x2, y2, cz) * fx) * fy) *
                          (1.0 - fz) +
                      ((at(cx, cy, z2) * ix + at(x2, cy, z2) * fx) * iy +
                       (at(cx, y2, z2) * ix + at(x2, y2, z2) * fx) * fy) *
                          fz;
            break;
        }
        default: {
            const float fx = static_cast<float>(xx - std::floor(xx));
            const float fy = static_cast<float>(yy - std::floor(yy));
            const float fz = static_cast<float>(zz - std::floor(zz));
            std::uint64_t k[4];
            for (int i = 0; i < 4; ++i) k[i] = Wrap(z1 + i - 1, sz);
            float alongZ[4][4];
            for (int i = 0; i < 4; ++i) {
                const std::uint64_t ii = Wrap(x1 + i - 1, sx);
                for (int j = 0; j < 4; ++j) {
                    const std::uint64_t jj = Wrap(y1 + j - 1, sy);
                    alongZ[i][j] = Cubic(fz, static_cast<float>(at(ii, jj, k[0])),
                                         static_cast<float>(at(ii, jj, k[1])),
                                         static_cast<float>(at(ii, jj, k[2])),
                                         static_cast<float>(at(ii, jj, k[3])));
                }
            }
            float alongY[4];
            for (int i = 0; i < 4; ++i)
                alongY[i] = Cubic(fy, alongZ[i][0], alongZ[i][1], alongZ[i][2], alongZ[i][3]);
            density = Cubic(fx, alongY[0], alongY[1], alongY[2], alongY[3]);
            break;
        }
    }
    return density < 0.0 ? 0.0 : density;
}

}  // namespace nsc::texture::patterns
