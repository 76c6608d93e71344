// The record of a farm job (job.json) and what the engines share: the frame-tiles, their parts,
// which tasks still have work, running Slurm's commands.
//
// Design note. A frame-tile is done when its part image and sidecar exist (both are written
// atomically, the sidecar last), so a task that died leaves nothing that counts as done.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "renderer/cli/commands.h"
#include "renderer/farm/json.h"
#include "renderer/image/image_data.h"

namespace nsc::cli::farmjob {

struct Unit {
    int frame = 1, tile = 1;
};

// What job.json records.
struct FarmJob {
    std::string scene, output, aov, cwd, nsc;
    Words render;  ///< nsc render's words for every part (absolute paths), without -o/--tile
    bool animated = false, numbered = false;
    int firstFrame = 1, lastFrame = 1, finalFrame = 1;
    int tiles = 1, chunk = 1;
    std::vector<Unit> units;
    int Tasks() const { return (static_cast<int>(units.size()) + chunk - 1) / chunk; }
};

std::string Absolute(const std::string& path);
/// `s` in single quotes for bash.
std::string Quote(const std::string& s);
/// OUT_STEM.farm beside the output.
std::string WorkFolderOf(const std::string& output);
/// The part image of a frame-tile (what nsc render names it: numbered in an animation).
std::string PartImage(const std::string& work, const FarmJob& job, const Unit& u, bool aov);
/// The file of `frame` for an output path (numbered in an animation, as nsc render does).
std::string FrameOutput(const FarmJob& job, const std::string& path, int frame);
bool UnitDone(const std::string& work, const FarmJob& job, const Unit& u);
farm::Json ToJson(const FarmJob& job);
std::optional<FarmJob> ReadJob(const std::string& work, std::string* error);
image::IoStatus WriteText(const std::string& path, const std::string& text);
/// Runs a command line through the shell; its standard output, and *status the exit status.
std::string Capture(const std::string& command, int* status);
std::string Trimmed(std::string s);
/// "1,3,4": an sbatch --array list.
std::string TaskList(const std::vector<int>& tasks);
/// The tasks (1-based) with a frame-tile not done.
std::vector<int> MissingTasks(const std::string& work, const FarmJob& job);
int PartsDone(const std::string& work, const FarmJob& job);
std::string LogOf(const std::string& work, int task);
/// Names the tasks of `ran` whose parts are missing, with their logs; returns exit code 1.
int ReportFailures(const std::string& work, const FarmJob& job, const std::vector<int>& ran);

}  // namespace nsc::cli::farmjob
