#include "renderer/function/internal_functions.h"

#include <iterator>

#include "renderer/function/internal/families.h"

namespace nsc::function {

namespace {

using namespace internal;

// Every internal function POV-Ray 3.7 has, by number (functions.inc's), one entry per number:
// the index is the number. The parameter count is POV-Ray's: x, y, z and the extra parameters
// functions.inc documents.
constexpr InternalFunction kInternalFunctions[] = {
    {0, "f_algbr_cyl1", 8, AlgebraicCylinder1},
    {1, "f_algbr_cyl2", 8, AlgebraicCylinder2},
    {2, "f_algbr_cyl3", 8, AlgebraicCylinder3},
    {3, "f_algbr_cyl4", 8, AlgebraicCylinder4},
    {4, "f_bicorn", 5, Bicorn},
    {5, "f_bifolia", 5, Bifolia},
    {6, "f_blob", 8, Blob},
    {7, "f_blob2", 7, Blob2},
    {8, "f_boy_surface", 5, BoySurface},
    {9, "f_comma", 4, Comma},
    {10, "f_cross_ellipsoids", 7, CrossEllipsoids},
    {11, "f_crossed_trough", 4, CrossedTrough},
    {12, "f_cubic_saddle", 4, CubicSaddle},
    {13, "f_cushion", 4, Cushion},
    {14, "f_devils_curve", 4, DevilsCurve},
    {15, "f_devils_curve_2d", 9, DevilsCurve2d},
    {16, "f_dupin_cyclid", 9, DupinCyclid},
    {17, "f_ellipsoid", 6, Ellipsoid},
    {18, "f_enneper", 4, Enneper},
    {19, "f_flange_cover", 7, FlangeCover},
    {20, "f_folium_surface", 6, FoliumSurface},
    {21, "f_folium_surface_2d", 9, FoliumSurface2d},
    {22, "f_glob", 4, Glob},
    {23, "f_heart", 4, Heart},
    {24, "f_helical_torus", 13, HelicalTorus},
    {25, "f_helix1", 10, Helix1},
    {26, "f_helix2", 10, Helix2},
    {27, "f_hex_x", 4, HexX},
    {28, "f_hex_y", 4, HexY},
    {29, "f_hetero_mf", 9, HeteroMultifractal},
    {30, "f_hunt_surface", 4, HuntSurface},
    {31, "f_hyperbolic_torus", 6, HyperbolicTorus},
    {32, "f_isect_ellipsoids", 7, IsectEllipsoids},
    {33, "f_kampyle_of_eudoxus", 6, KampyleOfEudoxus},
    {34, "f_kampyle_of_eudoxus_2d", 9, KampyleOfEudoxus2d},
    {35, "f_klein_bottle", 4, KleinBottle},
    {36, "f_kummer_surface_v1", 4, KummerSurfaceV1},
    {37, "f_kummer_surface_v2", 7, KummerSurfaceV2},
    {38, "f_lemniscate_of_gerono", 4, LemniscateOfGerono},
    {39, "f_lemniscate_of_gerono_2d", 9, LemniscateOfGerono2d},
    {40, "f_mesh1", 8, Mesh1},
    {41, "f_mitre", 4, Mitre},
    {42, "f_nodal_cubic", 4, NodalCubic},
    {43, "f_odd", 4, Odd},
    {44, "f_ovals_of_cassini", 7, OvalsOfCassini},
    {45, "f_paraboloid", 4, Paraboloid},
    {46, "f_parabolic_torus", 6, ParabolicTorus},
    {47, "f_ph", 3, Phi},
    {48, "f_pillow", 4, Pillow},
    {49, "f_piriform", 4, Piriform},
    {50, "f_piriform_2d", 10, Piriform2d},
    {51, "f_poly4", 8, Poly4},
    {52, "f_polytubes", 9, Polytubes},
    {53, "f_quantum", 4, Quantum},
    {54, "f_quartic_paraboloid", 4, QuarticParaboloid},
    {55, "f_quartic_saddle", 4, QuarticSaddle},
    {56, "f_quartic_cylinder", 6, QuarticCylinder},
    {57, "f_r", 3, Radius},
    {58, "f_ridge", 9, Ridge},
    {59, "f_ridged_mf", 9, RidgedMultifractal, true},
    {60, "f_rounded_box", 7, RoundedBox},
    {61, "f_sphere", 4, Sphere},
    {62, "f_spikes", 8, Spikes},
    {63, "f_spikes_2d", 7, Spikes2d},
    {64, "f_spiral", 9, Spiral},
    {65, "f_steiners_roman", 4, SteinersRoman},
    {66, "f_strophoid", 7, Strophoid},
    {67, "f_strophoid_2d", 10, Strophoid2d},
    {68, "f_superellipsoid", 5, Superellipsoid},
    {69, "f_th", 3, Theta},
    {70, "f_torus", 5, Torus},
    {71, "f_torus2", 6, Torus2},
    {72, "f_torus_gumdrop", 4, TorusGumdrop},
    {73, "f_umbrella", 4, Umbrella},
    {74, "f_witch_of_agnesi", 5, WitchOfAgnesi},
    {75, "f_witch_of_agnesi_2d", 9, WitchOfAgnesi2d},
    {76, "f_noise3d", 3, Noise3d},
    // functions.inc binds no name to 77: it is POV-Ray's evaluator of pattern functions
    // (internal/pattern.cpp).
    {77, "internal(77)", 3, BarePattern},
    {78, "f_noise_generator", 4, NoiseWithGenerator},
};

constexpr int kCount = static_cast<int>(std::size(kInternalFunctions));

constexpr bool IndexedByNumber() {
    for (int i = 0; i < kCount; ++i)
        if (kInternalFunctions[i].number != i) return false;
    return true;
}
static_assert(IndexedByNumber(), "kInternalFunctions[N] must be internal(N)");
static_assert(kCount == 79, "POV-Ray 3.7 has internal(0) to internal(78)");

const InternalFunction* Entry(int number) {
    if (number < 0 || number >= kCount) return nullptr;
    return &kInternalFunctions[number];
}

}  // namespace

const InternalFunction* FindInternalFunction(int number) {
    return Entry(number);
}

}  // namespace nsc::function
