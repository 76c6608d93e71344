#include "lang/build/text_font.h"

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_TRUETYPE_TABLES_H
#include FT_TRUETYPE_TAGS_H
#include FT_OUTLINE_H

#include <algorithm>
#include <memory>

namespace nsc::lang {

namespace {

struct LibraryDeleter {
    void operator()(FT_Library l) const { FT_Done_FreeType(l); }
};
struct FaceDeleter {
    void operator()(FT_Face f) const { FT_Done_Face(f); }
};

std::vector<unsigned char> SfntTable(FT_Face face, FT_ULong tag) {
    FT_ULong length = 0;
    if (FT_Load_Sfnt_Table(face, tag, 0, nullptr, &length) != 0 || length == 0) return {};
    std::vector<unsigned char> table(length);
    if (FT_Load_Sfnt_Table(face, tag, 0, table.data(), &length) != 0) return {};
    return table;
}

int U16(const std::vector<unsigned char>& t, std::size_t at) {
    return at + 2 <= t.size() ? (t[at] << 8) | t[at + 1] : 0;
}
int S16(const std::vector<unsigned char>& t, std::size_t at) {
    const int v = U16(t, at);
    return v >= 0x8000 ? v - 0x10000 : v;
}
std::size_t U32(const std::vector<unsigned char>& t, std::size_t at) {
    return at + 4 <= t.size() ? (std::size_t(U16(t, at)) << 16) | std::size_t(U16(t, at + 2)) : 0;
}

// The character maps POV-Ray 3.7 tries for an ASCII-charset string, in its order (platform,
// encoding): Macintosh Roman, Windows Unicode, Unicode 2.0, Windows symbol; of the formats it
// reads (0, 4 and 6).
FT_CharMap PovRayCharMap(FT_Face face) {
    static constexpr int kOrder[4][2] = {{1, 0}, {3, 1}, {0, 3}, {3, 0}};
    for (const auto& want : kOrder)
        for (int i = 0; i < face->num_charmaps; ++i) {
            FT_CharMap cm = face->charmaps[i];
            const long format = FT_Get_CMap_Format(cm);
            if (cm->platform_id == want[0] && cm->encoding_id == want[1] &&
                (format == 0 || format == 4 || format == 6))
                return cm;
        }
    return nullptr;
}

// One TrueType contour (on-curve points and conic control points) as line and quadratic
// segments: between two consecutive control points lies an implied on-curve point, their
// midpoint.
void AddContour(const FT_Vector* p, const char* tags, int n, double unit, glm::dvec2 shift,
                std::vector<scene::Text::Segment>& out) {
    if (n < 2) return;
    auto at = [&](int i) { return glm::dvec2(double(p[i].x), double(p[i].y)) * unit + shift; };
    auto on = [&](int i) { return FT_CURVE_TAG(tags[i]) == FT_CURVE_TAG_ON; };
    // Start at an on-curve point: the first one, or the midpoint of two control points.
    int first = -1;
    for (int i = 0; i < n; ++i)
        if (on(i)) {
            first = i;
            break;
        }
    const bool allControl = first < 0;
    if (allControl) first = 0;
    // Every point a control point: start between the last and the first, the first pending.
    const glm::dvec2 start = allControl ? 0.5 * (at(0) + at(n - 1)) : at(first);
    glm::dvec2 pen = start;
    bool pending = allControl;  // a control point waits for its end
    glm::dvec2 control = at(first);
    for (int k = 1; k <= n; ++k) {
        const int i = (first + k) % n;
        const bool closing = k == n;
        const glm::dvec2 q = closing ? start : at(i);
        if (closing || on(i)) {
            if (pending) {
                out.push_back({pen, control, q, true});
                pending = false;
            } else if (q != pen) {
                out.push_back({pen, 0.5 * (pen + q), q, false});
            }
            pen = q;
        } else {
            if (pending) {
                const glm::dvec2 mid = 0.5 * (control + q);
                out.push_back({pen, control, mid, true});
                pen = mid;
            }
            control = q;
            pending = true;
        }
    }
}

}  // namespace

std::vector<std::uint32_t> TextCodes(const std::string& s) {
    std::vector<std::uint32_t> codes;
    codes.reserve(s.size());
    for (unsigned char c : s) codes.push_back(c);
    return codes;
}

bool LayOutText(const std::string& font, const std::vector<std::uint32_t>& codes, double thickness,
                glm::dvec3 offset, scene::Text& out, std::string& error) {
    FT_Library raw = nullptr;
    if (FT_Init_FreeType(&raw) != 0) {
        error = "FreeType could not start";
        return false;
    }
    std::unique_ptr<FT_LibraryRec_, LibraryDeleter> library(raw);
    FT_Face rawFace = nullptr;
    if (FT_New_Memory_Face(raw, reinterpret_cast<const FT_Byte*>(font.data()),
                           static_cast<FT_Long>(font.size()), 0, &rawFace) != 0) {
        error = "not a font FreeType can read";
        return false;
    }
    std::unique_ptr<FT_FaceRec_, FaceDeleter> face(rawFace);
    const auto* head = static_cast<const TT_Header*>(FT_Get_Sfnt_Table(rawFace, FT_SFNT_HEAD));
    const auto* hhea = static_cast<const TT_HoriHeader*>(FT_Get_Sfnt_Table(rawFace, FT_SFNT_HHEA));
    const std::vector<unsigned char> glyf = SfntTable(rawFace, TTAG_glyf);
    const std::vector<unsigned char> loca = SfntTable(rawFace, TTAG_loca);
    const std::vector<unsigned char> hmtx = SfntTable(rawFace, TTAG_hmtx);
    if (!head || !hhea || glyf.empty() || loca.empty() || hmtx.empty()) {
        error =
            "not a TrueType font (POV-Ray's text reads TrueType outlines: the glyf, loca "
            "and hmtx tables)";
        return false;
    }
    const int unitsPerEm = head->Units_Per_EM;
    if (unitsPerEm < 16 || unitsPerEm > 16384) {
        error = "invalid TrueType font data (units per em " + std::to_string(unitsPerEm) + ")";
        return false;
    }
    FT_CharMap charMap = PovRayCharMap(rawFace);
    if (charMap) FT_Set_Charmap(rawFace, charMap);
    const bool symbolMap = charMap && FT_Get_CMap_Format(charMap) == 4;
    const long numGlyphs = rawFace->num_glyphs;
    const int numHMetrics = std::max<int>(1, hhea->number_Of_HMetrics);
    const bool longLoca = head->Index_To_Loc_Format != 0;
    const double unit = 1.0 / unitsPerEm;

    auto glyphIndex = [&](std::uint32_t code) -> FT_UInt {
        if (!charMap) return 0;
        FT_UInt g = FT_Get_Char_Index(rawFace, code);
        // POV-Ray looks for a symbol font's characters in the private use area, too.
        if (g == 0 && symbolMap && code < 0x100) g = FT_Get_Char_Index(rawFace, code + 0xF000);
        return g < numGlyphs ? g : 0;
    };
    auto advance = [&](FT_UInt g) {
        const int i = std::min<int>(int(g), numHMetrics - 1);
        return U16(hmtx, 4 * std::size_t(i));
    };
    auto leftBearing = [&](FT_UInt g) {
        if (int(g) < numHMetrics) return S16(hmtx, 4 * std::size_t(g) + 2);
        return S16(hmtx, 4 * std::size_t(numHMetrics) + 2 * (std::size_t(g) - numHMetrics));
    };
    auto glyfOffset = [&](FT_UInt g) -> std::size_t {
        return longLoca ? U32(loca, 4 * std::size_t(g)) : 2 * std::size_t(U16(loca, 2 * g));
    };

    out = scene::Text{};
    out.thickness = thickness;
    glm::dvec2 total{0};
    FT_UInt previous = 0;
    for (std::size_t i = 0; i < codes.size(); ++i) {
        const std::uint32_t code = codes[i];
        const FT_UInt g = glyphIndex(code);
        // The glyph header's box, as POV-Ray reads it: zero for a space, whose outline it
        // never reads.
        int numContours = 0, xMin = 0, yMin = 0, xMax = 0, yMax = 0;
        const std::size_t at = glyfOffset(g);
        const bool empty = glyfOffset(g + 1) <= at;
        if (code != ' ' && !empty && at + 10 <= glyf.size()) {
            numContours = S16(glyf, at);
            xMin = S16(glyf, at + 2);
            yMin = S16(glyf, at + 4);
            xMax = S16(glyf, at + 6);
            yMax = S16(glyf, at + 8);
        }
        scene::Text::Glyph glyph;
        const FT_Outline* outline = nullptr;
        if (numContours != 0 &&
            FT_Load_Glyph(rawFace, g, FT_LOAD_NO_SCALE | FT_LOAD_NO_HINTING | FT_LOAD_NO_BITMAP) ==
                0 &&
            rawFace->glyph->format == FT_GLYPH_FORMAT_OUTLINE) {
            outline = &rawFace->glyph->outline;
            // FreeType moves an outline whose header xMin differs from its left side bearing
            // by the difference (its phantom point at the origin); POV-Ray reads the points as
            // stored.
            FT_Outline_Translate(outline, xMin - leftBearing(g), 0);
            // POV-Ray widens the header's box to the points it reads (timrom.ttf's headers
            // are narrower than their glyphs).
            for (int k = 0; k < outline->n_points; ++k) {
                xMin = std::min<int>(xMin, int(outline->points[k].x));
                xMax = std::max<int>(xMax, int(outline->points[k].x));
                yMin = std::min<int>(yMin, int(outline->points[k].y));
                yMax = std::max<int>(yMax, int(outline->points[k].y));
            }
        }
        glm::dvec2 shift;
        if (i == 0) {
            // The first glyph starts at the origin; the next one after its width.
            shift = glm::dvec2(-xMin * unit, 0);
            total = glm::dvec2((advance(g) - leftBearing(g)) * unit, 0);
        } else {
            int kern = 0;
            FT_Vector k{0, 0};
            if (FT_HAS_KERNING(rawFace) &&
                FT_Get_Kerning(rawFace, previous, g, FT_KERNING_UNSCALED, &k) == 0)
                kern = std::max<int>(int(k.x), -unitsPerEm);
            shift = glm::dvec2(total.x + (leftBearing(g) - xMin + kern) * unit, total.y);
            total.x += (advance(g) + kern) * unit;
        }
        total += glm::dvec2(offset);
        previous = g;
        if (outline) {
            int begin = 0;
            for (int c = 0; c < outline->n_contours; ++c) {
                const int end = outline->contours[c];
                AddContour(outline->points + begin, outline->tags + begin, end - begin + 1, unit,
                           shift, glyph.segments);
                begin = end + 1;
            }
        }
        glyph.boxMin = glm::dvec2(xMin, yMin) * unit + shift;
        glyph.boxMax = glm::dvec2(xMax, yMax) * unit + shift;
        out.glyphs.push_back(std::move(glyph));
    }
    return true;
}

}  // namespace nsc::lang
