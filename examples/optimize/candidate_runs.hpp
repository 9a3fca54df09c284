#pragma once
// Runs one candidate (its walk and skill files) through the study's eval
// family on a list of seeds and every study engine, locally (worker
// processes) or as Slurm array jobs, and returns every trial record. The
// records do not depend on where they ran, nor on the number of workers.

#include <string>
#include <vector>

#include "study.hpp"
#include "trial_record.hpp"
#include "soccerbiped/world/backend_registry.hpp"

namespace soccerbiped::optimize {

struct Launcher {
  bool slurm = false;
  int jobs = 1;                        ///< local: worker processes
  int slurm_tasks = 0;                 ///< 0: one per trial, at most 64
  int slurm_cpus = 1;
  std::vector<std::string> sbatch_args;
  std::string eval_program;            ///< slurm: the soccerbiped-eval the tasks run
};

/// The runs take `step` (the study's search step, or its held-out one).
/// `files_dir` receives the candidate's files (walk.json, skill.json) when
/// they are needed on disk (Slurm), and the Slurm work directories.
std::vector<eval::TrialRecord> run_candidate(const Study& study, const CandidateFiles& files,
                                             const std::vector<std::uint64_t>& seeds, int trials,
                                             const StepSettings& step, const Launcher& launcher,
                                             const BackendRegistry& backends, const std::string& files_dir);

/// soccerbiped-eval beside this program's executable (where both are built
/// and installed); throws DataError when it is not there.
std::string sibling_eval_program();

}  // namespace soccerbiped::optimize
