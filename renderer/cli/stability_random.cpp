// `nsc bench --stability --random N` (see stability_random.h).
#include "renderer/cli/stability_random.h"

#include <filesystem>
#include <sstream>

#include "renderer/accuracy/accuracy.h"
#include "renderer/accuracy/random_patches.h"
#include "renderer/accuracy/subdivision_reference.h"
#include "renderer/image/atomic_file.h"

namespace nsc::cli {

namespace {

std::string Format(const char* format, double value) {
    char buf[64];
    std::snprintf(buf, sizeof buf, format, value);
    return buf;
}

}  // namespace

bool RunRandomCases(int count, const std::vector<RandomMethod>& methods, int width, int height,
                    int threads, const std::string& outDir, int listLimit,
                    std::vector<RandomRow>* out) {
    std::vector<RandomRow>& rows = *out;
    for (int seed = 1; seed <= count; ++seed) {
        const scene::Description scene = accuracy::RandomRationalCase(std::uint64_t(seed));
        const std::string name = accuracy::RandomCaseName(std::uint64_t(seed));
        if (!outDir.empty()) {
            image::TextOutput f((std::filesystem::path(outDir) / (name + ".nsc")).string());
            f << accuracy::RandomCaseScene(scene, name);
            if (!f.Commit().ok) return false;
        }
        const accuracy::SubdivisionReference reference(scene);
        const std::vector<accuracy::ReferenceRay> rays =
            accuracy::TraceCameraRays(reference, scene.camera, width, height, threads);
        const std::vector<signed char> shadows =
            accuracy::ReferenceShadows(scene, reference, rays, threads);
        for (const RandomMethod& m : methods) {
            render::Options o;
            o.width = width, o.height = height, o.threads = threads;
            o.cameraMethod = m.camera;
            o.secondaryMethod = m.secondary;
            const accuracy::Capture test = accuracy::RenderWithHits(scene, o);
            RandomRow row;
            row.caseName = name, row.method = m.name;
            row.shadows = accuracy::CompareShadowRays(scene, reference, rays, shadows, m.secondary);
            std::vector<accuracy::RayClass> classes;
            row.comparison = accuracy::CompareToReference(reference, rays, test.hits, {}, &classes);
            if (auto it = test.stats.counters.find("seedmap.nomap");
                it != test.stats.counters.end())
                row.noMapRays = long(it->second);
            std::fprintf(stderr, "  %-22s %-8s %.3f %%, shadow rays: %ld leaks, %ld false of %ld\n",
                         name.c_str(), m.name.c_str(), 100.0 * row.comparison.FailureRate(),
                         row.shadows.leaks, row.shadows.falseShadows, row.shadows.rays);
            int listed = 0;
            for (size_t i = 0; i < classes.size() && listed < listLimit; ++i) {
                const accuracy::RayClass k = classes[i];
                if (k == accuracy::RayClass::Agree || k == accuracy::RayClass::Neither) continue;
                const accuracy::ReferenceRay& ray = rays[i];
                std::printf(
                    "  %s %s pixel %zu,%zu: %s (reference: %zu roots, nearest t %.9g; "
                    "test object %d t %.9g)\n",
                    name.c_str(), m.name.c_str(), i % size_t(width), i / size_t(width),
                    accuracy::NameOf(k), ray.roots.size(),
                    ray.roots.empty() ? 0.0 : ray.roots.front().t, test.hits[i].objectIndex,
                    test.hits[i].t);
                ++listed;
            }
            rows.push_back(row);
        }
    }
    return true;
}

void PrintRandomTable(const std::vector<RandomRow>& rows, std::FILE* out) {
    std::fprintf(out,
                 "random rational cases against the subdivision reference (errors / diagonal)\n"
                 "%-22s %-8s %6s %6s %6s %6s %6s %6s %6s %10s %9s %9s %9s %9s %9s %6s %6s %6s\n",
                 "case", "method", "rays", "3roots", "ref", "holes", "farthr", "off", "false",
                 "rate", "t_max", "pt_p99", "uv_p99", "uv_max", "far_max", "shadow", "leaks",
                 "fshad");
    for (const RandomRow& r : rows) {
        const accuracy::ReferenceComparison& c = r.comparison;
        std::fprintf(out,
                     "%-22s %-8s %6ld %6ld %6ld %6ld %6ld %6ld %6ld %10.6f %9.2e %9.2e %9.2e "
                     "%9.2e %9.2e %6ld %6ld %6ld\n",
                     r.caseName.c_str(), r.method.c_str(), c.rays - c.unresolved, c.multiRoot,
                     c.referenceHits, c.holes, c.farther, c.off, c.falseHits, c.FailureRate(),
                     c.tErrorMax, c.pointErrorP99, c.uvErrorP99, c.uvErrorMax, c.fartherMax,
                     r.shadows.rays, r.shadows.leaks, r.shadows.falseShadows);
    }
}

std::string RandomMarkdown(const std::vector<RandomRow>& rows, int width, int height) {
    std::ostringstream f;
    f << "Random rational cases (`--random`), " << width << "x" << height
      << ", one camera ray per pixel centre, against the subdivision reference "
         "(renderer/accuracy/subdivision_reference.h). *farther*: a root of the ray farther "
         "than the nearest; *off*: a hit that is no root; errors are over agreeing rays, / the "
         "diagonal: |t − t_ref| (t max), hit-point distance (point p99), distance of the "
         "surface points at the method's and the reference's (u, v) (uv p99, uv max); far max: "
         "the largest t − t_ref of a farther root. Shadow rays: from each reference hit to the "
         "light, judged by the row's secondary method (seedmap's is clip); a leak is lit where "
         "the reference is occluded, a false shadow the reverse.\n\n"
         "| case | method | rays with ≥ 3 roots | reference hits | holes | farther | off | "
         "false | rate | t max | point p99 | uv p99 | uv max | far max | shadow rays | leaks | "
         "false "
         "shadows |\n"
         "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const RandomRow& r : rows) {
        const accuracy::ReferenceComparison& c = r.comparison;
        f << "| " << r.caseName << " | " << r.method << " | " << c.multiRoot << " | "
          << c.referenceHits << " | " << c.holes << " | " << c.farther << " | " << c.off << " | "
          << c.falseHits << " | " << Format("%.3f %%", 100.0 * c.FailureRate()) << " | "
          << Format("%.1e", c.tErrorMax) << " | " << Format("%.1e", c.pointErrorP99) << " | "
          << Format("%.1e", c.uvErrorP99) << " | " << Format("%.1e", c.uvErrorMax) << " | "
          << Format("%.1e", c.fartherMax) << " | " << r.shadows.rays << " | " << r.shadows.leaks
          << " | " << r.shadows.falseShadows << " |\n";
    }
    return f.str();
}

bool WriteRandomCsv(const std::string& path, const std::vector<RandomRow>& rows, int width,
                    int height) {
    image::TextOutput f(path);
    f << "case,method,width,height,rays,unresolved,multi_root,reference_hits,test_hits,agree,"
         "holes,farther,off,false_hits,rate,t_error_max,point_error_p99,point_error_max,"
         "uv_error_p99,uv_error_max,farther_max,off_max,shadow_rays,shadow_occluded,shadow_leaks,"
         "shadow_false,shadow_rate\n";
    for (const RandomRow& r : rows) {
        const accuracy::ReferenceComparison& c = r.comparison;
        f << r.caseName << ',' << r.method << ',' << width << ',' << height << ',' << c.rays << ','
          << c.unresolved << ',' << c.multiRoot << ',' << c.referenceHits << ',' << c.testHits
          << ',' << c.agree << ',' << c.holes << ',' << c.farther << ',' << c.off << ','
          << c.falseHits;
        for (double v : {c.FailureRate(), c.tErrorMax, c.pointErrorP99, c.pointErrorMax,
                         c.uvErrorP99, c.uvErrorMax, c.fartherMax, c.offMax})
            f << ',' << Format("%.9g", v);
        f << ',' << r.shadows.rays << ',' << r.shadows.occluded << ',' << r.shadows.leaks << ','
          << r.shadows.falseShadows << ',' << Format("%.9g", r.shadows.FailureRate()) << '\n';
    }
    return f.Commit().ok;
}

int CheckRandomRows(const std::vector<RandomRow>& rows,
                    const std::function<std::optional<double>(
                        const std::string& caseName, const std::string& method)>& allowed) {
    int failures = 0;
    for (const RandomRow& r : rows) {
        const accuracy::ReferenceComparison& c = r.comparison;
        const char* name = r.caseName.c_str();
        const char* method = r.method.c_str();
        if (c.unresolved > 0) {
            std::printf("FAIL %s %s: the reference left %ld rays unresolved\n", name, method,
                        c.unresolved);
            ++failures;
        }
        if (r.method == "seedmap" || r.method == "clip") {
            if (r.method == "seedmap" && r.noMapRays > 0) {
                std::printf(
                    "FAIL %s seedmap: no seed map was built; %ld camera rays went to clip\n", name,
                    r.noMapRays);
                ++failures;
            }
            if (r.shadows.leaks + r.shadows.falseShadows > 0) {
                std::printf(
                    "FAIL %s %s: %ld shadow leaks, %ld false shadows of %ld shadow rays "
                    "(must be 0)\n",
                    name, method, r.shadows.leaks, r.shadows.falseShadows, r.shadows.rays);
                ++failures;
            }
            if (c.holes + c.farther + c.off + c.falseHits > 0 ||
                c.pointErrorMax > kExactPointTolerance) {
                std::printf(
                    "FAIL %s %s: %ld holes, %ld farther roots, %ld off, %ld false hits (must be "
                    "0), point error %.2e of the diagonal (at most %.0e)\n",
                    name, method, c.holes, c.farther, c.off, c.falseHits, c.pointErrorMax,
                    kExactPointTolerance);
                ++failures;
            }
            continue;
        }
        if (r.method == "martin" && (c.off > 0 || c.falseHits > 0)) {
            std::printf(
                "FAIL %s martin: %ld hits that are no root of their ray, %ld false hits (Newton "
                "converges to a root or reports none: both must be 0)\n",
                name, c.off, c.falseHits);
            ++failures;
        }
        const std::optional<double> limit = allowed(r.caseName, r.method);
        if (!limit) {
            std::printf("FAIL %s %s: no recorded rate (add the row to the recorded file)\n", name,
                        method);
            ++failures;
        } else if (c.FailureRate() > *limit + 1e-9) {
            std::printf("FAIL %s %s: rate %.6f above the %.6f allowed\n", name, method,
                        c.FailureRate(), *limit);
            ++failures;
        }
        const std::string shadowCase = r.caseName + ":shadow";
        const std::optional<double> shadowLimit = allowed(shadowCase, r.method);
        if (!shadowLimit) {
            std::printf("FAIL %s %s: no recorded rate (add the row to the recorded file)\n",
                        shadowCase.c_str(), method);
            ++failures;
        } else if (r.shadows.FailureRate() > *shadowLimit + 1e-9) {
            std::printf("FAIL %s %s: rate %.6f above the %.6f allowed\n", shadowCase.c_str(),
                        method, r.shadows.FailureRate(), *shadowLimit);
            ++failures;
        }
    }
    return failures;
}

}  // namespace nsc::cli
