// Reading the images a scene's pigments use, once each, before rendering.
//
// Design note. The language records each image file once (scene::Description::images) with
// its resolved path; this step reads them through the OpenImageIO module (loaded only when a
// scene has images) and decodes them to linear RGBA (image_decode.h). Done before rendering,
// never per pixel; a file that cannot be read stops the command with the place in the scene
// that named it, before any time is spent rendering.
#pragma once

#include "renderer/image/image_data.h"
#include "renderer/scene/description.h"

namespace nsc::image {

/// Reads every image of `scene.images` into its `pixels`. On failure, the message is
/// "FILE:LINE:COL: error: ..." naming the image and why (missing, unreadable, corrupt, not
/// an image, too large) and the images after it are left unread.
IoStatus LoadSceneImages(scene::Description& scene);

/// The most pixels an image may have (POV-Ray has no limit; nsc keeps 16 bytes a pixel).
inline constexpr long long kMaxImagePixels = 64ll * 1024 * 1024;

}  // namespace nsc::image
