// POV-Ray's `text` layout: TrueType glyph outlines read with FreeType and placed as POV-Ray
// 3.7 places them.
//
// Design note. The language reads the font (FreeType, linked into nsc_lang only) and hands the
// renderer finished outlines in text units (scene::Text), so the renderer needs no font code.
// What POV-Ray reads from the font itself and not through FreeType's metrics is read here from
// the raw tables as POV-Ray does: the glyph header boxes (glyf, through loca), which make the
// object's bounding box, and the horizontal metrics (hmtx), which space the glyphs.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "renderer/scene/description.h"

namespace nsc::lang {

/// Lays out `codes` (character codes: Latin-1 bytes of an ASCII-charset string) in the
/// TrueType font whose file contents are `font`, as POV-Ray 3.7's text object: the first
/// glyph's left edge at x = 0, each next one advanced by its predecessor's advance width plus
/// the font's kerning for the pair plus `offset` (x and y; POV-Ray ignores its z). Fills
/// `out` (thickness included) and returns true, or sets `error` and returns false.
bool LayOutText(const std::string& font, const std::vector<std::uint32_t>& codes, double thickness,
                glm::dvec3 offset, scene::Text& out, std::string& error);

/// The character codes of a scene string as POV-Ray 3.7 reads one under its default
/// `charset ascii`: one code per byte.
std::vector<std::uint32_t> TextCodes(const std::string& s);

}  // namespace nsc::lang
