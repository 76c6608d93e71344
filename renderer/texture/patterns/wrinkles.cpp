// wrinkles: ten octaves of noise at p, 2p, 4p, ... weighted 1, 1/2, 1/4, ..., halved. For
// generators 2 and 3 each octave is 2 noise - 0.5, clamped to [0, 1].
#include <algorithm>

#include "renderer/texture/noise.h"
#include "renderer/texture/patterns/values.h"

namespace nsc::texture::patterns {

double WrinklesValue(const glm::dvec3& p, int generator) {
    const NoiseGenerator g = NoiseGeneratorFromNumber(generator);
    const bool original = generator == 0 || generator == 1;
    auto octave = [&](const glm::dvec3& q) {
        const double n = Noise(q, g);
        return original ? n : std::min(std::max(n * 2.0 - 0.5, 0.0), 1.0);
    };
    double sum = octave(p);
    double lambda = 2.0;
    double omega = 0.5;
    for (int i = 1; i < 10; ++i) {
        sum += omega * octave(p * lambda);
        lambda *= 2.0;
        omega *= 0.5;
    }
    return sum / 2.0;
}

}  // namespace nsc::texture::patterns
