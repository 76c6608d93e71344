// Writes a Model (cad_model.h) as an SDL include file: one `#declare NAME = union { ... }` per
// part, assemblies as unions of placed parts, the top-level object named by the user.
#pragma once

#include <string>

#include "renderer/cad/cad_model.h"

namespace nsc::cad {

struct IncOptions {
    std::string name;        ///< the top-level object's identifier
    std::string sourceFile;  ///< named in the header
    double scale = 1;        ///< multiplies every coordinate (and placement translation)
};

/// The .inc text. Every number is written with 17 significant digits, so the patches are the
/// file's doubles exactly (times the scale).
std::string WriteInc(const Model& model, const IncOptions& options);

}  // namespace nsc::cad
