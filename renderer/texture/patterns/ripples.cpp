// ripples and waves: sums of cosine-like rings (cycloidal of the distance) around POV-Ray's
// fixed wave sources (number_of_waves of them), the unit vectors of the vector noise at (i, 0, 0).
// ripples averages sin(2pi (d * frequency + phase)) and maps it to [0, 1]; waves weights each
// source by its own frequency from POV-Ray's rand() sequence (seeded -560851967), 0.2 (2.5 + mean).
#include <array>
#include <cmath>
#include <cstdint>

#include "renderer/texture/noise.h"
#include "renderer/texture/patterns/values.h"

namespace nsc::texture::patterns {

namespace {

struct WaveSources {
    std::array<glm::dvec3, kMaxWaveCount> centre;
    std::array<double, kMaxWaveCount> frequency;
};

const WaveSources& Sources() {
    // Built once, on first use, in static storage (the table is 128 KB).
    static const WaveSources& sources = []() -> const WaveSources& {
        static WaveSources s{};
        std::uint32_t state = static_cast<std::uint32_t>(-560851967);
        for (int i = 0; i < kMaxWaveCount; ++i) {
            const glm::dvec3 v = VectorNoise({static_cast<double>(i), 0.0, 0.0});
            const double length = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
            s.centre[i] = v / length;
            state = state * 1812433253u + 12345u;
            const int bits = static_cast<int>((state >> 16) & 0x7FFFu);
            s.frequency[i] = static_cast<double>(bits) * 0.000030518509476 + 0.01;
        }
        return s;
    }();
    return sources;
}

double Distance(const glm::dvec3& a, const glm::dvec3& b) {
    const glm::dvec3 d = a - b;
    const double length = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
    return length == 0.0 ? 1.0 : length;
}

}  // namespace

const glm::dvec3& WaveSource(int i) {
    return Sources().centre[static_cast<std::size_t>(i)];
}

double WaveFrequency(int i) {
    return Sources().frequency[static_cast<std::size_t>(i)];
}

double RipplesValue(const glm::dvec3& p, double frequency, double phase, int waveCount) {
    const WaveSources& s = Sources();
    const int count = WaveCount(waveCount);
    double sum = 0.0;
    for (int i = 0; i < count; ++i) {
        sum += Cycloidal(Distance(p, s.centre[i]) * frequency + phase);
    }
    return 0.5 * (1.0 + sum / static_cast<double>(count));
}

double WavesValue(const glm::dvec3& p, double frequency, double phase, int waveCount) {
    const WaveSources& s = Sources();
    const int count = WaveCount(waveCount);
    double sum = 0.0;
    for (int i = 0; i < count; ++i) {
        const double index = Distance(p, s.centre[i]) * frequency * s.frequency[i] + phase;
        sum += Cycloidal(index) / s.frequency[i];
    }
    return 0.2 * (2.5 + sum / static_cast<double>(count));
}

}  // namespace nsc::texture::patterns
