// The finish and interior blocks, read as POV-Ray 3.7's Parse_Finish and Parse_Interior read
// them: the same defaults, the same stored values (roughness and caustics as POV-Ray keeps them
// are converted by the renderer's formulas, renderer/render/finish.h), the same errors.
#include <cmath>
#include <string>

#include "lang/build/builders.h"

namespace nsc::lang {

namespace {

/// A list element that is a modifier word of reflection { } or irid { } (`fresnel`, ...).
bool IsModifier(const Value& v, std::string* word) {
    if (v.kind != ValueKind::String) return false;
    const std::string& s = v.Str();
    const std::string mark = kListModifierMark;
    if (s.compare(0, mark.size(), mark) != 0) return false;
    *word = s.substr(mark.size());
    return true;
}

/// reflection { [min,] max [fresnel [B]] [falloff F] [exponent E] [metallic [M]] }.
void ReadReflectionBlock(Evaluator& ev, const std::vector<Value>& list, SourceLoc at,
                         scene::Finish& f) {
    std::size_t i = 0;
    std::string word;
    auto isColor = [&](std::size_t k) {
        return k < list.size() && !IsModifier(list[k], &word) && list[k].IsNumeric();
    };
    if (!isColor(0)) ev.Fail(at, "finish: reflection { } starts with its colour");
    f.reflectionMin = ev.ToColor(list[i++], at);
    bool second = false;
    if (isColor(i)) {
        f.reflection = ev.ToColor(list[i++], at);
        second = true;
    } else {
        f.reflection = f.reflectionMin;
    }
    // An optional float after a word: POV-Ray's Allow_Float.
    auto optionalFloat = [&](double otherwise) {
        if (i < list.size() && !IsModifier(list[i], &word) && list[i].kind == ValueKind::Float)
            return list[i++].num[0];
        return otherwise;
    };
    auto requiredFloat = [&](const std::string& what) {
        if (i >= list.size() || IsModifier(list[i], &word) || list[i].kind != ValueKind::Float)
            ev.Fail(at, "finish: reflection { " + what + " } needs a float");
        const double v = list[i++].num[0];
        if (!std::isfinite(v)) ev.Fail(at, "finish: reflection " + what + " is not finite");
        return v;
    };
    while (i < list.size()) {
        if (!IsModifier(list[i], &word))
            ev.Fail(at,
                    "finish: reflection { } takes at most two colours, then fresnel, falloff, "
                    "exponent or metallic");
        ++i;
        if (word == "fresnel") {
            const int type = static_cast<int>(optionalFloat(1.0));
            if (type < 0 || type > 1)
                ev.Fail(at,
                        "finish: fresnel must be true or false (POV-Ray: \"fresnel must be "
                        "true or false\")");
            f.reflectionFresnel = type == 1;
            // Fresnel between a colour and itself would change nothing: alone it is the
            // maximum, from black.
            if (!second && f.reflectionFresnel) f.reflectionMin = scene::Color{0, 0, 0};
        } else if (word == "falloff") {
            f.reflectionFalloff = requiredFloat("falloff");
        } else if (word == "exponent") {
            const double e = requiredFloat("exponent");
            if (e == 0) ev.Fail(at, "finish: reflection exponent must not be 0");
            f.reflectionExponent = 1.0 / e;
        } else if (word == "metallic") {
            f.reflectionMetallic = optionalFloat(1.0);
        } else {
            ev.Fail(at, "finish: unexpected '" + word + "' in reflection { }");
        }
    }
}

/// irid { amount [thickness T] [turbulence V] }: the turbulence's x alone counts, as in POV-Ray.
void ReadIrid(Evaluator& ev, const std::vector<Value>& list, SourceLoc at, scene::Finish& f) {
    std::string word;
    if (list.empty() || IsModifier(list[0], &word) || list[0].kind != ValueKind::Float)
        ev.Fail(at, "finish: irid { } starts with its amount, a float");
    f.irid = list[0].num[0];
    for (std::size_t i = 1; i < list.size(); ++i) {
        if (!IsModifier(list[i], &word) || i + 1 >= list.size() || !list[i + 1].IsNumeric())
            ev.Fail(at, "finish: irid { amount [thickness T] [turbulence V] }");
        const Value& v = list[++i];
        if (word == "thickness") {
            if (v.kind != ValueKind::Float) ev.Fail(at, "finish: irid thickness is a float");
            f.iridThickness = v.num[0];
        } else if (word == "turbulence") {
            f.iridTurbulence = v.num[0];
        } else {
            ev.Fail(at, "finish: unexpected '" + word + "' in irid { }");
        }
    }
    if (!std::isfinite(f.irid) || !std::isfinite(f.iridThickness) ||
        !std::isfinite(f.iridTurbulence))
        ev.Fail(at, "finish: irid { } values must be finite");
}

}  // namespace

Value Evaluator::BuildFinish(std::vector<Elem>& elems, SourceLoc loc) {
    BlockReader r(*this, elems, loc, "finish");
    scene::Finish f = defaultTexture_.finish;
    if (r.PeekValue(ValueKind::Finish))
        f = *std::get<std::shared_ptr<const scene::Finish>>(r.Next().value.ref);
    // `albedo` scales diffuse, phong and specular at the end, by the brilliance, phong_size
    // and roughness the whole block gives (POV-Ray adjusts after reading the block).
    bool diffuseAlbedo = false, phongAlbedo = false, specularAlbedo = false;
    while (!r.AtEnd()) {
        if (r.AcceptKeyword("ambient")) {
            f.ambient = r.NextColor("the ambient value");
        } else if (r.AcceptKeyword("emission")) {
            f.emission = r.NextColor("the emission value");
        } else if (r.AcceptKeyword("diffuse")) {
            if (r.AcceptKeyword("albedo")) diffuseAlbedo = true;
            f.diffuse = r.NextShadingFloat("the diffuse value");
            // `diffuse A, B`: B lights the side away from the light (0 when not given).
            f.diffuseBack = r.PeekValue(ValueKind::Float)
                                ? r.NextShadingFloat("the backside diffuse value")
                                : 0.0;
        } else if (r.AcceptKeyword("brilliance")) {
            f.brilliance = r.NextShadingFloat("the brilliance value");
        } else if (r.AcceptKeyword("specular")) {
            if (r.AcceptKeyword("albedo")) specularAlbedo = true;
            f.specular = r.NextShadingFloat("the specular value");
        } else if (r.AcceptKeyword("roughness")) {
            f.roughness = r.NextShadingFloat("the roughness value");
            if (f.roughness <= 0) Fail(r.Loc(), "finish: roughness must be > 0");
        } else if (r.AcceptKeyword("phong")) {
            if (r.AcceptKeyword("albedo")) phongAlbedo = true;
            f.phong = r.NextShadingFloat("the phong value");
        } else if (r.AcceptKeyword("phong_size")) {
            f.phongSize = r.NextShadingFloat("the phong_size value");
        } else if (r.AcceptKeyword("metallic")) {
            f.metallic = r.PeekNumeric() ? r.NextShadingFloat("the metallic value") : 1.0;
        } else if (r.AcceptKeyword("conserve_energy")) {
            f.conserveEnergy = true;
        } else if (r.AcceptKeyword("crand")) {
            f.crand = r.NextShadingFloat("the crand value");
        } else if (r.AcceptKeyword("reflection_exponent")) {
            const SourceLoc at = r.HereLoc();
            const double e = r.NextShadingFloat("the reflection_exponent value");
            if (e == 0) Fail(at, "finish: reflection_exponent must not be 0");
            f.reflectionExponent = 1.0 / e;
        } else if (r.AcceptKeyword("reflection")) {
            SourceLoc at = r.HereLoc();
            const Value& v = r.NextValue("the reflection value");
            if (v.kind == ValueKind::Array) {
                ReadReflectionBlock(*this, v.Arr()->elems, at, f);
            } else {
                // The old form `reflection C`: the same at every angle.
                f.reflection = ToColor(v, at);
                f.reflectionMin = f.reflection;
                f.reflectionFalloff = 1.0;
                f.reflectionFresnel = false;
            }
        } else if (r.AcceptKeyword("irid")) {
            SourceLoc at = r.HereLoc();
            const Value& v = r.NextValue("the irid block");
            if (v.kind != ValueKind::Array) Fail(at, "finish: irid is a block: irid { amount }");
            ReadIrid(*this, v.Arr()->elems, at, f);
        } else if (SkipIgnored(*this, r, {"fresnel"})) {
        } else {
            r.Unexpected();
        }
    }
    if (diffuseAlbedo) {
        f.diffuse *= (f.brilliance + 1.0) / 2.0;
        f.diffuseBack *= (f.brilliance + 1.0) / 2.0;
    }
    if (phongAlbedo) f.phong *= (f.phongSize + 1.0) / 2.0;
    if (specularAlbedo) {
        // POV-Ray's exponent is 1 / roughness.
        const double e = 1.0 / f.roughness;
        f.specular *= (e + 2.0) / (4.0 * (2.0 - std::pow(2.0, -e / 2.0)));
    }
    Value v;
    v.kind = ValueKind::Finish;
    v.ref = std::make_shared<const scene::Finish>(f);
    return v;
}

Value Evaluator::BuildInterior(std::vector<Elem>& elems, SourceLoc loc) {
    BlockReader r(*this, elems, loc, "interior");
    scene::Interior in;
    if (r.PeekValue(ValueKind::Interior))
        in = *std::get<std::shared_ptr<const scene::Interior>>(r.Next().value.ref);
    while (!r.AtEnd()) {
        if (r.AcceptKeyword("ior")) {
            in.ior = r.NextShadingFloat("the ior value");
        } else if (r.AcceptKeyword("dispersion")) {
            in.dispersion = r.NextShadingFloat("the dispersion value");
        } else if (r.AcceptKeyword("dispersion_samples")) {
            const SourceLoc at = r.HereLoc();
            const double n = r.NextShadingFloat("the dispersion_samples value");
            if (static_cast<int>(n) < 2)
                Fail(at,
                     "interior: dispersion_samples must be at least 2 (POV-Ray: "
                     "\"Dispersion samples minimum is 2.\")");
            if (n > 1000) Fail(at, "interior: dispersion_samples above nsc's limit of 1000");
            in.dispersionSamples = static_cast<int>(n);
        } else if (r.AcceptKeyword("caustics")) {
            in.caustics = r.NextShadingFloat("the caustics value") * 45.0;
        } else if (r.AcceptKeyword("fade_distance")) {
            in.fadeDistance = r.NextShadingFloat("the fade_distance value");
        } else if (r.AcceptKeyword("fade_power")) {
            in.fadePower = r.NextShadingFloat("the fade_power value");
        } else if (r.AcceptKeyword("fade_color") || r.AcceptKeyword("fade_colour")) {
            in.fadeColor = r.NextColor("the fade_color value");
        } else {
            r.Unexpected();
        }
    }
    Value v;
    v.kind = ValueKind::Interior;
    v.ref = std::make_shared<const scene::Interior>(in);
    return v;
}

}  // namespace nsc::lang
