// `nsc bench` results: one row per scene × method × setting, and the gnuplot charts made of them.
//
// Design note. The charts are gnuplot scripts with their data beside them (DIR/charts/*.gp and
// *.dat), so they can be re-run or edited without re-measuring; gnuplot is only invoked when it
// is installed. Speed is the camera-ray cost (the method's build plus the camera-ray queries,
// what the seed map trades against), error the 99th-percentile pixel error of accuracy.h.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "renderer/accuracy/accuracy.h"

namespace nsc::cli {

/// \brief Median, minimum and maximum of one timing over the runs of a setting.
struct Spread {
    double median = 0, min = 0, max = 0;
};

struct BenchRow {
    std::string scene, method, parameter;  ///< e.g. "teapot", "seedmap", "density"
    double value = 0;                      ///< the parameter's value in this row
    bool isDefault = false;                ///< every parameter at the method's default
    int width = 0, height = 0, threads = 0, runs = 0;
    long nurbsInstances = 0;
    /// Pixels whose camera hit is a NURBS surface (the first run).
    long nurbsPixels = 0;
    Spread total;        ///< wall seconds of Render(): build + render (without the hit pass)
    Spread build;        ///< primitives, BVH, both methods' preprocessing
    Spread cameraBuild;  ///< the camera method's preprocessing (seed map, BVH over pieces, mesh)
    Spread render;       ///< tracing and shading every sample (the hit pass taken out)
    Spread trace;        ///< camera rays only: the hit queries through the pixel centres
    Spread shade;        ///< render - trace: shading, shadow and secondary rays
    std::map<std::string, double> phases;  ///< further build phases (medians), e.g. seedmap.raster
    double peakRssMb = 0;                  ///< peak resident set over the runs of this setting
    bool haveAccuracy = false;
    accuracy::Accuracy accuracy;
    std::map<std::string, double> counters;  ///< selected method counters of the first run
    bool pareto = false;                     ///< on its scene's Pareto front
    double CameraCost() const { return cameraBuild.median + trace.median; }
};

/// \brief Where and when the benchmark ran.
struct Machine {
    std::string cpu, date, loadBefore, loadAfter;
    int nproc = 0;
    double memoryGb = 0;
};

/// Marks the rows on each scene's Pareto front of (camera cost, pixel error p99, failure rate).
void MarkPareto(std::vector<BenchRow>& rows);

/// Writes DIR/charts/*.dat and *.gp and, when gnuplot is installed, DIR/*.png. Returns the PNG
/// paths made (empty when gnuplot is missing: *skipped is set true then).
std::vector<std::string> WriteCharts(const std::string& dir, const std::vector<BenchRow>& rows,
                                     const Machine& machine, bool* skipped);

}  // namespace nsc::cli
