// The evaluators of POV-Ray's internal functions, by family (one file each in this folder).
// Each takes the function's arguments (x, y, z, then the extra parameters) in order; the
// files say what each extra parameter means (as functions.inc documents it).
#pragma once

namespace nsc::function {
struct Context;
}

namespace nsc::function::internal {

// coordinates.cpp: distances and angles of the point
double Radius(const double* args, const Context& context);
double Theta(const double* args, const Context& context);
double Phi(const double* args, const Context& context);
double Sphere(const double* args, const Context& context);

// algebraic_surfaces.cpp: polynomials times a field strength, clamped to [-10, 10]
double Bicorn(const double* args, const Context& context);
double Bifolia(const double* args, const Context& context);
double BoySurface(const double* args, const Context& context);
double CrossedTrough(const double* args, const Context& context);
double CubicSaddle(const double* args, const Context& context);
double Cushion(const double* args, const Context& context);
double DevilsCurve(const double* args, const Context& context);
double Enneper(const double* args, const Context& context);
double FoliumSurface(const double* args, const Context& context);
double Glob(const double* args, const Context& context);
double Heart(const double* args, const Context& context);
double HuntSurface(const double* args, const Context& context);
double KampyleOfEudoxus(const double* args, const Context& context);
double KleinBottle(const double* args, const Context& context);
double KummerSurfaceV1(const double* args, const Context& context);
double KummerSurfaceV2(const double* args, const Context& context);
double LemniscateOfGerono(const double* args, const Context& context);
double Mitre(const double* args, const Context& context);
double NodalCubic(const double* args, const Context& context);
double Odd(const double* args, const Context& context);
double Paraboloid(const double* args, const Context& context);
double Pillow(const double* args, const Context& context);
double Piriform(const double* args, const Context& context);
double QuarticParaboloid(const double* args, const Context& context);
double QuarticSaddle(const double* args, const Context& context);
double QuarticCylinder(const double* args, const Context& context);
double SteinersRoman(const double* args, const Context& context);
double Strophoid(const double* args, const Context& context);
double Umbrella(const double* args, const Context& context);
double WitchOfAgnesi(const double* args, const Context& context);

// tori.cpp: the torus and its relatives
double Torus(const double* args, const Context& context);
double Torus2(const double* args, const Context& context);
double HyperbolicTorus(const double* args, const Context& context);
double ParabolicTorus(const double* args, const Context& context);
double DupinCyclid(const double* args, const Context& context);
double TorusGumdrop(const double* args, const Context& context);
double OvalsOfCassini(const double* args, const Context& context);

// plane_curves.cpp: curves of the (x, y) plane, extruded along z or swept around the y axis
// (their last three parameters: SOR switch, offset, angle; see support.h)
double AlgebraicCylinder1(const double* args, const Context& context);
double AlgebraicCylinder2(const double* args, const Context& context);
double AlgebraicCylinder3(const double* args, const Context& context);
double AlgebraicCylinder4(const double* args, const Context& context);
double DevilsCurve2d(const double* args, const Context& context);
double FoliumSurface2d(const double* args, const Context& context);
double KampyleOfEudoxus2d(const double* args, const Context& context);
double LemniscateOfGerono2d(const double* args, const Context& context);
double Piriform2d(const double* args, const Context& context);
double Strophoid2d(const double* args, const Context& context);
double WitchOfAgnesi2d(const double* args, const Context& context);

// blobs.cpp: fields summed from exponentials (blob components, ellipsoids) and an orbital
double Blob(const double* args, const Context& context);
double Blob2(const double* args, const Context& context);
double CrossEllipsoids(const double* args, const Context& context);
double FlangeCover(const double* args, const Context& context);
double IsectEllipsoids(const double* args, const Context& context);
double Spikes(const double* args, const Context& context);
double Quantum(const double* args, const Context& context);

// helices.cpp: shapes that wind around the y axis
double HelicalTorus(const double* args, const Context& context);
double Helix1(const double* args, const Context& context);
double Helix2(const double* args, const Context& context);
double Spiral(const double* args, const Context& context);

// solids.cpp: closed shapes given by a distance-like function
double Ellipsoid(const double* args, const Context& context);
double RoundedBox(const double* args, const Context& context);
double Superellipsoid(const double* args, const Context& context);
double Comma(const double* args, const Context& context);
double Poly4(const double* args, const Context& context);
double Polytubes(const double* args, const Context& context);

// periodic.cpp: patterns repeating across the plane
double HexX(const double* args, const Context& context);
double HexY(const double* args, const Context& context);
double Mesh1(const double* args, const Context& context);
double Spikes2d(const double* args, const Context& context);

// noise_functions.cpp: POV-Ray's noise (renderer/texture/noise.h) and the fractals summed from it
double Noise3d(const double* args, const Context& context);
double NoiseWithGenerator(const double* args, const Context& context);
double HeteroMultifractal(const double* args, const Context& context);
double Ridge(const double* args, const Context& context);
double RidgedMultifractal(const double* args, const Context& context);

// pattern.cpp: internal(77), the evaluator POV-Ray's `function { pattern { ... } }` calls
double BarePattern(const double* args, const Context& context);

}  // namespace nsc::function::internal
