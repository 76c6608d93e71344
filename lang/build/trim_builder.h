// trimmed_by { loop { nurbs_curve { ... } ... } ... } of a nurbs_patch (trim_builder.cpp).
#pragma once

#include <string>
#include <vector>

#include "lang/eval/evaluator.h"

namespace nsc::lang {

/// The blocks of a patch's trim: trimmed_by, loop, nurbs_curve.
bool IsTrimBlock(const std::string& keyword);
/// Builds one of them from its expanded body: a nurbs_curve is validated on its own (order,
/// knots, weights); a loop and trimmed_by check that they hold what they may.
Value BuildTrimBlock(Evaluator& ev, const std::string& keyword, std::vector<Elem>& elems,
                     SourceLoc loc);
/// True for a trimmed_by { } value.
bool IsTrimmedBy(const Value& v);
/// Reads a trimmed_by value into the patch's loops, checking every curve against the patch's
/// u_range x v_range and that each loop closes (kTrimTolerance) and orienting each loop's
/// curves head to tail.
void ReadTrimLoops(Evaluator& ev, const Value& trimmedBy, scene::NurbsPatch& patch);

/// How far, as a fraction of the larger side of the patch's u_range x v_range, a trim curve's
/// points may lie outside the range and a loop's curves may miss each other's ends.
inline constexpr double kTrimTolerance = 1e-5;

}  // namespace nsc::lang
