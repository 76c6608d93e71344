// waves: ripples whose every source has its own frequency, which scales its distance and
// divides its push, so long waves are tall (POV-Ray's waves normal).
#include <cmath>

#include "renderer/texture/normals/normals.h"
#include "renderer/texture/patterns/values.h"

namespace nsc::texture::normals {

void Waves(const scene::Normal& normal, const glm::dvec3& p, const NormalNoise& noise,
           glm::dvec3& n) {
    const double frequency = Single(normal.pattern.frequency);
    const double phase = Single(normal.pattern.phase);
    const double amount = Single(normal.amount);
    const int count = patterns::WaveCount(noise.waveCount);
    for (int i = 0; i < count; ++i) {
        const glm::dvec3 d = p - patterns::WaveSource(i);
        double length = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
        if (length == 0.0) length = 1.0;
        const double own = patterns::WaveFrequency(i);
        const double index = length * frequency * own + phase;
        const double scalar = patterns::Cycloidal(index) * amount / own;
        n += (scalar / (length * static_cast<double>(count))) * d;
    }
}

}  // namespace nsc::texture::normals
