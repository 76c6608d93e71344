// Image data as the file writers see it: planar float channels with names.
//
// Design note. The writers depend on nothing of the renderer: the CLI hands them a view of a
// rendered frame. Colour channels are linear light; writers encode for their format.
#pragma once

#include <string>
#include <vector>

namespace nsc::image {

/// \brief One named channel, width*height floats, row 0 at the top.
struct Channel {
    std::string name;
    const float* data = nullptr;
};

/// \brief A frame to write: at least R, G, B (linear); A and further channels optional.
struct ImageView {
    int width = 0, height = 0;
    std::vector<Channel> channels;
    const float* Find(const std::string& name) const {
        for (const Channel& c : channels)
            if (c.name == name) return c.data;
        return nullptr;
    }
};

/// \brief Outcome of an image operation; `message` says what went wrong, for the user.
struct IoStatus {
    bool ok = true;
    std::string message;
    static IoStatus Ok() { return {}; }
    static IoStatus Error(std::string m) { return {false, std::move(m)}; }
};

/// Linear light to an 8-bit sRGB code value (IEC 61966-2-1), rounded to nearest; NaN -> 0.
unsigned char LinearToSrgb8(float linear);
/// The same by its formula (a pow per call): the definition LinearToSrgb8's table follows.
unsigned char LinearToSrgb8Exact(float linear);

/// Converts R, G, B of `view` to interleaved 8-bit sRGB (3 bytes a pixel).
std::vector<unsigned char> EncodeSrgb8(const ImageView& view);

}  // namespace nsc::image
