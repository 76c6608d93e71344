// ctest: unit.render (tiling and pavement). The expected values are POV-Ray 3.7.0's, printed
// by a scene that reads each pattern through `function { pigment { P color_map { [0 rgb 0]
// [1 rgb 1] } } }` at the four points of kPoints (POV-Ray 3.7.0 takes neither pattern in a
// pattern { }): the red of a colour, which POV-Ray keeps in single precision, so the values
// are the pattern's to 1e-7. The #debug parity scripts tests/parity/130-135 compare many more
// points byte for byte.
#include <catch2/catch.hpp>

#include <glm/vec3.hpp>

#include "renderer/texture/pattern_value.h"

using nsc::scene::Pattern;
using nsc::texture::PatternValue;

namespace {

constexpr glm::dvec3 kPoints[4] = {{0.3, 0, 0.7}, {1.37, 0, -2.71}, {-5.1, 0, 3.3}, {2.25, 0, 4.6}};

Approx FromColour(double v) {
    return Approx(v).margin(1.5e-7);
}

struct TilingRow {
    int n;
    double values[4];
};
// tiling N at kPoints.
constexpr TilingRow kTilingRows[] = {
    {1, {0.400000006, 0.419999987, 0.800000012, 0.500000000}},
    {2, {0.295854807, 0.934619248, 0.810511768, 0.688377500}},
    {3, {0.843782246, 0.901928842, 0.992116153, 0.358716846}},
    {4, {0.791709602, 0.869238436, 0.989488244, 0.376755059}},
    {5, {0.597236514, 0.289746165, 0.873674512, 0.125585020}},
    {6, {0.699999988, 0.709999979, 0.899999976, 0.100000001}},
    {7, {0.500000000, 0.837106764, 0.678679645, 0.500000000}},
    {8, {0.666666687, 0.307871252, 0.183888689, 0.847520888}},
    {9, {0.666666687, 0.934619248, 0.661410749, 0.666666687}},
    {10, {0.400000006, 0.740000010, 0.400000006, 0.500000000}},
    {11, {0.800000012, 0.473333329, 0.933333337, 0.833333313}},
    {12, {0.800000012, 0.473333329, 0.466666669, 0.833333313}},
    {13, {0.733333349, 0.555012524, 0.609812438, 0.878679633}},
    {14, {0.239999995, 0.533007503, 0.565887451, 0.127207801}},
    {15, {0.200000003, 0.500000000, 0.699999988, 0.500000000}},
    {16, {0.000000000, 0.000000000, 0.959956408, 0.159572899}},
    {17, {0.166666836, 0.000000000, 0.979978204, 0.246453285}},
    {18, {0.699999988, 0.629999995, 0.899999976, 0.250000000}},
    {19, {0.562521458, 0.601285875, 0.661410749, 0.239144579}},
    {20, {0.562521458, 0.601285875, 0.661410749, 0.905811250}},
    {21, {0.741068363, 0.653935611, 0.694251657, 0.697414994}},
    {22, {0.248803392, 0.991243601, 0.666666687, 0.666666687}},
    {23, {0.200000003, 0.994944811, 0.288033873, 0.332050800}},
    {24, {0.119999997, 0.996966898, 0.172820330, 0.199230477}},
    {25, {0.459837258, 0.231932595, 0.557992995, 0.320203364}},
    {26, {0.035247829, 0.009173175, 0.277269721, 0.297210664}},
    {27, {0.381653279, 0.862827837, 0.160236165, 0.389896870}},
};

struct PavementRow {
    int sides, tiles, number, exterior, interior, form;
    double values[4];
};
// pavement number_of_sides S number_of_tiles T pattern N exterior E interior I form F.
constexpr PavementRow kPavementRows[] = {
    {3, 1, 1, 0, 0, 0, {0.687564433, 0.803857684, 0.984232306, 0.717433691}},
    {3, 6, 12, 2, 1, 2, {0.830330908, 0.909781933, 0.000000000, 0.000000000}},
    {3, 5, 3, 1, 2, 1, {0.220205218, 0.612284601, 1.000000000, 1.000000000}},
    {3, 4, 2, 0, 0, 3, {0.687564433, 0.612284601, 0.984232306, 0.000000000}},
    {4, 1, 1, 0, 0, 0, {0.400000006, 0.419999987, 0.800000012, 0.500000000}},
    {4, 6, 35, 2, 2, 2, {0.400000006, 0.059787259, 0.800000012, 0.500000000}},
    {4, 5, 8, 1, 1, 1, {1.000000000, 1.000000000, 0.800000012, 0.500000000}},
    {4, 6, 17, 0, 1, 0, {0.400000006, 0.419999987, 0.800000012, 0.500000000}},
    {6, 1, 1, 0, 0, 0, {0.687564433, 0.612284601, 0.000000000, 0.000000000}},
    {6, 5, 22, 0, 2, 2, {0.687564433, 0.485371590, 0.000000000, 0.000000000}},
    {6, 4, 7, 0, 1, 1, {0.687564433, 1.000000000, 0.000000000, 0.000000000}},
    {6, 3, 2, 0, 0, 0, {0.687564433, 0.612284601, 0.000000000, 0.000000000}},
};

}  // namespace

TEST_CASE("tiling: POV-Ray's 27 tilings, value for value", "[pattern][tiling]") {
    for (const TilingRow& row : kTilingRows) {
        Pattern p;
        p.kind = Pattern::Kind::Tiling;
        p.tilingType = row.n;
        for (int i = 0; i < 4; ++i) {
            INFO("tiling " << row.n << " at point " << i);
            CHECK(PatternValue(p, kPoints[i], 1) == FromColour(row.values[i]));
        }
    }
}

TEST_CASE("tiling: the Penrose tilings are 1 at their centre", "[pattern][tiling]") {
    Pattern p;
    p.kind = Pattern::Kind::Tiling;
    for (int n = 25; n <= 27; ++n) {
        p.tilingType = n;
        CHECK(PatternValue(p, {0, 0, 0}, 1) == 1.0);
    }
}

// POV-Ray's own constants put the edges of tilings 8 and 15 a hair above 1 (5.0000001 / 3,
// 0.50000001 + 1/2).
TEST_CASE("tiling: the value stays in [0, 1 + 1e-7] and ignores y", "[pattern][tiling]") {
    Pattern p;
    p.kind = Pattern::Kind::Tiling;
    for (int n = 1; n <= 27; ++n) {
        p.tilingType = n;
        for (int i = 0; i < 200; ++i) {
            const glm::dvec3 q{i * 0.173 - 17.0, 0.0, i * 0.291 - 29.0};
            const double v = PatternValue(p, q, 1);
            INFO("tiling " << n << " at " << q.x << ", " << q.z);
            CHECK(v >= 0.0);
            CHECK(v <= 1.0 + 1e-7);
            CHECK(PatternValue(p, q + glm::dvec3(0, 5.5, 0), 1) == v);
        }
    }
}

TEST_CASE("pavement: POV-Ray's pavers, value for value", "[pattern][pavement]") {
    for (const PavementRow& row : kPavementRows) {
        Pattern p;
        p.kind = Pattern::Kind::Pavement;
        p.pavementSides = row.sides;
        p.pavementTiles = row.tiles;
        p.pavementNumber = row.number;
        p.pavementExterior = row.exterior;
        p.pavementInterior = row.interior;
        p.pavementForm = row.form;
        for (int i = 0; i < 4; ++i) {
            INFO("pavement " << row.sides << " sides, " << row.tiles << " tiles, pattern "
                             << row.number << " at point " << i);
            CHECK(PatternValue(p, kPoints[i], 1) == FromColour(row.values[i]));
        }
    }
}

TEST_CASE("pavement: numbers outside the tables give 0, not a read past them",
          "[pattern][pavement]") {
    Pattern p;
    p.kind = Pattern::Kind::Pavement;
    p.pavementSides = 6;
    p.pavementTiles = 6;
    CHECK(PatternValue(p, kPoints[1], 1) == 0.0);
    p.pavementTiles = 5;
    p.pavementNumber = 23;
    CHECK(PatternValue(p, kPoints[1], 1) == 0.0);
    p.pavementNumber = 0;
    CHECK(PatternValue(p, kPoints[1], 1) == 0.0);
}
