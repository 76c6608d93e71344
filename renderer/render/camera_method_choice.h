// `--nurbs-method auto`, the default: which camera-ray method a scene's image should use.
//
// Design note. The seed map's cost is mostly fixed per process and image (the OpenGL
// libraries, the context, the shader variants, the map's buffers); what it saves is per camera
// sample that lands on a NURBS patch (a Newton solve from a seed instead of Bézier clipping of
// every patch the ray's box test lets through). So the choice is a break-even on the number of
// such samples, predicted before anything is built from the patches' screen boxes: the seed map
// when its saving over clip exceeds its fixed cost, clip otherwise. The prediction depends only
// on the scene, the camera and the image's size and sampling, never on the region a farm tile
// renders, the thread count or what the process has loaded already: every tile and frame of an
// image makes the same choice. The constants are CPU seconds measured on one core (docs/methods.md
// "Choosing the camera method", with the commands that measured them).
#pragma once

#include <span>
#include <string>

#include "renderer/methods/nurbs_method.h"
#include "renderer/scene/description.h"

namespace nsc::render {

/// \brief What `auto` predicted and chose for one image.
struct CameraMethodChoice {
    scene::NurbsMethod kind = scene::NurbsMethod::SeedMap;
    double coveredPixels = 0;    ///< pixels the patches' screen boxes cover (an upper bound)
    double samplesPerPixel = 1;  ///< camera samples per pixel the renderer will take
    double seedmapSeconds = 0;   ///< predicted CPU: fixed cost plus per-sample cost
    double clipSeconds = 0;      ///< predicted CPU of clip on the same samples
    /// e.g. "clip (auto: 61 k covered pixels x 1 sample: seedmap 0.21 s, clip 0.14 s)".
    std::string Explain() const;
};

/// The model's constants: CPU seconds on one core, per image and per camera sample that lands
/// in a pixel the patches' screen boxes cover (the boxes' union overestimates the patches'
/// own pixels, by about 1.6x on the teapot; the constants are fitted to that estimate).
struct CameraMethodCosts {
    double seedmapFixed = 0.21;         ///< OpenGL load and context, shader variants, the map
    double seedmapPerSample = 0.36e-6;  ///< Newton from a seed, its checks and fallbacks
    double clipPerSample = 1.0e-6;      ///< Bézier clipping of the patches the ray meets
};

/// The cheaper method by the model for the camera-ray instances `top` (those the camera
/// method would serve) seen by `camera` in a width x height image. A box reaching behind a
/// perspective camera, or an unprojectable camera, counts as covering the whole image.
CameraMethodChoice ChooseCameraMethod(const scene::Camera& camera,
                                      std::span<const NurbsInstance> top, int width, int height,
                                      double samplesPerPixel,
                                      const CameraMethodCosts& costs = CameraMethodCosts{});

}  // namespace nsc::render
