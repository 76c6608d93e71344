// The evaluators of POV-Ray's internal functions, by family (one file each in this folder).
// Each takes the function's arguments (x, y, z, then the extra parameters) in order.
#pragma once

namespace nsc::function {
struct Context;
}

namespace nsc::function::internal {

// coordinates.cpp: distances and angles of the point
double Radius(const double* args, const Context& context);
double Sphere(const double* args, const Context& context);

}  // namespace nsc::function::internal
