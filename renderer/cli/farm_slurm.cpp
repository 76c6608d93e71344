#include "renderer/cli/farm_slurm.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <thread>

#include "renderer/cli/exit_codes.h"
#include "renderer/farm/json.h"

namespace nsc::cli::farmjob {
namespace {

namespace fs = std::filesystem;
using farm::Json;

// Slurm's client commands must be on the PATH for --engine slurm.
bool HaveSbatch() {
    int status = 0;
    Capture("command -v sbatch >/dev/null 2>&1", &status);
    return status == 0;
}

struct Submission {
    std::vector<int> tasks;  ///< array indices submitted
    std::string arrayJob, mergeJob;
};

// The job's state from scontrol (squeue forgets it when it ends; sacct needs slurmdbd).
std::string JobState(const std::string& id) {
    int status = 0;
    const std::string out = Capture("scontrol show job " + id + " 2>/dev/null", &status);
    const size_t at = out.find("JobState=");
    if (status != 0 || at == std::string::npos) return "";
    return out.substr(at + 9, out.find_first_of(" \n", at) - at - 9);
}

int WaitForSlurm(const std::string& work, const FarmJob& job, const Submission& s) {
    constexpr int kSqueueRetries = 120;  // a minute of half-second polls
    int squeueFailures = 0;
    std::string last;
    for (;;) {
        int status = 0;
        const std::string ids = s.arrayJob.empty() ? s.mergeJob : s.arrayJob + "," + s.mergeJob;
        std::string queue = Capture("squeue -h -r -j " + ids + " -o '%i %t' 2>&1", &status);
        // Jobs purged from the controller's memory are unknown ids: no longer queued. Any other
        // failure (the controller restarting) is waited out for a while.
        if (status != 0 && queue.find("Invalid job id") != std::string::npos) {
            queue.clear();
        } else if (status != 0) {
            if (++squeueFailures > kSqueueRetries) {
                std::fprintf(stderr, "nsc: error: squeue keeps failing: %s\n",
                             Trimmed(queue).c_str());
                return kExitIo;
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(500));
            continue;
        }
        squeueFailures = 0;
        int running = 0, pending = 0;
        bool mergeQueued = false, arrayQueued = false;
        std::istringstream lines(queue);
        for (std::string id, state; lines >> id >> state;) {
            const bool isMerge = id == s.mergeJob;
            (isMerge ? mergeQueued : arrayQueued) = true;
            if (!isMerge) (state == "R" ? running : pending) += 1;
        }
        const std::string line =
            std::to_string(PartsDone(work, job)) + "/" + std::to_string(job.units.size()) +
            " parts, " + std::to_string(running) + " tasks running, " + std::to_string(pending) +
            " pending" + (mergeQueued && !arrayQueued ? ", merging" : "");
        if (line != last) std::fprintf(stderr, "nsc: farm: %s\n", line.c_str());
        last = line;
        if (!arrayQueued && !MissingTasks(work, job).empty()) {
            // afterok can no longer hold: the merge job would wait forever.
            int ignored = 0;
            Capture("scancel " + s.mergeJob + " 2>/dev/null", &ignored);
            return ReportFailures(work, job, s.tasks);
        }
        if (!arrayQueued && !mergeQueued) {
            const std::string state = JobState(s.mergeJob);
            if (state != "COMPLETED") {
                std::fprintf(stderr,
                             "nsc: error: the merge job %s ended %s (see %s/logs/merge.log)\n",
                             s.mergeJob.c_str(),
                             state.empty() ? "in an unknown state" : state.c_str(), work.c_str());
                return kExitTestFailed;
            }
            std::fprintf(stderr, "nsc: farm: done: %s\n", job.output.c_str());
            return kExitOk;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(500));
    }
}

}  // namespace

int SubmitSlurm(const std::string& work, const FarmJob& job, const std::vector<int>& tasks,
                const std::string& sbatchArgs, bool wait) {
    if (!HaveSbatch()) {
        std::fprintf(stderr,
                     "nsc: error: --engine slurm needs Slurm's sbatch, squeue and scontrol "
                     "on the PATH (or use --engine local)\n");
        return kExitIo;
    }
    Submission s;
    s.tasks = tasks;
    int status = 0;
    const std::string name = "nsc-" + fs::path(job.output).stem().string();
    if (!tasks.empty()) {
        const std::string command = "sbatch --parsable --job-name=" + Quote(name) +
                                    " --array=" + TaskList(tasks) +
                                    " --output=" + Quote(work + "/logs/task-%a.log") + " " +
                                    sbatchArgs + " " + Quote(work + "/task.sh");
        s.arrayJob = Trimmed(Capture(command, &status));
        s.arrayJob = s.arrayJob.substr(0, s.arrayJob.find(';'));  // "id;cluster"
        if (status != 0 || s.arrayJob.empty()) {
            std::fprintf(stderr, "nsc: error: sbatch failed: %s\n", command.c_str());
            return kExitIo;
        }
    }
    const std::string dependency = s.arrayJob.empty() ? "" : " --dependency=afterok:" + s.arrayJob;
    const std::string mergeCommand = "sbatch --parsable --job-name=" + Quote(name + "-merge") +
                                     dependency + " --output=" + Quote(work + "/logs/merge.log") +
                                     " " + sbatchArgs + " " + Quote(work + "/merge.sh");
    s.mergeJob = Trimmed(Capture(mergeCommand, &status));
    s.mergeJob = s.mergeJob.substr(0, s.mergeJob.find(';'));
    if (status != 0 || s.mergeJob.empty()) {
        std::fprintf(stderr, "nsc: error: sbatch failed: %s\n", mergeCommand.c_str());
        return kExitIo;
    }
    Json record = Json::Object();
    record.Set("array_job", Json::String(s.arrayJob)).Set("merge_job", Json::String(s.mergeJob));
    record.Set("tasks", Json::String(TaskList(tasks)));
    WriteText(work + "/submitted.json", record.Dump() + "\n");
    std::fprintf(stderr, "nsc: farm: submitted %zu tasks as job %s, the merge as job %s\n",
                 tasks.size(), s.arrayJob.empty() ? "-" : s.arrayJob.c_str(), s.mergeJob.c_str());
    return wait ? WaitForSlurm(work, job, s) : kExitOk;
}

}  // namespace nsc::cli::farmjob
