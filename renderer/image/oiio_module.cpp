// The OpenImageIO module: loaded by dlopen only where nsc needs OpenImageIO (oiio_abi.h).
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "renderer/image/oiio_abi.h"

namespace {

void SetError(char* err, int errLength, const std::string& message) {
    if (!err || errLength <= 0) return;
    std::snprintf(err, static_cast<size_t>(errLength), "%s", message.c_str());
}

bool IsFloatFormat(const std::string& path) {
    std::string ext = path.substr(path.find_last_of('.') + 1);
    std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
    return ext == "hdr" || ext == "pfm" || ext == "exr";
}

}  // namespace

extern "C" {

__attribute__((visibility("default"))) int nsc_oiio_abi_version(void) {
    return NSC_OIIO_ABI_VERSION;
}

__attribute__((visibility("default"))) int nsc_oiio_write(const char* path, int width, int height,
                                                          int channels, const float* pixels,
                                                          int linear, char* err, int errLength) {
    using namespace OIIO;
    auto out = ImageOutput::create(path);
    if (!out) {
        SetError(err, errLength,
                 std::string("no image format for '") + path + "': " + OIIO::geterror());
        return 1;
    }
    const bool floatFormat = IsFloatFormat(path);
    std::vector<float> data(pixels, pixels + static_cast<size_t>(width) * height * channels);
    // Formats without alpha (PPM, HDR: POV-Ray's +FP and +FH) refuse four channels: they get
    // the colour alone.
    if (channels == 4 && !out->supports("alpha")) {
        for (size_t p = 0; p < static_cast<size_t>(width) * height; ++p)
            for (int c = 0; c < 3; ++c) data[p * 3 + c] = pixels[p * 4 + c];
        data.resize(static_cast<size_t>(width) * height * 3);
        channels = 3;
    }
    ImageSpec spec(width, height, channels, floatFormat ? TypeDesc::FLOAT : TypeDesc::UINT8);
    if (!floatFormat && linear) {
        // Encode colour channels (not alpha) to sRGB for 8-bit formats.
        for (size_t i = 0; i < data.size(); ++i) {
            if (channels == 4 && i % 4 == 3) continue;
            float c = std::clamp(data[i], 0.0f, 1.0f);
            data[i] = c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
        }
        spec.attribute("oiio:ColorSpace", "sRGB");
    }
    if (!out->open(path, spec) || !out->write_image(TypeDesc::FLOAT, data.data()) ||
        !out->close()) {
        SetError(err, errLength, std::string("cannot write '") + path + "': " + out->geterror());
        return 1;
    }
    // Some writers (GIF, JPEG 2000, SGI) report success on a full disk and leave an empty or
    // truncated file: read the header back before the file may replace anything.
    auto in = ImageInput::open(path);
    if (!in || in->spec().width != width || in->spec().height != height) {
        SetError(err, errLength,
                 std::string("cannot write '") + path +
                     "': the file written cannot be read back (is the disk full?)");
        return 1;
    }
    in->close();
    return 0;
}

__attribute__((visibility("default"))) int nsc_oiio_compare(
    const unsigned char* rgb, int width, int height, const char* referencePath,
    double failThreshold, double warnThreshold, const char* diffPath, double diffScale,
    NscCompareResult* result, char* err, int errLength) {
    using namespace OIIO;
    ImageBuf reference(referencePath);
    if (!reference.read(0, 0, true, TypeDesc::FLOAT)) {
        SetError(
            err, errLength,
            std::string("cannot read reference '") + referencePath + "': " + reference.geterror());
        return 1;
    }
    ImageSpec spec(width, height, 3, TypeDesc::UINT8);
    ImageBuf render(spec);
    render.set_pixels(ROI(0, width, 0, height, 0, 1, 0, 3), TypeDesc::UINT8, rgb);
    // Compare colour only: a reference with alpha is compared on its first three channels.
    ImageBuf refRgb =
        reference.nchannels() == 3 ? reference : ImageBufAlgo::channels(reference, 3, {0, 1, 2});
    const ImageSpec& rs = refRgb.spec();
    *result = NscCompareResult{};
    result->referenceWidth = rs.width;
    result->referenceHeight = rs.height;
    result->sizeMismatch = (rs.width != width || rs.height != height) ? 1 : 0;
    auto cmp = ImageBufAlgo::compare(render, refRgb, failThreshold, warnThreshold);
    result->meanError = cmp.meanerror;
    result->rmsError = cmp.rms_error;
    result->psnr = cmp.PSNR;
    result->maxError = cmp.maxerror;
    result->maxX = cmp.maxx;
    result->maxY = cmp.maxy;
    result->pixelsOverFail = static_cast<long long>(cmp.nfail);
    result->pixelsOverWarn = static_cast<long long>(cmp.nwarn);
    result->pixels = static_cast<long long>(width) * height;
    if (diffPath && diffPath[0]) {
        ImageBuf diff = ImageBufAlgo::absdiff(render, refRgb);
        diff = ImageBufAlgo::mul(diff, static_cast<float>(diffScale));
        diff = ImageBufAlgo::clamp(diff, 0.0f, 1.0f);
        if (!diff.write(diffPath, TypeDesc::UINT8)) {
            SetError(err, errLength,
                     std::string("cannot write '") + diffPath + "': " + diff.geterror());
            return 1;
        }
    }
    return 0;
}

__attribute__((visibility("default"))) int nsc_oiio_read(const char* path, NscImageInfo* info,
                                                         float* pixels, long long capacity,
                                                         char* err, int errLength) {
    using namespace OIIO;
    // The stored values, untouched: no premultiplication of alpha, no colour conversion; nsc
    // decodes them as POV-Ray does.
    ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    config.attribute("oiio:RawColor", 1);
    auto in = ImageInput::open(path, &config);
    if (!in) {
        SetError(err, errLength, OIIO::geterror());
        return 1;
    }
    const ImageSpec& spec = in->spec();
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0 || spec.depth > 1) {
        SetError(err, errLength,
                 std::string("cannot read image '") + path + "': not a 2-D image with channels");
        return 1;
    }
    *info = NscImageInfo{};
    info->width = spec.width;
    info->height = spec.height;
    info->channels = std::min(spec.nchannels, 4);
    info->bitsPerSample = static_cast<int>(spec.format.size() * 8);
    info->isFloat = spec.format.is_floating_point() ? 1 : 0;
    info->hasAlpha = spec.alpha_channel >= 0 || spec.nchannels == 2 || spec.nchannels == 4 ? 1 : 0;
    info->fileGamma = spec.get_float_attribute("oiio:Gamma", 0.0f);
    const std::string space = spec.get_string_attribute("oiio:ColorSpace");
    info->declaresSrgb = space == "sRGB" ? 1 : 0;
    std::snprintf(info->format, sizeof info->format, "%s", in->format_name());
    if (!pixels) return 0;
    const long long count = static_cast<long long>(spec.width) * spec.height * info->channels;
    if (count > capacity) {
        SetError(err, errLength, "too large");
        return 1;
    }
    if (!in->read_image(0, 0, 0, info->channels, TypeDesc::FLOAT, pixels)) {
        SetError(err, errLength, in->geterror());
        return 1;
    }
    in->close();
    return 0;
}

}  // extern "C"
