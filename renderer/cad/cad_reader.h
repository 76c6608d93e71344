// Reads a STEP or IGES file through OpenCASCADE's XCAF readers into a Model (cad_model.h):
// parts with their faces converted to patches, assemblies with their placements, colours.
#pragma once

#include <functional>
#include <string>

#include "renderer/cad/cad_model.h"

namespace nsc::cad {

/// Thrown for a file that cannot be read (`malformed` false: missing or unreadable) or that
/// is not a model (`malformed` true: a syntax error, no shape).
struct ReadError {
    std::string message;
    bool malformed = true;
};

/// Reads the model at `path` (the format from the extension: .step/.stp, .iges/.igs).
/// `warn` receives each problem: a face not converted (also kept in Part::skipped), an
/// approximation, a repaired loop.
Model ReadModel(const std::string& path, const std::string& baseName, bool colors,
                const std::function<void(const std::string&)>& warn);

}  // namespace nsc::cad
