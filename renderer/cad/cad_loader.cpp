#include "renderer/cad/cad_loader.h"

#include <dlfcn.h>

#include "renderer/image/module_loader.h"

namespace nsc::cad {
namespace {

CadModule Load() {
    CadModule m;
    std::string tried;
    void* handle = image::OpenModule("nsc_cad.so", "NSC_CAD_MODULE", &tried);
    if (!handle) {
        m.error =
            "cannot load the CAD import module (nsc_cad.so; this nsc may have been built "
            "without OpenCASCADE):" +
            tried;
        return m;
    }
    auto version = reinterpret_cast<NscCadAbiVersionFn>(dlsym(handle, "nsc_cad_abi_version"));
    if (!version || version() != NSC_CAD_ABI_VERSION) {
        m.error = "the CAD import module nsc_cad.so does not match this nsc build";
        return m;
    }
    m.import = reinterpret_cast<NscCadImportFn>(dlsym(handle, "nsc_cad_import"));
    if (!m.import) m.error = "the CAD import module nsc_cad.so lacks its entry point";
    return m;
}

}  // namespace

const CadModule& LoadCadModule() {
    static const CadModule module = Load();
    return module;
}

}  // namespace nsc::cad
