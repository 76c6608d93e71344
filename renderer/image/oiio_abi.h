// The C interface of the OpenImageIO module (nsc_oiio.so).
//
// Design note. Debian's OpenImageIO maps ~260 shared libraries and costs ~0.3 CPU-s before
// main; an everyday `nsc render` to PNG or EXR should not pay that. So everything that needs
// OpenImageIO (golden-image comparison, other output formats) lives in a module that the
// executable loads with dlopen on first use, through this plain C interface.
#pragma once

#ifdef __cplusplus
extern "C" {
#endif

#define NSC_OIIO_ABI_VERSION 2

/// Result of comparing a render with a reference image (OIIO::ImageBufAlgo::compare).
typedef struct NscCompareResult {
    double meanError, rmsError, psnr, maxError;
    int maxX, maxY;
    long long pixelsOverFail, pixelsOverWarn, pixels;
    int sizeMismatch; /* the images differ in size */
    int referenceWidth, referenceHeight;
} NscCompareResult;

typedef int (*NscOiioAbiVersionFn)(void);

/// Writes interleaved pixels: `channels` floats per pixel. 8-bit formats get sRGB-encoded values
/// (`linear` = 0: the data are already encoded in [0,1]); float formats get linear data.
/// Returns 0 on success, else writes a message into err.
typedef int (*NscOiioWriteFn)(const char* path, int width, int height, int channels,
                              const float* pixels, int linear, char* err, int errLength);

/// Compares interleaved 8-bit RGB pixels with the image at referencePath. When diffPath is
/// not null and the comparison fails, writes |a-b| * diffScale there. Returns 0 on success
/// (whatever the verdict), else 1 with a message (missing or unreadable reference).
typedef int (*NscOiioCompareFn)(const unsigned char* rgb, int width, int height,
                                const char* referencePath, double failThreshold,
                                double warnThreshold, const char* diffPath, double diffScale,
                                NscCompareResult* result, char* err, int errLength);

/// What an image file holds, as nsc_oiio_read reports it.
typedef struct NscImageInfo {
    int width, height;
    int channels;      /* as stored: 1 grey, 2 grey + alpha, 3 RGB, 4 RGBA (more: the first 4) */
    int bitsPerSample; /* 8, 16, 32 ... */
    int isFloat;       /* half or float samples (EXR, HDR) */
    int hasAlpha;
    double fileGamma; /* the decoding gamma the file declares (PNG gAMA): 0 when none */
    int declaresSrgb; /* the file declares sRGB (PNG sRGB chunk) */
    char format[32];  /* OpenImageIO's name of the format ("png", "openexr", ...) */
} NscImageInfo;

/// Reads the image at `path`. With `pixels` null, fills `info` alone; else also writes
/// width*height*channels floats there (`capacity` floats at most), row 0 at the top, each the
/// stored value: integers divided by their maximum, floats as they are, alpha unassociated
/// (not premultiplied). Returns 0 on success, else 1 with the reason (missing, unreadable,
/// corrupt or truncated file).
typedef int (*NscOiioReadFn)(const char* path, NscImageInfo* info, float* pixels,
                             long long capacity, char* err, int errLength);

#ifdef __cplusplus
}
#endif
