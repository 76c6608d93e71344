// The OpenSubdiv module (nsc_osd.so): `nsc validate` loads it on first use, so no other command
// maps libosdCPU and the OpenMP runtime it brings (nsc_oiio.so does the same for OpenImageIO).
//
// Design note. Unlike the OpenImageIO module's C interface, this one passes C++ types
// (nurbs::Surface, ValidationReport): the module is built from the same sources, in the same
// build, as the executable. The handshake compares a stamp of that interface (NSC_BUILD_ID:
// the version and a hash of the headers whose types cross it), so a module built against
// another interface is refused instead of misread.
#pragma once

#include <string>

#include "renderer/validate/validate.h"

namespace nsc::validate {

/// What the module exports through its one entry point.
struct OsdModuleApi {
    const char* buildId;
    ValidationReport (*validateSurface)(const nurbs::Surface& surface,
                                        const ValidateOptions& options);
    const char* (*eligibilityName)(Eligibility e);
};

/// The module's entry point (extern "C"), by name for dlsym.
inline constexpr const char* kOsdModuleEntry = "nsc_osd_module";
using OsdModuleEntryFn = const OsdModuleApi* (*)();

/// \brief The loaded module; `api` is null when it could not be loaded.
struct OsdModule {
    const OsdModuleApi* api = nullptr;
    std::string error;  ///< why loading failed
    bool Loaded() const { return api != nullptr; }
};

/// Loads the module once per process: $NSC_OSD_MODULE if set, else nsc_osd.so beside the
/// running executable, else the library search path.
const OsdModule& LoadOsdModule();

}  // namespace nsc::validate
