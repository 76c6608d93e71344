#include "renderer/cad/extend_domain.h"

#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColStd_Array2OfReal.hxx>
#include <TColgp_Array2OfPnt.hxx>

#include <catch2/catch.hpp>

#include <cmath>

using nsc::cad::ExtendDomain;

namespace {

// A rational surface, cubic in u over three spans and quadratic in v over two, with uneven
// knots and weights: nothing about it is special.
Handle(Geom_BSplineSurface) Sample() {
    const int nu = 6, nv = 4;
    TColgp_Array2OfPnt poles(1, nu, 1, nv);
    TColStd_Array2OfReal weights(1, nu, 1, nv);
    for (int i = 1; i <= nu; ++i)
        for (int j = 1; j <= nv; ++j) {
            poles(i, j) = gp_Pnt(i + 0.3 * std::sin(j), j + 0.2 * std::cos(i), std::sin(i * j));
            weights(i, j) = 1 + 0.4 * std::sin(3.0 * i + j);
        }
    TColStd_Array1OfReal uk(1, 4), vk(1, 3);
    TColStd_Array1OfInteger um(1, 4), vm(1, 3);
    uk(1) = 0.5, uk(2) = 1.25, uk(3) = 2, uk(4) = 3.5;
    um(1) = 4, um(2) = 1, um(3) = 1, um(4) = 4;
    vk(1) = -1, vk(2) = 0.2, vk(3) = 1;
    vm(1) = 3, vm(2) = 1, vm(3) = 3;
    return new Geom_BSplineSurface(poles, weights, uk, vk, um, vm, 3, 2);
}

}  // namespace

TEST_CASE("an extended surface is the same surface, continued by its end spans") {
    Handle(Geom_BSplineSurface) s = Sample();
    Handle(Geom_BSplineSurface) e = ExtendDomain(s, 0.45, 3.6, -1.05, 1.02);
    REQUIRE_FALSE(e.IsNull());
    double u0, u1, v0, v1;
    e->Bounds(u0, u1, v0, v1);
    CHECK(u0 == 0.45);
    CHECK(u1 == 3.6);
    CHECK(v0 == -1.05);
    CHECK(v1 == 1.02);
    double worst = 0;
    // OpenCASCADE evaluates the original beyond its domain by the end spans' polynomials: the
    // extension must be that, inside and outside the old domain.
    for (int i = 0; i <= 20; ++i)
        for (int j = 0; j <= 20; ++j) {
            const double u = u0 + (u1 - u0) * i / 20, v = v0 + (v1 - v0) * j / 20;
            worst = std::max(worst, s->Value(u, v).Distance(e->Value(u, v)));
        }
    INFO("largest difference " << worst);
    CHECK(worst < 1e-12);
}

TEST_CASE("a domain that is already large enough leaves the surface as it is") {
    Handle(Geom_BSplineSurface) s = Sample();
    Handle(Geom_BSplineSurface) e = ExtendDomain(s, 1, 2, 0, 0.5);
    REQUIRE_FALSE(e.IsNull());
    CHECK(e->NbUPoles() == s->NbUPoles());
    CHECK(e->NbVPoles() == s->NbVPoles());
    for (int i = 1; i <= s->NbUPoles(); ++i)
        for (int j = 1; j <= s->NbVPoles(); ++j) CHECK(e->Pole(i, j).IsEqual(s->Pole(i, j), 0));
}
