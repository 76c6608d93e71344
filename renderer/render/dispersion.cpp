// Spectral bands for dispersion: their ior and their hue.
#include "renderer/render/dispersion.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace nsc::render {

namespace {

constexpr double kViolet = 380.0, kRed = 730.0;
constexpr double kBandwidth = kRed - kViolet, kCentre = (kViolet + kRed) / 2;

// The hue curve of POV-Ray 3.6's ComputeDispersion: three clipped parabolas of hc, which runs
// from 0.03 (violet) to 0.964 (red); red has a second, small peak at the violet end.
Rgb HueCurve(double wavelength) {
    constexpr double kFrom = 375.0, kWidth = 360.0;  // the span nsc integrates over
    if (wavelength < kFrom || wavelength > kFrom + kWidth) return Rgb(0.0);
    const double hc = 0.964 - 0.934 * (1.0 - (wavelength - kFrom) / kWidth);
    const double b = std::max(0.0, 0.98 * (1.0 - std::pow(4.0 * (hc - 0.28), 2)));
    const double g = std::max(0.0, 0.97 * (1.1 - std::pow(4.5 * (hc - 0.57), 2)));
    double r = 1.15 - std::pow(5.0 * (hc - 0.75), 2);
    if (r < 0.0) r = 0.12 - std::pow(4.0 * (hc - 0.12), 2);
    return {std::max(0.0, r), g, b};
}

// The cumulative integral of the curve every 5 nm from 375 nm, normalised to end at 1.
constexpr int kEntries = 74;
constexpr double kBase = 375.0, kStep = 5.0;
using HueTable = std::array<Rgb, kEntries>;

HueTable BuildHueTable() {
    HueTable t{};
    constexpr int kSub = 64;  // midpoint rule within each 5 nm step
    Rgb sum(0.0);
    t[0] = sum;
    for (int i = 1; i < kEntries; ++i) {
        for (int k = 0; k < kSub; ++k)
            sum += HueCurve(kBase + (i - 1 + (k + 0.5) / kSub) * kStep) * (kStep / kSub);
        t[i] = sum;
    }
    for (Rgb& e : t) e /= sum;
    return t;
}

Rgb HueIntegral(double wavelength) {
    static const HueTable table = BuildHueTable();
    double offset = std::clamp((wavelength - kBase) / kStep, 0.0, kEntries - 1.0);
    const int index = std::min(static_cast<int>(offset), kEntries - 2);
    offset -= index;
    return (1.0 - offset) * table[index] + offset * table[index + 1];
}

}  // namespace

SpectralBand BandOf(int i, int n) {
    // POV-Ray keeps a band's numbers in floats.
    SpectralBand b;
    b.wavelength = static_cast<float>(
        kViolet + kBandwidth * ((static_cast<float>(i) + 0.5f) / static_cast<float>(n)));
    b.bandwidth = static_cast<float>(kBandwidth / static_cast<float>(n));
    return b;
}

double DispersedRatio(double ratio, double dispersionRatio, const SpectralBand& band) {
    return ratio * std::pow(dispersionRatio, -(band.wavelength - kCentre) / kBandwidth);
}

Rgb BandHue(const SpectralBand& band) {
    return (HueIntegral(band.wavelength + band.bandwidth / 2) -
            HueIntegral(band.wavelength - band.bandwidth / 2)) *
           (kBandwidth / band.bandwidth);
}

}  // namespace nsc::render
