// A small deterministic random number generator (PCG32, O'Neill 2014).
//
// Design note. Every random choice in a render is drawn from an Rng seeded by the pixel (and
// sample), never from a shared generator, so the image does not depend on thread scheduling.
#pragma once

#include <cstdint>

namespace nsc::math {

class Rng {
  public:
    Rng() { SetSequence(0, 0); }
    explicit Rng(std::uint64_t seed, std::uint64_t stream = 0) { SetSequence(seed, stream); }

    void SetSequence(std::uint64_t seed, std::uint64_t stream) {
        state_ = 0u;
        inc_ = (stream << 1u) | 1u;
        NextU32();
        state_ += seed;
        NextU32();
    }

    std::uint32_t NextU32() {
        std::uint64_t old = state_;
        state_ = old * 6364136223846793005ULL + inc_;
        auto xorShifted = static_cast<std::uint32_t>(((old >> 18u) ^ old) >> 27u);
        auto rot = static_cast<std::uint32_t>(old >> 59u);
        return (xorShifted >> rot) | (xorShifted << ((~rot + 1u) & 31u));
    }

    /// Uniform in [0, 1): 32 random bits, so exactly representable and never 1.
    double Uniform() { return NextU32() * 0x1p-32; }

    /// A seed mixing several integers (pixel x, y, sample, ...), via SplitMix64 finalisation.
    static std::uint64_t Hash(std::uint64_t a, std::uint64_t b = 0, std::uint64_t c = 0) {
        std::uint64_t h = a * 0x9E3779B97F4A7C15ULL ^
                          (b + 0x632BE59BD9B4E019ULL) * 0xBF58476D1CE4E5B9ULL ^
                          (c + 0x94D049BB133111EBULL) * 0x94D049BB133111EBULL;
        h ^= h >> 30;
        h *= 0xBF58476D1CE4E5B9ULL;
        h ^= h >> 27;
        h *= 0x94D049BB133111EBULL;
        h ^= h >> 31;
        return h;
    }

  private:
    std::uint64_t state_ = 0, inc_ = 1;
};

}  // namespace nsc::math
