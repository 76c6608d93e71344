// Finds and loads the OpenImageIO module (oiio_abi.h) on first use.
#pragma once

#include <string>

#include "renderer/image/oiio_abi.h"

namespace nsc::image {

/// \brief The module's entry points; null members when it could not be loaded.
struct OiioModule {
    NscOiioWriteFn write = nullptr;
    NscOiioCompareFn compare = nullptr;
    NscOiioReadFn read = nullptr;
    std::string error;  ///< why loading failed
    bool Loaded() const { return write && compare && read; }
};

/// Loads the module once per process: $NSC_OIIO_MODULE if set, else nsc_oiio.so beside the
/// running executable, else the library search path.
const OiioModule& LoadOiioModule();

}  // namespace nsc::image
