// The camera kinds' rays, one file each in this folder, and the table that names them.
//
// Design note. Each kind maps a normalised image position (sx, sy) in [0,1]^2 (sx right, sy
// down) to a ray, as POV-Ray 3.7's CreateCameraRay does, from the frame below: the vectors
// the description holds, unit length for the kinds POV-Ray normalises (the angle-based ones,
// whose image is a range of angles rather than a plane). A kind may have no ray at a position
// (outside a fisheye's circle): the sample is then not traced. The point (x0, y0) each kind
// reports is where POV-Ray evaluates the camera normal: its own image coordinates, which for
// the fisheyes are the polar angles of the position.
#pragma once

#include <span>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "renderer/scene/description.h"

namespace nsc::render {

/// \brief The camera's vectors as the kinds read them.
struct CameraFrame {
    glm::dvec3 location{0}, direction{0, 0, 1}, right{1, 0, 0}, up{0, 1, 0};
    double lengthRight = 1, lengthUp = 1;           ///< the lengths the scene gave right and up
    double aspectRatio = 4.0 / 3.0;                 ///< POV-Ray's per-kind aspect ratio
    double angle = 90, hAngle = 360, vAngle = 180;  ///< degrees
};

/// \brief One kind's ray before focal blur and the camera normal.
struct CameraSample {
    glm::dvec3 origin{0}, direction{0, 0, 1};  ///< direction not normalised
    glm::dvec2 normalPoint{0};                 ///< (x0, y0): where the camera normal is asked
};

/// The kind's ray through (sx, sy); false where it has none.
using CameraRayFunction = bool (*)(const CameraFrame& frame, double sx, double sy,
                                   CameraSample& out);

/// \brief A camera kind's row: its ray, how POV-Ray sets up its frame, and whether its rays
/// are a projection a rasteriser draws (the seed map serves only those).
struct CameraKindRow {
    scene::Camera::Kind kind;
    CameraRayFunction ray;
    bool normalise;    ///< right, up and direction are taken at unit length
    bool projectable;  ///< straight rays through a plane: perspective and orthographic
};

/// The table: one row per scene::Camera::Kind.
std::span<const CameraKindRow> CameraKindTable();
/// The row of `kind` (perspective's for an unknown value).
const CameraKindRow& CameraKindOf(scene::Camera::Kind kind);

bool PerspectiveRay(const CameraFrame& frame, double sx, double sy, CameraSample& out);
bool OrthographicRay(const CameraFrame& frame, double sx, double sy, CameraSample& out);
bool FisheyeRay(const CameraFrame& frame, double sx, double sy, CameraSample& out);
bool UltraWideAngleRay(const CameraFrame& frame, double sx, double sy, CameraSample& out);
bool OmnimaxRay(const CameraFrame& frame, double sx, double sy, CameraSample& out);
bool PanoramicRay(const CameraFrame& frame, double sx, double sy, CameraSample& out);
bool Cylinder1Ray(const CameraFrame& frame, double sx, double sy, CameraSample& out);
bool Cylinder2Ray(const CameraFrame& frame, double sx, double sy, CameraSample& out);
bool Cylinder3Ray(const CameraFrame& frame, double sx, double sy, CameraSample& out);
bool Cylinder4Ray(const CameraFrame& frame, double sx, double sy, CameraSample& out);
bool SphericalRay(const CameraFrame& frame, double sx, double sy, CameraSample& out);

}  // namespace nsc::render
