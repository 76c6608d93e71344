// Image data as the file writers see it: named float channels, planar or interleaved.
//
// Design note. The writers depend on nothing of the renderer: the CLI hands them a view of a
// rendered frame. Colour channels are linear light; writers encode for their format.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace nsc::image {

/// \brief One named channel, width*height floats, row 0 at the top; pixel i is data[i * stride].
/// A stride lets a view name the channels of an interleaved frame (RGBA: stride 4) without
/// copying it into planes first (4 MB of page-faulted memory for a 512x512 frame).
struct Channel {
    std::string name;
    const float* data = nullptr;
    int stride = 1;
    float At(std::size_t i) const { return data[i * std::size_t(stride)]; }
};

/// \brief A frame to write: at least R, G, B (linear); A and further channels optional.
struct ImageView {
    int width = 0, height = 0;
    std::vector<Channel> channels;
    /// A part of a larger image (a farm's tile): where its top-left pixel lies in the whole
    /// fullWidth x fullHeight image. EXR records it as the data window inside the display
    /// window; 0 x 0: the view is the whole image.
    int originX = 0, originY = 0, fullWidth = 0, fullHeight = 0;
    const Channel* Find(const std::string& name) const {
        for (const Channel& c : channels)
            if (c.name == name) return &c;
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

/// Converts R, G, B of `view` to interleaved 8-bit sRGB (3 bytes a pixel), on up to `threads`
/// threads (the same bytes on any number).
std::vector<unsigned char> EncodeSrgb8(const ImageView& view, int threads = 1);

}  // namespace nsc::image
