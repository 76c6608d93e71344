// The root a secondary ray starts on, proved alone in a box so clipping can skip the box.
//
// Design note. A shadow, reflection or refraction ray leaves a NURBS hit from an origin moved
// off the surface by the hit's error bound, so the ray meets that surface again just behind
// its start (t slightly below tMin). Bézier clipping finds every root, this one too, and has to
// subdivide right down to it before it can reject it by its t: on the teapot with shadows that
// was 70 % of all clip steps (458k of 652k, `--stats` counters, POV-Ray's teapot.inc at 512²).
//
// Knowing where the ray starts (the previous hit's (u, v)), the root can be proved away
// instead. On a piece-local box U around it the projected net G (RayPlanes) is injective when
// its interval Jacobian satisfies ||I - A J(U)||∞ <= kappa < 1 for A the inverse of the box's
// midpoint Jacobian (mean-value theorem: ||A (G(x) - G(y))|| >= (1 - kappa) ||x - y||), so U
// holds at most one root. From a Newton point x on it, that root lies within
// rho = ||A G(x)||∞ / (1 - kappa) of x, and its ray parameter within rho times a bound on the
// gradient of t(u, v) over the piece of t(x). When that is still below tMin, U holds no root
// the ray may report, and ClipPieceRoots drops every box inside it. Everything outside U is
// clipped as before: the answer is the same set of roots. The proof fails (no box, plain
// clipping) when the ray grazes the surface, when the piece is too curved near the start, or
// when the start lies on another piece.
#pragma once

#include "renderer/methods/bezier_clip.h"
#include "renderer/methods/ray_planes.h"
#include "renderer/nurbs/bezier.h"

namespace nsc::render {

/// Finds, for the ray's projected net of `piece` (ProjectNet), a piece-local box around the root
/// near local (s0, r0) that holds no root with t >= tMin, to put in ClipQuery's exclusion.
/// False when no such box is proved.
bool ProveStartRoot(const nurbs::BezierPatch& piece, const glm::dvec2* net, const RayPlanes& planes,
                    double s0, double r0, double tMin, ClipQuery* query);

}  // namespace nsc::render
