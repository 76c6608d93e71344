#include "renderer/cli/bench_charts.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <set>

#include "renderer/image/atomic_file.h"

namespace nsc::cli {
namespace {

// A chart's data or script: a failed write is said, and the chart is then not drawn.
void Commit(image::TextOutput& out) {
    if (auto s = out.Commit(); !s.ok) std::fprintf(stderr, "bench: %s\n", s.message.c_str());
}

namespace fs = std::filesystem;

// Log axes cannot show 0: errors and rates below these floors are drawn on them.
constexpr double kErrorFloor = 1e-16, kRateFloor = 1e-6;

double ErrorOf(const BenchRow& r) {
    return std::max(r.accuracy.pixelErrorP99, kErrorFloor);
}
double RateOf(const BenchRow& r) {
    return std::max(r.accuracy.FailureRate(), kRateFloor);
}

bool HaveGnuplot() {
    return std::system("gnuplot --version >/dev/null 2>&1") == 0;
}

std::string Quote(const std::string& s) {
    std::string out = "'";
    for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
    return out + "'";
}

/// Paper Table 2 (seconds, proposed / Martin et al.), by our scene names.
struct PaperRow {
    const char* scene;
    const char* object;
    double proposed, martin;
};
const PaperRow kPaper[] = {{"duck", "duck", 5.578, 6.437},
                           {"phone", "mobile phone", 4.297, 5.422},
                           {"machine_part", "machine part", 1.890, 2.203}};

/// A gnuplot double-quoted string: "\n" in it is a line break.
std::string DQuote(const std::string& s) {
    std::string out = "\"";
    for (char c : s) out += c == '"' ? std::string("\\\"") : std::string(1, c);
    return out + "\"";
}

}  // namespace

void MarkPareto(std::vector<BenchRow>& rows) {
    for (BenchRow& a : rows) {
        if (!a.haveAccuracy) continue;
        a.pareto = true;
        for (const BenchRow& b : rows) {
            if (&a == &b || !b.haveAccuracy || b.scene != a.scene) continue;
            const double ta = a.CameraCost(), tb = b.CameraCost();
            const double ea = a.accuracy.pixelErrorP99, eb = b.accuracy.pixelErrorP99;
            const double fa = a.accuracy.FailureRate(), fb = b.accuracy.FailureRate();
            const bool noWorse = tb <= ta && eb <= ea && fb <= fa;
            const bool better = tb < ta || eb < ea || fb < fa;
            if (noWorse && better) {
                a.pareto = false;
                break;
            }
        }
    }
}

namespace {

/// A gnuplot script and the chart it draws.
struct Chart {
    std::string script, png;
};

// Per scene: camera-ray cost against error, one curve per method and parameter, with the
// Pareto front; the data files and the script.
Chart WriteSceneChart(const std::string& dir, const fs::path& charts, const std::string& scene,
                      const std::vector<BenchRow>& rows, const std::string& subtitle) {
    std::vector<std::pair<std::string, std::string>> series;  // (title, data file)
    std::set<std::pair<std::string, std::string>> seen;
    for (const BenchRow& r : rows)
        if (r.scene == scene && r.haveAccuracy) seen.insert({r.method, r.parameter});
    for (const BenchRow& r : rows) {
        if (r.scene != scene || !r.haveAccuracy || !seen.count({r.method, r.parameter})) continue;
        seen.erase({r.method, r.parameter});
        const std::string file = scene + "_" + r.method + "_" + r.parameter + ".dat";
        // The method's default row (measured once) lies on every one of its parameters'
        // curves; each curve is drawn in order of cost.
        std::vector<const BenchRow*> points;
        for (const BenchRow& q : rows)
            if (q.scene == scene && q.haveAccuracy && q.method == r.method &&
                (q.parameter == r.parameter || q.isDefault))
                points.push_back(&q);
        std::sort(points.begin(), points.end(), [](const BenchRow* a, const BenchRow* b) {
            return a->CameraCost() < b->CameraCost();
        });
        image::TextOutput f((charts / file).string());
        f << "# camera_cost_s pixel_error_p99 failure_rate " << r.parameter << " (" << r.method
          << "; the default row has its own parameter's value)\n";
        for (const BenchRow* q : points)
            f << q->CameraCost() << " " << ErrorOf(*q) << " " << RateOf(*q) << " " << q->value
              << "\n";
        series.push_back({r.method + " " + r.parameter, file});
        Commit(f);
    }
    const std::string front = scene + "_pareto.dat";
    {
        std::vector<const BenchRow*> p;
        for (const BenchRow& r : rows)
            if (r.scene == scene && r.pareto) p.push_back(&r);
        std::sort(p.begin(), p.end(), [](const BenchRow* a, const BenchRow* b) {
            return a->CameraCost() < b->CameraCost();
        });
        image::TextOutput f((charts / front).string());
        f << "# the Pareto front: camera_cost_s pixel_error_p99 failure_rate method parameter "
             "value\n";
        for (const BenchRow* r : p)
            f << r->CameraCost() << " " << ErrorOf(*r) << " " << RateOf(*r) << " " << r->method
              << " " << r->parameter << " " << r->value << "\n";
        Commit(f);
    }
    const std::string png = (fs::path(dir) / (scene + "_pareto.png")).string();
    const std::string gp = (charts / (scene + "_pareto.gp")).string();
    image::TextOutput g(gp);
    g << "# " << scene << ": camera-ray cost against error (made by nsc bench)\n"
      << "set terminal pngcairo size 900,900 font 'sans,10'\nset output " << Quote(png) << "\n"
      << "cd " << Quote(charts.string()) << "\n"
      << "set multiplot layout 2,1 title "
      << DQuote(scene + ": camera-ray cost against error\\n" + subtitle) << "\n"
      << "set logscale xy\nset grid\nset key outside right top\nset format y '10^{%L}'\n"
      << "set xlabel 'camera-ray cost, s (method build + camera rays; median of runs)'\n"
      << "set ylabel 'pixel error p99 / diagonal (failure = 1)'\n"
      << "plot " << Quote(front)
      << " using 1:2 with steps lw 2 lc rgb 'black' title 'Pareto front', \\\n"
      << "     " << Quote(front) << " using 1:2 with points pt 6 ps 2.5 lc rgb 'black' notitle";
    for (size_t i = 0; i < series.size(); ++i)
        g << ", \\\n     " << Quote(series[i].second) << " using 1:2 with linespoints lc " << i + 1
          << " pt " << i + 1 << " title " << Quote(series[i].first);
    g << "\nset ylabel 'failure rate (holes + false hits + wrong roots)'\n"
      << "set format y '10^{%L}'\n"
      << "plot " << Quote(front)
      << " using 1:3 with points pt 6 ps 2.5 lc rgb 'black' title 'Pareto front'";
    for (size_t i = 0; i < series.size(); ++i)
        g << ", \\\n     " << Quote(series[i].second) << " using 1:3 with linespoints lc " << i + 1
          << " pt " << i + 1 << " title " << Quote(series[i].first);
    g << "\nunset multiplot\n";
    Commit(g);
    return {gp, png};
}

// The paper's comparison: seedmap / martin at their defaults, per scene (nothing when no
// scene has both).
void WritePaperComparison(const std::string& dir, const fs::path& charts,
                          const std::vector<std::string>& scenes, const std::vector<BenchRow>& rows,
                          const std::string& subtitle, std::vector<Chart>& out) {
    image::TextOutput f((charts / "paper_comparison.dat").string());
    f << "# scene trace_ratio camera_cost_ratio total_ratio paper_ratio (seedmap / martin)\n";
    bool any = false, anyPaper = false;
    for (const std::string& scene : scenes) {
        const BenchRow *s = nullptr, *m = nullptr;
        for (const BenchRow& r : rows)
            if (r.scene == scene && r.isDefault) {
                if (r.method == "seedmap") s = &r;
                if (r.method == "martin") m = &r;
            }
        if (!s || !m || m->trace.median <= 0) continue;
        double paper = NAN;
        for (const PaperRow& p : kPaper)
            if (scene == p.scene) paper = p.proposed / p.martin;
        f << scene << " " << s->trace.median / m->trace.median << " "
          << s->CameraCost() / std::max(m->CameraCost(), 1e-12) << " "
          << s->total.median / std::max(m->total.median, 1e-12) << " ";
        if (std::isnan(paper))
            f << "NaN\n";
        else
            f << paper << "\n", anyPaper = true;
        any = true;
    }
    if (any) {
        const std::string png = (fs::path(dir) / "paper_comparison.png").string();
        const std::string gp = (charts / "paper_comparison.gp").string();
        image::TextOutput g(gp);
        g << "# seedmap / martin per scene beside the paper's Table 2 (made by nsc bench)\n"
          << "set terminal pngcairo size 900,500 font 'sans,10'\nset output " << Quote(png) << "\n"
          << "cd " << Quote(charts.string()) << "\n"
          << "set title "
          << DQuote("seedmap time / martin time (below 1: seedmap faster)\\n" + subtitle) << "\n"
          << "set style data histograms\nset style histogram clustered gap 1\n"
          << "set style fill solid 0.8 border -1\nset boxwidth 0.9\nset yrange [0:*]\n"
          << "set grid y\nset key outside right top\nset ylabel 'ratio'\n"
          << "plot 'paper_comparison.dat' using 2:xtic(1) title 'camera rays (trace)', \\\n"
          << "     '' using 3 title 'camera rays + method build', \\\n"
          << "     '' using 4 title 'whole render', \\\n";
        if (anyPaper) g << "     '' using 5 title 'paper Table 2 (render)', \\\n";
        g << "     1 with lines lc rgb 'black' dt 2 notitle\n";
        Commit(g);
        out.push_back({gp, png});
    }
    Commit(f);
}

// Runs gnuplot on each script; the charts it made.
std::vector<std::string> RunGnuplot(const std::vector<Chart>& charts) {
    std::vector<std::string> made;
    for (const Chart& c : charts) {
        const std::string cmd = "gnuplot " + Quote(c.script) + " 2>" + Quote(c.script + ".log");
        if (std::system(cmd.c_str()) == 0 && fs::exists(c.png))
            made.push_back(c.png);
        else
            std::fprintf(stderr, "bench: gnuplot failed on %s (see %s.log)\n", c.script.c_str(),
                         c.script.c_str());
    }
    return made;
}

}  // namespace

std::vector<std::string> WriteCharts(const std::string& dir, const std::vector<BenchRow>& rows,
                                     const Machine& machine, bool* skipped) {
    const fs::path charts = fs::path(dir) / "charts";
    std::error_code ec;
    fs::create_directories(charts, ec);
    std::vector<std::string> scenes;
    for (const BenchRow& r : rows)
        if (std::find(scenes.begin(), scenes.end(), r.scene) == scenes.end())
            scenes.push_back(r.scene);
    const std::string subtitle =
        machine.cpu + ", " + std::to_string(machine.nproc) + " cores, " + machine.date;
    std::vector<Chart> made;
    for (const std::string& scene : scenes)
        made.push_back(WriteSceneChart(dir, charts, scene, rows, subtitle));
    WritePaperComparison(dir, charts, scenes, rows, subtitle, made);
    *skipped = !HaveGnuplot();
    if (*skipped) return {};
    return RunGnuplot(made);
}

}  // namespace nsc::cli
