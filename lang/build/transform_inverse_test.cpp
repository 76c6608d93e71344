// PovInverse: each transform step's inverse with POV-Ray's arithmetic, so that a pattern's
// point at x = 1e5 lands on the same double as in POV-Ray.
#include <catch2/catch.hpp>

#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "lang/build/builders.h"
#include "lang/build/transform_inverse.h"
#include "lang/lang.h"

using nsc::lang::PovInverse;

TEST_CASE("PovInverse: a scale's inverse is the reciprocals, exactly") {
    const glm::dmat4 s = glm::scale(glm::dmat4(1.0), glm::dvec3(0.37, 3, -7.1));
    const glm::dmat4 inv = PovInverse(s);
    CHECK(inv[0][0] == 1.0 / 0.37);
    CHECK(inv[1][1] == 1.0 / 3.0);
    CHECK(inv[2][2] == 1.0 / -7.1);
    CHECK(inv[3] == glm::dvec4(0, 0, 0, 1));
    CHECK(inv[0][1] == 0.0);
}

TEST_CASE("PovInverse: a translation's inverse negates it, exactly") {
    const glm::dmat4 t = glm::translate(glm::dmat4(1.0), glm::dvec3(0.1, -2.5, 1e5 + 0.3));
    const glm::dmat4 inv = PovInverse(t);
    CHECK(inv[3] == glm::dvec4(-0.1, 2.5, -(1e5 + 0.3), 1));
    CHECK(glm::dmat3(inv) == glm::dmat3(1.0));
}

TEST_CASE("PovInverse: a rotation's inverse is its transpose") {
    const glm::dmat4 r = nsc::lang::PovRotation(glm::dvec3(10, 20, 30));
    const glm::dmat4 inv = PovInverse(r);
    for (int c = 0; c < 3; ++c)
        for (int k = 0; k < 3; ++k) CHECK(inv[c][k] == r[k][c]);
}

TEST_CASE("PovInverse: another matrix by its cofactors") {
    glm::dmat4 m(1.0);
    m[0] = glm::dvec4(2, 0.5, 0, 0);
    m[1] = glm::dvec4(0.25, 1, 0.1, 0);
    m[2] = glm::dvec4(0, -0.3, 3, 0);
    m[3] = glm::dvec4(1, 2, 3, 1);
    const glm::dmat4 p = m * PovInverse(m);
    for (int c = 0; c < 4; ++c)
        for (int k = 0; k < 4; ++k) CHECK(p[c][k] == Approx(c == k ? 1.0 : 0.0).margin(1e-15));
    // A rotation moved is no pure rotation: inverted whole, it still undoes the matrix.
    const glm::dmat4 q = glm::translate(glm::dmat4(1.0), glm::dvec3(1, 2, 3)) *
                         nsc::lang::PovRotation(glm::dvec3(0, 45, 0));
    const glm::dvec4 back = PovInverse(q) * (q * glm::dvec4(0.3, -0.7, 2, 1));
    CHECK(back.x == Approx(0.3));
    CHECK(back.y == Approx(-0.7));
    CHECK(back.z == Approx(2.0));
}

namespace {

nsc::scene::Description Read(const std::string& text) {
    std::string errs;
    nsc::lang::Result r =
        nsc::lang::EvaluateString(text, "test.nsc", {}, [&](const nsc::lang::Diagnostic& d) {
            if (d.severity == nsc::lang::Diagnostic::Severity::Error) errs += d.text;
        });
    REQUIRE(errs.empty());
    REQUIRE(r.scene);
    return *r.scene;
}

void RequireEqual(const glm::dmat4& a, const glm::dmat4& b) {
    for (int c = 0; c < 4; ++c)
        for (int k = 0; k < 4; ++k) CHECK(a[c][k] == b[c][k]);
}

}  // namespace

TEST_CASE("A declared transform keeps its inverse, composed step by step") {
    const nsc::scene::Description d = Read(
        "#declare T = transform { scale 0.37 rotate 20 * y translate <1, 2, 3> }\n"
        "sky_sphere { pigment { gradient y transform T }\n"
        "             pigment { gradient y transform { T inverse } } }\n");
    REQUIRE(d.skySphere);
    REQUIRE(d.skySphere->pigments.size() == 2);
    const glm::dmat4 s = glm::scale(glm::dmat4(1.0), glm::dvec3(0.37));
    const glm::dmat4 r = nsc::lang::PovRotation(glm::dvec3(0, 20, 0));
    const glm::dmat4 t = glm::translate(glm::dmat4(1.0), glm::dvec3(1, 2, 3));
    const glm::dmat4 inverse = PovInverse(s) * PovInverse(r) * PovInverse(t);
    RequireEqual(d.skySphere->pigments[0].patternFromWorld, inverse);
    // `inverse` inverts the kept matrix and inverse each by cofactors, as POV-Ray's MInvers.
    RequireEqual(d.skySphere->pigments[1].patternFromWorld, nsc::lang::CofactorInverse(inverse));
}
