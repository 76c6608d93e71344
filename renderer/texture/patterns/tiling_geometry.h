// The constants POV-Ray 3.7's tiling and pavement patterns build their geometry from
// (pattern.cpp's SQRT3 ... INVSQRPHI, at the digits it writes them with), and its epsilon
// for keeping a tile's values off its neighbours' ranges.
#pragma once

namespace nsc::texture::patterns::tiling {

inline constexpr double kSqrt3Half = 0.86602540378443864676372317075294;
inline constexpr double kSqrt3 = 1.7320508075688772935274463415059;
inline constexpr double kSqrt2 = 1.4142135623730950488016887242097;
inline constexpr double kSqrt2Half = 0.70710678118654752440084436210485;

inline constexpr double kSin18 = 0.30901699437494742410229341718282;
inline constexpr double kSin36 = 0.58778525229247312916870595463907;
inline constexpr double kSin54 = 0.80901699437494742410229341718282;
inline constexpr double kSin72 = 0.95105651629515357211643933337938;
inline constexpr double kSin108 = kSin72;
inline constexpr double kSin144 = kSin36;
inline constexpr double kSin162 = kSin18;
inline constexpr double kCos18 = kSin72;
inline constexpr double kCos36 = kSin54;
inline constexpr double kCos54 = kSin36;
inline constexpr double kCos72 = kSin18;
inline constexpr double kCos108 = -kCos72;
inline constexpr double kCos144 = -kCos36;
inline constexpr double kCos162 = -kCos18;
inline constexpr double kTan18 = 0.32491969623290632615587141221513;
inline constexpr double kTan36 = 0.72654252800536088589546675748062;
inline constexpr double kTan54 = 1.3763819204711735382072095819109;
inline constexpr double kTan72 = 3.0776835371752534025702905760369;
inline constexpr double kTan108 = -kTan72;
inline constexpr double kTan126 = -kTan54;
inline constexpr double kTan144 = -kTan36;
inline constexpr double kTan162 = -kTan18;

inline constexpr double kPhi = 1.6180339887498948482045868343656;         ///< golden ratio
inline constexpr double kInvPhi = 0.61803398874989484820458683436564;     ///< 1 / phi
inline constexpr double kSqrPhi = 2.6180339887498948482045868343656;      ///< phi squared
inline constexpr double kInvSqrPhi = 0.38196601125010515179541316563436;  ///< 1 / phi squared

inline constexpr double kEpsilon = 1e-6;  ///< POV-Ray's TILING_EPSILON

}  // namespace nsc::texture::patterns::tiling
