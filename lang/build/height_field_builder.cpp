// height_field { IMAGE | function W, H { F } [smooth] [water_level L] [hierarchy [B]] }, as
// POV-Ray 3.7's Parse_HField and Make_Pattern_Image read it.
//
// Design note. An image file is only found and recorded here (the renderer reads it before
// rendering and turns its pixels into heights, renderer/shapes/height_field.cpp), with no
// decoding curve: POV-Ray reads a height field's image as stored. A function is run now, at
// every grid point, as POV-Ray's parser does: pixel (i, j) of the W x H image it makes is
// F(i / (W - 1), j / (H - 1), 0), stored as 16 bits, and the image's row j is the grid's row
// H - 1 - j. A pigment function gives its colour, stored as 16 bits a channel, and the height
// is the greyscale of that.
#include <algorithm>
#include <cmath>

#include "lang/build/builders.h"
#include "lang/build/shape_table.h"
#include "renderer/function/vm.h"

namespace nsc::lang {

namespace {

// The largest grid nsc builds from a function: POV-Ray keeps 16-bit sizes, and 4096^2 points
// are already 32 MB of heights.
constexpr double kMaxFunctionSize = 4096;

// POV-Ray's 16-bit image storage of a value: truncated, and (where POV-Ray's cast has no
// defined result) clamped to 0..65535.
std::uint16_t Store16(double v) {
    const float scaled = static_cast<float>(v) * 65535.0f;
    if (!(scaled > 0)) return 0;
    return scaled >= 65535.0f ? 65535 : static_cast<std::uint16_t>(scaled);
}

void ReadFunction(Evaluator& ev, BlockReader& r, scene::HeightField& hf) {
    const SourceLoc at = r.HereLoc();
    const Value& list = r.NextValue("the function's sizes and body");
    const auto* arr = list.kind == ValueKind::Array
                          ? std::get_if<std::shared_ptr<ArrayValue>>(&list.ref)
                          : nullptr;
    if (!arr || !*arr || (*arr)->elems.size() != 3 || !(*arr)->elems[0].IsNumeric() ||
        !(*arr)->elems[1].IsNumeric() || (*arr)->elems[2].kind != ValueKind::Function)
        ev.Fail(at, "height_field: expected function WIDTH, HEIGHT { BODY }");
    const double w = (*arr)->elems[0].num[0], h = (*arr)->elems[1].num[0];
    if (!(w >= 2 && h >= 2 && w <= kMaxFunctionSize && h <= kMaxFunctionSize))
        ev.Fail(at, "height_field: the function's width and height must be 2 to " +
                        std::to_string(static_cast<int>(kMaxFunctionSize)) + ", got " + Num(w) +
                        ", " + Num(h));
    const auto* program =
        std::get_if<std::shared_ptr<const scene::FunctionProgram>>(&(*arr)->elems[2].ref);
    if (!program || !*program) ev.Fail(at, "height_field: the function has no compiled body");
    const scene::FunctionProgram& f = **program;
    hf.width = static_cast<int>(w);  // POV-Ray truncates the sizes
    hf.depth = static_cast<int>(h);
    ev.CheckMemory(at, "the height_field's grid",
                   static_cast<std::size_t>(hf.width) * hf.depth * 8);
    if (!f.pigment && f.parameterCount != 3)
        ev.Fail(at, "height_field: the function must take x, y, z, it takes " +
                        std::to_string(f.parameterCount));
    if (!f.unevaluated.empty())
        ev.Unsupported(at, f.unevaluated + "{function}",
                       f.unevaluated +
                           " is not evaluated by nsc yet: the height_field's "
                           "function gives 0 there");
    scene::SceneQueries* queries = nullptr;
    scene::Pigment pigment;
    if (f.pigment) {
        pigment = *f.pigment;
        if (pigment.pattern.noiseGenerator == 0)
            pigment.pattern.noiseGenerator = ev.scene_.settings.noiseGenerator;
        queries = &ev.Queries(at, "height_field { function { pigment { } } }");
    } else if (f.readsPigments) {
        ev.Queries(at, "a height_field function that reads a pigment function");
    }
    function::Context context;
    context.noiseGenerator = ev.scene_.settings.noiseGenerator;
    hf.heights.resize(static_cast<std::size_t>(hf.width) * hf.depth);
    for (int j = 0; j < hf.depth; ++j) {
        const double py = static_cast<double>(j) / (hf.depth - 1);
        const std::size_t row = static_cast<std::size_t>(hf.depth - 1 - j) * hf.width;
        for (int i = 0; i < hf.width; ++i) {
            const double px = static_cast<double>(i) / (hf.width - 1);
            if (queries) {
                const scene::Color c = queries->EvalPigment(pigment, glm::dvec3(px, py, 0));
                const float r16 = Store16(c.r) / 65535.0f, g16 = Store16(c.g) / 65535.0f,
                            b16 = Store16(c.b) / 65535.0f;
                hf.heights[row + i] = Store16(0.297 * r16 + 0.589 * g16 + 0.114 * b16);
            } else {
                const double args[3] = {px, py, 0.0};
                hf.heights[row + i] = Store16(function::Run(f, args, context));
            }
        }
    }
}

}  // namespace

scene::Shape BuildHeightField(Evaluator& ev, BlockReader& r, SourceLoc loc) {
    scene::HeightField hf;
    if (r.AcceptKeyword("function")) {
        ReadFunction(ev, r, hf);
    } else {
        std::string format;
        if (!r.AtEnd() && r.Peek().isKeyword && IsImageFormatWord(ev.Name(r.Peek().sym))) {
            const SourceLoc at = r.Peek().loc;
            format = ev.Name(r.Next().sym);
            if (format == "pot")
                ev.Unsupported(at, "height_field-pot",
                               "height_field: nsc reads no 'pot' files (Fractint's 16-bit GIF "
                               "pairs): the height field is empty");
            if (format == "sys") format = "png";
        }
        const SourceLoc nameAt = r.HereLoc();
        const Value& name = r.NextValue("the image file name or function W, H { }");
        if (name.kind != ValueKind::String)
            ev.Fail(nameAt, "height_field: expected the image file name, a string, got " +
                                std::string(KindName(name.kind)));
        if (format != "pot") {
            scene::ImageGamma gamma;
            gamma.kind = scene::ImageGamma::Kind::None;  // heights are the stored values
            hf.image = RegisterImageFile(ev, "height_field", name.Str(), nameAt, format, gamma, -1);
        }
    }
    for (;;) {
        if (r.AcceptKeyword("smooth")) {
            hf.smooth = true;
        } else if (r.AcceptKeyword("water_level")) {
            hf.waterLevel = r.NextFloat("the water level");
        } else if (r.AcceptKeyword("hierarchy")) {
            if (r.PeekNumeric()) hf.hierarchy = r.NextFloat("the hierarchy flag") != 0;
        } else {
            break;
        }
    }
    (void)loc;
    return hf;
}

}  // namespace nsc::lang
