#include "renderer/nurbs/primitives.h"

#include <cmath>

namespace nsc::nurbs {

ProfileCurve UnitCircle() {
    const double h = std::sqrt(0.5);
    ProfileCurve c;
    c.order = 3;
    c.knots = {0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1};
    c.points = {{1, 0, 0, 1},   {1, 1, 0, h},  {0, 1, 0, 1},  {-1, 1, 0, h}, {-1, 0, 0, 1},
                {-1, -1, 0, h}, {0, -1, 0, 1}, {1, -1, 0, h}, {1, 0, 0, 1}};
    return c;
}

Surface Revolve(const ProfileCurve& profile) {
    const ProfileCurve circle = UnitCircle();
    const int nu = int(circle.points.size()), nv = int(profile.points.size());
    std::vector<glm::dvec4> pts(std::size_t(nu) * nv);
    for (int j = 0; j < nv; ++j) {
        const glm::dvec4& q = profile.points[j];
        for (int i = 0; i < nu; ++i) {
            const glm::dvec4& c = circle.points[i];
            // Circle (x, y) maps to world (x, -z): u starts at +x and turns towards -z.
            pts[i + j * nu] = glm::dvec4(q.x * c.x, q.y, -q.x * c.y, q.w * c.w);
        }
    }
    return Surface(circle.order, profile.order, nu, nv, circle.knots, profile.knots, pts);
}

Surface MakeSphere(double radius, glm::dvec3 center) {
    const double h = std::sqrt(0.5), r = radius;
    ProfileCurve semi;
    semi.order = 3;
    semi.knots = {0, 0, 0, 0.5, 0.5, 1, 1, 1};
    semi.points = {{0, -r, 0, 1}, {r, -r, 0, h}, {r, 0, 0, 1}, {r, r, 0, h}, {0, r, 0, 1}};
    Surface s = Revolve(semi);
    if (center == glm::dvec3(0)) return s;
    std::vector<glm::dvec4> pts;
    for (int j = 0; j < s.CountV(); ++j)
        for (int i = 0; i < s.CountU(); ++i)
            pts.push_back(glm::dvec4(s.ControlPoint(i, j) + center, s.Weight(i, j)));
    return Surface(3, 3, s.CountU(), s.CountV(), s.KnotsU(), s.KnotsV(), pts);
}

Surface MakeTorus(double major, double minor) {
    ProfileCurve c = UnitCircle();
    for (auto& p : c.points) p = glm::dvec4(major + minor * p.x, minor * p.y, 0, p.w);
    return Revolve(c);
}

}  // namespace nsc::nurbs
