// DumpScene: the evaluated scene as stable text or JSON (`nsc dump`). Numbers print with %.17g
// so the dump is exact and reproducible; the order is the description's order.
#include <cmath>
#include <cstdio>
#include <sstream>

#include "lang/build/shape_table.h"
#include "lang/lang.h"
#include "lang/stack_guard.h"

namespace nsc::lang {

namespace {

std::string N(double d) {
    if (!std::isfinite(d)) return "null";  // cannot happen for validated scenes; keeps JSON valid
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", d);
    std::string s(buf);
    if (s == "-0") s = "0";
    return s;
}

struct Writer {
    bool json;
    std::ostringstream out;

    std::string Vec(const double* v, int n) {
        std::string s = json ? "[" : "<";
        for (int i = 0; i < n; ++i) s += (i ? ", " : "") + N(v[i]);
        return s + (json ? "]" : ">");
    }
    std::string V3(const glm::dvec3& v) {
        double a[3] = {v.x, v.y, v.z};
        return Vec(a, 3);
    }
    std::string V2(const glm::dvec2& v) {
        double a[2] = {v.x, v.y};
        return Vec(a, 2);
    }
    std::string V4(const glm::dvec4& v) {
        double a[4] = {v.x, v.y, v.z, v.w};
        return Vec(a, 4);
    }
    std::string C(const scene::Color& c) {
        double a[5] = {c.r, c.g, c.b, c.filter, c.transmit};
        return Vec(a, 5);
    }
    std::string M(const glm::dmat4& m) {
        // Rows of the 3x4 affine part, as a reader writes matrices.
        std::string s = json ? "[" : "[";
        for (int r = 0; r < 3; ++r) {
            double row[4] = {m[0][r], m[1][r], m[2][r], m[3][r]};
            s += (r ? ", " : "") + Vec(row, 4);
        }
        return s + "]";
    }
    std::string List(const std::vector<double>& v) {
        std::string s = json ? "[" : "{";
        for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + N(v[i]);
        return s + (json ? "]" : "}");
    }
    std::string Q(const std::string& s) {
        std::string r = "\"";
        for (char c : s) {
            if (c == '"' || c == '\\') {
                r += '\\';
                r += c;
            } else if (static_cast<unsigned char>(c) < 32) {
                char b[8];
                std::snprintf(b, sizeof b, "\\u%04x", c);
                r += b;
            } else
                r += c;
        }
        return r + "\"";
    }

    // One key/value: text "key value", JSON "\"key\": value".
    std::string KV(const std::string& k, const std::string& v) {
        return json ? Q(k) + ": " + v : k + " " + v;
    }
    std::string Join(const std::vector<std::string>& parts) {
        std::string s;
        for (std::size_t i = 0; i < parts.size(); ++i)
            s += (i ? (json ? ", " : " ") : "") + parts[i];
        return json ? "{" + s + "}" : s;
    }

    // One shape parameter: numbers as N(), vectors as V2/V3, lists in braces (text) or brackets.
    std::string Field(const ShapeFieldValue& value) {
        struct Print {
            Writer& w;
            std::string operator()(double d) const { return N(d); }
            std::string operator()(const glm::dvec2& v) const { return w.V2(v); }
            std::string operator()(const glm::dvec3& v) const { return w.V3(v); }
            std::string operator()(bool b) const { return b ? "true" : "false"; }
            std::string operator()(std::size_t n) const { return std::to_string(n); }
            std::string operator()(const std::vector<double>* v) const { return w.List(*v); }
            std::string operator()(const std::vector<glm::dvec4>* v) const {
                std::string pts = w.json ? "[" : "{";
                for (std::size_t i = 0; i < v->size(); ++i) pts += (i ? ", " : "") + w.V4((*v)[i]);
                return pts + (w.json ? "]" : "}");
            }
        };
        return std::visit(Print{*this}, value);
    }

    std::string ShapeParams(const scene::Shape& shape, std::string& kind) {
        kind = std::string(ShapeKeyword(shape));
        std::vector<std::string> p;
        for (const ShapeField& f : ShapeFields(shape)) p.push_back(KV(f.name, Field(f.value)));
        return Join(p);
    }

    std::string Material(const scene::Object& o) {
        const scene::Pigment& pg = o.texture.pigment;
        const std::string kind = scene::NameOf(pg.kind);
        std::vector<std::string> pig = {KV("kind", json ? Q(kind) : kind)};
        if (pg.kind == scene::Pigment::Kind::Pattern) {
            std::string pattern = "?";
            for (const scene::PatternName& n : scene::kPatternNames)
                if (n.kind == pg.pattern.kind) pattern = n.name;
            pig.push_back(KV("pattern", json ? Q(pattern) : pattern));
            std::vector<std::string> entries;
            for (const scene::ColorMapEntry& e : pg.colorMap)
                entries.push_back(json ? "[" + N(e.value) + ", " + C(e.color) + "]"
                                       : "[" + N(e.value) + " " + C(e.color) + "]");
            std::string list;
            for (std::size_t i = 0; i < entries.size(); ++i)
                list += (i ? (json ? ", " : " ") : "") + entries[i];
            pig.push_back(KV("color_map", entries.empty() ? (json ? Q("default") : "default")
                                                          : (json ? "[" + list + "]" : list)));
        } else if (pg.kind == scene::Pigment::Kind::ImageMap ||
                   pg.kind == scene::Pigment::Kind::ImagePattern) {
            const scene::ImageMap& im = pg.image;
            pig.push_back(KV("file", Q(im.file ? im.file->path : "")));
            pig.push_back(KV("map_type", N(im.mapType)));
            pig.push_back(KV("interpolate", N(im.interpolate)));
            pig.push_back(KV("once", im.once ? "1" : "0"));
        } else {
            pig.push_back(KV("color1", C(pg.color1)));
            if (pg.kind != scene::Pigment::Kind::Solid) pig.push_back(KV("color2", C(pg.color2)));
        }
        if (pg.uvMapping) pig.push_back(KV("uv_mapping", "1"));
        pig.push_back(KV("pattern_from_world", M(pg.patternFromWorld)));
        const scene::Finish& f = o.texture.finish;
        std::vector<std::string> fin = {
            KV("ambient", C(f.ambient)),       KV("diffuse", N(f.diffuse)),
            KV("brilliance", N(f.brilliance)), KV("phong", N(f.phong)),
            KV("phong_size", N(f.phongSize)),  KV("specular", N(f.specular)),
            KV("roughness", N(f.roughness)),   KV("reflection", C(f.reflection)),
            KV("metallic", N(f.metallic))};
        // The normal, when there is one: its kind (or pattern), amount and map sizes.
        std::string normal;
        if (const auto& nm = o.texture.normal) {
            static constexpr const char* kKinds[] = {"pattern",  "bumps",    "dents",   "ripples",
                                                     "waves",    "wrinkles", "quilted", "facets",
                                                     "bump_map", "average"};
            static_assert(std::size(kKinds) ==
                          static_cast<std::size_t>(scene::Normal::Kind::Average) + 1);
            std::string kindName = kKinds[static_cast<int>(nm->kind)];
            if (nm->kind == scene::Normal::Kind::Pattern)
                for (const scene::PatternName& n : scene::kPatternNames)
                    if (n.kind == nm->pattern.kind) kindName = n.name;
            const std::vector<std::string> fields = {
                KV("kind", json ? Q(kindName) : kindName),
                KV("amount", N(nm->amount)),
                KV("accuracy", N(nm->accuracy)),
                KV("no_bump_scale", nm->noBumpScale ? "true" : "false"),
                KV("slope_map", std::to_string(nm->slopeMap.size())),
                KV("normal_map", std::to_string(nm->normalMap.size())),
                KV("pattern_from_world", M(nm->patternFromWorld))};
            normal = json ? ", " + KV("normal", Join(fields)) : " normal { " + Join(fields) + " }";
        }
        // The rest only where a scene set them, so dumps of plain finishes stay as they were.
        const scene::Finish plain;
        auto colorsDiffer = [](const scene::Color& a, const scene::Color& b) {
            return a.r != b.r || a.g != b.g || a.b != b.b;
        };
        if (colorsDiffer(f.reflectionMin, f.reflection))
            fin.push_back(KV("reflection_min", C(f.reflectionMin)));
        if (f.reflectionFresnel) fin.push_back(KV("fresnel", N(1)));
        if (f.reflectionFalloff != plain.reflectionFalloff)
            fin.push_back(KV("falloff", N(f.reflectionFalloff)));
        if (f.reflectionExponent != plain.reflectionExponent)
            fin.push_back(KV("reflect_exp", N(f.reflectionExponent)));
        if (f.reflectionMetallic != 0)
            fin.push_back(KV("reflection_metallic", N(f.reflectionMetallic)));
        if (f.conserveEnergy) fin.push_back(KV("conserve_energy", N(1)));
        if (colorsDiffer(f.emission, plain.emission)) fin.push_back(KV("emission", C(f.emission)));
        if (f.diffuseBack != 0) fin.push_back(KV("diffuse_back", N(f.diffuseBack)));
        if (f.crand != 0) fin.push_back(KV("crand", N(f.crand)));
        if (f.irid != 0) {
            fin.push_back(KV("irid", N(f.irid)));
            fin.push_back(KV("irid_thickness", N(f.iridThickness)));
            fin.push_back(KV("irid_turbulence", N(f.iridTurbulence)));
        }
        const scene::Interior& in = o.interior;
        std::vector<std::string> parts;
        if (in.fadeDistance != 0 || in.fadePower != 0) {
            parts.push_back(KV("fade_distance", N(in.fadeDistance)));
            parts.push_back(KV("fade_power", N(in.fadePower)));
            parts.push_back(KV("fade_color", C(in.fadeColor)));
        }
        if (in.caustics != 0) parts.push_back(KV("caustics", N(in.caustics)));
        if (in.dispersion != 1) {
            parts.push_back(KV("dispersion", N(in.dispersion)));
            parts.push_back(KV("dispersion_samples", N(in.dispersionSamples)));
        }
        std::string inside;
        for (std::size_t k = 0; k < parts.size(); ++k)
            inside += (k ? (json ? ", " : " ") : "") + parts[k];
        if (!inside.empty()) {
            if (json)
                return KV("pigment", Join(pig)) + normal + ", " + KV("finish", Join(fin)) + ", " +
                       KV("ior", N(o.interior.ior)) + ", " + inside;
            return "pigment { " + Join(pig) + " }" + normal + " finish { " + Join(fin) + " } ior " +
                   N(o.interior.ior) + " " + inside;
        }
        if (json)
            return KV("pigment", Join(pig)) + normal + ", " + KV("finish", Join(fin)) + ", " +
                   KV("ior", N(o.interior.ior));
        return "pigment { " + Join(pig) + " }" + normal + " finish { " + Join(fin) + " } ior " +
               N(o.interior.ior);
    }

    void Object(const scene::Object& o, const std::string& index, int depth) {
        std::string kind;
        std::string params = ShapeParams(o.shape, kind);
        std::string src = o.source.file + ":" + std::to_string(o.source.line) + ":" +
                          std::to_string(o.source.column);
        if (json) {
            out << "{" << KV("index", Q(index)) << ", " << KV("kind", Q(kind)) << ", "
                << KV("params", params) << ", " << KV("world_from_object", M(o.worldFromObject))
                << ", " << Material(o) << ", " << KV("no_shadow", o.noShadow ? "true" : "false")
                << ", " << KV("inverse", o.inverse ? "true" : "false") << ", "
                << KV("source", Q(src));
            // The draw modifiers only where given, so plain objects dump as they did.
            if (o.noImage) out << ", " << KV("no_image", "true");
            if (o.noReflection) out << ", " << KV("no_reflection", "true");
            if (o.doubleIlluminate) out << ", " << KV("double_illuminate", "true");
            if (o.boundedByDropped) out << ", " << KV("bounded_by_dropped", "true");
            auto list = [&](const char* name, const std::vector<scene::Object>& objects,
                            const char* tag) {
                if (objects.empty()) return;
                out << ", \"" << name << "\": [";
                for (std::size_t i = 0; i < objects.size(); ++i) {
                    if (i) out << ", ";
                    Object(objects[i], index + "." + tag + std::to_string(i), depth + 1);
                }
                out << "]";
            };
            list("clipped_by", o.clippedBy, "clip");
            list("bounded_by", o.boundedBy, "bound");
            if (auto* g = std::get_if<scene::Csg>(&o.shape)) {
                out << ", \"children\": [";
                for (std::size_t i = 0; i < g->children.size(); ++i) {
                    if (i) out << ", ";
                    Object(g->children[i], index + "." + std::to_string(i), depth + 1);
                }
                out << "]";
            }
            out << "}";
            return;
        }
        std::string pad(static_cast<std::size_t>(depth * 2), ' ');
        out << pad << "object " << index << " " << kind << " " << params << "\n";
        out << pad << "  transform " << M(o.worldFromObject) << "\n";
        out << pad << "  " << Material(o) << "\n";
        if (o.noShadow || o.inverse || o.noImage || o.noReflection || o.doubleIlluminate ||
            o.boundedByDropped)
            out << pad << "  flags" << (o.noShadow ? " no_shadow" : "")
                << (o.inverse ? " inverse" : "") << (o.noImage ? " no_image" : "")
                << (o.noReflection ? " no_reflection" : "")
                << (o.doubleIlluminate ? " double_illuminate" : "")
                << (o.boundedByDropped ? " bounded_by_dropped" : "") << "\n";
        out << pad << "  source " << src << "\n";
        for (std::size_t i = 0; i < o.clippedBy.size(); ++i)
            Object(o.clippedBy[i], index + ".clip" + std::to_string(i), depth + 1);
        for (std::size_t i = 0; i < o.boundedBy.size(); ++i)
            Object(o.boundedBy[i], index + ".bound" + std::to_string(i), depth + 1);
        if (auto* g = std::get_if<scene::Csg>(&o.shape))
            for (std::size_t i = 0; i < g->children.size(); ++i)
                Object(g->children[i], index + "." + std::to_string(i), depth + 1);
    }
};

}  // namespace

namespace {
std::string DumpSceneHere(const scene::Description& scene, bool json) {
    Writer w{json, {}};
    const scene::Camera& c = scene.camera;
    const char* camKind = scene::NameOf(c.kind);
    std::vector<std::string> cam = {
        w.KV("kind", json ? w.Q(camKind) : camKind), w.KV("location", w.V3(c.location)),
        w.KV("direction", w.V3(c.direction)), w.KV("right", w.V3(c.right)), w.KV("up", w.V3(c.up))};
    // What else makes the rays: the angles the non-planar kinds read, the normal, focal blur.
    using CameraKind = scene::Camera::Kind;
    if (c.kind == CameraKind::Spherical) {
        cam.push_back(w.KV("h_angle", N(c.hAngle)));
        cam.push_back(w.KV("v_angle", N(c.vAngle)));
    } else if (c.kind != CameraKind::Perspective && c.kind != CameraKind::Orthographic) {
        cam.push_back(w.KV("angle", N(c.angle)));
    }
    if (c.normal) cam.push_back(w.KV("normal", json ? "true" : "yes"));
    if (c.aperture != 0 && c.blurSamples > 0) {
        cam.push_back(w.KV("aperture", N(c.aperture)));
        const std::string lo = std::to_string(c.blurSamplesMin), hi = std::to_string(c.blurSamples);
        cam.push_back(w.KV("blur_samples", json ? "[" + lo + ", " + hi + "]" : lo + " " + hi));
        cam.push_back(w.KV("focal_distance", N(c.focalDistance)));
        cam.push_back(w.KV("confidence", N(c.confidence)));
        cam.push_back(w.KV("variance", N(c.variance)));
    }
    const scene::Settings& s = scene.settings;
    std::vector<std::string> set = {
        w.KV("assumed_gamma", s.assumedGammaSet ? N(s.assumedGamma) : (json ? "null" : "unset")),
        w.KV("max_trace_level", std::to_string(s.maxTraceLevel)),
        w.KV("adc_bailout", N(s.adcBailout)),
        w.KV("ambient_light", w.C(s.ambientLight)),
        w.KV("background", w.C(s.background)),
        w.KV("nurbs_method",
             json ? w.Q(scene::NameOf(s.nurbsMethod)) : scene::NameOf(s.nurbsMethod)),
        w.KV("secondary_method",
             json ? w.Q(scene::NameOf(s.secondaryMethod)) : scene::NameOf(s.secondaryMethod))};
    if (json)
        w.out << "{\"camera\": " << w.Join(cam) << ",\n \"settings\": " << w.Join(set)
              << ",\n \"lights\": [";
    else
        w.out << "camera " << w.Join(cam) << "\nsettings " << w.Join(set) << "\n";
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        const scene::Light& L = scene.lights[i];
        const char* kind = L.kind == scene::Light::Kind::Point  ? "point"
                           : L.kind == scene::Light::Kind::Spot ? "spotlight"
                                                                : "cylinder";
        std::vector<std::string> p = {
            w.KV("index", std::to_string(i)), w.KV("kind", json ? w.Q(kind) : kind),
            w.KV("position", w.V3(L.position)), w.KV("color", w.C(L.color))};
        if (L.kind != scene::Light::Kind::Point || L.parallel) {
            p.push_back(w.KV("point_at", w.V3(L.pointAt)));
            p.push_back(w.KV("radius", N(L.radius)));
            p.push_back(w.KV("falloff", N(L.falloff)));
            p.push_back(w.KV("tightness", N(L.tightness)));
        }
        if (L.parallel) p.push_back(w.KV("parallel", "true"));
        if (L.area) {
            const scene::AreaLight& a = *L.area;
            p.push_back(
                w.KV("area_light",
                     w.Join({w.KV("axis1", w.V3(a.axis1)), w.KV("axis2", w.V3(a.axis2)),
                             w.KV("size1", std::to_string(a.size1)),
                             w.KV("size2", std::to_string(a.size2)),
                             w.KV("adaptive", std::to_string(a.adaptive)),
                             w.KV("jitter", a.jitter ? "true" : "false"),
                             w.KV("circular", a.circular ? "true" : "false"),
                             w.KV("orient", a.orient ? "true" : "false"),
                             w.KV("area_illumination", a.fullIllumination ? "true" : "false")})));
        }
        if (L.projectedThrough) p.push_back(w.KV("projected_through", "true"));
        p.push_back(w.KV("shadowless", L.shadowless ? "true" : "false"));
        p.push_back(w.KV("fade_distance", N(L.fadeDistance)));
        p.push_back(w.KV("fade_power", N(L.fadePower)));
        if (json)
            w.out << (i ? ",\n  " : "\n  ") << w.Join(p);
        else
            w.out << "light " << w.Join(p) << "\n";
    }
    if (json) w.out << "],\n \"objects\": [";
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        if (json) w.out << (i ? ",\n  " : "\n  ");
        w.Object(scene.objects[i], std::to_string(i), 0);
    }
    // The atmosphere, when the scene has one (lang/build/atmosphere.cpp reads it).
    std::vector<std::pair<std::string, std::vector<std::string>>> atmosphere;
    if (scene.skySphere) {
        const scene::SkySphere& k = *scene.skySphere;
        atmosphere.push_back({"sky_sphere",
                              {w.KV("pigments", std::to_string(k.pigments.size())),
                               w.KV("emission", w.C(k.emission)),
                               w.KV("legacy_layers", k.legacyLayers ? "true" : "false")}});
    }
    for (const scene::Fog& f : scene.fogs)
        atmosphere.push_back(
            {"fog",
             {w.KV("type", std::to_string(f.type)), w.KV("distance", N(f.distance)),
              w.KV("color", w.C(f.color)), w.KV("offset", N(f.offset)), w.KV("alt", N(f.altitude)),
              w.KV("up", w.V3(f.up)),
              w.KV("turbulence", f.turbulent ? w.V3(f.turbulence) : (json ? "null" : "none"))}});
    for (const scene::Rainbow& r : scene.rainbows)
        atmosphere.push_back(
            {"rainbow",
             {w.KV("direction", w.V3(r.antisolar)), w.KV("up", w.V3(r.up)),
              w.KV("angle", N(r.angle)), w.KV("width", N(r.width)), w.KV("distance", N(r.distance)),
              w.KV("jitter", N(r.jitter)), w.KV("arc_angle", N(r.arcAngle)),
              w.KV("falloff_angle", N(r.falloffAngle)),
              w.KV("colors", std::to_string(r.colorMap.size()))}});
    if (json) {
        w.out << "]";
        if (!atmosphere.empty()) {
            w.out << ",\n \"atmosphere\": [";
            for (std::size_t i = 0; i < atmosphere.size(); ++i) {
                std::vector<std::string> p = atmosphere[i].second;
                p.insert(p.begin(), w.KV("kind", w.Q(atmosphere[i].first)));
                w.out << (i ? ",\n  " : "\n  ") << w.Join(p);
            }
            w.out << "]";
        }
        w.out << "}\n";
    } else {
        for (const auto& [kind, p] : atmosphere) w.out << kind << " " << w.Join(p) << "\n";
    }
    return w.out.str();
}
}  // namespace

// CSG is walked recursively: on the language's own stack, whatever the caller's is.
std::string DumpScene(const scene::Description& scene, bool json) {
    std::string out;
    RunOnLanguageStack([&] { out = DumpSceneHere(scene, json); });
    return out;
}

}  // namespace nsc::lang
