// ripples: rings around POV-Ray's wave sources (number_of_waves of them, 10 by default); each
// source pushes the normal along the direction from it by the cycloidal of the distance (times the
// pattern's frequency, plus its phase), averaged over the sources and times the amount (POV-Ray's
// ripples normal).
#include <cmath>

#include "renderer/texture/normals/normals.h"
#include "renderer/texture/patterns/values.h"

namespace nsc::texture::normals {

void Ripples(const scene::Normal& normal, const glm::dvec3& p, const NormalNoise& noise,
             glm::dvec3& n) {
    const double frequency = Single(normal.pattern.frequency);
    const double phase = Single(normal.pattern.phase);
    const double amount = Single(normal.amount);
    const int count = patterns::WaveCount(noise.waveCount);
    for (int i = 0; i < count; ++i) {
        const glm::dvec3 d = p - patterns::WaveSource(i);
        double length = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
        if (length == 0.0) length = 1.0;
        const double scalar = patterns::Cycloidal(length * frequency + phase) * amount;
        n += (scalar / (length * static_cast<double>(count))) * d;
    }
}

}  // namespace nsc::texture::normals
