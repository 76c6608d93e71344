// The internal functions built on POV-Ray's noise (renderer/texture/noise.h): the noise itself
// (f_noise3d with the scene's noise_generator, f_noise_generator with its own) and three
// fractals summed from octaves of it, each octave the noise at the point scaled once more by
// the lacunarity (lambda):
//
// - f_hetero_mf(H, lacunarity, octaves, offset, T, noise): a heterogeneous multifractal. The
//   signal starts as the noise recentred to [-1, 1] plus the offset; each further octave adds
//   the same at the finer scale, weighted by lacunarity^(-H i) and multiplied by the signal so
//   far, int(T) times (T < 1: a plain 1/f sum). A fractional part of octaves adds a last octave
//   scaled by that fraction and by the signal.
// - f_ridge(lambda, octaves, omega, offset, ridge, noise): octaves of |noise - ridge| (scaled
//   so the larger side of the ridge reaches 1) less the offset, octave i weighted by omega^i
//   (the fraction of octaves weights a last one) and divided by the sum of the weights, then
//   scaled by 1 / max(offset, 1 - offset).
// - f_ridged_mf(H, lacunarity, octaves, offset, gain, noise): Musgrave's ridged multifractal:
//   each octave is (offset - |2 noise - 1|)^2, weighted by the previous octave times the gain
//   (held to [0, 1]) and by lacunarity^(-H i); the octaves are counted as POV-Ray's loop counts
//   them (every whole number i from 1 below octaves).
//
// POV-Ray's readings of the numbers, kept:
// - The "noise" parameter (and f_noise_generator's) is `int(n) & 3`, the int conversion being
//   x86-64's: 0 and 1 are the original generator, 2 the range-corrected one, 3 Perlin's, so -1
//   is 3 and 5 is 1; NaN and numbers beyond int's range become INT_MIN, hence 0.
// - Octave counts are compared as doubles ("i < octaves") but truncated to int where POV-Ray
//   truncates them (f_ridge's count, the fractions), with the same x86-64 conversion.
// - f_ridged_mf computes its table of octave weights lacunarity^(-H i) at the first call of its
//   function and keeps it: later calls use the first call's H, lacunarity and number of
//   weights, whatever they pass (a function declared anew, `function { internal(59) }`, starts
//   afresh; a copy shares the table). Weights past the first call's table are read from beyond
//   POV-Ray's array: POV-Ray 3.7.0.10 on Linux finds 0 there or next to it (the sum moved by
//   1e-15 where measured); nsc takes 0. POV-Ray fails with std::bad_alloc when that first call's
//   octaves are -1.125 or less (its array size goes negative); nsc computes on.
// Every loop is POV-Ray's, so a count of 1e9 octaves takes as long as there; T's repeated
// product stops as soon as further factors could only change its sign.
#include <algorithm>
#include <array>
#include <cmath>
#include <mutex>

#include <glm/vec3.hpp>

#include "renderer/function/internal/families.h"
#include "renderer/function/internal/support.h"
#include "renderer/function/vm.h"
#include "renderer/texture/noise.h"

namespace nsc::function::internal {

namespace {

using texture::Noise;
using texture::NoiseGenerator;

glm::dvec3 Point(const double* args) {
    return {args[0], args[1], args[2]};
}

// A "noise" parameter: POV-Ray's `(int)n & 3`, then its generator of that number.
NoiseGenerator GeneratorParameter(double n) {
    return texture::NoiseGeneratorFromNumber(TruncatedToInt(n) & 3);
}

// `value` multiplied by `factor`, `times` times (not at all when times <= 0), as POV-Ray's loop
// multiplies it, in a few thousand steps at most: once the product is 0, infinite or NaN, or
// |factor| is 1, the remaining factors can only flip its sign (never a NaN's).
double MultipliedRepeatedly(double value, double factor, int times) {
    while (times > 0) {
        value *= factor;
        --times;
        if (value == 0 || !std::isfinite(value) || std::fabs(factor) == 1) break;
    }
    if (times % 2 == 1 && std::signbit(factor) && !std::isnan(value)) value = -value;
    return value;
}

}  // namespace

// f_noise3d: the noise at the point, with global_settings' noise_generator.
double Noise3d(const double* args, const Context& context) {
    return Noise(Point(args), texture::NoiseGeneratorFromNumber(context.noiseGenerator));
}

// f_noise_generator(generator): the noise at the point with the given generator.
double NoiseWithGenerator(const double* args, const Context&) {
    return Noise(Point(args), GeneratorParameter(args[3]));
}

double HeteroMultifractal(const double* args, const Context&) {
    const double h = args[3], lacunarity = args[4], octaves = args[5], offset = args[6];
    const int power = TruncatedToInt(args[7]);
    const NoiseGenerator generator = GeneratorParameter(args[8]);
    glm::dvec3 p = Point(args);
    double signal = (Noise(p, generator) * 2.0 - 1.0) + offset;
    p *= lacunarity;
    const double step = std::pow(lacunarity, -h);
    double weight = step;
    for (double i = 1; i < octaves; ++i) {
        double increment = ((Noise(p, generator) * 2.0 - 1.0) + offset) * weight;
        increment = MultipliedRepeatedly(increment, signal, power);
        signal += increment;
        p *= lacunarity;
        weight *= step;
    }
    const double fraction = octaves - TruncatedToInt(octaves);
    if (fraction != 0.0) {
        const double increment = ((Noise(p, generator) * 2.0 - 1.0) + offset) * weight;
        signal += fraction * increment * signal;
    }
    return signal;
}

double Ridge(const double* args, const Context&) {
    const glm::dvec3 p = Point(args);
    const double lambda = args[3], octavesArg = args[4], omega = args[5], offset = args[6];
    const double ridge = args[7];
    const NoiseGenerator generator = GeneratorParameter(args[8]);
    const int octaves = TruncatedToInt(octavesArg);
    const double ridgeScale = 1.0 / std::max(ridge, 1.0 - ridge);
    const double scale = 1.0 / std::max(offset, 1.0 - offset);
    const double fraction = octavesArg - static_cast<double>(octaves);
    const auto layer = [&](const glm::dvec3& q) {
        return std::fabs(Noise(q, generator) - ridge) * ridgeScale;
    };
    double value = layer(p) - offset;
    double total = 1.0, frequency = lambda, amplitude = omega;
    for (long long i = 2; i <= octaves; ++i) {
        value += amplitude * (layer(p * frequency) - offset);
        total += amplitude;
        frequency *= lambda;
        amplitude *= omega;
    }
    if (fraction != 0.0) {
        value += amplitude * (layer(p * frequency) - offset) * fraction;
        total += amplitude * fraction;
    }
    return value * scale / total;
}

double RidgedMultifractal(const double* args, const Context& context) {
    const double lacunarity = args[4], octaves = args[5], offset = args[6], gain = args[7];
    const NoiseGenerator generator = GeneratorParameter(args[8]);
    // The weights' H, lacunarity and octaves: the first call's (the memory's values).
    std::array<double, 3> table = {args[3], args[4], args[5]};
    if (scene::FirstCallMemory* memory = context.firstCall) {
        std::call_once(memory->filled, [&] { memory->values = table; });
        table = memory->values;
    }
    const double tableH = table[0], tableLacunarity = table[1], tableOctaves = table[2];

    const auto ridged = [&](const glm::dvec3& q) {
        double s = Noise(q, generator) * 2.0 - 1.0;
        if (s < 0.0) s = -s;
        s = offset - s;
        return s * s;
    };
    glm::dvec3 p = Point(args);
    double signal = ridged(p);
    double result = signal;
    double frequency = 1.0;  // tableLacunarity^i, multiplied up as POV-Ray builds its table
    for (double i = 1; i < octaves; ++i) {
        p *= lacunarity;
        double weight = signal * gain;
        if (weight > 1.0) weight = 1.0;
        if (weight < 0.0) weight = 0.0;
        signal = ridged(p) * weight;
        frequency *= tableLacunarity;
        const double octaveWeight = i <= tableOctaves ? std::pow(frequency, -tableH) : 0.0;
        result += signal * octaveWeight;
    }
    return result;
}

}  // namespace nsc::function::internal
