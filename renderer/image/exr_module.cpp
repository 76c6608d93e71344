// nsc_exr.so: the OpenEXR writer, behind exr_writer.h's module entry point.
#include "renderer/image/exr_writer.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>

#include <exception>

namespace nsc::image {
namespace {

IoStatus WriteExrFile(const std::string& path, const ImageView& view) {
    try {
        Imf::Header header(view.width, view.height);
        const bool part = view.fullWidth > 0 && view.fullHeight > 0;
        if (part) {
            header.displayWindow() =
                Imath::Box2i({0, 0}, {view.fullWidth - 1, view.fullHeight - 1});
            header.dataWindow() =
                Imath::Box2i({view.originX, view.originY},
                             {view.originX + view.width - 1, view.originY + view.height - 1});
        }
        header.compression() = Imf::ZIP_COMPRESSION;
        Imf::FrameBuffer frame;
        for (const Channel& c : view.channels) {
            const size_t xStride = sizeof(float) * static_cast<size_t>(c.stride);
            const size_t yStride = xStride * static_cast<size_t>(view.width);
            header.channels().insert(c.name, Imf::Channel(Imf::FLOAT));
            // OpenEXR addresses a slice by the data window's coordinates.
            char* base = reinterpret_cast<char*>(const_cast<float*>(c.data));
            if (part)
                base -= std::ptrdiff_t(view.originX) * std::ptrdiff_t(xStride) +
                        std::ptrdiff_t(view.originY) * std::ptrdiff_t(yStride);
            frame.insert(c.name, Imf::Slice(Imf::FLOAT, base, xStride, yStride));
        }
        Imf::OutputFile file(path.c_str(), header);
        file.setFrameBuffer(frame);
        file.writePixels(view.height);
    } catch (const std::exception& e) {
        return IoStatus::Error("cannot write '" + path + "': " + e.what());
    }
    return IoStatus::Ok();
}

IoStatus ReadExrFile(const std::string& path, ExrPlanes* out) {
    try {
        Imf::InputFile file(path.c_str());
        const Imath::Box2i window = file.header().dataWindow();
        const int width = window.max.x - window.min.x + 1;
        const int height = window.max.y - window.min.y + 1;
        out->width = width;
        out->height = height;
        out->originX = window.min.x;
        out->originY = window.min.y;
        out->channels.clear();
        const Imf::ChannelList& list = file.header().channels();
        for (Imf::ChannelList::ConstIterator c = list.begin(); c != list.end(); ++c)
            out->channels.emplace_back(c.name(),
                                       std::vector<float>(static_cast<size_t>(width) * height));
        // The slices are addressed by the data window's coordinates.
        Imf::FrameBuffer frame;
        const std::ptrdiff_t origin =
            std::ptrdiff_t(window.min.x) + std::ptrdiff_t(window.min.y) * width;
        for (auto& [name, values] : out->channels)
            frame.insert(name,
                         Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(values.data() - origin),
                                    sizeof(float), sizeof(float) * size_t(width)));
        file.setFrameBuffer(frame);
        file.readPixels(window.min.y, window.max.y);
    } catch (const std::exception& e) {
        return IoStatus::Error("cannot read '" + path + "': " + e.what());
    }
    return IoStatus::Ok();
}

}  // namespace
}  // namespace nsc::image

extern "C" __attribute__((visibility("default"))) const nsc::image::ExrModuleApi* nsc_exr_module() {
    static const nsc::image::ExrModuleApi api{NSC_BUILD_ID, &nsc::image::WriteExrFile,
                                              &nsc::image::ReadExrFile};
    return &api;
}
