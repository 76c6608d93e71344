// Image maps as data: `image_map { png "f.png" map_type 1 interpolate 2 once ... }` and
// `image_pattern { ... }`, resolved by the language; the pixels added by the renderer's loader.
//
// Design note. The language finds the file (its search folders and read restrictions) and
// records the resolved path; it does not read images (it links no image library). Before
// rendering, the command loads every file of Description::images once through OpenImageIO
// (renderer/image/image_read.h) into `pixels`: linear float RGBA, decoded as POV-Ray 3.7
// decodes the file. Pigments share the file by pointer, so an image used by many objects is
// read once, and its pixels are read-only while rendering.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

namespace nsc::scene {

/// \brief An image's pixels: row 0 at the top, 4 floats a pixel (linear R, G, B, and alpha:
/// 1 opaque).
struct ImagePixels {
    int width = 0, height = 0;
    std::vector<float> rgba;
    bool hasAlpha = false;  ///< the file has an alpha channel (transmit is 1 - alpha)
    /// A palette image's index of each pixel, row 0 at the top (empty for other images): what
    /// material_map picks its texture by, as POV-Ray does.
    std::vector<std::uint8_t> paletteIndex;
    /// What the file stored (a height_field reads its values by them, as POV-Ray does): its
    /// channels (1 grey, 2 grey + alpha, 3 RGB, 4 RGBA), bits per sample, float samples.
    int channels = 4, bitsPerSample = 8;
    bool isFloat = false;
    const float* At(int x, int y) const {
        return rgba.data() + (static_cast<std::size_t>(y) * width + x) * 4;
    }
};

/// \brief How a file's values become linear light (POV-Ray's Parse_Image and its readers).
struct ImageGamma {
    /// FileDefault: as POV-Ray 3.7 does for the format (8-bit PNG, TGA, JPEG, BMP: sRGB, or a
    /// PNG's own gAMA/sRGB chunk; PPM/PGM, EXR, HDR: linear). None: the values as they are
    /// (image_pattern and bump_map without `gamma`). Srgb / Power: `gamma srgb` / `gamma G`.
    enum class Kind { FileDefault, None, Srgb, Power };
    Kind kind = Kind::FileDefault;
    double power = 1.0;  ///< Power: the decoding exponent
    bool operator==(const ImageGamma&) const = default;
};

/// \brief One image file as a scene names it, shared by every pigment that reads it.
struct ImageFile {
    std::string path;    ///< resolved, readable (checked by the language)
    std::string name;    ///< as the scene wrote it, for messages
    std::string format;  ///< the keyword given (png, jpeg, ...), else the extension's
    ImageGamma gamma{};
    int premultiplied = -1;  ///< `premultiplied B`: 0 or 1; -1 as the file says
    std::string file;        ///< where the scene named it, for messages
    int line = 0, column = 0;
    /// Set by the loader before rendering; null until then (a pigment of an unloaded image
    /// is transparent, as POV-Ray's image_map off the image).
    std::shared_ptr<const ImagePixels> pixels;
};

/// \brief The mapping of an image_map / image_pattern (POV-Ray's ImageData without the data).
struct ImageMap {
    std::shared_ptr<ImageFile> file;
    /// map_type: 0 planar, 1 spherical, 2 cylindrical, 5 torus (image_pattern and bump_map
    /// take any number, as POV-Ray does, and draw the others as planar).
    int mapType = 0;
    /// interpolate: 0 none, 2 bilinear, 3 bicubic, 4 normalized distance.
    int interpolate = 0;
    bool once = false;
    double filterAll = 0.0, transmitAll = 0.0;  ///< `filter all F`, `transmit all T`
    glm::dvec2 repeat{1.0, 1.0};                ///< repeat <u, v> (POV-Ray 3.7.1)
    glm::dvec2 offset{0.0, 0.0};                ///< offset <u, v> (POV-Ray 3.7.1)
    /// image_pattern: what the value is. Color: the colour's grey; Index: a palette index /
    /// 255 (nsc reads no palettes: as Color); Alpha: the transmit (1 - alpha) if the file has
    /// alpha, else the red channel.
    enum class Use { Color, Index, Alpha };
    Use use = Use::Color;
};

}  // namespace nsc::scene
