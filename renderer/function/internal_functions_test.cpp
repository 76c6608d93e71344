// POV-Ray's internal functions (internal_functions.h) against POV-Ray 3.7 itself.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <vector>

#include "renderer/function/internal_functions.h"
#include "renderer/function/vm.h"

using namespace nsc::function;

namespace {

struct Measured {
    int number;
    std::vector<double> args;  // x, y, z, then the extra parameters
    double value;              // POV-Ray 3.7.0.10's
    int generator = 2;         // global_settings { noise_generator N } (f_noise3d reads it)
};

// The values POV-Ray 3.7.0.10 gives, measured by
//   python3 renderer/function/measure_internal_functions.py --write
// which evaluates every row in a scene like
//   #include "functions.inc"
//   #debug concat(str(f_torus(0.3, 0.2, -0.5, 1, 0.25), 0, 16), "\n")
// run as `povray +Imeasure.pov -D +W8 +H8` (the #debug text is on stderr). Each function has
// at least two points, and more where a special case triggers: the SOR switch and angle of the
// plane curves, the clamps, the moved points on the y axis, each cross-section type, the
// folded cells, NaN products (which the clamp turns into its upper limit). The noise functions
// are measured at fractional, negative, far (1e5, 3e9), lattice and just-below-lattice points,
// f_noise3d under each noise_generator (a row's last number), the others with every reading of
// their "noise" parameter (int(n) & 3) and varied octaves (fractional, one, less than one),
// offsets, H, lacunarity and powers; f_ridged_mf each time as a function called for the first
// time (see the program test below for the calls after).
// clang-format off
const Measured kMeasured[] = {
    {0, {0.3, 0.4, -0.2, 1, 10, 0, 0, 0}, 9.7000000000000028e-2},  // f_algbr_cyl1
    {0, {-0.7, 0.4, -0.2, 2, 10, 0, 0, 0}, 2.6000000000000023e-2},  // f_algbr_cyl1
    {0, {0.3, 0.4, -0.2, 1, 10, 1, 0.1, 0}, 1.0979984591670362e-1},  // f_algbr_cyl1
    {0, {0.3, 0.4, -0.2, 1, 10, 1, 0.6, 30}, -4.6958335545800729e-2},  // f_algbr_cyl1
    {0, {3, 0.4, -0.2, 5, 2, 0, 0, 0}, 2.0000000000000000e0},  // f_algbr_cyl1
    {0, {1e200, 0, 1, 0, 3, 0, 0, 0}, -3.0000000000000000e0},  // f_algbr_cyl1
    {1, {0.3, 0.4, -0.2, 1, 10, 0, 0, 0}, 3.4200000000000008e-2},  // f_algbr_cyl2
    {1, {0.3, -0.4, 0.5, 1, 10, 1, 0.2, -45}, -7.4044117165131169e-1},  // f_algbr_cyl2
    {1, {2.3, -0.4, 0.5, 1, 3, 0, 0, 0}, -3.0000000000000000e0},  // f_algbr_cyl2
    {1, {1e200, 0, 1, 0, 3, 0, 0, 0}, 3.0000000000000000e0},  // f_algbr_cyl2
    {2, {0.3, 0.4, -0.2, 1, 10, 0, 0, 0}, -6.2500000000000027e-2},  // f_algbr_cyl3
    {2, {0.3, -0.4, 0.5, 1.5, 10, 1, 0.2, 60}, -3.0796319156070417e-2},  // f_algbr_cyl3
    {3, {0.3, 0.4, -0.2, 1, 10, 0, 0, 0}, -1.0650000000000002e-1},  // f_algbr_cyl4
    {3, {0.3, -0.4, 0.5, 1.5, 10, 2, -0.3, 0}, -1.7254286589278405e-2},  // f_algbr_cyl4
    {3, {0.3, -0.4, 0.5, 1.5, 10, -1, -0.3, 20}, -2.7750000000000026e-2},  // f_algbr_cyl4
    {4, {0.3, 0.4, -0.2, 1, 1}, 1.3430000000000002e-1},  // f_bicorn
    {4, {0.5, -0.6, 0.7, 3, 0.8}, -2.3268000000000004e0},  // f_bicorn
    {4, {2.5, -1.6, 0.7, 3, 0.8}, -1.0000000000000000e1},  // f_bicorn
    {5, {0.3, 0.4, -0.2, 1, 3}, 7.1900000000000004e-2},  // f_bifolia
    {5, {0.5, 0.6, 0.7, 2, 2.5}, -1.9999999999999929e-1},  // f_bifolia
    {6, {0.3, 0.4, -0.2, 1, 1, 1, 1, 1}, -6.0319999999999991e-1},  // f_blob
    {6, {0.1, 0.2, 0.1, 0.8, 1.5, 1.2, 0.7, 0.9}, -1.0341776919999999e0},  // f_blob
    {6, {3, 0.2, 0.1, 0.8, 1.5, 1.2, 0.7, 0.9}, 0},  // f_blob
    {7, {0.3, 0.4, -0.2, 1, 1, 1, 0}, -1.2498396366446207e0},  // f_blob2
    {7, {0.5, -0.1, 0.2, 0.7, 2, 1.5, 1}, -1.0761227712579480e0},  // f_blob2
    {8, {0.3, 0.4, -0.2, 1, 1}, -1.0000000000000000e1},  // f_boy_surface
    {8, {0.2, -0.1, 0.5, 0.5, 2}, -2.2468897187196273e-2},  // f_boy_surface
    {8, {1.2, -1.1, 1.5, 0.5, 2}, -1.0000000000000000e1},  // f_boy_surface
    {9, {0.3, 0.4, -0.2, 1}, -1.0102051443364346e-2},  // f_comma
    {9, {0, 0.1, 0, 1}, 9.8038936689283087e-3},  // f_comma
    {9, {-0.2, 0.1, 0.3, 0.8}, 1.2748459580402831e-1},  // f_comma
    {10, {0.3, 0.4, -0.2, 0.5, 1, 1, 0.5}, -3.4789370408791584e-1},  // f_cross_ellipsoids
    {10, {0.1, -0.6, 0.2, 2, 1.5, 1.2, 0}, -6.0189128287926650e-1},  // f_cross_ellipsoids
    {11, {0.3, 0.4, -0.2, 1}, -3.9640000000000000e-1},  // f_crossed_trough
    {11, {1.3, -0.4, 2.2, 3}, 1.0000000000000000e1},  // f_crossed_trough
    {11, {3.3, -0.4, 2.2, 3}, 1.0000000000000000e1},  // f_crossed_trough
    {11, {1e200, 0, 1, 0}, 1.0000000000000000e1},  // f_crossed_trough
    {12, {0.3, 0.4, -0.2, 1}, -1.6299999999999997e-1},  // f_cubic_saddle
    {12, {1.3, -0.7, 0.2, 2}, -4.6800000000000006e0},  // f_cubic_saddle
    {13, {0.3, 0.4, -0.2, 1}, 2.3099999999999952e-2},  // f_cushion
    {13, {0.6, -0.5, 0.9, 2}, -8.2200000000000166e-2},  // f_cushion
    {14, {0.3, 0.4, -0.2, 1}, 1.1000000000000003e-3},  // f_devils_curve
    {14, {0.6, -0.5, 0.9, 2}, -2.4786000000000006e0},  // f_devils_curve
    {15, {0.3, 0.4, -0.2, 1, 0.6, 0.5, 0, 0, 0}, 9.9000000000000039e-3},  // f_devils_curve_2d
    {15, {0.3, 0.4, -0.2, 1, 0.6, 0.5, 1, 0.2, 0}, -5.7844410203711867e-3},  // f_devils_curve_2d
    {15, {0.3, 0.4, -0.2, 2, 0.6, 0.5, 1, 0.2, 15}, -2.2594467199711139e-2},  // f_devils_curve_2d
    {16, {0.3, 0.4, -0.2, 1, 4.9, 1.2, 0.3, 0.4, 0.5}, -1.0000000000000000e1},  // f_dupin_cyclid
    {16, {0.5, -0.4, 0.2, 0.01, 2, 0.5, 0.1, 0.2, 1.5}, -2.3381156250000004e-1},  // f_dupin_cyclid
    {17, {0.3, 0.4, -0.2, 1, 2, 3}, 1.0440306508910551e0},  // f_ellipsoid
    {17, {-1.3, 0.4, 2.2, 0.5, 0.25, 1}, 2.2961925006410069e0},  // f_ellipsoid
    {18, {0.3, 0.7, -0.1, 1}, 4.9331850754458184e-1},  // f_enneper
    {18, {0.3, 0.7, 0.5, 1}, 1.4545816186556919e-1},  // f_enneper
    {18, {0.3, -0.2, -0.6, 0.5}, 4.0158101851851820e-4},  // f_enneper
    {19, {0.3, 0.4, -0.2, 0.03, 1, 1, 0.5}, -2.2109013895275789e0},  // f_flange_cover
    {19, {0.6, -0.2, 0.1, 0.5, 2, 1.3, 0}, -2.2849944516724761e0},  // f_flange_cover
    {20, {0.3, 0.4, -0.2, 1, 1, 1}, 2.0000000000000000e-1},  // f_folium_surface
    {20, {-0.5, 0.4, 0.6, 2, 0.5, 1.5}, 2.5499999999999998e0},  // f_folium_surface
    {21, {0.3, 0.4, -0.2, 1, 1, 1, 0, 0, 0}, -1.9600000000000000e-1},  // f_folium_surface_2d
    {21, {-0.5, 0.4, 0.6, 2, 0.5, 1.5, 1, 0.3, 0}, -1.3999611024134972e0},  // f_folium_surface_2d
    {21, {-0.5, 0.4, 0.6, 2, 0.5, 1.5, 1, 0.3, -75}, -1.4991143548304899e0},  // f_folium_surface_2d
    {22, {0.3, 0.4, -0.2, 1}, -1.9473500000000004e-1},  // f_glob
    {22, {-0.8, 0.1, 0.2, 3}, -2.7120000000000037e-2},  // f_glob
    {23, {0.3, 0.4, -0.2, 1}, 2.3697599999999999e-1},  // f_heart
    {23, {-0.5, 0.3, 0.7, 2}, 7.7865999999999991e-2},  // f_heart
    {24, {0.3, 0.4, -0.2, 1, 16, 0.18, 1, 0, 0.3, 1, 0.1, 0.1, 0}, -5.0412050591584840e-1},  // f_helical_torus
    {24, {0, 0.4, 0, 1, 16, 0.18, 1, 0, 0.3, 1, 0.1, 0.1, 0}, 3.7768193292158547e-1},  // f_helical_torus
    {24, {-0.9, 0.2, 0.5, 1.1, 8, 1, 0.5, 0.2, 0.25, 2, 3, 0.2, 0.7}, 1.5809154931299556e-1},  // f_helical_torus
    {24, {-0.9, -0.2, -0.5, 1.1, -8, 1, 0.5, 0.2, 0.25, 2, 3, 0.2, 0.7}, -2.2948804898082074e-1},  // f_helical_torus
    {25, {0.3, 0.4, -0.2, 2, 1, 0.1, 0.4, 1, 1, 0}, 6.6055512754639896e-1},  // f_helix1
    {25, {0, 0.4, 0, 2, 1, 0.1, 0.4, 1, 1, 0}, 3.0000000000000004e-1},  // f_helix1
    {25, {0.5, -0.3, 0.2, 3, 2, 0.1, 0.5, 1.5, 0, 0}, 1.7590130943632090e-1},  // f_helix1
    {25, {0.5, -0.3, 0.2, 3, 2, 0.1, 0.5, 1.5, 0.5, 45}, 1.3852832213696109e-1},  // f_helix1
    {25, {-0.5, 0.7, -0.2, 1, 0.5, 0.2, 0.3, 0.8, 2, 0}, 6.3851648071345046e-1},  // f_helix1
    {26, {0.3, 0.4, -0.2, 0, 2, 0.3, 0.5, 0, 1, 0}, 2.6076662291523292e-1},  // f_helix2
    {26, {0.3, 0.4, -0.2, 0, 2, 0.3, 0.5, 0, 0, 0}, 1.3445920537575495e-1},  // f_helix2
    {26, {-0.6, 1.4, 0.7, 0, 3, 0.3, 0.5, 0, 0.5, 30}, 7.0150030865948860e-1},  // f_helix2
    {27, {0.3, 0.4, -0.2, 0}, 4.9641016151377535e-1},  // f_hex_x
    {27, {1.1, 2, 0, 0}, 5.5000000000000000e-1},  // f_hex_x
    {27, {-2.5, -4.1, 0.3, 0}, 3.9544826719043362e-1},  // f_hex_x
    {27, {0.8, 0.1, 0, 0}, 8.0000000000000000e-1},  // f_hex_x
    {27, {0.1, 1.4, 0, 0}, 7.6602540378443855e-1},  // f_hex_x
    {28, {0.3, 0.4, -0.2, 0}, 5.9807621135331610e-2},  // f_hex_y
    {28, {1.1, 2, 0, 0}, 4.7372055837117424e-2},  // f_hex_y
    {28, {-2.5, -4.1, 0.3, 0}, 1.1506350946109698e-1},  // f_hex_y
    {28, {0.8, 0.1, 0, 0}, 1.0000000000000009e-1},  // f_hex_y
    {28, {0.1, 1.4, 0, 0}, 1.0000000000000009e-1},  // f_hex_y
    {29, {0.3, 0.4, 0.5, 0.5, 2, 6, 1, 1, 2}, 4.9916456552477637e0},  // f_hetero_mf
    {29, {0.3, 0.4, 0.5, 0.5, 2, 6, 1, 0, 2}, 3.0533484451576447e0},  // f_hetero_mf
    {29, {0.3, 0.4, 0.5, 0.5, 2, 6, 0.3, 2, 2}, 3.0140645608351129e-1},  // f_hetero_mf
    {29, {0.3, 0.4, 0.5, 0.8, 2.5, 4.5, 1, 1, 1}, 2.0534634360313975e0},  // f_hetero_mf
    {29, {-1.7, 2.25, -3.1, 0.5, 2, 6, 1, 3.7, 3}, 1.3147944296944170e15},  // f_hetero_mf
    {29, {-1.7, 2.25, -3.1, -0.3, 1.7, 3.25, 0.5, 1, 2}, 3.0155606325089623e0},  // f_hetero_mf
    {29, {1234.5, -987.25, 4096.75, 0.25, 2.1, 5, 0.8, 1, 2}, 1.9886002874293121e0},  // f_hetero_mf
    {29, {-99999.7, 200000.125, 7.5, 0.5, 0.5, 3, 1, 1, -1}, 1.0119465795568814e1},  // f_hetero_mf
    {29, {0.3, 0.4, 0.5, 0.5, 2, 1, 1, 1, 2}, 9.5174253386677368e-1},  // f_hetero_mf
    {29, {0.3, 0.4, 0.5, 0.5, 2, 0.5, 1, 1, 2}, 1.3657413749759504e0},  // f_hetero_mf
    {29, {0.3, 0.4, 0.5, 0.5, 2, 4, 1.3, 5, 2}, 2.7680772582137640e15},  // f_hetero_mf
    {29, {0.3, 0.4, 0.5, 0.5, 2, 6, 0.3, 3000000, 2}, 2.5174253386677363e-1},  // f_hetero_mf
    {29, {-1.7, 2.25, -3.1, 0.5, 2, 5, 0.2, 2000001, 3}, 4.8266282831212086e-1},  // f_hetero_mf
    {29, {-1.7, 2.25, -3.1, 0.5, 2, 5, -0.4, 2000000, 3}, -1.1733717168787916e-1},  // f_hetero_mf
    {29, {0.3, 0.4, 0.5, 0.5, 2, 6, 1, 1e10, 0}, 2.9743810881058854e0},  // f_hetero_mf
    {30, {0.3, 0.4, -0.2, 0.01}, 1.0000000000000000e1},  // f_hunt_surface
    {30, {2, -1.5, 1.2, 0.05}, 1.0000000000000000e1},  // f_hunt_surface
    {30, {0.3, 0.4, -0.2, 1}, 1.0000000000000000e1},  // f_hunt_surface
    {31, {0.3, 0.4, -0.2, 1, 0.6, 0.4}, -9.6099999999999994e-2},  // f_hyperbolic_torus
    {31, {-0.8, 0.2, 0.5, 2, 1, 0.3}, -4.7119999999999935e-1},  // f_hyperbolic_torus
    {32, {0.3, 0.4, -0.2, 0.5, 1, 1, 0.5}, -2.9851621875937706e-1},  // f_isect_ellipsoids
    {32, {0.1, -0.6, 0.2, 2, 1.5, 1.2, 0}, -3.5605201715285428e-1},  // f_isect_ellipsoids
    {33, {0.3, 0.4, -0.2, 1, 0.5, 1}, -2.1440000000000001e-1},  // f_kampyle_of_eudoxus
    {33, {1.3, -0.4, 0.7, 2, 0.2, 1.5}, 1.0000000000000000e1},  // f_kampyle_of_eudoxus
    {34, {0.3, 0.4, -0.2, 1, 0.5, 1, 0, 0, 0}, -1.9690000000000001e-1},  // f_kampyle_of_eudoxus_2d
    {34, {1.3, -0.4, 0.7, 2, 0.2, 1.5, 1, 0.1, 0}, 1.0000000000000000e1},  // f_kampyle_of_eudoxus_2d
    {34, {1.3, -0.4, 0.7, 2, 0.2, 1.5, 1, 0.1, 90}, -3.8902070775906634e0},  // f_kampyle_of_eudoxus_2d
    {35, {0.3, 0.4, -0.2, 1}, -1.6260090000000003e0},  // f_klein_bottle
    {35, {-0.5, 0.6, 0.7, 0.5}, -1.3185000000000009e0},  // f_klein_bottle
    {36, {0.3, 0.4, -0.2, 1}, -7.2089999999999987e-1},  // f_kummer_surface_v1
    {36, {1.2, -0.6, 0.9, 2}, 1.4541999999999997e0},  // f_kummer_surface_v1
    {37, {0.3, 0.4, -0.2, 1, -0.97, -2, 0}, 1.2948000000000000e0},  // f_kummer_surface_v2
    {37, {0.8, -0.6, 0.5, 1.5, -1, -1, 0.5}, 3.3730500000000001e0},  // f_kummer_surface_v2
    {38, {0.3, 0.4, -0.2, 1}, -1.1810000000000003e-1},  // f_lemniscate_of_gerono
    {38, {0.9, -0.1, 0.2, 3}, 3.1169999999999973e-1},  // f_lemniscate_of_gerono
    {39, {0.3, 0.4, -0.2, 1, 1, 1, 0, 0, 0}, -7.8100000000000032e-2},  // f_lemniscate_of_gerono_2d
    {39, {0.9, -0.1, 0.2, 3, 0.8, 1.4, 1, 0.3, 0}, 5.4585255282083383e-1},  // f_lemniscate_of_gerono_2d
    {39, {0.9, -0.1, 0.2, 3, 0.8, 1.4, 1, 0.3, 120}, -8.6489843617647413e-1},  // f_lemniscate_of_gerono_2d
    {40, {0.3, 0.4, -0.2, 1, 1, 1, 1, 1}, 2.7434157719628964e-1},  // f_mesh1
    {40, {-1.3, 0.1, 2.7, 0.5, 0.7, 2, 0.3, 1.5}, 3.5150294957532617e-1},  // f_mesh1
    {40, {2.3, -0.1, -3.7, 0.5, 0.7, 2, 0.3, 1.5}, 4.2077147263805141e-1},  // f_mesh1
    {41, {0.3, 0.4, -0.2, 1}, 2.3599999999999994e-2},  // f_mitre
    {41, {-0.2, 0.6, 0.5, 2}, 7.2799999999999949e-2},  // f_mitre
    {42, {0.3, 0.4, -0.2, 1}, -5.3600000000000012e-1},  // f_nodal_cubic
    {42, {0.1, 1.5, 1.2, 0.5}, 2.8484999999999996e0},  // f_nodal_cubic
    {43, {0.3, 0.4, -0.2, 1}, 2.3099999999999952e-2},  // f_odd
    {43, {0.6, -0.5, 0.9, 2}, -8.2200000000000166e-2},  // f_odd
    {44, {0.3, 0.4, -0.2, 1, 0.5, 0.2, 3}, -1.5410000000000001e-1},  // f_ovals_of_cassini
    {44, {-0.7, 0.1, 0.6, 2, 0.8, 0.5, 4}, 3.5200000000000031e-1},  // f_ovals_of_cassini
    {45, {0.3, 0.4, -0.2, 1}, 2.7000000000000002e-1},  // f_paraboloid
    {45, {-1.3, 0.4, 0.5, 2}, -3.0800000000000001e0},  // f_paraboloid
    {46, {0.3, 0.4, -0.2, 1, 0.6, 0.3}, -1.8810000000000004e-1},  // f_parabolic_torus
    {46, {-0.8, 0.2, 0.5, 2, 1, 0.3}, -1.4885999999999999e0},  // f_parabolic_torus
    {47, {0.3, 0.4, -0.2}, 7.3358132364008304e-1},  // f_ph
    {47, {-0.3, -0.8, 0.1}, 2.7651577814414310e0},  // f_ph
    {48, {0.3, 0.4, -0.2, 1}, -2.5470000000000002e-1},  // f_pillow
    {48, {0.9, -0.8, 0.7, 2}, -1.2683999999999997e0},  // f_pillow
    {49, {0.3, 0.4, -0.2, 1}, 1.8110000000000004e-1},  // f_piriform
    {49, {0.7, -0.1, 0.2, 4}, -2.1159999999999988e-1},  // f_piriform
    {49, {3.7, -0.1, 0.2, 4}, 1.0000000000000000e1},  // f_piriform
    {50, {0.3, 0.4, -0.2, 1, 1, -1, 1, 0, 0, 0}, -1.4110000000000003e-1},  // f_piriform_2d
    {50, {0.7, -0.1, 0.2, 4, 1.2, -0.5, 0.8, 1, 0.1, 0}, 5.2178834269153356e-1},  // f_piriform_2d
    {50, {0.7, -0.1, 0.2, 4, 1.2, -0.5, 0.8, 1, 0.1, -30}, -3.4804096295944333e-1},  // f_piriform_2d
    {51, {0.3, 0.4, -0.2, 0.5, 0.2, -0.3, 0.1, 0.05}, -1.7912487245360098e-1},  // f_poly4
    {51, {0.3, 2, -0.2, 0.5, 0.2, -3, 0.1, 0.05}, 5.3605551275463990e0},  // f_poly4
    {52, {0.3, 0.4, -0.2, 3, 0.5, 0.2, -0.3, 0.1, 0.05}, 1.8136302945023959e-1},  // f_polytubes
    {52, {-0.7, 1.1, 0.4, 5.7, 0.8, 0.1, 0.2, -0.1, 0.02}, 7.7360040413136497e-1},  // f_polytubes
    {52, {-0.7, 1.1, 0.4, 0, 0.8, 0.1, 0.2, -0.1, 0.02}, 1.0000000000000000e4},  // f_polytubes
    {52, {1, 0, 1, 3e9, 0, 0, 0, 0, 0}, 1.0000000000000000e4},  // f_polytubes
    {53, {0.3, 0.4, -0.2, 0}, 1.1718295226386315e0},  // f_quantum
    {53, {0, 0.9, 0, 0}, -6.4726558762033548e-2},  // f_quantum
    {53, {1.5, -0.6, 2, 0}, -3.8786433213685214e-1},  // f_quantum
    {54, {0.3, 0.4, -0.2, 1}, 3.9030000000000000e-1},  // f_quartic_paraboloid
    {54, {1.1, -0.4, 0.7, 2}, -4.2084000000000010e0},  // f_quartic_paraboloid
    {55, {0.3, 0.4, -0.2, 1}, 3.9350000000000001e-1},  // f_quartic_saddle
    {55, {1.1, -0.4, 0.7, 2}, -3.2480000000000011e0},  // f_quartic_saddle
    {56, {0.3, 0.4, -0.2, 1, 0.5, 1}, 9.9199999999999982e-2},  // f_quartic_cylinder
    {56, {-0.6, 1.4, 0.3, 2, 0.7, 0.4}, -1.7511999999999994e0},  // f_quartic_cylinder
    {57, {0.3, 0.4, -0.2}, 5.3851648071345046e-1},  // f_r
    {57, {-1.5, 2.5, 0.25}, 2.9261749776799064e0},  // f_r
    {58, {0.3, 0.4, 0.5, 2, 6, 0.5, 0.5, 0.5, 2}, -7.0049053429736823e-1},  // f_ridge
    {58, {0.3, 0.4, 0.5, 2, 3.3, 0.5, 0.2, 0.7, 2}, 5.3729329558998442e-2},  // f_ridge
    {58, {-1.7, 2.25, -3.1, 2.5, 5, 0.6, 0.1, 0.3, 1}, 5.1359627828532304e-1},  // f_ridge
    {58, {-1.7, 2.25, -3.1, 1.9, 4, 0.45, 0.5, 0.5, 3}, -5.4267086814650112e-1},  // f_ridge
    {58, {1234.5, -987.25, 4096.75, 2, 6, 0.5, 0.5, 0.5, 2}, -4.0888925034821089e-1},  // f_ridge
    {58, {-99999.7, 200000.125, 7.5, 3, 2.5, 0.4, 0.6, 0.2, 1}, -3.3382080390755577e-1},  // f_ridge
    {58, {0.3, 0.4, 0.5, 2, 1, 0.5, 0.5, 0.5, 2}, -9.0348506773354718e-1},  // f_ridge
    {58, {0.3, 0.4, 0.5, 2, 0.5, 0.5, 0.5, 0.5, 2}, -8.3065262463983931e-1},  // f_ridge
    {58, {0.3, 0.4, 0.5, 2, 6, 0.5, 0.5, 0.5, -1}, -3.7644820558601126e-1},  // f_ridge
    {59, {0.3, 0.4, 0.5, 0.5, 2, 6, 1, 2, 2}, 1.9275039156625493e0},  // f_ridged_mf
    {59, {0.3, 0.4, 0.5, 0.9, 3, 6, 1, 2, 2}, 1.3619517815909188e0},  // f_ridged_mf
    {59, {0.3, 0.4, 0.5, 0.7, 2.5, 4.5, 0.8, 0.5, 1}, 4.5043930291094654e-1},  // f_ridged_mf
    {59, {-1.7, 2.25, -3.1, 0.5, 2, 6, 1, 2, 3}, 1.2739467653044276e0},  // f_ridged_mf
    {59, {-1.7, 2.25, -3.1, 1.2, 1.9, 7, 1.1, 3, 2}, 1.6360498566560984e0},  // f_ridged_mf
    {59, {1234.5, -987.25, 4096.75, 0.5, 2, 6, 1, 2, 2}, 1.3664034634731324e0},  // f_ridged_mf
    {59, {-99999.7, 200000.125, 7.5, 0.25, 2.2, 5, 0.9, 1.5, -1}, 1.0423742465034125e0},  // f_ridged_mf
    {59, {0.3, 0.4, 0.5, 0.5, 2, 1, 1, 2, 2}, 9.0581385077114671e-1},  // f_ridged_mf
    {59, {0.3, 0.4, 0.5, 0.5, 2, 6, 0.2, 0, 2}, 2.3025796584308953e-2},  // f_ridged_mf
    {60, {0.3, 0.4, -0.2, 0.1, 1, 1, 1}, -1.0000100000000001e-1},  // f_rounded_box
    {60, {1.3, -0.4, 0.2, 0.2, 1, 0.5, 0.3}, 3.1961424227066324e-1},  // f_rounded_box
    {60, {1.3, -1.4, -2.2, 0.2, 1, 0.5, 0.3}, 2.2228072879171430e0},  // f_rounded_box
    {60, {0.95, 0.95, 0.1, 0.2, 1, 1, 1}, 1.2131034355964134e-2},  // f_rounded_box
    {61, {0.3, 0.4, -0.2, 1}, -4.6148351928654945e-1},  // f_sphere
    {61, {-1.5, 2.5, 0.25, 0.5}, 2.4261749776799064e0},  // f_sphere
    {62, {0.3, 0.4, -0.2, 0.05, 1, 0.5, 1, 1}, 9.7602549422431757e-1},  // f_spikes
    {62, {-0.5, 0.2, 0.6, 0.2, 2, 1.5, 0.7, 1.3}, 1.2731400635330237e0},  // f_spikes
    {63, {0.3, 0.4, -0.2, 1, 3, 4, 2}, 6.6073106064923666e-2},  // f_spikes_2d
    {63, {-1.3, -0.4, 0.7, 0.8, 5, 2, 0.5}, -4.4464627118742506e-1},  // f_spikes_2d
    {64, {0.3, 0.4, -0.2, 0.3, 0.1, 1, 0, 0, 1}, 3.1690638475272603e-1},  // f_spiral
    {64, {0, 0.05, 0, 0.3, 0.1, 1, 0, 0, 1}, -4.9999999989999999e-2},  // f_spiral
    {64, {-0.4, 0.02, -0.3, 0.3, 0.1, 1, 0, 0, 0}, -3.0724914704870043e-2},  // f_spiral
    {64, {-0.4, 0.02, 0.3, 0.3, 0.1, 1, 0, 0, 0.5}, 3.0742816462834415e-2},  // f_spiral
    {64, {0.05, 0.02, -0.01, 0.3, 0.1, 1, 0, 0, 3}, -4.5227744249483388e-2},  // f_spiral
    {65, {0.3, 0.4, -0.2, 1}, -4.0000000000000453e-4},  // f_steiners_roman
    {65, {-0.7, 0.6, 0.5, 2}, -3.5779999999999981e-1},  // f_steiners_roman
    {66, {0.3, 0.4, -0.2, 1, 0.5, 0.2, 1}, 9.1999999999999993e-2},  // f_strophoid
    {66, {-0.7, 0.6, 0.5, 2, -0.5, -0.2, 1.5}, -3.2559999999999993e0},  // f_strophoid
    {67, {0.3, 0.4, -0.2, 1, 0.5, 0.2, 1, 0, 0, 0}, 8.7999999999999989e-2},  // f_strophoid_2d
    {67, {-0.7, 0.6, 0.5, 2, -0.5, -0.2, 1.5, 1, 0.3, 0}, 6.3243816414869762e-1},  // f_strophoid_2d
    {67, {-0.7, 0.6, 0.5, 2, -0.5, -0.2, 1.5, 1, 0.3, 200}, -5.1971896538414528e-1},  // f_strophoid_2d
    {68, {0.3, 0.4, -0.2, 0.5, 0.5}, 5.6654533999441252e-1},  // f_superellipsoid
    {68, {-0.7, 0.6, 0.5, 1.5, 0.3}, -9.5128093904831115e-2},  // f_superellipsoid
    {69, {0.3, 0.4, -0.2}, 2.1587989303424644e0},  // f_th
    {69, {-0.3, -0.8, 0.1}, -1.2490457723982544e0},  // f_th
    {70, {0.3, 0.2, -0.5, 1, 0.25}, 2.1239552444951273e-1},  // f_torus
    {70, {-1.3, 0.4, 0.5, 0.8, 0.1}, 6.1516283156393197e-1},  // f_torus
    {71, {0.3, 0.4, -0.2, 1, 1, 0.25}, -9.8675625000000000e-1},  // f_torus2
    {71, {-1.3, 0.4, 0.5, 2, 0.8, 0.1}, -4.9729999999999990e0},  // f_torus2
    {72, {0.3, 0.4, -0.2, 1}, -1.0000000000000000e1},  // f_torus_gumdrop
    {72, {-1.3, 0.4, 0.5, 0.2}, 2.2477999999999909e-1},  // f_torus_gumdrop
    {73, {0.3, 0.4, -0.2, 1}, -7.3999999999999995e-2},  // f_umbrella
    {73, {-1.3, 0.4, 0.5, 2}, -3.1800000000000002e0},  // f_umbrella
    {74, {0.3, 0.4, -0.2, 1, 0.04}, -2.8000000000000003e-2},  // f_witch_of_agnesi
    {74, {-1.3, 0.4, 0.5, 2, 0.1}, -1.4320000000000004e0},  // f_witch_of_agnesi
    {75, {0.3, 0.4, -0.2, 1, 0.5, 0.3, 0, 0, 0}, 1.6399999999999997e-1},  // f_witch_of_agnesi_2d
    {75, {-1.3, 0.4, 0.5, 2, 0.1, 0.2, 1, 0.3, 0}, -5.6343736269516249e-1},  // f_witch_of_agnesi_2d
    {75, {-1.3, 0.4, 0.5, 2, 0.1, 0.2, 1, 0.3, 45}, -1.2782529590294145e-1},  // f_witch_of_agnesi_2d
    {76, {0.3, 0.4, 0.5}, 4.7587126693338684e-1},  // f_noise3d
    {76, {-1.7, 2.25, -3.1}, 5.9008592572259699e-1},  // f_noise3d
    {76, {1234.5, -987.25, 4096.75}, 3.5913927365765175e-1},  // f_noise3d
    {76, {-99999.7, 200000.125, 7.5}, 5.2766477816127653e-1},  // f_noise3d
    {76, {2, 3, -4}, 7.4391292798942992e-1},  // f_noise3d
    {76, {-2.00000000001, 0.5, -3}, 6.1705949745138300e-1},  // f_noise3d
    {76, {3e9, -0.25, 1}, 0},  // f_noise3d
    {76, {0.3, 0.4, 0.5}, 4.1903169558950397e-1, 1},  // f_noise3d
    {76, {-1.7, 2.25, -3.1}, 6.5219144204145003e-1, 1},  // f_noise3d
    {76, {1234.5, -987.25, 4096.75}, 1.8073301971435551e-1, 1},  // f_noise3d
    {76, {-99999.7, 200000.125, 7.5}, 5.2476385005873070e-1, 1},  // f_noise3d
    {76, {2, 3, -4}, 9.6621649999999999e-1, 1},  // f_noise3d
    {76, {-2.00000000001, 0.5, -3}, 7.0725575000207828e-1, 1},  // f_noise3d
    {76, {3e9, -0.25, 1}, 0, 1},  // f_noise3d
    {76, {0.3, 0.4, 0.5}, 6.7807530508139955e-1, 3},  // f_noise3d
    {76, {-1.7, 2.25, -3.1}, 6.4133141415606039e-1, 3},  // f_noise3d
    {76, {1234.5, -987.25, 4096.75}, 6.0202351644463610e-1, 3},  // f_noise3d
    {76, {-99999.7, 200000.125, 7.5}, 5.8945929252065881e-1, 3},  // f_noise3d
    {76, {2, 3, -4}, 4.7874669269671086e-1, 3},  // f_noise3d
    {76, {-2.00000000001, 0.5, -3}, 5.7005347381588587e-1, 3},  // f_noise3d
    {76, {3e9, -0.25, 1}, 1.0000000000000000e0, 3},  // f_noise3d
    {77, {0.3, 0.4, -0.2}, 0},  // internal(77)
    {77, {-1.3, 0.4, 0.5}, 0},  // internal(77)
    {78, {0.3, 0.4, 0.5, 0}, 4.1903169558950397e-1},  // f_noise_generator
    {78, {0.3, 0.4, 0.5, 1}, 4.1903169558950397e-1},  // f_noise_generator
    {78, {0.3, 0.4, 0.5, 2}, 4.7587126693338684e-1},  // f_noise_generator
    {78, {0.3, 0.4, 0.5, 3}, 6.7807530508139955e-1},  // f_noise_generator
    {78, {0.3, 0.4, 0.5, -1}, 6.7807530508139955e-1},  // f_noise_generator
    {78, {0.3, 0.4, 0.5, -2}, 4.7587126693338684e-1},  // f_noise_generator
    {78, {0.3, 0.4, 0.5, 5}, 4.1903169558950397e-1},  // f_noise_generator
    {78, {0.3, 0.4, 0.5, 2.9}, 4.7587126693338684e-1},  // f_noise_generator
    {78, {0.3, 0.4, 0.5, 1e10}, 4.1903169558950397e-1},  // f_noise_generator
    {78, {-1.7, 2.25, -3.1, 1}, 6.5219144204145003e-1},  // f_noise_generator
    {78, {-1.7, 2.25, -3.1, 2}, 5.9008592572259699e-1},  // f_noise_generator
    {78, {-1.7, 2.25, -3.1, 3}, 6.4133141415606039e-1},  // f_noise_generator
    {78, {-99999.7, 200000.125, 7.5, 3}, 5.8945929252065881e-1},  // f_noise_generator
};
// clang-format on

// The relative difference, 0 when both are 0.
double Deviation(double got, double want) {
    if (got == want) return 0;
    return std::fabs(got - want) / std::max(std::fabs(got), std::fabs(want));
}

struct Documented {
    int number;
    const char* name;
    int extraParameters;  // as functions.inc's comments list them
};

// functions.inc's bindings and the extra parameters its comments document (POV-Ray's trap
// table has the same counts; 77 has no binding there and takes x, y, z).
const Documented kDocumented[] = {
    {0, "f_algbr_cyl1", 5},
    {1, "f_algbr_cyl2", 5},
    {2, "f_algbr_cyl3", 5},
    {3, "f_algbr_cyl4", 5},
    {4, "f_bicorn", 2},
    {5, "f_bifolia", 2},
    {6, "f_blob", 5},
    {7, "f_blob2", 4},
    {8, "f_boy_surface", 2},
    {9, "f_comma", 1},
    {10, "f_cross_ellipsoids", 4},
    {11, "f_crossed_trough", 1},
    {12, "f_cubic_saddle", 1},
    {13, "f_cushion", 1},
    {14, "f_devils_curve", 1},
    {15, "f_devils_curve_2d", 6},
    {16, "f_dupin_cyclid", 6},
    {17, "f_ellipsoid", 3},
    {18, "f_enneper", 1},
    {19, "f_flange_cover", 4},
    {20, "f_folium_surface", 3},
    {21, "f_folium_surface_2d", 6},
    {22, "f_glob", 1},
    {23, "f_heart", 1},
    {24, "f_helical_torus", 10},
    {25, "f_helix1", 7},
    {26, "f_helix2", 7},
    {27, "f_hex_x", 1},
    {28, "f_hex_y", 1},
    {29, "f_hetero_mf", 6},
    {30, "f_hunt_surface", 1},
    {31, "f_hyperbolic_torus", 3},
    {32, "f_isect_ellipsoids", 4},
    {33, "f_kampyle_of_eudoxus", 3},
    {34, "f_kampyle_of_eudoxus_2d", 6},
    {35, "f_klein_bottle", 1},
    {36, "f_kummer_surface_v1", 1},
    {37, "f_kummer_surface_v2", 4},
    {38, "f_lemniscate_of_gerono", 1},
    {39, "f_lemniscate_of_gerono_2d", 6},
    {40, "f_mesh1", 5},
    {41, "f_mitre", 1},
    {42, "f_nodal_cubic", 1},
    {43, "f_odd", 1},
    {44, "f_ovals_of_cassini", 4},
    {45, "f_paraboloid", 1},
    {46, "f_parabolic_torus", 3},
    {47, "f_ph", 0},
    {48, "f_pillow", 1},
    {49, "f_piriform", 1},
    {50, "f_piriform_2d", 7},
    {51, "f_poly4", 5},
    {52, "f_polytubes", 6},
    {53, "f_quantum", 1},
    {54, "f_quartic_paraboloid", 1},
    {55, "f_quartic_saddle", 1},
    {56, "f_quartic_cylinder", 3},
    {57, "f_r", 0},
    {58, "f_ridge", 6},
    {59, "f_ridged_mf", 6},
    {60, "f_rounded_box", 4},
    {61, "f_sphere", 1},
    {62, "f_spikes", 5},
    {63, "f_spikes_2d", 4},
    {64, "f_spiral", 6},
    {65, "f_steiners_roman", 1},
    {66, "f_strophoid", 4},
    {67, "f_strophoid_2d", 7},
    {68, "f_superellipsoid", 2},
    {69, "f_th", 0},
    {70, "f_torus", 2},
    {71, "f_torus2", 3},
    {72, "f_torus_gumdrop", 1},
    {73, "f_umbrella", 1},
    {74, "f_witch_of_agnesi", 2},
    {75, "f_witch_of_agnesi_2d", 6},
    {76, "f_noise3d", 0},
    {77, "internal(77)", 0},
    {78, "f_noise_generator", 1},
};

}  // namespace

TEST_CASE("Internal functions give POV-Ray's values", "[function]") {
    double worst = 0;
    for (const Measured& m : kMeasured) {
        Context context;
        context.noiseGenerator = m.generator;
        const InternalFunction* f = FindInternalFunction(m.number);
        INFO("internal(" << m.number << ")");
        REQUIRE(f != nullptr);
        INFO(f->name);
        REQUIRE(static_cast<int>(m.args.size()) == f->parameterCount);
        const double got = f->evaluate(m.args.data(), context);
        const double deviation = Deviation(got, m.value);
        INFO("nsc " << got << ", POV-Ray " << m.value);
        CHECK(deviation <= 1e-9);
        worst = std::max(worst, deviation);
    }
    WARN("largest relative deviation from POV-Ray: " << worst);
}

TEST_CASE("Every implemented internal function is measured at two points or more", "[function]") {
    for (int n = 0; n <= 78; ++n) {
        if (!FindInternalFunction(n)) continue;
        const auto rows = std::count_if(std::begin(kMeasured), std::end(kMeasured),
                                        [n](const Measured& m) { return m.number == n; });
        INFO("internal(" << n << ")");
        CHECK(rows >= 2);
    }
}

TEST_CASE("Every internal number is implemented", "[function]") {
    for (int n = 0; n <= 78; ++n) {
        INFO("internal(" << n << ")");
        const InternalFunction* f = FindInternalFunction(n);
        REQUIRE(f != nullptr);
        CHECK(f->number == n);
        CHECK(f->evaluate != nullptr);
        // Only f_ridged_mf keeps something from its first call.
        CHECK(f->remembersFirstCall == (n == 59));
    }
    for (int n : {-1, 79, 1000}) {
        CHECK(FindInternalFunction(n) == nullptr);
    }
}

TEST_CASE("Internal functions have functions.inc's names and parameter counts", "[function]") {
    REQUIRE(std::size(kDocumented) == 79);
    for (const Documented& d : kDocumented) {
        INFO(d.name);
        const InternalFunction* f = FindInternalFunction(d.number);
        REQUIRE(f != nullptr);
        CHECK(std::strcmp(f->name, d.name) == 0);
        CHECK(f->parameterCount == 3 + d.extraParameters);
    }
}

TEST_CASE("A program's Internal instruction runs the table's evaluator", "[function]") {
    // f_torus(x, y, z, 1, 0.25) as a compiled program would call it.
    nsc::scene::FunctionProgram program;
    program.name = "torus";
    program.parameterCount = 5;
    using Op = nsc::scene::FunctionProgram::Op;
    for (int i = 0; i < 5; ++i) program.code.push_back({Op::Parameter, i, 0});
    program.code.push_back({Op::Internal, 70, 5});
    program.maxStack = 5;
    const double args[] = {0.3, 0.2, -0.5, 1, 0.25};
    CHECK(Deviation(Run(program, args, Context{}), 2.1239552444951276e-1) <= 1e-9);
}

namespace {

// A program `function { internal(N) }` as the compiler makes it, with its first-call memory.
nsc::scene::FunctionProgram InternalProgram(int number) {
    const InternalFunction* f = FindInternalFunction(number);
    nsc::scene::FunctionProgram program;
    program.name = f->name;
    program.parameterCount = f->parameterCount;
    using Op = nsc::scene::FunctionProgram::Op;
    for (int i = 0; i < f->parameterCount; ++i) program.code.push_back({Op::Parameter, i, 0});
    program.code.push_back({Op::Internal, number, f->parameterCount});
    program.maxStack = f->parameterCount;
    if (f->remembersFirstCall) program.firstCall = std::make_shared<nsc::scene::FirstCallMemory>();
    return program;
}

}  // namespace

TEST_CASE("f_ridged_mf keeps its first call's octave weights, as in POV-Ray", "[function]") {
    // Measured with povray 3.7.0.10: one function called twice, then a copy of another.
    //   #declare R = function { internal(59) }
    //   R(0.3, 0.4, 0.5, 0.5, 2, 6, 1, 2, 2)  1.9275039156625493  (its own weights)
    //   R(0.3, 0.4, 0.5, 0.9, 3, 6, 1, 2, 2)  2.4665517301343218  (H 0.5, lacunarity 2's)
    // (afresh the second call gives 1.3619517815909188: kMeasured). A first call with 2.5
    // octaves makes three weights; a later call with 3.5 octaves finds none for its fourth
    // octave (POV-Ray reads past its array, and finds 0 there), so it adds nothing:
    //   R(0.3, 0.4, 0.5, 0.5, 2, 2.5, 1, 2, 2)  1.6352294769925388
    //   R(0.3, 0.4, 0.5, 0.5, 2, 3.5, 1, 2, 2)  1.6352294769925388
    const nsc::scene::FunctionProgram program = InternalProgram(59);
    const double first[] = {0.3, 0.4, 0.5, 0.5, 2, 6, 1, 2, 2};
    const double second[] = {0.3, 0.4, 0.5, 0.9, 3, 6, 1, 2, 2};
    CHECK(Deviation(Run(program, first, Context{}), 1.9275039156625493) <= 1e-9);
    CHECK(Deviation(Run(program, second, Context{}), 2.4665517301343218) <= 1e-9);
    CHECK(Deviation(Run(program, first, Context{}), 1.9275039156625493) <= 1e-9);
    // A copy shares the memory, as a copied POV-Ray function shares its function's.
    const nsc::scene::FunctionProgram copy = program;
    CHECK(Deviation(Run(copy, second, Context{}), 2.4665517301343218) <= 1e-9);

    const nsc::scene::FunctionProgram fewer = InternalProgram(59);
    const double twoAndHalf[] = {0.3, 0.4, 0.5, 0.5, 2, 2.5, 1, 2, 2};
    const double threeAndHalf[] = {0.3, 0.4, 0.5, 0.5, 2, 3.5, 1, 2, 2};
    CHECK(Deviation(Run(fewer, twoAndHalf, Context{}), 1.6352294769925388) <= 1e-9);
    CHECK(Deviation(Run(fewer, threeAndHalf, Context{}), 1.6352294769925388) <= 1e-9);
}

TEST_CASE("f_noise3d reads the context's noise generator through a program", "[function]") {
    const nsc::scene::FunctionProgram program = InternalProgram(76);
    const double p[] = {0.3, 0.4, 0.5};
    const double want[] = {4.1903169558950397e-1, 4.7587126693338684e-1, 6.7807530508139955e-1};
    for (int generator = 1; generator <= 3; ++generator) {
        Context context;
        context.noiseGenerator = generator;
        CHECK(Deviation(Run(program, p, context), want[generator - 1]) <= 1e-9);
    }
}
