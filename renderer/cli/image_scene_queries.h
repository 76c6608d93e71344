// The scene queries of the command: the renderer's, with the images an object's height fields
// read loaded first, so that trace() and inside() meet a height field from an image file while
// the scene is read, as POV-Ray's (which reads the image when it parses the object).
//
// Design note. The language records image files without reading them; the renderer reads them
// before rendering (image_read.h). A scene query asks before that, so this wrapper, which the
// command alone can make (it links both the image reader and the renderer), reads the images of
// each object it is handed. The pixels go into the shared ImageFile, so the render reuses them.
// A file that cannot be read is left unread here: the loader before rendering reports it.
#pragma once

#include <memory>

#include "renderer/scene/queries.h"

namespace nsc::cli {

std::unique_ptr<scene::SceneQueries> MakeImageLoadingSceneQueries();

}  // namespace nsc::cli
