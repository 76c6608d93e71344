#include "renderer/cli/image_scene_queries.h"

#include <variant>

#include "renderer/image/image_read.h"
#include "renderer/render/scene_queries.h"

namespace nsc::cli {

namespace {

void CollectImages(const scene::Object& object, scene::Description& into) {
    if (const auto* hf = std::get_if<scene::HeightField>(&object.shape)) {
        if (hf->image && !hf->image->pixels) into.images.push_back(hf->image);
    } else if (const auto* csg = std::get_if<scene::Csg>(&object.shape)) {
        for (const scene::Object& child : csg->children) CollectImages(child, into);
    }
}

class ImageLoadingQueries final : public scene::SceneQueries {
  public:
    Handle Add(const scene::Object& object) override {
        scene::Description images;
        CollectImages(object, images);
        if (!images.images.empty()) (void)image::LoadSceneImages(images);
        return inner_->Add(object);
    }
    TraceHit Trace(Handle object, const glm::dvec3& origin, const glm::dvec3& direction) override {
        return inner_->Trace(object, origin, direction);
    }
    bool Inside(Handle object, const glm::dvec3& point) override {
        return inner_->Inside(object, point);
    }
    void Extent(Handle object, glm::dvec3* lo, glm::dvec3* hi) override {
        inner_->Extent(object, lo, hi);
    }
    scene::Color EvalPigment(const scene::Pigment& pigment, const glm::dvec3& point) override {
        return inner_->EvalPigment(pigment, point);
    }

  private:
    std::unique_ptr<scene::SceneQueries> inner_ = render::MakeSceneQueries();
};

}  // namespace

std::unique_ptr<scene::SceneQueries> MakeImageLoadingSceneQueries() {
    return std::make_unique<ImageLoadingQueries>();
}

}  // namespace nsc::cli
