// POV-Ray's `tiles { TEXTURE... tile2 TEXTURE... }`: the old form of a checker of two textures.
//
// Each side's textures are layers, one over the other, as in a declared layered texture. The
// side before `tile2` is the checker's second colour, the side after it the first: measured
// with povray, `tiles { A tile2 B }` draws exactly `checker texture { B } texture { A }`.
#include "lang/build/builders.h"

namespace nsc::lang {

namespace {

// The layered texture of one side: its textures in order, each a layer over the last.
scene::Texture ReadTileSide(Evaluator& ev, BlockReader& r, SourceLoc sideAt, const char* side) {
    if (!r.PeekValue(ValueKind::Texture))
        ev.Fail(r.AtEnd() ? sideAt : r.Peek().loc,
                std::string("tiles: ") + side + " needs a texture (POV-Ray: \"texture expected\")");
    scene::Texture stack = *std::get<std::shared_ptr<const scene::Texture>>(r.Next().value.ref);
    while (r.PeekValue(ValueKind::Texture)) {
        const SourceLoc at = r.Peek().loc;
        LayerTexture(ev, at, stack,
                     *std::get<std::shared_ptr<const scene::Texture>>(r.Next().value.ref));
    }
    return stack;
}

}  // namespace

Value Evaluator::BuildTiles(std::vector<Elem>& elems, SourceLoc loc) {
    BlockReader r(*this, elems, loc, "tiles");
    scene::Texture first = ReadTileSide(*this, r, loc,
                                        "tiles: the first tile needs a texture (POV-Ray: "
                                        "\"First texture missing from tiles\")");
    if (!r.AcceptKeyword("tile2"))
        Fail(r.AtEnd() ? loc : r.Peek().loc,
             "tiles: expected 'tile2' and the second tile's textures (POV-Ray: \"Expected "
             "'tile2'\")");
    const SourceLoc secondAt = r.AtEnd() ? loc : r.Peek().loc;
    scene::Texture second =
        ReadTileSide(*this, r, secondAt, "tiles: the second tile, after tile2, needs a texture");
    if (!r.AtEnd()) r.Unexpected();

    scene::Texture checker = defaultTexture_;
    checker.layersBelow.clear();
    checker.pattern = scene::Pattern{};
    checker.pattern.kind = scene::Pattern::Kind::Checker;
    checker.patternFromWorld = glm::dmat4(1.0);
    checker.textureMap = {
        {0.0, std::make_shared<const scene::Texture>(std::move(second))},
        {1.0, std::make_shared<const scene::Texture>(std::move(first))},
    };
    Value v;
    v.kind = ValueKind::Texture;
    v.ref = std::make_shared<const scene::Texture>(std::move(checker));
    return v;
}

}  // namespace nsc::lang
