// The C interface of the CAD import module (nsc_cad.so), which reads STEP and IGES through
// OpenCASCADE and writes the model as nurbs_patch objects.
//
// Design note. OpenCASCADE's toolkits cost start-up time and memory that a render should not
// pay, so only `nsc import` loads them, through this module and this plain C interface (as
// nsc_oiio.so does for OpenImageIO). The module writes the .inc text through a callback and
// reports each problem through another, so the command owns the output file and stderr.
#pragma once

#ifdef __cplusplus
extern "C" {
#endif

#define NSC_CAD_ABI_VERSION 1

/// What the command asks for.
typedef struct NscCadOptions {
    double scale;     /* multiplies every coordinate (OpenCASCADE's length unit, mm, times scale) */
    const char* name; /* the identifier of the top-level object (a valid SDL identifier) */
    int colors;       /* write the file's colours as pigments (0: no textures at all) */
} NscCadOptions;

/// What the import did, for the command's summary line.
typedef struct NscCadSummary {
    int parts;        /* distinct parts (#declared unions of patches) */
    int instances;    /* placed parts in the model */
    int faces;        /* faces of the distinct parts */
    int patches;      /* faces written as nurbs_patch */
    int notConverted; /* faces that could not be written (each one reported) */
    int warnings;     /* problems reported through the warning callback */
} NscCadSummary;

typedef int (*NscCadAbiVersionFn)(void);

/// Receives a piece of the .inc text.
typedef void (*NscCadTextSink)(const char* text, unsigned long length, void* context);
/// Receives one problem (a face not converted, an approximation, a gap closed), one line.
typedef void (*NscCadWarningSink)(const char* message, void* context);

/// Reads `path` (.step/.stp or .iges/.igs) and writes the model's .inc text to `text`.
/// Returns 0 on success; 1 when the file is malformed or holds no shape (a message in err);
/// 2 when it cannot be read (missing, unreadable).
typedef int (*NscCadImportFn)(const char* path, const NscCadOptions* options, NscCadTextSink text,
                              NscCadWarningSink warning, void* context, NscCadSummary* summary,
                              char* err, int errLength);

#ifdef __cplusplus
}
#endif
