// ctest: unit.render.noise. The expected values are POV-Ray 3.7's own, printed by
//   povray +Irenderer/texture/noise_test_values.pov -D -F +W8 +H8
// (its #debug text on stderr, 15 decimals); that script says how each was obtained.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <thread>
#include <vector>

#include "renderer/texture/noise.h"

using namespace nsc::texture;

namespace {

// POV-Ray prints 15 decimals: a value agrees when it differs by no more than their rounding.
Approx Measured(double v) {
    return Approx(v).epsilon(1e-12).margin(1e-15);
}

void RequireMeasured(const glm::dvec3& got, const glm::dvec3& expected) {
    REQUIRE(got.x == Measured(expected.x));
    REQUIRE(got.y == Measured(expected.y));
    REQUIRE(got.z == Measured(expected.z));
}

struct NoiseSample {
    glm::dvec3 p;
    double original, rangeCorrected, perlin;  // f_noise_generator(x, y, z, 1 | 2 | 3)
};
struct VectorSample {
    glm::dvec3 p;
    glm::dvec3 noise;                                 // vturbulence(2, 0.5, 1, P)
    glm::dvec3 turb2_05_6, turb21_045_6, turb3_07_3;  // vturbulence(Lambda, Omega, Octaves, P)
};
struct MarbleSample {
    int generator;
    glm::dvec3 p;
    double value;  // marble ramp_wave turbulence <0.1, 0, 0> octaves 6 lambda 2.1 omega 0.45
};

// clang-format off
const NoiseSample kNoise[] = {
    {{0.5, 0.25, 0.125}, 0.258405382180786, 0.397187532464982, 0.541267503979949},
    {{-1.3, 2.7, -0.4}, 0.65156090485675, 0.589777053412945, 0.804440136836841},
    {{3, 4, 5}, 0.1731135, 0.35540680757997, 0.48543505511271},
    {{-7, 0, 12}, 0.949737, 0.73584034900374, 0.478662555343043},
    {{100000.5, -99999.25, 12345.75}, 0.575469136291504, 0.552503057727166, 0.477367886624417},
    {{-0.00000000001, 0.5, 0.5}, 0.359933687493686, 0.446921763717244, 0.573330516342842},
    {{-2.00000000005, 1.5, -3.75}, 0.81133323047195, 0.668042456990486, 0.51522442041123},
};
const VectorSample kVector[] = {
    {{0.5, 0.25, 0.125},
     {-0.241594617819214, -0.299778573402405, -0.305249414562988},
     {-0.254419887272339, -0.37797228629303, -0.296248894641113},
     {-0.252685200295902, -0.392846686337617, -0.288988195907667},
     {0.192257063657151, -0.198332485391543, -0.005554303756492}},
    {{-1.3, 2.7, -0.4},
     {0.15156090485675, -0.061512087995356, 0.133986726303437},
     {0.133815479233426, 0.005368377238297, 0.096636659805305},
     {0.135363675165229, -0.0242146795136, 0.131938055194903},
     {0.456792199028463, -0.105409459497988, -0.417208283842418}},
    {{3, 4, 5},
     {-0.3268865, 0.447265, 0.4654385},
     {-0.318319659375, 0.198150828125, 0.67935034375},
     {-0.101362401014221, 0.507210151118935, 0.305443065495211},
     {-0.281670837231419, 0.149583949340569, 0.329045151320391}},
    {{-7, 0, 12},
     {0.449737, -0.4268635, 0.162974},
     {0.250966515625, -0.40600691875, 0.07916356875},
     {0.529678359180135, -0.249988573939114, 0.134819974837657},
     {-0.098203212048161, -0.031365889539946, 0.25343146202736}},
    {{100000.5, -99999.25, 12345.75},
     {0.075469136291504, -0.119051069018555, -0.183800571533203},
     {0.291391645041504, -0.063775878393555, -0.269783118408203},
     {0.154682678675815, -0.177490512984614, -0.340761013940685},
     {0.233610863676871, -0.318888555753446, -0.14946002713281}},
    {{-0.00000000001, 0.5, 0.5},
     {-0.140066312506314, 0.150289887500078, -0.576997000005551},
     {0.051031718726431, 0.368431121875911, -0.729245609402354},
     {-0.053186883990115, 0.245599354132317, -0.698658896956636},
     {0.136987290890763, 0.16378206378476, -0.560047740967885}},
    {{-2.00000000005, 1.5, -3.75},
     {0.31133323047195, -0.156176370300266, -0.632180035178534},
     {0.304563746101047, -0.211190167179854, -0.731855069578882},
     {0.453344110876349, -0.228674917013624, -0.751668688456195},
     {0.633821210925044, -0.074824720819042, -0.377045162168027}},
};
const MarbleSample kMarble[] = {
    {1, {10.3, 0.7, -1.2}, 0.434637096216965},
    {1, {4.25, -3.5, 8.125}, 0.300773754669907},
    {1, {12345.5, -678.25, 0.75}, 0.480842443235964},
    {2, {10.3, 0.7, -1.2}, 0.437693100917836},
    {2, {4.25, -3.5, 8.125}, 0.307173751653607},
    {2, {12345.5, -678.25, 0.75}, 0.486157445333596},
    {3, {10.3, 0.7, -1.2}, 0.334489077907583},
    {3, {4.25, -3.5, 8.125}, 0.337145828168522},
    {3, {12345.5, -678.25, 0.75}, 0.403858854793874},
};
// clang-format on

}  // namespace

TEST_CASE("Noise gives POV-Ray's values for each generator", "[noise]") {
    for (const NoiseSample& s : kNoise) {
        CAPTURE(s.p.x, s.p.y, s.p.z);
        REQUIRE(Noise(s.p, NoiseGenerator::Original) == Measured(s.original));
        REQUIRE(Noise(s.p, NoiseGenerator::RangeCorrected) == Measured(s.rangeCorrected));
        REQUIRE(Noise(s.p, NoiseGenerator::Perlin) == Measured(s.perlin));
    }
}

TEST_CASE("Generator numbers other than 2 and 3 are the original noise", "[noise]") {
    REQUIRE(NoiseGeneratorFromNumber(0) == NoiseGenerator::Original);
    REQUIRE(NoiseGeneratorFromNumber(1) == NoiseGenerator::Original);
    REQUIRE(NoiseGeneratorFromNumber(2) == NoiseGenerator::RangeCorrected);
    REQUIRE(NoiseGeneratorFromNumber(3) == NoiseGenerator::Perlin);
    REQUIRE(NoiseGeneratorFromNumber(7) == NoiseGenerator::Original);
}

TEST_CASE("VectorNoise and VectorTurbulence give POV-Ray's values", "[noise]") {
    for (const VectorSample& s : kVector) {
        CAPTURE(s.p.x, s.p.y, s.p.z);
        RequireMeasured(VectorNoise(s.p), s.noise);
        RequireMeasured(VectorTurbulence(s.p, 1, 2, 0.5), s.noise);
        RequireMeasured(VectorTurbulence(s.p, 6, 2, 0.5), s.turb2_05_6);
        // 2.1 and 0.45 are not floats: POV-Ray's single-precision lambda and omega show.
        RequireMeasured(VectorTurbulence(s.p, 6, 2.1, 0.45), s.turb21_045_6);
        RequireMeasured(VectorTurbulence(s.p, 3, 3, 0.7), s.turb3_07_3);
    }
}

TEST_CASE("Turbulence gives POV-Ray's values, as marble shows them", "[noise]") {
    for (const MarbleSample& s : kMarble) {
        CAPTURE(s.generator, s.p.x, s.p.y, s.p.z);
        const double turbulence =
            Turbulence(s.p, 6, 2.1, 0.45, NoiseGeneratorFromNumber(s.generator));
        REQUIRE(std::fmod(s.p.x + 0.1 * turbulence, 1.00001) == Measured(s.value));
    }
}

TEST_CASE("One octave of turbulence is the noise itself, recentred for generators 2 and 3",
          "[noise]") {
    const glm::dvec3 p(1.7, -2.2, 0.35);
    REQUIRE(Turbulence(p, 1, 2, 0.5, NoiseGenerator::Original) ==
            Noise(p, NoiseGenerator::Original));
    for (NoiseGenerator g : {NoiseGenerator::RangeCorrected, NoiseGenerator::Perlin}) {
        const double recentred = std::min(std::max(2 * Noise(p, g) - 0.5, 0.0), 1.0);
        REQUIRE(Turbulence(p, 1, 2, 0.5, g) == recentred);
        // Fewer than one octave is one octave, as in POV-Ray's loop.
        REQUIRE(Turbulence(p, 0, 2, 0.5, g) == recentred);
    }
}

TEST_CASE("Scalar noise stays in [0, 1]; lattice points have the original noise's value",
          "[noise]") {
    for (int i = 0; i < 20000; ++i) {
        const glm::dvec3 p(std::sin(i * 1.3) * 40, std::cos(i * 0.7) * 40, i * 0.013 - 130);
        for (NoiseGenerator g :
             {NoiseGenerator::Original, NoiseGenerator::RangeCorrected, NoiseGenerator::Perlin}) {
            const double n = Noise(p, g);
            REQUIRE(n >= 0.0);
            REQUIRE(n <= 1.0);
        }
    }
    // At a lattice point only its own corner counts, and VectorNoise is then half of the
    // corner's three values: noise - 0.5 is VectorNoise's x.
    const glm::dvec3 lattice(3, 4, 5);
    REQUIRE(Noise(lattice, NoiseGenerator::Original) - 0.5 == VectorNoise(lattice).x);
}

TEST_CASE("Noise is deterministic and its tables safe to build from several threads", "[noise]") {
    auto sample = [] {
        std::vector<double> values;
        for (int i = 0; i < 2000; ++i) {
            const glm::dvec3 p(i * 0.37, -i * 0.11, i * 0.05);
            values.push_back(Noise(p, NoiseGenerator::Perlin));
            values.push_back(VectorTurbulence(p, 4, 2, 0.5).y);
        }
        return values;
    };
    std::vector<std::vector<double>> results(4);
    std::vector<std::thread> threads;
    for (auto& r : results) threads.emplace_back([&r, &sample] { r = sample(); });
    for (auto& t : threads) t.join();
    for (const auto& r : results) REQUIRE(r == results[0]);
    REQUIRE(sample() == results[0]);
}
