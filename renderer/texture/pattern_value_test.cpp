// ctest: unit.render.pattern_value. The expected values are POV-Ray 3.7's own, printed by
//   povray +Irenderer/texture/pattern_value_test_values.pov -D -F +W8 +H8
// (its #debug text on stderr, 17 decimals): `function { pattern { P } }` at four points for
// each pattern P named in the comment of its case. The description is built here by hand, as
// the parser resolves it: the transforms' inverse in patternFromPoint, a scalar turbulence as
// a vector of three equal components, marble, wood and the spirals with their default
// triangle wave, checker, brick and hexagon with their default frequency 0.
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "renderer/scene/function.h"
#include "renderer/texture/pattern.h"
#include "renderer/texture/pattern_value.h"
#include "renderer/texture/patterns/values.h"

using nsc::scene::Pattern;
using nsc::texture::PatternValue;

namespace {

using K = Pattern::Kind;
using W = Pattern::Wave;

// POV-Ray prints 17 significant decimals. All but one value agree to 1e-14 (relative); a
// ripples value under frequency 2.5 differs by 3e-14 (its ten sines sum in another order).
Approx Measured(double v) {
    return Approx(v).epsilon(1e-13).margin(1e-16);
}

// `scale s` as POV-Ray stores it: the inverse transform is the division by s.
void Scale(Pattern& p, const glm::dvec3& s) {
    glm::dmat4 m{1.0};
    m[0][0] = 1.0 / s.x;
    m[1][1] = 1.0 / s.y;
    m[2][2] = 1.0 / s.z;
    p.patternFromPoint = m * p.patternFromPoint;
}

void Turb(Pattern& p, const glm::dvec3& t) {
    p.hasTurbulence = true;
    p.turbulence = t;
}

nsc::scene::Warp MakeWarp(nsc::scene::Warp::Kind kind) {
    nsc::scene::Warp w;
    w.kind = kind;
    return w;
}

nsc::scene::Warp ScaleWarp(const glm::dvec3& s) {
    nsc::scene::Warp w;
    w.kind = nsc::scene::Warp::Kind::Transform;
    w.transform[0][0] = 1.0 / s.x;
    w.transform[1][1] = 1.0 / s.y;
    w.transform[2][2] = 1.0 / s.z;
    return w;
}

struct Case {
    const char* label;
    std::function<void(Pattern&)> setup;
    std::vector<double> expected;  // at kPoints, in order
};

const std::vector<glm::dvec3> kPoints = {
    {0.3, -1.2, 2.5}, {-2.7, 0.45, 1.3}, {5.1, 3.3, -0.8}, {0.9, 0.2, -1.7}};

const std::vector<Case> kCases = {
    {"bozo",  // bozo
     [](Pattern& p) { p.kind = K::Bozo; },
     {0.42441917127773693, 0.52284699922506062, 0.37234699673071536, 0.60683067030943694}},
    {"bozo_scale",  // bozo scale 0.8
     [](Pattern& p) {
         p.kind = K::Bozo;
         Scale(p, {0.8, 0.8, 0.8});
     },
     {0.43494958288035818, 0.48726127872361280, 0.56081408682322753, 0.52954297403685446}},
    {"bozo_turb",  // bozo turbulence 0.3 octaves 4
     [](Pattern& p) {
         p.kind = K::Bozo;
         Turb(p, {0.3, 0.3, 0.3});
         p.octaves = 4;
     },
     {0.45592111669264501, 0.42584716945093398, 0.32080665539980496, 0.59425879209559496}},
    {"bozo_ng1",  // bozo noise_generator 1
     [](Pattern& p) {
         p.kind = K::Bozo;
         p.noiseGenerator = 1;
     },
     {0.31399651267455997, 0.51492875422131490, 0.20769549016752614, 0.68637444835306238}},
    {"bozo_ng3",  // bozo noise_generator 3
     [](Pattern& p) {
         p.kind = K::Bozo;
         p.noiseGenerator = 3;
     },
     {0.32191179370143724, 0.58350418194857745, 0.29894993088902211, 0.19839857917264514}},
    {"bozo_freq",  // bozo frequency 2 phase 0.25
     [](Pattern& p) {
         p.kind = K::Bozo;
         p.frequency = 2;
         p.phase = 0.25;
     },
     {0.09882834255547390, 0.29568399845012117, 0.99469399346143073, 0.46365134061887381}},
    {"bozo_sine",  // bozo sine_wave
     [](Pattern& p) {
         p.kind = K::Bozo;
         p.wave = W::Sine;
     },
     {0.72861957852412240, 0.42847029762686101, 0.85939749005937638, 0.18902249037667124}},
    {"spotted",  // spotted
     [](Pattern& p) { p.kind = K::Spotted; },
     {0.42441917127773693, 0.52284699922506062, 0.37234699673071536, 0.60683067030943694}},
    {"spotted_ng3",  // spotted noise_generator 3 scale <0.5, 1, 2>
     [](Pattern& p) {
         p.kind = K::Spotted;
         p.noiseGenerator = 3;
         Scale(p, {0.5, 1, 2});
     },
     {0.47963725062288465, 0.65220361754827061, 0.47986513356717542, 0.46266108550866764}},
    {"bumps",  // bumps
     [](Pattern& p) { p.kind = K::Bumps; },
     {0.42441917127773693, 0.52284699922506062, 0.37234699673071536, 0.60683067030943694}},
    {"bumps_turb",  // bumps turbulence <0.2, 0.4, 0.1> lambda 2.5 omega 0.6
     [](Pattern& p) {
         p.kind = K::Bumps;
         Turb(p, {0.2, 0.4, 0.1});
         p.lambda = 2.5;
         p.omega = 0.6;
     },
     {0.45434126231799704, 0.42341543364709577, 0.32279127730295687, 0.59282938767925564}},
    {"dents",  // dents
     [](Pattern& p) { p.kind = K::Dents; },
     {0.07645131837673003, 0.14293015327860625, 0.05162303880244262, 0.22346142714237291}},
    {"dents_ng1",  // dents noise_generator 1 frequency 3
     [](Pattern& p) {
         p.kind = K::Dents;
         p.noiseGenerator = 1;
         p.frequency = 3;
     },
     {0.09287433750731633, 0.40960258307112840, 0.02687834067828018, 0.97007335889815338}},
    {"agate",  // agate
     [](Pattern& p) { p.kind = K::Agate; },
     {0.82542821109289355, 0.56778644143240475, 0.81718420315690177, 0.50517044878181094}},
    {"agate_turb",  // agate agate_turb 0.5 scale 0.8 turbulence 0.3 octaves 4
     [](Pattern& p) {
         p.kind = K::Agate;
         p.agateTurbulence = 0.5;
         Scale(p, {0.8, 0.8, 0.8});
         Turb(p, {0.3, 0.3, 0.3});
         p.octaves = 4;
     },
     {0.63170936843405356, 0.63854200694998642, 0.00560517030364369, 0.99497481660729725}},
    {"agate_ng1",  // agate noise_generator 1 omega 0.7
     [](Pattern& p) {
         p.kind = K::Agate;
         p.noiseGenerator = 1;
         p.omega = 0.7;
     },
     {0.11751406489529015, 0.09636256051487173, 0.90058763251171314, 0.44494424405300487}},
    {"agate_ng3",  // agate noise_generator 3 turbulence <0.5, 0.1, 0.2>
     [](Pattern& p) {
         p.kind = K::Agate;
         p.noiseGenerator = 3;
         Turb(p, {0.5, 0.1, 0.2});
     },
     {0.83037534804572111, 0.08635951217497163, 0.43515322891997515, 0.02801093912166811}},
    {"granite",  // granite
     [](Pattern& p) { p.kind = K::Granite; },
     {0.37815260442444321, 0.20255327505381118, 0.29149207686241074, 0.13615453199757516}},
    {"granite_ng1",  // granite noise_generator 1
     [](Pattern& p) {
         p.kind = K::Granite;
         p.noiseGenerator = 1;
     },
     {0.40481228042740014, 0.20575686553396072, 0.24349688444718939, 0.16816381917730128}},
    {"granite_ng3",  // granite noise_generator 3 scale 0.5
     [](Pattern& p) {
         p.kind = K::Granite;
         p.noiseGenerator = 3;
         Scale(p, {0.5, 0.5, 0.5});
     },
     {0.35323909888600147, 0.46389868661306410, 0.63396413154571285, 0.43350660696298210}},
    {"granite_turb",  // granite turbulence 0.2
     [](Pattern& p) {
         p.kind = K::Granite;
         Turb(p, {0.2, 0.2, 0.2});
     },
     {0.07815849919861269, 0.52600440961471984, 0.25155198933918604, 0.34581411350367353}},
    {"wrinkles",  // wrinkles
     [](Pattern& p) { p.kind = K::Wrinkles; },
     {0.52055699251175158, 0.41954033294507742, 0.50295213432720864, 0.54590522247949647}},
    {"wrinkles_ng1",  // wrinkles noise_generator 1
     [](Pattern& p) {
         p.kind = K::Wrinkles;
         p.noiseGenerator = 1;
     },
     {0.49457731947002115, 0.38620371517385188, 0.47134284997287423, 0.51518543221706159}},
    {"wrinkles_ng3",  // wrinkles noise_generator 3 cubic_wave
     [](Pattern& p) {
         p.kind = K::Wrinkles;
         p.noiseGenerator = 3;
         p.wave = W::Cubic;
     },
     {0.17587508747741609, 0.48562809368399462, 0.24882187596166502, 0.21994576731588023}},
    {"marble",  // marble
     [](Pattern& p) {
         p.kind = K::Marble;
         p.wave = W::Triangle;
     },
     {0.59999999999999998, 0.60003999999999991, 0.19989999999999863, 0.19999999999999996}},
    {"marble_turb",  // marble turbulence 0.5
     [](Pattern& p) {
         p.kind = K::Marble;
         p.wave = W::Triangle;
         Turb(p, {0.5, 0.5, 0.5});
     },
     {0.36585359966765019, 0.57185436227060205, 0.80821239070499917, 0.87549619268280354}},
    {"marble_ramp",  // marble ramp_wave turbulence <0.7, 0.1, 0.1> lambda 2.1 omega 0.45 scale 2
     [](Pattern& p) {
         p.kind = K::Marble;
         Turb(p, {0.7, 0.1, 0.1});
         p.lambda = 2.1;
         p.omega = 0.45;
         Scale(p, {2, 2, 2});
     },
     {0.74687689919923506, 0.15728735400047089, 0.27810603768782372, 0.91371723024801677}},
    {"marble_ng3",  // marble turbulence 0.5 noise_generator 3
     [](Pattern& p) {
         p.kind = K::Marble;
         p.wave = W::Triangle;
         Turb(p, {0.5, 0.5, 0.5});
         p.noiseGenerator = 3;
     },
     {0.88733827023929690, 0.43504094360124146, 0.84031357456666722, 0.38309739036231161}},
    {"wood",  // wood
     [](Pattern& p) {
         p.kind = K::Wood;
         p.wave = W::Triangle;
     },
     {0.47384337537059640, 0.52555372273160206, 0.14895403878995062, 0.15609110854142250}},
    {"wood_turb",  // wood turbulence 0.1
     [](Pattern& p) {
         p.kind = K::Wood;
         p.wave = W::Triangle;
         Turb(p, {0.1, 0.1, 0.1});
     },
     {0.11690105074522705, 0.37024408884246274, 0.70934172288000141, 0.98435526036012577}},
    {"wood_ramp",  // wood ramp_wave turbulence <0.1, 0.2, 0.3> octaves 3
     [](Pattern& p) {
         p.kind = K::Wood;
         Turb(p, {0.1, 0.2, 0.3});
         p.octaves = 3;
     },
     {0.21855387384206093, 0.93665645848272305, 0.16399359602296748, 0.60005606582766036}},
    {"leopard",  // leopard
     [](Pattern& p) { p.kind = K::Leopard; },
     {0.00016083933994731, 0.10479115073331591, 0.36036668027180607, 0.00001038680515817}},
    {"leopard_scale",  // leopard scale 0.3 turbulence 0.2
     [](Pattern& p) {
         p.kind = K::Leopard;
         Scale(p, {0.3, 0.3, 0.3});
         Turb(p, {0.2, 0.2, 0.2});
     },
     {0.64106187437498763, 0.00249623582952177, 0.61978972606008631, 0.16954457030011294}},
    {"gradient_x",  // gradient x
     [](Pattern& p) { p.kind = K::Gradient; },
     {0.29999999999999999, 0.30001999999999995, 0.09999999999999964, 0.90000000000000002}},
    {"gradient_v",  // gradient <1, 2, -0.5>
     [](Pattern& p) {
         p.kind = K::Gradient;
         p.gradient = {1, 2, -0.5};
     },
     {0.53795013541885117, 0.93074233784363747, 0.28087294371101557, 0.93833692801476731}},
    {"gradient_tri",  // gradient y frequency -1.5 phase 0.1 triangle_wave
     [](Pattern& p) {
         p.kind = K::Gradient;
         p.gradient = {0, 1, 0};
         p.frequency = -1.5;
         p.phase = 0.1;
         p.wave = W::Triangle;
     },
     {0.20001999701976825, 0.85000000298023215, 0.69999999701976723, 0.39999999701976785}},
    {"gradient_scallop",  // gradient z scallop_wave scale 3
     [](Pattern& p) {
         p.kind = K::Gradient;
         p.gradient = {0, 0, 1};
         p.wave = W::Scallop;
         Scale(p, {3, 3, 3});
     },
     {0.50000000000000033, 0.97814760073380569, 0.74314482547739424, 0.97814760073380569}},
    {"gradient_cubic",  // gradient x cubic_wave frequency 0.7
     [](Pattern& p) {
         p.kind = K::Gradient;
         p.wave = W::Cubic;
         p.frequency = 0.7;
     },
     {0.11377799644017220, 0.03364389314186157, 0.01401399953436843, 0.69060598499464976}},
    {"gradient_poly",  // gradient x poly_wave 2.5 scale 4
     [](Pattern& p) {
         p.kind = K::Gradient;
         p.wave = W::Poly;
         p.waveExponent = 2.5;
         Scale(p, {4, 4, 4});
     },
     {0.00154046969298328, 0.06021551463804820, 0.03965808457143382, 0.02401354598190363}},
    {"gradient_poly_f",  // gradient <0, 1, 1> poly_wave 2.3 phase 0.37
     [](Pattern& p) {
         p.kind = K::Gradient;
         p.gradient = {0, 1, 1};
         p.wave = W::Poly;
         p.waveExponent = 2.3;
         p.phase = 0.37;
     },
     {0.05765747614303421, 0.31772592749962081, 0.01047034977931125, 0.06729804864878916}},
    {"gradient_freq0",  // gradient x frequency 0
     [](Pattern& p) {
         p.kind = K::Gradient;
         p.frequency = 0;
     },
     {0.29999999999999999, 0.29999999999999982, 0.09999999999999964, 0.90000000000000002}},
    {"onion",  // onion
     [](Pattern& p) { p.kind = K::Onion; },
     {0.78926513619627059, 0.03026401490035191, 0.12698947281615602, 0.93390796058137160}},
    {"onion_turb",  // onion turbulence 0.4 sine_wave
     [](Pattern& p) {
         p.kind = K::Onion;
         Turb(p, {0.4, 0.4, 0.4});
         p.wave = W::Sine;
     },
     {0.01177341615477073, 0.97463454108149961, 0.26545320260076816, 0.66654258057738469}},
    {"spherical",  // spherical scale 3
     [](Pattern& p) {
         p.kind = K::Spherical;
         Scale(p, {3, 3, 3});
     },
     {0.07024495460124314, 0.00000000000000000, 0.00000000000000000, 0.35536401313954280}},
    {"cylindrical",  // cylindrical scale 3
     [](Pattern& p) {
         p.kind = K::Cylindrical;
         Scale(p, {3, 3, 3});
     },
     {0.16068811253238868, 0.00111172908188684, 0.00000000000000000, 0.35882053127762181}},
    {"boxed",  // boxed scale 6
     [](Pattern& p) {
         p.kind = K::Boxed;
         Scale(p, {6, 6, 6});
     },
     {0.58333333333333337, 0.55000000000000004, 0.15000000000000013, 0.71666666666666667}},
    {"planar",  // planar scale 2
     [](Pattern& p) {
         p.kind = K::Planar;
         Scale(p, {2, 2, 2});
     },
     {0.40000000000000002, 0.77500000000000002, 0.00000000000000000, 0.90000000000000002}},
    {"radial",  // radial
     [](Pattern& p) { p.kind = K::Radial; },
     {0.76900770392397488, 0.57141653828003136, 0.02475368599207739, 0.17249758046958985}},
    {"radial_freq",  // radial frequency 6
     [](Pattern& p) {
         p.kind = K::Radial;
         p.frequency = 6;
     },
     {0.61400622354384904, 0.42846922968018797, 0.14852211595246434, 0.03497548281753859}},
    {"ripples",  // ripples
     [](Pattern& p) { p.kind = K::Ripples; },
     {0.45261197383823704, 0.45268408899769674, 0.55908557873986064, 0.32187454985760039}},
    {"ripples_freq",  // ripples frequency 2.5 phase 0.3 scale 0.4
     [](Pattern& p) {
         p.kind = K::Ripples;
         p.frequency = 2.5;
         p.phase = 0.3;
         Scale(p, {0.4, 0.4, 0.4});
     },
     {0.90225171239344926, 0.41885726531153322, 0.49581269488674629, 0.18756930647560122}},
    {"waves",  // waves
     [](Pattern& p) { p.kind = K::Waves; },
     {0.44816595431682443, 0.43574449270710303, 0.33179115490661015, 0.60644091413480783}},
    {"waves_freq",  // waves frequency 1.7 phase 0.6 triangle_wave
     [](Pattern& p) {
         p.kind = K::Waves;
         p.frequency = 1.7;
         p.phase = 0.6;
         p.wave = W::Triangle;
     },
     {0.41711898571177652, 0.39475705162194963, 0.28200290078771673, 0.86759767685855582}},
    {"checker",  // checker
     [](Pattern& p) {
         p.kind = K::Checker;
         p.frequency = 0;
     },
     {0.00000000000000000, 0.00000000000000000, 1.00000000000000000, 0.00000000000000000}},
    {"checker_scale",  // checker scale 0.7 frequency 3
     [](Pattern& p) {
         p.kind = K::Checker;
         Scale(p, {0.7, 0.7, 0.7});
         p.frequency = 3;
     },
     {0.99997999999999987, 0.99997999999999987, 0.99997999999999987, 0.00000000000000000}},
    {"hexagon",  // hexagon
     [](Pattern& p) {
         p.kind = K::Hexagon;
         p.frequency = 0;
     },
     {1.00000000000000000, 1.00000000000000000, 1.00000000000000000, 2.00000000000000000}},
    {"hexagon_wave",  // hexagon phase 0.3 triangle_wave
     [](Pattern& p) {
         p.kind = K::Hexagon;
         p.frequency = 0;
         p.phase = 0.3;
         p.wave = W::Triangle;
     },
     {0.00000000000000000, 0.00000000000000000, 0.00000000000000000, 0.00000000000000000}},
    {"hexagon_freq",  // hexagon frequency 1.5
     [](Pattern& p) {
         p.kind = K::Hexagon;
         p.frequency = 1.5;
     },
     {0.49998999999999993, 0.49998999999999993, 0.49998999999999993, 0.99997999999999987}},
    {"hexagon_scale",  // hexagon scale 0.4
     [](Pattern& p) {
         p.kind = K::Hexagon;
         Scale(p, {0.4, 0.4, 0.4});
         p.frequency = 0;
     },
     {2.00000000000000000, 2.00000000000000000, 2.00000000000000000, 2.00000000000000000}},
    {"brick",  // brick
     [](Pattern& p) {
         p.kind = K::Brick;
         p.frequency = 0;
     },
     {1.00000000000000000, 1.00000000000000000, 1.00000000000000000, 1.00000000000000000}},
    {"brick_freq",  // brick frequency 2.5 phase 0.2 scale 0.3
     [](Pattern& p) {
         p.kind = K::Brick;
         p.frequency = 2.5;
         p.phase = 0.2;
         Scale(p, {0.3, 0.3, 0.3});
     },
     {0.69998000298023211, 0.69998000298023211, 0.69998000298023211, 0.69998000298023211}},
    {"brick_size",  // brick brick_size <1, 0.5, 0.7> mortar 0.1
     [](Pattern& p) {
         p.kind = K::Brick;
         p.brickSize = {1, 0.5, 0.7};
         p.mortar = 0.1;
         p.frequency = 0;
     },
     {1.00000000000000000, 0.00000000000000000, 1.00000000000000000, 0.00000000000000000}},
    {"spiral1",  // spiral1 5
     [](Pattern& p) {
         p.kind = K::Spiral1;
         p.arms = 5;
         p.wave = W::Triangle;
     },
     {0.13630097274255615, 0.68849600628786956, 0.03701143557149678, 0.70806867217610270}},
    {"spiral2",  // spiral2 3 turbulence 0.2
     [](Pattern& p) {
         p.kind = K::Spiral2;
         p.arms = 3;
         p.wave = W::Triangle;
         Turb(p, {0.2, 0.2, 0.2});
     },
     {0.46606178843807200, 0.57648056876720499, 0.61092949302074828, 0.63456214626282614}},
    {"spiral1_turb",  // spiral1 2 turbulence 0.3 scale 2
     [](Pattern& p) {
         p.kind = K::Spiral1;
         p.arms = 2;
         p.wave = W::Triangle;
         Turb(p, {0.3, 0.3, 0.3});
         Scale(p, {2, 2, 2});
     },
     {0.16813200208122048, 0.40784206517149624, 0.92631781677675740, 0.89336725048010890}},
    {"cells",  // cells
     [](Pattern& p) { p.kind = K::Cells; },
     {0.10592041374184191, 0.56878285133279860, 0.72568792453967035, 0.95931306038983166}},
    {"crackle",  // crackle
     [](Pattern& p) { p.kind = K::Crackle; },
     {0.19136385485098251, 0.20462024010925850, 0.03262419741491562, 0.59804311952590616}},
    {"crackle_m1",  // crackle metric 1 form <0.5, 0.2, 0.1> offset 0.2
     [](Pattern& p) {
         p.kind = K::Crackle;
         p.crackleMetric = 1;
         p.crackleForm = {0.5, 0.2, 0.1};
         p.crackleOffset = 0.2;
     },
     {0.67502169970422987, 0.95099218966905030, 0.99065337893553085, 0.66914064390584826}},
    {"crackle_m3",  // crackle metric 3 scale 0.7
     [](Pattern& p) {
         p.kind = K::Crackle;
         p.crackleMetric = 3;
         Scale(p, {0.7, 0.7, 0.7});
     },
     {0.15755289846651482, 0.14400883247117907, 0.06187397686576196, 0.21324276397549979}},
    {"crackle_solid",  // crackle solid
     [](Pattern& p) {
         p.kind = K::Crackle;
         p.crackleSolid = true;
     },
     {0.46710175267118842, 0.28160153715625308, 0.48462699603498371, 0.64984417428619279}},
    {"cubic",  // cubic
     [](Pattern& p) {
         p.kind = K::Cubic;
         p.frequency = 0;
     },
     {2.00000000000000000, 3.00000000000000000, 0.00000000000000000, 5.00000000000000000}},
    {"quilted",  // quilted control0 0.2 control1 0.8
     [](Pattern& p) {
         p.kind = K::Quilted;
         p.frequency = 0;
         p.control0 = 0.2;
         p.control1 = 0.8;
     },
     {0.06443909266033673, 0.04371346814154359, 0.18920024798855503, 0.18920024798855475}},
    {"mandel",  // mandel 30 scale 3
     [](Pattern& p) {
         p.kind = K::Mandel;
         p.maxIterations = 30;
         Scale(p, {3, 3, 3});
     },
     {1.00000000000000000, 1.00000000000000000, 0.00000000000000000, 1.00000000000000000}},
    {"mandel_e5",  // mandel 20 exponent 5 exterior 6, 0.2 scale 4
     [](Pattern& p) {
         p.kind = K::Mandel;
         p.maxIterations = 20;
         p.fractalExponent = 5;
         p.exteriorType = 6;
         p.exteriorFactor = 0.2;
         Scale(p, {4, 4, 4});
     },
     {1.00000000000000000, 1.00000000000000000, 0.43183063172114133, 1.00000000000000000}},
    {"julia",  // julia <-0.7, 0.27>, 40 interior 1, 2 scale 4
     [](Pattern& p) {
         p.kind = K::Julia;
         p.juliaC = {-0.7, 0.27};
         p.maxIterations = 40;
         p.interiorType = 1;
         p.interiorFactor = 2;
         Scale(p, {4, 4, 4});
     },
     {0.10687594598986444, 0.43614976165105296, 0.00000000000000000, 0.13782028476690744}},
    {"magnet1m",  // magnet 1 mandel 30 scale 2
     [](Pattern& p) {
         p.kind = K::Magnet;
         p.maxIterations = 30;
         Scale(p, {2, 2, 2});
     },
     {1.00000000000000000, 0.10000000000000001, 0.20000000000000001, 1.00000000000000000}},
    {"magnet2j",  // magnet 2 julia <1.2, -0.4>, 30 scale 3
     [](Pattern& p) {
         p.kind = K::Magnet;
         p.magnetType = 2;
         p.magnetJulia = true;
         p.juliaC = {1.2, -0.4};
         p.maxIterations = 30;
         Scale(p, {3, 3, 3});
     },
     {1.00000000000000000, 1.00000000000000000, 0.10000000000000001, 1.00000000000000000}},
    {"warp_repeat",  // gradient x warp { repeat x * 0.7 flip x offset <0, 0.3, 0> }
     [](Pattern& p) {
         p.kind = K::Gradient;
         auto w = MakeWarp(nsc::scene::Warp::Kind::Repeat);
         w.axis = 0;
         w.width = 0.7;
         w.flip = {-1, 1, 1};
         w.offset = {0, 0.3, 0};
         p.warps.push_back(w);
     },
     {0.29999999999999999, 0.09999995231628400, 0.50000008344650304, 0.49999997615814207}},
    {"warp_black_hole",  // onion warp { black_hole <0.5, 0, 0>, 3 strength 0.7 falloff 1.5 inverse
                         // }
     [](Pattern& p) {
         p.kind = K::Onion;
         auto w = MakeWarp(nsc::scene::Warp::Kind::BlackHole);
         w.center = {0.5, 0, 0};
         w.radius = 3;
         w.strength = 0.7;
         w.falloff = 1.5;
         w.inverse = true;
         p.warps.push_back(w);
     },
     {0.75132198785242243, 0.03026401490035191, 0.12698947281615602, 0.61873351057681192}},
    {"warp_cylindrical",  // gradient <1, 0.5, 0> warp { cylindrical orientation <1, 1, 0> dist_exp
                          // 0.5 }
     [](Pattern& p) {
         p.kind = K::Gradient;
         p.gradient = glm::dvec3(1, 0.5, 0) / std::sqrt(1.25);
         auto w = MakeWarp(nsc::scene::Warp::Kind::Cylindrical);
         w.orientation = glm::dvec3(1, 1, 0) / std::sqrt(2.0);
         w.distExp = 0.5;
         p.warps.push_back(w);
     },
     {0.64858726547790924, 0.55915972823437254, 0.07744101526320257, 0.39736774408960418}},
    {"warp_toroidal",  // gradient <1, 1, 0> warp { toroidal major_radius 2 dist_exp 1 }
     [](Pattern& p) {
         p.kind = K::Gradient;
         p.gradient = glm::dvec3(1, 1, 0) / std::sqrt(2.0);
         auto w = MakeWarp(nsc::scene::Warp::Kind::Toroidal);
         w.majorRadius = 2;
         w.distExp = 1;
         p.warps.push_back(w);
     },
     {0.50446156268688336, 0.77022346495600291, 0.18278077907732815, 0.24763795361876970}},
    // gradient x scale 0.5 warp { spherical } scale <1, 2, 1> warp { turbulence 0.3 }
    // translate 0.2 turbulence 0.1: the last written acts first, the classic turbulence last.
    {"warp_order",
     [](Pattern& p) {
         p.kind = K::Gradient;
         p.patternFromPoint[3] = glm::dvec4(-0.2, -0.2, -0.2, 1);
         auto turb = MakeWarp(nsc::scene::Warp::Kind::Turbulence);
         turb.turbulence = {0.3, 0.3, 0.3};
         p.warps = {turb, ScaleWarp({1, 2, 1}), MakeWarp(nsc::scene::Warp::Kind::Spherical),
                    ScaleWarp({0.5, 0.5, 0.5})};
         Turb(p, {0.1, 0.1, 0.1});
     },
     {0.46250244710934374, 0.90588945468864202, 0.88602500886485047, 0.60528725554549778}},
};

}  // namespace

TEST_CASE("Pattern values equal POV-Ray 3.7's", "[pattern_value]") {
    for (const Case& c : kCases) {
        Pattern p;
        c.setup(p);
        for (size_t i = 0; i < kPoints.size(); ++i) {
            INFO(c.label << " at point " << i);
            CHECK(PatternValue(p, kPoints[i], 2) == Measured(c.expected[i]));
        }
    }
}

TEST_CASE("Pattern values use the global noise generator unless the pattern names one",
          "[pattern_value]") {
    Pattern named;
    named.kind = K::Bozo;
    named.noiseGenerator = 3;
    Pattern global;
    global.kind = K::Bozo;
    const glm::dvec3 q{0.3, -1.2, 2.5};
    CHECK(PatternValue(global, q, 3) == PatternValue(named, q, 1));
    CHECK(PatternValue(global, q, 1) != PatternValue(global, q, 2));
}

TEST_CASE("The function pattern wraps values above 1 and lifts negative ones, as POV-Ray",
          "[pattern_value]") {
    Pattern p;
    p.kind = K::Function;
    p.function = std::make_shared<const nsc::scene::FunctionProgram>();
    const nsc::texture::FunctionRunner runX = [](const nsc::scene::FunctionProgram&,
                                                 const glm::dvec3& q, int) { return q.x; };
    CHECK(PatternValue(p, {0.25, 0, 0}, 2, runX) == Approx(0.25));
    CHECK(PatternValue(p, {1.0, 0, 0}, 2, runX) == 1.0);  // 1 is not above 1: kept
    CHECK(PatternValue(p, {2.5, 0, 0}, 2, runX) == Approx(0.5));
    CHECK(PatternValue(p, {-0.25, 0, 0}, 2, runX) == Approx(0.75));
    // Without an interpreter (the 3-argument form) a function pattern is 0.
    CHECK(PatternValue(p, {0.25, 0, 0}, 2) == 0.0);
}

namespace {

// A 2 x 2 x 3 density file of 8-bit voxels, value x + 2y + 4z times 20.
std::shared_ptr<const nsc::scene::DensityFile> Voxels() {
    auto d = std::make_shared<nsc::scene::DensityFile>();
    d->sizeX = 2;
    d->sizeY = 2;
    d->sizeZ = 3;
    d->bytes = 1;
    for (int z = 0; z < 3; ++z)
        for (int y = 0; y < 2; ++y)
            for (int x = 0; x < 2; ++x) d->voxels.push_back(20u * (x + 2 * y + 4 * z));
    return d;
}

}  // namespace

TEST_CASE("density_file: the voxel, its trilinear mix, tricubic through the voxels, 0 outside",
          "[pattern_value]") {
    Pattern p;
    p.kind = K::DensityFile;
    p.densityFile = Voxels();
    // No interpolation: the voxel the point is in (x, y halves, z thirds).
    CHECK(PatternValue(p, {0.75, 0.25, 0.5}, 2) == Approx((1 + 4) * 20 / 255.0));
    CHECK(PatternValue(p, {0.25, 0.75, 0.9}, 2) == Approx((2 + 8) * 20 / 255.0));
    // Outside the unit cube: 0 (1 itself is outside).
    CHECK(PatternValue(p, {1.0, 0.5, 0.5}, 2) == 0.0);
    CHECK(PatternValue(p, {0.5, -0.01, 0.5}, 2) == 0.0);
    // Trilinear: halfway in x between voxel 0 and 1 of the first row and layer.
    p.densityInterpolate = 1;
    CHECK(PatternValue(p, {0.25, 0.0, 0.0}, 2) == Approx(10 / 255.0));
    // The next voxel after the last wraps to the first: at x = 0.75 the mix of 1 and 0.
    CHECK(PatternValue(p, {0.75, 0.0, 0.0}, 2) == Approx(10 / 255.0));
    // Tricubic passes through the voxels at their corners (single precision).
    p.densityInterpolate = 2;
    CHECK(PatternValue(p, {0.5, 0.5, 1.0 / 3.0 + 1e-12}, 2) ==
          Approx((1 + 2 + 4) * 20 / 255.0).epsilon(1e-6));
    // A 16-bit file divides by 65535.
    auto wide = std::make_shared<nsc::scene::DensityFile>(*Voxels());
    wide->bytes = 2;
    p.densityFile = wide;
    p.densityInterpolate = 0;
    CHECK(PatternValue(p, {0.75, 0.25, 0.5}, 2) == Approx(100 / 65535.0));
    // No file: 0.
    p.densityFile = nullptr;
    CHECK(PatternValue(p, {0.5, 0.5, 0.5}, 2) == 0.0);
}

TEST_CASE("object: 1 where the object answers inside, 0 elsewhere and without an answer",
          "[pattern_value]") {
    Pattern p;
    p.kind = K::Object;
    CHECK(PatternValue(p, {0, 0, 0}, 2) == 0.0);
    auto ball = std::make_shared<nsc::scene::PatternObject>();
    ball->inside = [](const glm::dvec3& q) { return q.x * q.x + q.y * q.y + q.z * q.z < 1.0; };
    p.object = ball;
    CHECK(PatternValue(p, {0.2, 0.3, -0.1}, 2) == 1.0);
    CHECK(PatternValue(p, {1.5, 0, 0}, 2) == 0.0);
    // The pattern's transform moves the object with it.
    p.patternFromPoint[3] = glm::dvec4(-2, 0, 0, 1);
    CHECK(PatternValue(p, {2.5, 0, 0}, 2) == 1.0);
}

// Far points show the last bits of POV-Ray's arithmetic (tests/parity/159_wood.pov and
// 165_gradient.pov print these at 12 decimals): cycloidal() reduces its value to the fraction
// first, and gradient's vector is normalised by the reciprocal of its length.
TEST_CASE("Far points take POV-Ray's cycloidal and gradient normalisation", "[pattern_value]") {
    CHECK(nsc::texture::patterns::Cycloidal(100000.5) == std::sin(0.5 * 6.283185307179586));
    CHECK(nsc::texture::patterns::Cycloidal(-100000.5) == -std::sin(0.5 * 6.283185307179586));

    Pattern gradient;
    gradient.kind = K::Gradient;
    gradient.gradient = {3, 0, 4};
    // povray: 0.440000000010 (dividing by the length instead gives 0.440000000002).
    CHECK(PatternValue(gradient, {1e5, 0.3, -0.7}, 2) == Approx(0.440000000010).margin(5e-13));

    Pattern wood;
    wood.kind = K::Wood;
    wood.wave = W::Triangle;
    Turb(wood, {0.05, 0.3, 0.5});
    wood.octaves = 3;
    // povray: 0.898390745764 (the sine of the whole value gives 0.898390745822).
    CHECK(PatternValue(wood, {-1e5, 1e5, 2.5}, 2) == Approx(0.898390745764).margin(5e-13));
}

// Off a surface (eval_pigment) POV-Ray's slope and aoi are 0, and the frequency step still acts.
TEST_CASE("slope and aoi off a surface are 0 moved by the phase", "[pattern_value]") {
    nsc::texture::TexturePoint bare;
    bare.onSurface = false;
    for (K kind : {K::Slope, K::Aoi}) {
        Pattern p;
        p.kind = kind;
        CHECK(nsc::texture::PatternValueAt(p, {1, 2, 3}, bare) == 0.0);
        p.phase = 0.3;
        CHECK(nsc::texture::PatternValueAt(p, {1, 2, 3}, bare) == Approx(0.3).epsilon(1e-6));
    }
}

// POV-Ray keeps brick's mortar in single precision (tests/parity/166 prints this point): at
// x = -3e7 + 0.1 the brick's fraction is 0.10000000149, within the mortar 0.1f but not 0.1.
TEST_CASE("brick's mortar is single precision, as POV-Ray's", "[pattern_value]") {
    Pattern brick;
    brick.kind = K::Brick;
    brick.frequency = 0.0;
    brick.brickSize = {1, 0.5, 0.7};
    brick.mortar = 0.1;
    CHECK(PatternValue(brick, {-3e7, 0.25, 1e7 + 0.5}, 2) == 0.0);  // povray: 0
    CHECK(PatternValue(brick, {0.5, 0.25, 0.2}, 2) == 1.0);
}
