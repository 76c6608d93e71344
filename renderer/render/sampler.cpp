#include "renderer/render/sampler.h"

#include <cmath>

namespace nsc::render {

namespace {
// A permutation of 0..count-1 evaluated without storage (Kensler 2013, "Correlated
// Multi-Jittered Sampling", permute()).
unsigned Permute(unsigned i, unsigned l, unsigned p) {
    unsigned w = l - 1;
    w |= w >> 1;
    w |= w >> 2;
    w |= w >> 4;
    w |= w >> 8;
    w |= w >> 16;
    do {
        i ^= p;
        i *= 0xe170893d;
        i ^= p >> 16;
        i ^= (i & w) >> 4;
        i ^= p >> 8;
        i *= 0x0929eb3f;
        i ^= p >> 23;
        i ^= (i & w) >> 1;
        i *= 1 | p >> 27;
        i *= 0x6935fa69;
        i ^= (i & w) >> 11;
        i *= 0x74dcb303;
        i ^= (i & w) >> 2;
        i *= 0x9e501cc3;
        i ^= (i & w) >> 2;
        i *= 0xc860a3df;
        i &= w;
        i ^= i >> 5;
    } while (i >= l);
    return (i + p) % l;
}
}  // namespace

PixelSampler::PixelSampler(int count, math::Rng& rng) : count_(count < 1 ? 1 : count), rng_(rng) {
    side_ = static_cast<int>(std::lround(std::sqrt(static_cast<double>(count_))));
    if (side_ * side_ != count_) {
        side_ = 0;
        permutationSeed_ = rng_.NextU32();
    }
}

glm::dvec2 PixelSampler::Offset(int index) {
    if (count_ == 1) return {0.5, 0.5};
    if (side_ > 0) {
        int cx = index % side_, cy = index / side_;
        double jx = rng_.Uniform(), jy = rng_.Uniform();
        return {(cx + jx) / side_, (cy + jy) / side_};
    }
    unsigned row =
        Permute(static_cast<unsigned>(index), static_cast<unsigned>(count_), permutationSeed_);
    double jx = rng_.Uniform(), jy = rng_.Uniform();
    return {(index + jx) / count_, (row + jy) / count_};
}

}  // namespace nsc::render
