// The stdlib's NURBS macros and teaset models, evaluated by nsc's own language front end and
// checked with the geometry kernel: exact shapes stay exact, the nets equal the C++ primitives,
// the teaset patches match the data and OpenSubdiv's limit surface.
#include <functional>
#include <random>
#include <string>

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>

#include "lang/lang.h"
#include "renderer/nurbs/primitives.h"
#include "renderer/nurbs/surface.h"
#include "renderer/nurbs/test_support.h"
#include "renderer/validate/validate.h"

using namespace nsc;

namespace {

struct Evaluated {
    std::vector<nurbs::Surface> surfaces;
    std::vector<glm::dmat4> worldFromObject;
    std::string messages;
    int errors = 0;
};

void Collect(const scene::Object& o, Evaluated& out) {
    if (const auto* c = std::get_if<scene::Csg>(&o.shape)) {
        for (const auto& child : c->children) Collect(child, out);
    } else if (const auto* p = std::get_if<scene::NurbsPatch>(&o.shape)) {
        out.surfaces.emplace_back(*p);
        out.worldFromObject.push_back(o.worldFromObject);
    }
}

Evaluated Run(const std::string& text) {
    lang::Options options;
    options.stdlibDir = std::string(NSC_SOURCE_DIR) + "/stdlib";
    options.includePaths.push_back(options.stdlibDir);
    options.useEnvironmentIncludePath = false;
    Evaluated e;
    const lang::Result r = lang::EvaluateString(
        text, "stdlib_test.pov", options, [&](const lang::Diagnostic& d) { e.messages += d.text; });
    e.errors = r.errors;
    if (r.scene)
        for (const auto& o : r.scene->objects) Collect(o, e);
    return e;
}

double NetDistance(const nurbs::Surface& a, const nurbs::Surface& b) {
    REQUIRE(a.CountU() == b.CountU());
    REQUIRE(a.CountV() == b.CountV());
    REQUIRE(a.KnotsU() == b.KnotsU());
    REQUIRE(a.KnotsV() == b.KnotsV());
    double d = 0;
    for (int j = 0; j < a.CountV(); ++j)
        for (int i = 0; i < a.CountU(); ++i)
            d = std::max(d, glm::length(a.ControlPointW(i, j) - b.ControlPointW(i, j)));
    return d;
}

template <typename F>
double WorstOver(const nurbs::Surface& s, int n, F f) {
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> uni(0, 1);
    double worst = 0;
    for (int k = 0; k < n; ++k) {
        const double u = k < 81 ? (k % 9) / 8.0 : uni(rng), v = k < 81 ? (k / 9) / 8.0 : uni(rng);
        const glm::dvec2 ud = s.UDomain(), vd = s.VDomain();
        const double uu = ud.x + u * (ud.y - ud.x), vv = vd.x + v * (vd.y - vd.x);
        worst = std::max(worst, f(uu, vv, s.Evaluate(uu, vv)));
    }
    return worst;
}

}  // namespace

TEST_CASE("stdlib: NURBS_Sphere and NURBS_Torus are exact and equal the C++ primitives",
          "[stdlib]") {
    const Evaluated e =
        Run("#include \"nurbs_shapes.inc\"\n"
            "object { NURBS_Sphere(<0.5, -2, 3>, 1.5) }\n"
            "NURBS_Torus(3, 0.8)\n");
    INFO(e.messages);
    REQUIRE(e.errors == 0);
    REQUIRE(e.surfaces.size() == 2);
    const glm::dvec3 c(0.5, -2, 3);
    const double sphereErr = WorstOver(e.surfaces[0], 5000, [&](double, double, glm::dvec3 p) {
        return std::abs(glm::length(p - c) - 1.5);
    });
    const double torusErr = WorstOver(e.surfaces[1], 5000, [&](double, double, glm::dvec3 p) {
        return std::abs(glm::length(p - 3.0 * glm::normalize(glm::dvec3(p.x, 0, p.z))) - 0.8);
    });
    INFO("sphere " << sphereErr << " torus " << torusErr);
    REQUIRE(sphereErr <= 1e-12);
    REQUIRE(torusErr <= 1e-12);
    REQUIRE(NetDistance(e.surfaces[0], nurbs::MakeSphere(1.5, c)) <= 1e-15);
    REQUIRE(NetDistance(e.surfaces[1], nurbs::MakeTorus(3, 0.8)) <= 1e-15);
    // Outward normals, including at the poles.
    REQUIRE(glm::dot(e.surfaces[0].Normal(0.3, 0.0), glm::dvec3(0, -1, 0)) > 1 - 1e-12);
    REQUIRE(glm::dot(e.surfaces[0].Normal(0.3, 1.0), glm::dvec3(0, 1, 0)) > 1 - 1e-12);
}

TEST_CASE("stdlib: cone, cylinder and disk are exact", "[stdlib]") {
    const Evaluated e =
        Run("#include \"nurbs_shapes.inc\"\n"
            "NURBS_Cone(<1, 2, 3>, 0.7, <-1, 0.5, 4>, 0.2)\n"
            "NURBS_Cylinder(<0, 0, 0>, <0, 2, 0>, 1)\n"
            "NURBS_Disk(<1, 1, 1>, <0.3, 1, -2>, 2)\n"
            "NURBS_Capped_Cylinder(<0, 0, 0>, <0, 1, 0>, 0.5)\n");
    INFO(e.messages);
    REQUIRE(e.errors == 0);
    REQUIRE(e.surfaces.size() == 6);
    const glm::dvec3 base(1, 2, 3), cap(-1, 0.5, 4), axis = glm::normalize(cap - base);
    const double h = glm::length(cap - base);
    const double coneErr = WorstOver(e.surfaces[0], 3000, [&](double, double, glm::dvec3 p) {
        const double t = glm::dot(p - base, axis);
        const double r = glm::length(p - base - t * axis);
        return std::max(std::abs(r - (0.7 + (0.2 - 0.7) * t / h)), std::max(-t, t - h));
    });
    const double cylErr = WorstOver(e.surfaces[1], 3000, [&](double, double, glm::dvec3 p) {
        return std::abs(std::hypot(p.x, p.z) - 1.0);
    });
    const glm::dvec3 dc(1, 1, 1), dn = glm::normalize(glm::dvec3(0.3, 1, -2));
    const double diskErr = WorstOver(e.surfaces[2], 3000, [&](double, double, glm::dvec3 p) {
        return std::max(std::abs(glm::dot(p - dc, dn)), glm::length(p - dc) - 2.0);
    });
    INFO("cone " << coneErr << " cylinder " << cylErr << " disk " << diskErr);
    REQUIRE(coneErr <= 1e-12);
    REQUIRE(cylErr <= 1e-12);
    REQUIRE(diskErr <= 1e-12);
    REQUIRE(glm::dot(e.surfaces[2].Normal(0.2, 0.5), dn) > 1 - 1e-12);
    REQUIRE(glm::dot(e.surfaces[2].Normal(0.2, 1.0), dn) > 1 - 1e-12);  // the centre (a pole)
    // The capped cylinder's disks face away from the tube.
    REQUIRE(glm::dot(e.surfaces[4].Normal(0.6, 0.5), glm::dvec3(0, -1, 0)) > 1 - 1e-12);
    REQUIRE(glm::dot(e.surfaces[5].Normal(0.6, 0.5), glm::dvec3(0, 1, 0)) > 1 - 1e-12);
}

TEST_CASE("stdlib: revolve, extrude, ruled and loft builders", "[stdlib]") {
    const Evaluated e = Run(R"(#include "nurbs_builders.inc"
#declare Prof = array[5] {<0.2, 0, 0, 1>, <1, 0.5, 0, 2>, <0.4, 1, 0, 0.5>, <0.9, 1.5, 0, 1>,
                          <0.3, 2, 0, 1>}
#declare ProfK = array[9] {0, 0, 0, 0, 0.4, 1, 1, 1, 1}
NURBS_Revolve(4, 5, ProfK, Prof)
#declare CA = array[4] {<0, 0, 0, 1>, <1, 1, 0, 0.5>, <2, -1, 0.5, 2>, <3, 0, 0, 1>}
#declare CB = array[4] {<0, 0, 2, 1>, <1, 2, 2, 1>, <2, 0, 2.5, 1>, <3, 1, 2, 1>}
#declare CK = array[7] {0, 0, 0, 0.5, 1, 1, 1}
NURBS_Extrude(3, 4, CK, CA, <0.5, 1, 2>)
NURBS_Ruled(3, 4, CK, CA, CB)
#declare LC = array[4][4];
#declare K = 0;
#while (K < 4)
  #declare I = 0;
  #while (I < 4)
    #declare C = CA[I];
    #declare LC[K][I] = <C.x + 0.3 * K * K, C.y + sin(K + I), C.z + 1.5 * K, C.t>;
    #declare I = I + 1;
  #end
  #declare K = K + 1;
#end
NURBS_Loft(3, 4, CK, 4, LC, 4)
)");
    INFO(e.messages);
    REQUIRE(e.errors == 0);
    REQUIRE(e.surfaces.size() == 4);
    // Revolve: each v-column is the profile turned about +y.
    std::vector<glm::dvec4> prof{
        {0.2, 0, 0, 1}, {1, 0.5, 0, 2}, {0.4, 1, 0, 0.5}, {0.9, 1.5, 0, 1}, {0.3, 2, 0, 1}};
    nurbs::ProfileCurve pc{4, {0, 0, 0, 0, 0.4, 1, 1, 1, 1}, prof};
    REQUIRE(NetDistance(e.surfaces[0], nurbs::Revolve(pc)) <= 1e-15);
    // Curves as surfaces (v linear, both rows the curve) to evaluate them with the kernel.
    auto curve = [](std::vector<glm::dvec4> pts) {
        std::vector<glm::dvec4> two = pts;
        two.insert(two.end(), pts.begin(), pts.end());
        return nurbs::Surface(3, 2, 4, 2, {0, 0, 0, 0.5, 1, 1, 1}, {0, 0, 1, 1}, two);
    };
    std::vector<glm::dvec4> ca{{0, 0, 0, 1}, {1, 1, 0, 0.5}, {2, -1, 0.5, 2}, {3, 0, 0, 1}};
    std::vector<glm::dvec4> cb{{0, 0, 2, 1}, {1, 2, 2, 1}, {2, 0, 2.5, 1}, {3, 1, 2, 1}};
    const nurbs::Surface A = curve(ca), B = curve(cb);
    const glm::dvec3 dir(0.5, 1, 2);
    const double extrudeErr = WorstOver(e.surfaces[1], 1000, [&](double u, double v, glm::dvec3 p) {
        return glm::length(p - (A.Evaluate(u, 0) + v * dir));
    });
    const double ruledErr = WorstOver(e.surfaces[2], 1000, [&](double u, double v, glm::dvec3 p) {
        const glm::dvec3 a = A.Evaluate(u, 0), b = B.Evaluate(u, 0);
        const double t = glm::dot(p - a, b - a) / glm::dot(b - a, b - a);
        const double ends = v == 0 ? glm::length(p - a) : v == 1 ? glm::length(p - b) : 0.0;
        return std::max(glm::length(p - (a + t * (b - a))), ends);
    });
    // Loft: passes through every curve at its chord-length parameter.
    const nurbs::Surface& L = e.surfaces[3];
    REQUIRE(L.OrderV() == 4);
    std::vector<nurbs::Surface> rows;
    for (int k = 0; k < 4; ++k) {
        std::vector<glm::dvec4> pts;
        for (int i = 0; i < 4; ++i)
            pts.push_back(ca[i] + glm::dvec4(0.3 * k * k, std::sin(k + i), 1.5 * k, 0));
        rows.push_back(curve(pts));
    }
    std::vector<double> t{0};
    for (int k = 1; k < 4; ++k) {
        double d = 0;
        for (int i = 0; i < 4; ++i)
            d += glm::length(rows[k].ControlPoint(i, 0) - rows[k - 1].ControlPoint(i, 0));
        t.push_back(t.back() + d / 4);
    }
    double loftErr = 0;
    for (int k = 0; k < 4; ++k)
        for (int s = 0; s <= 20; ++s)
            loftErr = std::max(loftErr, glm::length(L.Evaluate(s / 20.0, t[k] / t.back()) -
                                                    rows[k].Evaluate(s / 20.0, 0)));
    INFO("extrude " << extrudeErr << " ruled " << ruledErr << " loft " << loftErr);
    REQUIRE(extrudeErr <= 1e-12);
    REQUIRE(ruledErr <= 1e-12);
    REQUIRE(loftErr <= 1e-12);
}

TEST_CASE("stdlib: builder misuse is reported at the call", "[stdlib]") {
    const Evaluated e =
        Run("#include \"nurbs_shapes.inc\"\n"
            "NURBS_Cone(<1, 2, 3>, 1, <1, 2, 3>, 1)\n");
    REQUIRE(e.errors > 0);
    REQUIRE_THAT(e.messages, Catch::Contains("NURBS_Cone: base and cap coincide"));
}

TEST_CASE("stdlib: teapot.inc and teacup.inc are the Newell data, exact and OpenSubdiv-valid",
          "[stdlib]") {
    const Evaluated e =
        Run("#include \"teapot.inc\"\n#include \"teacup.inc\"\n"
            "object { Teapot }\nobject { Teacup }\n"
            "object { Teapot_Lid }\n");
    INFO(e.messages);
    REQUIRE(e.errors == 0);
    REQUIRE(e.surfaces.size() == 32 + 26 + 8);
    const auto pot = nurbs::testing::LoadTeaset(nurbs::testing::TestData("teaset/teapot.txt"));
    const auto cup = nurbs::testing::LoadTeaset(nurbs::testing::TestData("teaset/teacup.txt"));
    double worst = 0;
    for (std::size_t k = 0; k < 58; ++k) {
        const nurbs::Surface& s = e.surfaces[k];
        const nurbs::Surface& d = k < 32 ? pot[k] : cup[k - 32];
        for (int j = 0; j < 4; ++j)
            for (int i = 0; i < 4; ++i) {
                const glm::dvec3 p = d.ControlPoint(i, j);
                // teapot.inc is y-up: (x, y, z) -> (x, z, -y); the teacup data already is.
                const glm::dvec3 want = k < 32 ? glm::dvec3(p.x, p.z, -p.y) : p;
                REQUIRE(glm::length(s.ControlPoint(i, j) - want) == 0.0);
            }
        const auto r = validate::ValidateSurface(s, 2);
        REQUIRE(r.eligibility == validate::Eligibility::BezierPatches);
        worst = std::max({worst, r.maxEvalDeviation, r.maxMeshDeviation});
    }
    INFO("worst OpenSubdiv deviation " << worst);
    REQUIRE(worst <= 1e-12);
    // The lid knob is the top of the pot (y-up).
    double top = 0;
    for (int k = 20; k < 28; ++k) top = std::max(top, e.surfaces[k].HullBounds().hi.y);
    REQUIRE(top == 3.15);
}
