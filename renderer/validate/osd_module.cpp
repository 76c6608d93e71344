// nsc_osd.so: the validation against OpenSubdiv, behind osd_module.h's entry point.
#include "renderer/validate/osd_module.h"

namespace {

nsc::validate::ValidationReport ValidateSurfaceEntry(
    const nsc::nurbs::Surface& surface, const nsc::validate::ValidateOptions& options) {
    return nsc::validate::ValidateSurface(surface, options);
}

}  // namespace

extern "C" __attribute__((visibility("default"))) const nsc::validate::OsdModuleApi*
nsc_osd_module() {
    static const nsc::validate::OsdModuleApi api{NSC_BUILD_ID, &ValidateSurfaceEntry,
                                                 &nsc::validate::EligibilityName};
    return &api;
}
