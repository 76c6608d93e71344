// Finds and loads the CAD import module (cad_abi.h) for `nsc import`.
#pragma once

#include <string>

#include "renderer/cad/cad_abi.h"

namespace nsc::cad {

/// \brief The module's entry point; null when it could not be loaded.
struct CadModule {
    NscCadImportFn import = nullptr;
    std::string error;  ///< why loading failed
    bool Loaded() const { return import != nullptr; }
};

/// Loads the module once per process: $NSC_CAD_MODULE if set, else nsc_cad.so beside the
/// running executable (or installed beside nsc's other modules), else the library search path.
const CadModule& LoadCadModule();

}  // namespace nsc::cad
