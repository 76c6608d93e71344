// The inverse of one transform step, as POV-Ray computes it.
#pragma once

#include <glm/glm.hpp>

namespace nsc::lang {

/// The inverse of `m`, one translate, scale, rotate or matrix step, with POV-Ray's arithmetic:
/// a translation's negated vector, a scale's reciprocals and a rotation's transpose, exactly;
/// any other matrix by cofactors over the determinant. A general inverse differs from these in
/// the last bits, which a pattern shows at far points (its value at x = 1e5 moves by 1e-11).
glm::dmat4 PovInverse(const glm::dmat4& m);

/// POV-Ray's general 4 x 4 inverse (MInvers): the cofactors over the determinant, for any matrix.
glm::dmat4 CofactorInverse(const glm::dmat4& m);

}  // namespace nsc::lang
