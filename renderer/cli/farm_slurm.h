// nsc farm --engine slurm: the job array and the merge job submitted with sbatch, and --wait.
#pragma once

#include <string>
#include <vector>

#include "renderer/cli/farm_job.h"

namespace nsc::cli::farmjob {

/// Submits `tasks` as one array (task.sh) and the merge (merge.sh, afterok on the array), each
/// with `sbatchArgs`; with `wait`, follows them to the end. Returns the exit code.
int SubmitSlurm(const std::string& work, const FarmJob& job, const std::vector<int>& tasks,
                const std::string& sbatchArgs, bool wait);

}  // namespace nsc::cli::farmjob
