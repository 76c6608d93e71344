// The camera, resolved exactly as POV-Ray 3.7's Parse_Camera does (3.5+ syntax): the type
// first, then modifiers in any order; afterwards, in this order, `angle` sets the direction's
// length from right's length (perspective and orthographic; the other kinds keep the angle),
// `look_at` turns direction/right/up using `sky` (keeping their lengths and right's
// handedness), orthographic cameras size right/up, focal_point sets the focal distance, and
// the transforms apply last (not to the camera normal). Also global_settings and background.
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "lang/build/builders.h"

namespace nsc::lang {

namespace {

using CameraKind = scene::Camera::Kind;

// More focal blur samples than this a pixel are no image anyone waits for; the bound keeps the
// confidence test's table (one quantile per sample count) small.
constexpr int kMaxBlurSamples = 4096;

// The camera type keywords (the cylinders take their number after `cylinder`).
bool PeekCameraType(BlockReader& r) {
    for (const char* kw : {"perspective", "orthographic", "fisheye", "ultra_wide_angle", "omnimax",
                           "panoramic", "spherical", "cylinder", "mesh_camera"})
        if (r.PeekKeyword(kw)) return true;
    return false;
}

}  // namespace

Value Evaluator::BuildCamera(std::vector<Elem>& elems, SourceLoc loc) {
    BlockReader r(*this, elems, loc, "camera");
    CameraValue cam;
    if (r.PeekValue(ValueKind::Camera))
        cam = *std::get<std::shared_ptr<const CameraValue>>(r.Next().value.ref);
    scene::Camera& c = cam.camera;
    if (PeekCameraType(r)) {
        const Elem& kw = r.Next();
        const std::string type = Name(kw.sym);
        if (type == "cylinder") {
            const double n = r.NextFloat("the cylinder camera's type (1 to 4)");
            const int i = static_cast<int>(n);  // POV-Ray truncates
            if (i < 1 || i > 4)
                Fail(kw.loc, "camera: cylinder type must be 1, 2, 3 or 4, not " + Num(n));
            c.kind = i == 1   ? CameraKind::Cylinder1
                     : i == 2 ? CameraKind::Cylinder2
                     : i == 3 ? CameraKind::Cylinder3
                              : CameraKind::Cylinder4;
        } else if (type == "mesh_camera") {
            // The mesh camera's rays leave the faces of its meshes: not drawn by nsc yet.
            Unsupported(kw.loc, "camera mesh_camera",
                        "camera type 'mesh_camera' is not supported by nsc yet: the scene is "
                        "drawn with a perspective camera");
            c.kind = CameraKind::Perspective;
        } else {
            for (const scene::CameraKindName& k : scene::kCameraKindNames)
                if (type == k.name) c.kind = k.kind;
        }
    }
    const bool projection = c.kind == CameraKind::Perspective || c.kind == CameraKind::Orthographic;
    bool hadUp = false, hadRight = false, hadAngle = false, hadLookAt = false, hadFocal = false;
    double angle = 0;
    // POV-Ray's Direction_Length: what the focal distance is when no focal_point is given.
    double directionLength = 1.0;
    glm::dvec3 up = c.up, right = c.right, lookAt = cam.lookAt, focalPoint(0);
    glm::dmat4 trans(1.0);
    while (!r.AtEnd()) {
        glm::dmat4 m;
        if (ReadTransform(*this, r, m)) {
            trans = m * trans;
            continue;
        }
        if (r.AcceptKeyword("location")) {
            c.location = r.NextVec3("the camera location");
            continue;
        }
        if (r.AcceptKeyword("right")) {
            right = r.NextVec3("the right vector");
            hadRight = true;
            continue;
        }
        if (r.AcceptKeyword("up")) {
            up = r.NextVec3("the up vector");
            hadUp = true;
            continue;
        }
        if (r.AcceptKeyword("direction")) {
            c.direction = r.NextVec3("the direction vector");
            continue;
        }
        if (r.AcceptKeyword("sky")) {
            cam.sky = r.NextVec3("the sky vector");
            continue;
        }
        if (r.AcceptKeyword("look_at")) {
            lookAt = r.NextVec3("the look_at point");
            hadLookAt = true;
            continue;
        }
        if (r.PeekKeyword("angle")) {
            SourceLoc at = r.Next().loc;
            if (c.kind == CameraKind::Spherical) {
                // `angle H [, V]`: V defaults to half of H.
                c.hAngle = r.NextFloat("the spherical camera's horizontal angle");
                if (c.hAngle < 0) Fail(at, "camera: negative horizontal angle");
                c.vAngle = r.PeekNumeric() ? r.NextFloat("the vertical angle") : c.hAngle * 0.5;
                if (c.vAngle < 0) Fail(at, "camera: negative vertical angle");
                continue;
            }
            if (c.kind == CameraKind::Orthographic && !r.PeekNumeric())
                angle = 0;
            else
                angle = r.NextFloat("the camera angle");
            if (angle < 0) Fail(at, "camera: negative viewing angle");
            hadAngle = true;
            continue;
        }
        if (PeekCameraType(r)) Fail(r.HereLoc(), "camera: the camera type must come first");
        if (r.PeekKeyword("blur_samples")) {
            // `blur_samples [min,] max`.
            SourceLoc at = r.Next().loc;
            // POV-Ray keeps the counts as integers (truncated).
            const double given = r.NextFloat("the number of focal blur samples");
            if (!(std::fabs(given) < 1e9)) Fail(at, "camera: illegal number of focal blur samples");
            const int first = static_cast<int>(given);
            if (first <= 0) Fail(at, "camera: illegal number of focal blur samples");
            if (r.PeekNumeric()) {
                const double maxGiven = r.NextFloat("the maximum number of focal blur samples");
                if (!(std::fabs(maxGiven) < 1e9))
                    Fail(at, "camera: illegal number of focal blur samples");
                const int second = static_cast<int>(maxGiven);
                if (second == 0) {
                    c.blurSamples = first;
                    c.blurSamplesMin = 0;
                } else {
                    if (first > second)
                        Fail(at,
                             "camera: focal blur samples minimum must not be larger than "
                             "maximum");
                    c.blurSamplesMin = first;
                    c.blurSamples = second;
                }
            } else {
                c.blurSamples = first;
                c.blurSamplesMin = 0;
            }
            if (c.blurSamples > kMaxBlurSamples)
                Fail(at, "camera: at most " + std::to_string(kMaxBlurSamples) +
                             " focal blur samples, not " + std::to_string(c.blurSamples));
            continue;
        }
        if (r.PeekKeyword("confidence")) {
            SourceLoc at = r.Next().loc;
            const double k = r.NextFloat("the confidence");
            if (k > 0 && k < 1)
                c.confidence = k;
            else
                Warn(at, "camera: illegal confidence value " + Num(k) + "; the default is used");
            continue;
        }
        if (r.PeekKeyword("variance")) {
            SourceLoc at = r.Next().loc;
            const double k = r.NextFloat("the variance");
            if (k >= 0 && k <= 1)
                c.variance = k;
            else
                Warn(at, "camera: illegal variance value " + Num(k) + "; the default is used");
            continue;
        }
        if (r.AcceptKeyword("aperture")) {
            c.aperture = r.NextFloat("the aperture");
            continue;
        }
        if (r.AcceptKeyword("focal_point")) {
            focalPoint = r.NextVec3("the focal point");
            hadFocal = true;
            continue;
        }
        if (r.PeekValue(ValueKind::Normal)) {
            const Elem& e = r.Next();
            const auto& normal = std::get<std::shared_ptr<const scene::Normal>>(e.value.ref);
            if (normal)
                c.normal = normal;
            else
                Unsupported(e.loc, "camera normal",
                            "this camera normal is not supported by nsc and is ignored");
            continue;
        }
        r.Unexpected();
    }
    c.up = up;
    c.right = right;
    if (hadAngle) {
        // Only the plane projections turn the angle into direction's length; the other kinds
        // read it as it is.
        if (projection) {
            if (angle >= 180) Fail(loc, "camera: viewing angle has to be smaller than 180 degrees");
            if (angle > 0) {
                double dl = glm::length(c.direction);
                if (dl == 0) Fail(loc, "camera: zero-length direction vector");
                c.direction /= dl;
                double rightLength = glm::length(c.right);
                directionLength = rightLength / std::tan(angle * M_PI / 360.0) / 2.0;
                c.direction *= directionLength;
            }
        }
        cam.angle = angle;
        c.angle = angle;
    }
    if (hadLookAt) {
        directionLength = glm::length(c.direction);
        double upLength = glm::length(c.up);
        double rightLength = glm::length(c.right);
        double handedness = glm::dot(glm::cross(c.up, c.direction), c.right);
        c.direction = lookAt - c.location;
        if (glm::dot(c.direction, c.direction) < 1e-10)
            Fail(loc, "camera: location and look_at point must be different");
        c.direction = glm::normalize(c.direction);
        glm::dvec3 savedRight = c.right;
        c.right = glm::cross(cam.sky, c.direction);
        if (std::fabs(c.right.x) < 1e-10 && std::fabs(c.right.y) < 1e-10 &&
            std::fabs(c.right.z) < 1e-10) {
            Warn(loc,
                 "camera: the look_at direction and the sky vector are parallel; "
                 "using the given right vector");
            c.right = savedRight;
        }
        c.right = glm::normalize(c.right);
        c.up = glm::cross(c.direction, c.right);
        c.direction *= directionLength;
        c.right *= handedness > 0 ? rightLength : -rightLength;
        c.up *= upLength;
        cam.lookAt = lookAt;
    }
    if (c.kind == CameraKind::Orthographic && ((!hadUp && !hadRight) || hadAngle)) {
        double k1 = glm::length(cam.lookAt - c.location);
        double k2 = glm::length(c.direction);
        if (k1 > 1e-10 && k2 > 1e-10) {
            c.right *= k1 / k2;
            c.up *= k1 / k2;
        }
    }
    // The focal distance: to the focal point from the untransformed location, else (unless a
    // copied camera has one) the direction's length as angle or look_at left it.
    if (hadFocal) {
        c.focalDistance = glm::length(focalPoint - c.location);
        cam.focalSet = true;
    } else if (!cam.focalSet) {
        c.focalDistance = directionLength;
    }
    if (c.focalDistance == 0) c.focalDistance = 1.0;
    // Transforms apply last: points as points, the frame vectors as directions.
    c.location = glm::dvec3(trans * glm::dvec4(c.location, 1.0));
    c.direction = glm::dvec3(trans * glm::dvec4(c.direction, 0.0));
    c.right = glm::dvec3(trans * glm::dvec4(c.right, 0.0));
    c.up = glm::dvec3(trans * glm::dvec4(c.up, 0.0));
    cam.sky = glm::dvec3(trans * glm::dvec4(cam.sky, 0.0));
    cam.lookAt = glm::dvec3(trans * glm::dvec4(cam.lookAt, 1.0));
    for (const glm::dvec3& vec : {c.location, c.direction, c.right, c.up})
        if (!std::isfinite(vec.x) || !std::isfinite(vec.y) || !std::isfinite(vec.z))
            Fail(loc, "camera: the resulting camera vectors are not finite");
    for (double v : {c.angle, c.hAngle, c.vAngle, c.aperture, c.focalDistance})
        if (!std::isfinite(v))
            Fail(loc, "camera: an angle, aperture or focal distance is not finite");
    // Rays start at the location: beyond the geometry's limit their arithmetic overflows.
    for (int i = 0; i < 3; ++i)
        if (!(std::fabs(c.location[i]) <= kMaxMagnitude))
            Fail(loc, "camera: a coordinate of the location is " + Num(c.location[i]) +
                          ", too large: nsc limits geometry to magnitudes of " +
                          Num(kMaxMagnitude) +
                          " (larger values overflow the renderer's arithmetic)");
    Value v;
    v.kind = ValueKind::Camera;
    v.ref = std::make_shared<const CameraValue>(cam);
    return v;
}

namespace {
scene::NurbsMethod ReadMethod(Evaluator& ev, BlockReader& r, const char* field) {
    SourceLoc at = r.HereLoc();
    if (r.AtEnd() || !r.Peek().isKeyword)
        ev.Fail(at,
                std::string("global_settings: ") + field + " expects " + scene::NurbsMethodList());
    std::string m = ev.Name(r.Next().sym);
    if (scene::IsNurbsMethodName(m)) return scene::NurbsMethodNamed(m);
    ev.Fail(at, std::string("global_settings: unknown ") + field + " '" + m + "' (expected " +
                    scene::NurbsMethodList() + ")");
}
}  // namespace

void Evaluator::BuildGlobalSettings(std::vector<Elem>& elems, SourceLoc loc) {
    BlockReader r(*this, elems, loc, "global_settings");
    scene::Settings& s = scene_.settings;
    while (!r.AtEnd()) {
        if (r.AcceptKeyword("assumed_gamma")) {
            s.assumedGamma = r.NextFloat("the assumed_gamma value");
            s.assumedGammaSet = true;
        } else if (r.AcceptKeyword("max_trace_level")) {
            double f = r.NextFloat("the max_trace_level value");
            if (f < 1 || f > 256)
                Fail(r.Loc(), "global_settings: max_trace_level must be 1 to 256");
            s.maxTraceLevel = static_cast<int>(f);
        } else if (r.AcceptKeyword("adc_bailout")) {
            s.adcBailout = r.NextFloat("the adc_bailout value");
        } else if (r.AcceptKeyword("noise_generator")) {
            s.noiseGenerator = ReadNoiseGenerator(*this, r, 1, "global_settings");
        } else if (r.AcceptKeyword("number_of_waves")) {
            const SourceLoc at = r.HereLoc();
            const double n = r.NextFloat("the number_of_waves value");
            if (!(n >= 1)) {
                Warn(at,
                     "global_settings: number_of_waves must be greater than 0; changed to 1 "
                     "(as POV-Ray)");
                s.numberOfWaves = 1;
            } else if (n > 4096) {
                Warn(at,
                     "global_settings: number_of_waves above 4096 is taken as 4096 (nsc's "
                     "limit on wave sources)");
                s.numberOfWaves = 4096;
            } else {
                s.numberOfWaves = static_cast<int>(n);
            }
        } else if (r.AcceptKeyword("ambient_light")) {
            s.ambientLight = r.NextColor("the ambient_light colour");
        } else if (r.AcceptKeyword("irid_wavelength")) {
            s.iridWavelength = r.NextColor("the irid_wavelength colour");
        } else if (r.AcceptKeyword("nurbs_method")) {
            s.nurbsMethod = ReadMethod(*this, r, "nurbs_method");
        } else if (r.AcceptKeyword("secondary_method")) {
            s.secondaryMethod = ReadMethod(*this, r, "secondary_method");
        } else if (r.PeekKeyword("charset")) {
            r.Next();
            if (!r.AtEnd() && r.Peek().isKeyword)
                r.Next();
            else if (!r.AtEnd())
                r.Next();
        } else if (SkipIgnored(*this, r, {"max_intersections", "hf_gray_16", "mm_per_unit"})) {
        } else {
            r.Unexpected();
        }
    }
}

void Evaluator::BuildBackground(std::vector<Elem>& elems, SourceLoc loc) {
    BlockReader r(*this, elems, loc, "background");
    scene_.settings.background = r.NextColor("the background colour");
    if (!r.AtEnd()) r.Unexpected();
}

void Evaluator::FinishGamma() {
    // POV-Ray decides when the scene has been read, by the version in force at its end. A scene
    // that never gives a #version is nsc's own language, 3.7 (POV-Ray would take it as 3.62).
    scene::Settings& s = scene_.settings;
    const bool before37 = versionGiven_ && languageVersion_ < 3.7 - 1e-9;
    s.legacyGamma = !s.assumedGammaSet && before37;
    s.legacyOpacity = before37;
}

}  // namespace nsc::lang
