// The limits on the numbers that become geometry, and the checks every builder applies.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "lang/build/builders.h"

namespace nsc::lang {

/// "<subject> is <v>, too large: ..." at `at`.
[[noreturn]] void FailTooLarge(Evaluator& ev, SourceLoc at, const std::string& subject, double v);

/// Fails unless |v| <= kMaxMagnitude. The subject is a view of a literal: a message is built
/// only when a check fails.
void CheckMagnitude(Evaluator& ev, SourceLoc at, std::string_view subject, double v);

/// Fails unless every coordinate of v is within kMaxMagnitude. `prefix` names the object
/// ("sphere: "), `noun` the point ("the centre"); an `index` > 0 numbers it ("corner 2").
void CheckPoint(Evaluator& ev, SourceLoc at, std::string_view prefix, std::string_view noun,
                glm::dvec3 v, std::size_t index = 0);

/// Reads the vector `field` names (in a message about a missing or mistyped value) and checks
/// it as CheckPoint does, at where it was written.
glm::dvec3 ReadCheckedPoint(Evaluator& ev, BlockReader& r, std::string_view field,
                            std::string_view prefix, std::string_view noun);
/// Reads the float `field` names and checks it as CheckMagnitude does (`subject`).
double ReadCheckedFloat(Evaluator& ev, BlockReader& r, std::string_view field,
                        std::string_view subject);

/// After a transform (`how`, at `at`) on the object being built (`what`): every part of it must
/// still be within the limits, in the world and through the transform's inverse.
void CheckPlaced(Evaluator& ev, const ObjNode& node, SourceLoc at, const std::string& what,
                 const std::string& how);

}  // namespace nsc::lang
