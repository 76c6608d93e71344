#include "renderer/image/oiio_loader.h"

#include <dlfcn.h>

#include "renderer/image/module_loader.h"

namespace nsc::image {
namespace {

OiioModule Load() {
    OiioModule m;
    std::string tried;
    void* handle = OpenModule("nsc_oiio.so", "NSC_OIIO_MODULE", &tried);
    if (!handle) {
        m.error = "cannot load the OpenImageIO module (nsc_oiio.so):" + tried;
        return m;
    }
    auto version = reinterpret_cast<NscOiioAbiVersionFn>(dlsym(handle, "nsc_oiio_abi_version"));
    if (!version || version() != NSC_OIIO_ABI_VERSION) {
        m.error = "the OpenImageIO module nsc_oiio.so does not match this nsc build";
        return m;
    }
    m.write = reinterpret_cast<NscOiioWriteFn>(dlsym(handle, "nsc_oiio_write"));
    m.compare = reinterpret_cast<NscOiioCompareFn>(dlsym(handle, "nsc_oiio_compare"));
    m.read = reinterpret_cast<NscOiioReadFn>(dlsym(handle, "nsc_oiio_read"));
    if (!m.Loaded()) m.error = "the OpenImageIO module nsc_oiio.so lacks entry points";
    return m;
}

}  // namespace

const OiioModule& LoadOiioModule() {
    static const OiioModule module = Load();
    return module;
}

}  // namespace nsc::image
