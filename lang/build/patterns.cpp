// pattern { }: a pattern and its modifiers read into a scene::Pattern, as
// `function { pattern { agate scale 2 } }` gives it; pigments read theirs with the same
// reader (ReadPatternPart), so a pattern means one thing wherever it is written.
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_inverse.hpp>

#include "lang/build/builders.h"
#include "lang/build/transform_inverse.h"

namespace nsc::lang {

namespace {

using Wave = scene::Pattern::Wave;

struct WaveWord {
    const char* name;
    Wave wave;
};
constexpr WaveWord kWaveWords[] = {
    {"ramp_wave", Wave::Ramp},       {"triangle_wave", Wave::Triangle}, {"sine_wave", Wave::Sine},
    {"scallop_wave", Wave::Scallop}, {"cubic_wave", Wave::Cubic},       {"poly_wave", Wave::Poly},
};

}  // namespace

const scene::PatternName* PeekPatternName(Evaluator& ev, BlockReader& r) {
    if (r.AtEnd() || !r.Peek().isKeyword) return nullptr;
    const std::string& word = ev.Name(r.Peek().sym);
    for (const scene::PatternName& p : scene::kPatternNames)
        if (word == p.name) return &p;
    return nullptr;
}

bool IsBlockPattern(scene::Pattern::Kind kind) {
    using Kind = scene::Pattern::Kind;
    return kind == Kind::Checker || kind == Kind::Brick || kind == Kind::Hexagon ||
           kind == Kind::Square || kind == Kind::Triangular || kind == Kind::Cubic;
}

namespace {

bool IsFractal(scene::Pattern::Kind kind) {
    using Kind = scene::Pattern::Kind;
    return kind == Kind::Mandel || kind == Kind::Julia || kind == Kind::Magnet;
}

int ReadIterations(BlockReader& r) {
    return static_cast<int>(r.NextFloat("the fractal's max_iteration"));
}

// magnet N mandel M, magnet N julia <c>, M: POV-Ray's magnet fractals.
void ReadMagnet(Evaluator& ev, BlockReader& r, scene::Pattern& p) {
    const SourceLoc at = r.HereLoc();
    const int type = static_cast<int>(r.NextFloat("the magnet type"));
    if (r.AcceptKeyword("mandel")) {
        p.magnetJulia = false;
    } else if (r.AcceptKeyword("julia")) {
        p.magnetJulia = true;
    } else {
        ev.Fail(r.HereLoc(),
                "pattern: magnet needs 'mandel' or 'julia' after its type (POV-Ray: \"Invalid "
                "magnet pattern found. Valid types are 'mandel' and 'julia'.\")");
    }
    if (type != 1 && type != 2)
        ev.Fail(at, "pattern: the magnet type must be 1 or 2, got " + std::to_string(type));
    p.magnetType = type;
    if (p.magnetJulia) p.juliaC = r.NextVec2("the magnet julia constant");
    p.maxIterations = ReadIterations(r);
}

// POV-Ray keeps the tiling and pavement numbers in an unsigned char: 257 is 1, -1 is 255.
int ByteOf(double v) {
    return static_cast<unsigned char>(static_cast<int>(v));
}

// pavement's modifiers: number_of_sides, number_of_tiles and pattern (only pavement has them,
// as POV-Ray says), and its own exterior, interior and form.
bool ReadPavementModifier(Evaluator& ev, BlockReader& r, scene::Pattern& p) {
    using Kind = scene::Pattern::Kind;
    const SourceLoc at = r.HereLoc();
    struct Word {
        const char* name;
        int scene::Pattern::*field;
        bool pavementOnly;
    };
    static constexpr Word kWords[] = {
        {"number_of_sides", &scene::Pattern::pavementSides, true},
        {"number_of_tiles", &scene::Pattern::pavementTiles, true},
        {"pattern", &scene::Pattern::pavementNumber, true},
        {"exterior", &scene::Pattern::pavementExterior, false},
        {"interior", &scene::Pattern::pavementInterior, false},
        {"form", &scene::Pattern::pavementForm, false},
    };
    for (const Word& w : kWords) {
        if (!r.PeekKeyword(w.name)) continue;
        if (p.kind != Kind::Pavement) {
            if (!w.pavementOnly) return false;  // the fractals' and crackle's
            ev.Fail(at, std::string("pattern: '") + w.name +
                            "' is only for pavement (POV-Ray: \"Keyword '" + w.name +
                            "' can only be used in a pavement statement.\")");
        }
        r.Next();
        p.*w.field = ByteOf(r.NextFloat(std::string("the pavement's ") + w.name));
        return true;
    }
    return false;
}

// The fractal's and crackle's modifiers: exponent, exterior, interior, metric, form, offset,
// solid, and quilted's control points.
bool ReadCellAndFractalModifier(Evaluator& ev, BlockReader& r, scene::Pattern& p) {
    using Kind = scene::Pattern::Kind;
    const SourceLoc at = r.HereLoc();
    if (ReadPavementModifier(ev, r, p)) return true;
    if (r.AcceptKeyword("exponent")) {
        if (p.kind != Kind::Mandel && p.kind != Kind::Julia)
            ev.Fail(at, "pattern: 'exponent' is only for mandel and julia");
        const int n = static_cast<int>(r.NextFloat("the fractal exponent"));
        if (n >= 2 && n <= scene::kMaxFractalExponent) {
            p.fractalExponent = n;
        } else {
            ev.Warn(at, "pattern: a fractal exponent must be 2 to " +
                            std::to_string(scene::kMaxFractalExponent) + ", not " +
                            std::to_string(n) + "; using 2 (as POV-Ray does)");
            p.fractalExponent = 2;
        }
    } else if (r.AcceptKeyword("exterior")) {
        if (!IsFractal(p.kind))
            ev.Fail(at, "pattern: 'exterior' is only for mandel, julia and magnet here");
        p.exteriorType = static_cast<int>(r.NextFloat("the exterior type"));
        if (p.exteriorType < 0 || p.exteriorType > 6)
            ev.Fail(at,
                    "pattern: the fractal exterior type must be 0 to 6 (POV-Ray: \"Invalid "
                    "fractal pattern exterior type. Valid types are 0 to 6.\")");
        p.exteriorFactor = r.NextFloat("the exterior factor");
    } else if (r.AcceptKeyword("interior")) {
        if (!IsFractal(p.kind))
            ev.Fail(at, "pattern: 'interior' is only for mandel, julia and magnet here");
        p.interiorType = static_cast<int>(r.NextFloat("the interior type"));
        if (p.interiorType < 0 || p.interiorType > 6)
            ev.Fail(at,
                    "pattern: the fractal interior type must be 0 to 6 (POV-Ray: \"Invalid "
                    "fractal pattern interior type. Valid types are 0 to 6.\")");
        p.interiorFactor = r.NextFloat("the interior factor");
    } else if (p.kind == Kind::Crackle && r.AcceptKeyword("metric")) {
        // A vector for compatibility: POV-Ray reads only its x.
        p.crackleMetric = r.NextVec3("the crackle metric").x;
    } else if (p.kind == Kind::Crackle && r.AcceptKeyword("form")) {
        p.crackleForm = r.NextVec3("the crackle form");
    } else if (p.kind == Kind::Crackle && r.AcceptKeyword("offset")) {
        p.crackleOffset = r.NextFloat("the crackle offset");
    } else if (r.AcceptKeyword("solid")) {
        if (p.kind != Kind::Crackle) ev.Fail(at, "pattern: 'solid' is only for crackle");
        p.crackleSolid = true;
    } else if (r.AcceptKeyword("control0")) {
        if (p.kind != Kind::Quilted) ev.Fail(at, "pattern: 'control0' is only for quilted");
        p.control0 = r.NextFloat("control0");
    } else if (r.AcceptKeyword("control1")) {
        if (p.kind != Kind::Quilted) ev.Fail(at, "pattern: 'control1' is only for quilted");
        p.control1 = r.NextFloat("control1");
    } else {
        return false;
    }
    return true;
}

// `slope <dir>` or `slope { [point_at] <v> [, low, high] [altitude <dir> [, low, high]] }` (a
// list block, its words marked), as POV-Ray's ParseSlopePattern reads it: the slope and the
// altitude weighted by the lengths of their vectors.
void ReadSlope(Evaluator& ev, BlockReader& r, scene::Pattern& p) {
    const SourceLoc at = r.HereLoc();
    const Value& v = r.NextValue("the slope direction");
    const std::vector<Value> list =
        v.kind == ValueKind::Array ? v.Arr()->elems : std::vector<Value>{v};
    const std::string mark = kListModifierMark;
    auto isWord = [&](std::size_t i, const char* word) {
        return i < list.size() && list[i].kind == ValueKind::String && list[i].Str() == mark + word;
    };
    auto vector = [&](std::size_t i) {
        if (i >= list.size() || !list[i].IsNumeric())
            ev.Fail(at,
                    "slope: needs a direction vector: slope { [point_at] <v> [, low, high] "
                    "[altitude <dir> [, low, high]] }");
        return list[i].n == 1 ? glm::dvec3(list[i].num[0]) : list[i].AsVec3();
    };
    // `, low, high` after a vector at i: the range, or none (POV-Ray warns of an empty one).
    auto range = [&](std::size_t& i, double& low, double& width) {
        double lo = 0.0, hi = 0.0;
        if (i < list.size() && list[i].IsNumeric() && list[i].n == 1) lo = list[i++].num[0];
        if (i < list.size() && list[i].IsNumeric() && list[i].n == 1) hi = list[i++].num[0];
        if (hi != 0.0 && hi == lo) {
            ev.Warn(at,
                    "slope: zero gradient range, ignored (POV-Ray: \"Zero gradient range, "
                    "ignoring.\")");
            low = width = 0.0;
        } else {
            low = lo;
            width = hi - lo;
        }
    };
    std::size_t i = 0;
    p.slopePointAt = isWord(i, "point_at");
    if (p.slopePointAt) ++i;
    glm::dvec3 slope = vector(i++);
    double low = 0.0, width = 0.0;
    range(i, low, width);
    p.slopeLow = low;
    p.slopeHigh = low + (width != 0.0 ? width : 1.0);
    glm::dvec3 altitude(0.0);
    p.altitudeLow = p.altitudeWidth = 0.0;
    if (isWord(i, "altitude")) {
        if (p.slopePointAt)
            ev.Fail(at,
                    "slope: 'altitude' cannot go with 'point_at' (POV-Ray: \"Keyword "
                    "'altitude' cannot be used with 'point_at' in slope pattern.\")");
        altitude = vector(++i);
        ++i;
        range(i, p.altitudeLow, p.altitudeWidth);
    }
    if (i < list.size())
        ev.Fail(at,
                "slope: expected slope { [point_at] <v> [, low, high] [altitude <dir> [, low, "
                "high]] }");
    if (p.slopePointAt) {
        p.slopeDirection = slope;  // the point looked at, as given
        p.slopeWeight = 1.0;
        p.altitudeWeight = 0.0;
        p.altitudeDirection = glm::dvec3(0.0);
        return;
    }
    double slopeLength = glm::length(slope);
    const double altitudeLength = glm::length(altitude);
    // POV-Ray sums the two lengths in single precision.
    const float total = static_cast<float>(slopeLength + altitudeLength);
    if (total == 0.0f)
        ev.Fail(at,
                "slope: the slope and the altitude vectors are both zero (POV-Ray: \"Zero "
                "length for both slope and gradient.\")");
    p.slopeDirection = slopeLength != 0.0 ? slope / slopeLength : slope;
    p.altitudeDirection = altitudeLength != 0.0 ? altitude / altitudeLength : altitude;
    slopeLength /= static_cast<double>(total);
    p.slopeWeight = slopeLength;
    p.altitudeWeight = 1.0 - slopeLength;
}

}  // namespace

bool ReadPatternPart(Evaluator& ev, BlockReader& r, scene::Pattern& p,
                     const std::function<void(scene::Pattern::Kind)>& readBlockColors) {
    using Kind = scene::Pattern::Kind;
    if (const scene::PatternName* name = PeekPatternName(ev, r)) {
        r.Next();
        p.kind = name->kind;
        // POV-Ray's defaults, set by the pattern keyword (a later modifier overrides them):
        // the block patterns are not wrapped by a frequency, and marble, wood and the
        // spirals are triangle waves.
        p.frequency = IsBlockPattern(p.kind) || p.kind == Kind::Quilted ? 0.0 : 1.0;
        const bool triangle = p.kind == Kind::Marble || p.kind == Kind::Wood ||
                              p.kind == Kind::Spiral1 || p.kind == Kind::Spiral2;
        p.wave = triangle ? Wave::Triangle : Wave::Ramp;
        // The pattern keyword's own values: gradient's direction, spiral arms, block colours.
        switch (p.kind) {
            case Kind::Gradient:
                p.gradient = r.NextVec3("the gradient direction");
                break;
            case Kind::Spiral1:
            case Kind::Spiral2:
                p.arms = static_cast<int>(r.NextFloat("the number of arms"));
                break;
            case Kind::Slope:
                ReadSlope(ev, r, p);
                break;
            case Kind::Tiling: {
                const SourceLoc at = r.HereLoc();
                p.tilingType = ByteOf(r.NextFloat("the tiling number"));
                if (p.tilingType < 1 || p.tilingType > 27)
                    ev.Fail(at,
                            "pattern: the tiling number must be 1 to 27 (POV-Ray: \"Tiling "
                            "number must be between 1 and 27.\")");
                break;
            }
            case Kind::Pavement:
                p.pavementSides = 3;
                p.pavementTiles = 1;
                p.pavementNumber = 1;
                p.pavementExterior = p.pavementInterior = p.pavementForm = 0;
                break;
            case Kind::DensityFile:
                p.densityFile = ReadDensityFile(ev, r);
                p.densityInterpolate = 0;
                break;
            case Kind::Mandel:
                p.maxIterations = ReadIterations(r);
                break;
            case Kind::Julia:
                p.juliaC = r.NextVec2("the julia constant");
                p.maxIterations = ReadIterations(r);
                break;
            case Kind::Magnet:
                ReadMagnet(ev, r, p);
                break;
            case Kind::Checker:
            case Kind::Hexagon:
            case Kind::Brick:
            case Kind::Square:
            case Kind::Triangular:
            case Kind::Cubic:
                if (readBlockColors) {
                    readBlockColors(p.kind);
                } else {
                    // Colours given to a block pattern in a pattern { } mean nothing: its
                    // value is the index of the block.
                    while (!r.AtEnd() && !r.Peek().isKeyword && r.Peek().value.IsNumeric())
                        r.Next();
                }
                break;
            default:
                break;
        }
        return true;
    }
    if (r.PeekValue(ValueKind::PigmentPattern)) {
        // pigment_pattern { PIGMENT }: a pattern whose value is the pigment's greyscale.
        p = scene::Pattern{};
        p.kind = Kind::PigmentPattern;
        p.pigment = std::get<std::shared_ptr<const scene::Pigment>>(r.Next().value.ref);
        return true;
    }
    if (r.PeekValue(ValueKind::Pigment) && r.Peek().value.n == 2) {
        // object { O }: the object pattern (object_pattern.cpp), its colours aside.
        const auto& pigment = *std::get<std::shared_ptr<const scene::Pigment>>(r.Next().value.ref);
        p = scene::Pattern{};
        p.kind = Kind::Object;
        p.object = pigment.pattern.object;
        return true;
    }
    if (p.kind == Kind::DensityFile && r.AcceptKeyword("interpolate")) {
        p.densityInterpolate = static_cast<int>(r.NextFloat("the density_file interpolate value"));
        return true;
    }
    if (ReadCellAndFractalModifier(ev, r, p)) return true;
    if (r.AcceptKeyword("agate_turb")) {
        // POV-Ray keeps agate_turb in single precision.
        p.agateTurbulence = static_cast<float>(r.NextFloat("the agate_turb value"));
    } else if (r.AcceptKeyword("turbulence")) {
        SourceLoc at = r.HereLoc();
        const Value& v = r.NextValue("the turbulence");
        if (!v.IsNumeric()) ev.Fail(at, "pattern: turbulence needs a float or a vector");
        p.turbulence = v.n == 1 ? glm::dvec3(v.num[0]) : v.AsVec3();
        p.hasTurbulence = true;
    } else if (r.AcceptKeyword("octaves")) {
        p.octaves = static_cast<int>(r.NextFloat("the octaves value"));
    } else if (r.AcceptKeyword("omega")) {
        p.omega = r.NextFloat("the omega value");
    } else if (r.AcceptKeyword("lambda")) {
        p.lambda = r.NextFloat("the lambda value");
    } else if (r.AcceptKeyword("frequency")) {
        p.frequency = r.NextFloat("the frequency");
    } else if (r.AcceptKeyword("phase")) {
        p.phase = r.NextFloat("the phase");
    } else if (r.AcceptKeyword("noise_generator")) {
        p.noiseGenerator = ReadNoiseGenerator(ev, r, 0, "pattern");
    } else if (r.AcceptKeyword("brick_size")) {
        p.brickSize = r.NextVec3("the brick_size");
    } else if (r.AcceptKeyword("mortar")) {
        p.mortar = r.NextFloat("the mortar width");
    } else {
        for (const WaveWord& w : kWaveWords) {
            if (r.AcceptKeyword(w.name)) {
                p.wave = w.wave;
                if (w.wave == Wave::Poly && r.PeekNumeric())
                    p.waveExponent = r.NextFloat("the poly_wave exponent");
                return true;
            }
        }
        return false;
    }
    return true;
}

void CheckPatternParameters(Evaluator& ev, const scene::Pattern& p, SourceLoc at) {
    if (p.kind != scene::Pattern::Kind::Pavement) return;
    // POV-Ray's limits, checked once the pattern is read: the paver tables' sizes.
    const int sides = p.pavementSides;
    if (sides != 3 && sides != 4 && sides != 6)
        ev.Fail(at,
                "pavement: number_of_sides must be 3, 4 or 6 (POV-Ray: \"number_of_sides "
                "of pavement must be 3, 4 or 6.\")");
    const int maxTiles = sides == 6 ? 5 : 6;
    if (p.pavementTiles < 1 || p.pavementTiles > maxTiles)
        ev.Fail(at, "pavement: number_of_tiles must be 1 to " + std::to_string(maxTiles) +
                        " with " + std::to_string(sides) +
                        " sides (POV-Ray: \"number_of_tiles of pavement must be between 1 "
                        "and " +
                        std::to_string(maxTiles) + ".\")");
    const int* shapes = sides == 3   ? scene::kPavementTriangleShapes
                        : sides == 4 ? scene::kPavementSquareShapes
                                     : scene::kPavementHexagonShapes;
    const int most = shapes[p.pavementTiles - 1];
    if (p.pavementNumber < 1 || p.pavementNumber > most) {
        std::string list;
        for (int i = 0; i < maxTiles; ++i) {
            if (i) list += ',';
            list += std::to_string(shapes[i]);
        }
        ev.Fail(at, "pavement: pattern must be 1 to " + std::to_string(most) + " for " +
                        std::to_string(p.pavementTiles) + " tiles of " + std::to_string(sides) +
                        " sides (POV-Ray: \"pattern value for pavement is out of range. max "
                        "per tile:(" +
                        list + ")\")");
    }
}

bool ReadFunctionPattern(Evaluator& ev, BlockReader& r, scene::Pattern& p) {
    if (!r.PeekValue(ValueKind::Function)) return false;
    const Elem& el = r.Next();
    const auto& program = std::get<std::shared_ptr<const scene::FunctionProgram>>(el.value.ref);
    if (program->pigment)
        ev.Fail(el.loc, "pigment: a pigment function (function { pigment { } }) is no pattern");
    if (program->parameterCount > 3)
        ev.Fail(el.loc, "pigment: a function pattern is a function of x, y, z; this one takes " +
                            std::to_string(program->parameterCount) + " parameters");
    if (!program->unevaluated.empty())
        ev.Unsupported(el.loc, program->unevaluated + "{function}",
                       program->unevaluated +
                           " is not evaluated by nsc yet: the function pattern gives 0 there");
    p.kind = scene::Pattern::Kind::Function;
    p.function = program;
    p.frequency = 1.0;
    p.wave = Wave::Ramp;
    return true;
}

scene::Pattern Evaluator::BuildPattern(std::vector<Elem>& elems, SourceLoc loc,
                                       std::string* unevaluated) {
    BlockReader r(*this, elems, loc, "pattern");
    scene::Pattern p;
    bool named = false;
    // The transforms since the last warp, composed from each one's inverse as POV-Ray does.
    glm::dmat4 patternFromPoint(1.0);
    while (!r.AtEnd()) {
        glm::dmat4 m, inverse;
        if (ReadTransform(*this, r, m, &inverse)) {
            patternFromPoint = patternFromPoint * inverse;
        } else if (r.PeekValue(ValueKind::Warp)) {
            ReadWarp(r, p, patternFromPoint);
            patternFromPoint = glm::dmat4(1.0);
        } else if (PeekPatternName(*this, r) || r.PeekValue(ValueKind::PigmentPattern) ||
                   (r.PeekValue(ValueKind::Pigment) && r.Peek().value.n == 2)) {
            // A pattern keyword, pigment_pattern { P }, or object { O } (the object pattern).
            ReadPatternPart(*this, r, p, nullptr);
            named = true;
        } else if (ReadPatternPart(*this, r, p, nullptr)) {
        } else if (!r.AtEnd() && r.Peek().isKeyword) {
            // A pattern nsc does not know yet (crackle, mandel, ...) or a modifier.
            const std::string& word = Name(r.Next().sym);
            if (unevaluated->empty()) *unevaluated = "'" + word + "' in a pattern";
            named = true;
            while (!r.AtEnd() && !r.Peek().isKeyword && r.Peek().value.IsNumeric()) r.Next();
        } else {
            r.Unexpected();
        }
    }
    // Its pattern may have been a block nsc ignores (pigment_pattern { }, warned about).
    if (!named && unevaluated->empty()) *unevaluated = "a pattern { } without a pattern nsc knows";
    CheckPatternParameters(*this, p, loc);
    p.patternFromPoint = patternFromPoint;
    return p;
}

}  // namespace nsc::lang
