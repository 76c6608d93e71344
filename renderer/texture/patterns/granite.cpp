// granite: a 1/f sum of six octaves of folded noise, |0.5 - noise| (generator 1), or
// min(|1 - 2 noise|, 0.5) (generators 2 and 3), sampled at 4p, 8p, ... 128p.
#include <cmath>

#include "renderer/texture/noise.h"
#include "renderer/texture/patterns/values.h"

namespace nsc::texture::patterns {

double GraniteValue(const glm::dvec3& p, int generator) {
    const NoiseGenerator g = NoiseGeneratorFromNumber(generator);
    const bool original = generator == 0 || generator == 1;
    const glm::dvec3 base = p * 4.0;
    double sum = 0.0;
    double freq = 1.0;
    for (int i = 0; i < 6; ++i, freq *= 2.0) {
        const double n = Noise(base * freq, g);
        double fold;
        if (original) {
            fold = std::fabs(0.5 - n);
        } else {
            fold = std::fabs(1.0 - 2.0 * n);
            if (fold > 0.5) fold = 0.5;
        }
        sum += fold / freq;
    }
    return sum;
}

}  // namespace nsc::texture::patterns
