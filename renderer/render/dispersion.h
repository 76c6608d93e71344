// Dispersion: an interior's `dispersion` splits refracted light into `dispersion_samples`
// spectral bands, each refracted by its own ior and weighted by its hue, as POV-Ray 3.7 does
// (its SpectralBand: bands of equal width between 380 and 730 nm).
//
// Design note. POV-Ray weights a band by the difference of a tabulated hue integral across the
// band. Its table is described as the integral of POV-Ray 3.6's hue curve (ComputeDispersion's
// quadratic peaks); nsc integrates that curve itself (BandHue), over 375-735 nm, which comes
// within 0.013 of POV-Ray's table: bands that see the same colour sum to it exactly, and the
// coloured fringes differ by at most about that fraction.
#pragma once

#include "renderer/render/shading.h"

namespace nsc::render {

/// One spectral band: its centre and width in nanometres. A width of 0 is white light.
struct SpectralBand {
    double wavelength = 555.0;
    double bandwidth = 0.0;
    bool Monochromatic() const { return bandwidth > 0.0; }
};

/// Band `i` of `n` (from violet): POV-Ray's SpectralBand(i, n).
SpectralBand BandOf(int i, int n);

/// The ior ratio `ratio` of a surface for light of `band`, given the surface's dispersion ratio:
/// ratio * dispersion^(-(wavelength - 555) / 350).
double DispersedRatio(double ratio, double dispersionRatio, const SpectralBand& band);

/// The colour weight of a band: the hue integral across it, scaled by 350 / bandwidth, so the
/// bands of a split average to white.
Rgb BandHue(const SpectralBand& band);

}  // namespace nsc::render
