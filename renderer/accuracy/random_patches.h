// Generated random rational NURBS cases for the stability suite (`nsc bench --stability
// --random N`, tests/stability/).
//
// Design note. The hand-written stability cases each provoke one failure mode; these are the
// unfriendly average instead: every case is a few degree-5/6 rational B-spline surfaces with
// non-uniform interior knots and weights drawn log-uniformly from [0.1, 10], whose control
// polygons zig-zag in depth so that one surface folds over itself and a camera ray crosses it
// three to five times (sheets), the other surface folding across the first (folds). A case is a
// pure function of its seed: the generator owns its 64-bit generator (SplitMix64) and maps bits
// to numbers itself, so the cases are the same on every machine and standard library (the
// <random> distributions are not specified bit for bit). The scene is built directly as
// scene::Description: a perspective camera framing the surfaces, one light, no trims.
#pragma once

#include <cstdint>
#include <string>

#include "renderer/scene/description.h"

namespace nsc::accuracy {

/// \brief SplitMix64 (Steele, Lea, Flood 2014): small, fast, and fully specified.
class SeededRandom {
  public:
    explicit SeededRandom(std::uint64_t seed) : state_(seed) {}
    std::uint64_t Next();
    double Uniform();                      ///< in [0, 1), 53 random bits
    double Uniform(double lo, double hi);  ///< in [lo, hi)
    double LogUniform(double lo, double hi);
    int Int(int lo, int hi);  ///< in [lo, hi], inclusive

  private:
    std::uint64_t state_;
};

struct RandomCaseOptions {
    int surfaces = 2;   ///< the folded sheet plus this many - 1 crossing folds
    int minDegree = 5;  ///< degrees drawn from [minDegree, maxDegree] in u and v alike
    int maxDegree = 6;
    double minWeight = 0.1, maxWeight = 10;  ///< log-uniform
};

/// The name the suite gives the case of `seed`: "random_rational_<seed>".
std::string RandomCaseName(std::uint64_t seed);

/// The case of `seed`: surfaces as top-level objects 0, 1, ... (one NURBS surface each).
scene::Description RandomRationalCase(std::uint64_t seed, const RandomCaseOptions& options = {});

/// The case as a scene file (nsc's SDL, 17 significant digits, so it loads as the same
/// numbers): to render, probe or inspect a case (`nsc bench --stability --random N -o DIR`
/// writes DIR/<name>.nsc). Lights as point lights, pigments as solid colours.
std::string RandomCaseScene(const scene::Description& scene, const std::string& title);

}  // namespace nsc::accuracy
