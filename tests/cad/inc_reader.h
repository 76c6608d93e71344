// Reads back the nurbs_patch objects of an .inc written by `nsc import`, for the tests that
// compare them with OpenCASCADE's faces: the tests' own small reader of exactly that output,
// independent of the language's.
#pragma once

#include <string>
#include <vector>

#include "renderer/cad/cad_model.h"

namespace nsc::cad::test {

/// The patches in file order. `reversed` is taken from the face comment before each patch.
/// Throws std::runtime_error naming the offset of the first thing it cannot read.
std::vector<Patch> ReadIncPatches(const std::string& text);

}  // namespace nsc::cad::test
