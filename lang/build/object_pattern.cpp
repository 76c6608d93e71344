// The object pattern: `pigment { object { O c1, c2 } }`, 1 inside O and 0 outside, as POV-Ray
// 3.7's Parse_Pattern reads it (an object, then a list of two colours or two pigments: outside,
// inside; those not given are the default map's blue and green, or black pigments).
//
// Design note. Whether a point is inside is the renderer's answer, asked through the scene
// queries (renderer/scene/queries.h) as trace() and inside() ask it: the object goes over once
// as its description and the pattern keeps a function that asks by handle, holding the queries
// alive for as long as the scene is. So the pattern works while the scene is read
// (`function { pattern { object { O } } }`) and when it is rendered; the language still sees
// no renderer type. A program without the renderer (nsc_lang_check) has no queries: the
// pattern is then outside everywhere, with a warning.
#include <memory>
#include <string>
#include <vector>

#include "lang/build/builders.h"

namespace nsc::lang {

void FlattenObject(const ObjNode& node, scene::Object& out);  // build/objects.cpp

std::shared_ptr<const scene::PatternObject> Evaluator::AnswerInside(
    SourceLoc objectAt, const std::shared_ptr<const ObjNode>& node) {
    auto object = std::make_shared<scene::PatternObject>();
    if (!queries_ && options_.sceneQueries) queries_ = options_.sceneQueries();
    if (queries_) {
        scene::SceneQueries::Handle handle;
        if (auto it = queried_.find(node.get()); it != queried_.end()) {
            handle = it->second.second;
        } else {
            CheckCopy(objectAt, *node);
            scene::Object flat;
            FlattenObject(*node, flat);
            handle = queries_->Add(flat);
            queried_.emplace(node.get(), std::make_pair(node, handle));
        }
        // The queries answer inside() from geometry built once and only read after: safe from
        // every render thread.
        object->inside = [queries = queries_, handle](const glm::dvec3& point) {
            return queries->Inside(handle, point);
        };
    } else {
        Unsupported(objectAt, "object pattern",
                    "the object pattern needs the renderer's geometry, which this program does "
                    "not have (nsc check, render and dump have it): every point is outside");
    }
    return object;
}

Value Evaluator::BuildObjectPattern(std::vector<Elem>& elems, SourceLoc loc, BlockClass in) {
    BlockReader r(*this, elems, loc, "object pattern");
    const SourceLoc objectAt = r.HereLoc();
    if (!r.PeekValue(ValueKind::Object) || r.Peek().value.Obj().isLight)
        Fail(objectAt,
             "object pattern: expected an object first (POV-Ray: \"object or object "
             "identifier expected.\")");
    const auto node = std::get<std::shared_ptr<const ObjNode>>(r.Next().value.ref);

    // In a texture or a normal the list is two textures or two normals (outside, inside):
    // the entries of a pattern of them; those not given are the #default texture, or a normal
    // that tilts nothing.
    if (in == BlockClass::Texture || in == BlockClass::Normal) {
        const bool texture = in == BlockClass::Texture;
        const ValueKind kind = texture ? ValueKind::Texture : ValueKind::Normal;
        std::vector<Value> entries;
        while (!r.AtEnd() && entries.size() < 2 && r.PeekValue(kind))
            entries.push_back(r.Next().value);
        if (!r.AtEnd()) r.Unexpected();
        scene::Pattern pattern;
        pattern.kind = scene::Pattern::Kind::Object;
        pattern.object = AnswerInside(objectAt, node);
        Value v;
        v.kind = kind;
        v.n = 2;
        if (texture) {
            scene::Texture t;
            t.pattern = pattern;
            for (std::size_t i = 0; i < 2; ++i)
                t.textureMap.push_back(
                    {static_cast<double>(i),
                     i < entries.size()
                         ? std::get<std::shared_ptr<const scene::Texture>>(entries[i].ref)
                         : std::make_shared<const scene::Texture>(defaultTexture_)});
            v.ref = std::make_shared<const scene::Texture>(std::move(t));
        } else {
            scene::Normal n;
            n.pattern = pattern;
            for (std::size_t i = 0; i < 2; ++i) {
                std::shared_ptr<const scene::Normal> entry;
                if (i < entries.size())
                    entry = std::get<std::shared_ptr<const scene::Normal>>(entries[i].ref);
                if (!entry) {
                    scene::Normal flat;
                    flat.kind = scene::Normal::Kind::Bumps;
                    flat.amount = 0.0;
                    entry = std::make_shared<const scene::Normal>(flat);
                }
                n.normalMap.push_back({static_cast<double>(i), std::move(entry)});
            }
            v.ref = std::make_shared<const scene::Normal>(std::move(n));
        }
        return v;
    }

    // The list: colours, or pigments (not mixed).
    scene::Pigment p;
    p.kind = scene::Pigment::Kind::Pattern;
    p.pattern.kind = scene::Pattern::Kind::Object;
    std::vector<scene::Color> colors;
    std::vector<std::shared_ptr<const scene::Pigment>> pigments;
    while (!r.AtEnd() && colors.size() + pigments.size() < 2) {
        const SourceLoc at = r.HereLoc();
        if (r.PeekNumeric() && pigments.empty())
            colors.push_back(r.NextColor("the object pattern's colour"));
        else if (r.PeekValue(ValueKind::Pigment) && colors.empty())
            pigments.push_back(std::get<std::shared_ptr<const scene::Pigment>>(r.Next().value.ref));
        else if (r.PeekNumeric() || r.PeekValue(ValueKind::Pigment))
            Fail(at,
                 "object pattern: its entries are both colours or both pigments (POV-Ray: "
                 "\"No matching } in 'object'\")");
        else
            break;
    }
    if (!r.AtEnd()) r.Unexpected();
    const std::span<const scene::ColorMapEntry> defaults =
        scene::DefaultColorMap(scene::Pattern::Kind::Object);
    if (!colors.empty()) {
        for (std::size_t i = 0; i < 2; ++i)
            p.colorMap.push_back(
                {static_cast<double>(i), i < colors.size() ? colors[i] : defaults[i].color});
    } else if (!pigments.empty()) {
        for (std::size_t i = 0; i < 2; ++i)
            p.pigmentMap.push_back(
                {static_cast<double>(i),
                 i < pigments.size() ? pigments[i] : std::make_shared<const scene::Pigment>()});
    }

    p.pattern.object = AnswerInside(objectAt, node);
    Value v;
    v.kind = ValueKind::Pigment;
    v.n = 2;
    v.ref = std::make_shared<const scene::Pigment>(std::move(p));
    return v;
}

}  // namespace nsc::lang
