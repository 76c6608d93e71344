#include "renderer/texture/material_map.h"

#include "renderer/texture/image_map.h"

namespace nsc::texture {

std::size_t MaterialMapIndex(const scene::ImageMap& map, const glm::dvec3& p, std::size_t count) {
    if (count == 0 || !map.file || !map.file->pixels) return 0;
    const scene::ImagePixels& image = *map.file->pixels;
    ImageCoordinates at;
    if (!MapToImage(map, image.width, image.height, p, &at)) return 0;
    std::size_t n = 0;
    if (!image.paletteIndex.empty()) {
        // A palette image: the pixel's index, as POV-Ray reads it (the texel under the point,
        // whatever the interpolation).
        n = image.paletteIndex[TexelOffset(map, image, at)];
    } else {
        // POV-Ray truncates the single-precision red times 255 to an int; a value beyond what
        // an int holds (an HDR image) or below 0 is taken as 0 here rather than overflowing.
        const double number = static_cast<float>(ImageColorAt(map, image, at).r) * 255.0;
        if (!(number >= 0.0) || number >= 2147483647.0) return 0;
        n = static_cast<std::size_t>(static_cast<int>(number));
    }
    // POV-Ray 3.7 takes a number above the count modulo the count, then walks its list of
    // textures that many steps, stopping at the last: a number equal to the count is the last.
    if (n > count) n %= count;
    return n < count ? n : count - 1;
}

const scene::Texture& MaterialMapEntry(const scene::Texture& t, const glm::dvec3& p) {
    return *t.textureMap[MaterialMapIndex(*t.materialMap, p, t.textureMap.size())].texture;
}

}  // namespace nsc::texture
