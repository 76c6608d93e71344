#include <cmath>

#include "renderer/function/internal/families.h"

namespace nsc::function::internal {

// f_r: the distance from the origin.
double Radius(const double* args, const Context&) {
    return std::sqrt(args[0] * args[0] + args[1] * args[1] + args[2] * args[2]);
}

// f_sphere(x, y, z, radius): negative inside the sphere, as isosurfaces want.
double Sphere(const double* args, const Context& context) {
    return Radius(args, context) - args[3];
}

}  // namespace nsc::function::internal
