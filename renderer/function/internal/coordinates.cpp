// f_r, f_th, f_ph and f_sphere: the point's spherical coordinates about the y axis.
#include <cmath>

#include "renderer/function/internal/families.h"

namespace nsc::function::internal {

// f_r: the distance from the origin.
double Radius(const double* args, const Context&) {
    return std::sqrt(args[0] * args[0] + args[1] * args[1] + args[2] * args[2]);
}

// f_th: the longitude around the y axis, measured from +z towards +x (atan2(x, z)).
double Theta(const double* args, const Context&) {
    return std::atan2(args[0], args[2]);
}

// f_ph: the angle from the +y axis, in [0, pi].
double Phi(const double* args, const Context&) {
    return std::atan2(std::sqrt(args[0] * args[0] + args[2] * args[2]), args[1]);
}

// f_sphere(x, y, z, radius): negative inside the sphere, as isosurfaces want.
double Sphere(const double* args, const Context& context) {
    return Radius(args, context) - args[3];
}

}  // namespace nsc::function::internal
