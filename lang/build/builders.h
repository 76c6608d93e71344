// Shared pieces of the block builders (objects, textures, camera, settings): a typed cursor
// over an expanded block and the modifiers every builder reads the same way.
#pragma once

#include <cstdio>
#include <functional>
#include <initializer_list>
#include <set>
#include <string>
#include <string_view>

#include "lang/eval/evaluator.h"

namespace nsc::lang {

/// A number for a message, shortest form ("1e+30", "0.5").
inline std::string Num(double d) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", d);
    return buf;
}
/// CSG levels an object may nest: the renderer and `nsc dump` walk CSG recursively, on threads
/// whose stack is whatever `ulimit -s` gives.
constexpr std::uint32_t kMaxCsgDepth = 128;
/// The largest magnitude a coordinate, radius or knot may have (lang/build/geometry_limits.cpp says
/// why).
constexpr double kMaxMagnitude = 1e30;

/// The words reflection { } and irid { } take (`fresnel`, `falloff F`, `thickness T`, ...) and
/// slope { }'s `point_at` and `altitude`: a list keeps each as a string marked by
/// kListModifierMark, which no scene string can begin with, for the finish (lang/build/
/// finish.cpp) or the slope pattern (patterns.cpp) to read.
inline constexpr const char* kListModifierMark = "\x01";
inline bool IsListModifier(std::string_view kw) {
    return kw == "metallic" || kw == "fresnel" || kw == "falloff" || kw == "exponent" ||
           kw == "thickness" || kw == "turbulence" || kw == "point_at" || kw == "altitude";
}

/// \brief A cursor over an expanded block, with typed reads that report located errors.
class BlockReader {
  public:
    /// `keepFunctions`: the block reads function values itself (a pigment's function
    /// pattern); elsewhere they are warned about and dropped.
    BlockReader(Evaluator& ev, std::vector<Elem>& elems, SourceLoc loc, const char* what,
                bool keepFunctions = false)
        : ev_(ev), elems_(elems), loc_(loc), what_(what) {
        if (!keepFunctions) DropFunctionPatterns();
    }

    bool AtEnd() const { return i_ >= elems_.size(); }
    Elem& Peek() { return elems_[i_]; }
    Elem& Next() { return elems_[i_++]; }
    bool PeekKeyword(const char* kw) {
        return !AtEnd() && Peek().isKeyword && ev_.Name(Peek().sym) == kw;
    }
    bool AcceptKeyword(const char* kw) {
        if (PeekKeyword(kw)) {
            ++i_;
            return true;
        }
        return false;
    }
    bool PeekValue(ValueKind kind) {
        return !AtEnd() && !Peek().isKeyword && Peek().value.kind == kind;
    }
    bool PeekNumeric() { return !AtEnd() && !Peek().isKeyword && Peek().value.IsNumeric(); }
    SourceLoc HereLoc() { return AtEnd() ? loc_ : Peek().loc; }

    const Value& NextValue(std::string_view field) {
        if (AtEnd()) ev_.Fail(loc_, std::string(what_) + ": missing " + std::string(field));
        Elem& el = Next();
        if (el.isKeyword)
            ev_.Fail(el.loc, std::string(what_) + ": expected " + std::string(field) +
                                 ", found keyword '" + ev_.Name(el.sym) + "'");
        return el.value;
    }
    double NextFloat(std::string_view field) {
        SourceLoc at = HereLoc();
        const Value& v = NextValue(field);
        if (v.kind != ValueKind::Float)
            ev_.Fail(at, std::string(what_) + ": " + std::string(field) + " must be a float, got " +
                             KindName(v.kind));
        if (!std::isfinite(v.num[0]))
            ev_.Fail(at,
                     std::string(what_) + ": " + std::string(field) + " is not a finite number");
        return v.num[0];
    }
    /// A float that the shading multiplies (a finish's or a light's): within kMaxMagnitude,
    /// as colours are, so that a pixel never overflows to infinity or NaN.
    double NextShadingFloat(std::string_view field) {
        SourceLoc at = HereLoc();
        const double v = NextFloat(field);
        if (!(std::fabs(v) <= kMaxMagnitude))
            ev_.Fail(at, std::string(what_) + ": " + std::string(field) + " is " + Num(v) +
                             ", too large: nsc limits the values of textures and lights to "
                             "magnitudes of " +
                             Num(kMaxMagnitude) + " (larger ones overflow the shading)");
        return v;
    }
    glm::dvec3 NextVec3(std::string_view field) {
        SourceLoc at = HereLoc();
        const Value& v = NextValue(field);
        if (!v.IsNumeric())
            ev_.Fail(at, std::string(what_) + ": " + std::string(field) +
                             " must be a vector, got " + KindName(v.kind));
        glm::dvec3 r = ev_.ToVec3(v, at);
        if (!std::isfinite(r.x) || !std::isfinite(r.y) || !std::isfinite(r.z))
            ev_.Fail(at, std::string(what_) + ": " + std::string(field) + " is not finite");
        return r;
    }
    glm::dvec2 NextVec2(std::string_view field) {
        SourceLoc at = HereLoc();
        const Value& v = NextValue(field);
        if (!v.IsNumeric())
            ev_.Fail(at, std::string(what_) + ": " + std::string(field) +
                             " must be a 2-D vector, got " + KindName(v.kind));
        glm::dvec2 r = v.n == 1 ? glm::dvec2(v.num[0]) : glm::dvec2(v.num[0], v.num[1]);
        return r;
    }
    scene::Color NextColor(std::string_view field) {
        SourceLoc at = HereLoc();
        return ev_.ToColor(NextValue(field), at);
    }
    [[noreturn]] void Unexpected() {
        Elem& el = Peek();
        if (el.isKeyword)
            ev_.Fail(el.loc,
                     std::string("unexpected keyword '") + ev_.Name(el.sym) + "' in " + what_);
        ev_.Fail(el.loc,
                 std::string(KindName(el.value.kind)) + " is not expected here in " + what_);
    }
    const char* What() const { return what_; }
    SourceLoc Loc() const { return loc_; }

  private:
    // A function value in a block other than a pigment (`normal { function { ... } }`, a
    // macro's function spliced into one) is a function pattern nsc does not draw there:
    // warned about like the keyword.
    void DropFunctionPatterns() {
        for (std::size_t i = 0; i < elems_.size();) {
            if (!elems_[i].isKeyword && elems_[i].value.kind == ValueKind::Function) {
                ev_.Unsupported(elems_[i].loc, "function{}",
                                "'function { ... }' is not supported by nsc and is ignored");
                elems_.erase(elems_.begin() + static_cast<std::ptrdiff_t>(i));
            } else {
                ++i;
            }
        }
    }

    Evaluator& ev_;
    std::vector<Elem>& elems_;
    std::size_t i_ = 0;
    SourceLoc loc_;
    const char* what_;
};

/// Reads translate/rotate/scale/matrix/transform (or a transform value) if next; `inverse`, if
/// given, receives its inverse as POV-Ray computes it.
bool ReadTransform(Evaluator& ev, BlockReader& r, glm::dmat4& m, glm::dmat4* inverse = nullptr);
/// Skips a keyword POV-Ray accepts and nsc ignores (warning once), with one value after it.
bool SkipIgnored(Evaluator& ev, BlockReader& r, std::initializer_list<const char*> words);
/// The number after `noise_generator`, truncated as POV-Ray reads it: 1 to 3, or (a pattern's
/// own, `lowest` 0) 0 for global_settings' choice; else an error naming `where`.
int ReadNoiseGenerator(Evaluator& ev, BlockReader& r, int lowest, const char* where);
void TransformTexture(scene::Texture& t, const glm::dmat4& m);
/// Puts `top` on `stack` as POV-Ray layers `texture {stack} texture {top}` (texture_maps.cpp):
/// top first, then its layers, then the stack's. A pattern of textures is no layer: on either
/// side it is POV-Ray's error.
void LayerTexture(Evaluator& ev, SourceLoc at, scene::Texture& stack, const scene::Texture& top);
/// `warp { }` in a texture (texture_maps.cpp): on the pattern of textures given in the block,
/// or (`patternHere` false) POV-Ray's error.
void ReadTextureWarp(Evaluator& ev, BlockReader& r, scene::Texture& t, bool patternHere);
/// The entries of the pigment's (texture's) map that left their value out: weight 1 in an
/// average map, else the error POV-Ray gives, at `at` (texture_maps.cpp).
void CheckMapValues(Evaluator& ev, scene::Pigment& p, SourceLoc at);
void CheckMapValues(Evaluator& ev, scene::Texture& t, SourceLoc at);
/// The pattern keyword (scene::kPatternNames) next in `r`, or null.
const scene::PatternName* PeekPatternName(Evaluator& ev, BlockReader& r);
/// checker, hexagon, brick, square, triangular and cubic: patterns whose value is the index
/// of a block.
bool IsBlockPattern(scene::Pattern::Kind kind);
/// Reads a pattern keyword with its own values, or one pattern modifier (turbulence, octaves,
/// omega, lambda, frequency, phase, the wave types, noise_generator, agate_turb, brick_size,
/// mortar), into `p`: the one reader of `pattern { }` and of pattern pigments. A block
/// pattern's colour list is read by `readBlockColors` (null: skipped). False when the next
/// element is neither.
bool ReadPatternPart(Evaluator& ev, BlockReader& r, scene::Pattern& p,
                     const std::function<void(scene::Pattern::Kind)>& readBlockColors);
/// The checks POV-Ray makes once a pattern is read (pavement's numbers against its tables).
void CheckPatternParameters(Evaluator& ev, const scene::Pattern& p, SourceLoc at);
/// A `warp { }` value next in `r`, added to the pattern as POV-Ray adds it to its warp list
/// (lang/build/warps.cpp): the transform given since the last warp (`headFromPoint`, the
/// inverse of those transforms, then reset to the identity) and the warp act before every
/// warp already there. False when the next element is no warp.
bool ReadWarp(BlockReader& r, scene::Pattern& p, glm::dmat4& headFromPoint);
/// A function value next in `r` (`function { ... }`, or a macro's function spliced in) made
/// the pattern: POV-Ray's function pattern of x, y, z (lang/build/patterns.cpp). False when
/// the next element is no function.
bool ReadFunctionPattern(Evaluator& ev, BlockReader& r, scene::Pattern& p);
/// `df3 "FILE"` after density_file: the file's voxels (density_file.cpp), or an error there.
std::shared_ptr<const scene::DensityFile> ReadDensityFile(Evaluator& ev, BlockReader& r);
void ApplyTransform(ObjNode& node, const glm::dmat4& m, bool hasTexture);
void PropagateTexture(ObjNode& node);
// Object modifiers that change what is drawn (object_modifiers.cpp).
/// A clipped_by { } or bounded_by { } value among an object's modifiers.
void ApplyClipBound(Evaluator& ev, const Elem& el, ObjNode& node);
/// no_image, no_reflection, double_illuminate; false if `mod` is none of them.
bool ReadDrawFlag(Evaluator& ev, BlockReader& r, const std::string& mod, ObjNode& node);
/// An object's transform reaching its clipping and bounding objects.
void TransformModifierObjects(scene::Object& o, const glm::dmat4& m);
/// What POV-Ray's parser does with a top-level object's bounds (Link_To_Frame).
void LinkToFrame(scene::Object& o);
glm::dmat4 PovRotation(glm::dvec3 degrees);

/// POV-Ray's image file keywords (png, tga, ..., pot, sys; image_maps.cpp).
bool IsImageFormatWord(std::string_view word);
/// The image file `name` that block `kw` names at `nameAt`, found as POV-Ray finds it (the
/// format from its extension when `format` is empty) and recorded once per file and decoding
/// in the scene's images; a missing or refused file is a located error.
std::shared_ptr<scene::ImageFile> RegisterImageFile(Evaluator& ev, const std::string& kw,
                                                    const std::string& name, SourceLoc nameAt,
                                                    std::string format,
                                                    const scene::ImageGamma& gamma,
                                                    int premultiplied);

}  // namespace nsc::lang
