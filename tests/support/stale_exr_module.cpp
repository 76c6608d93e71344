// A stand-in for an nsc_exr.so of another build: the right entry point with another stamp.
// cli_test.sh checks that nsc refuses it instead of calling into it.
#include "renderer/image/exr_writer.h"

namespace {

nsc::image::IoStatus NeverCalled(const std::string&, const nsc::image::ImageView&) {
    return nsc::image::IoStatus::Error("the stale module was called");
}

}  // namespace

extern "C" __attribute__((visibility("default"))) const nsc::image::ExrModuleApi* nsc_exr_module() {
    static const nsc::image::ExrModuleApi api{"another build", &NeverCalled, nullptr};
    return &api;
}
