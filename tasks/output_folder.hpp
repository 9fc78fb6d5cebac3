#pragma once
// What a run does to its output folder before writing into it (issue 17),
// with the folder's lock held (tasks/output_lock.hpp): a fresh run removes an
// earlier run's files that gfem's manifest lists (tasks/output_manifest.hpp)
// and nothing else; a resumed run goes on only in the folder of the run its
// checkpoint belongs to.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "tasks/output_manifest.hpp"

namespace gfem {

struct FolderPlan {
  std::filesystem::path dir;
  std::vector<std::string> files;      // every file (relative to dir) the run may write
  std::vector<std::string> row_files;  // the CSV files a checkpoint's offsets describe: series.csv, then the probes
};

// A fresh run: removes what the old manifest lists (see
// remove_listed_outputs), prints on stderr what it removed and what it left,
// and writes a manifest for a new run id listing plan.files. Returns it.
OutputManifest prepare_fresh_output_folder(const FolderPlan& plan);

// A resumed run of `run_id`, whose checkpoint has row_files at the lengths
// output_bytes, at simulated time `time_s`. Throws CheckpointError (bad
// input) if the folder's CSV files belong to another run, or cannot be shown
// to belong to this one; warns on stderr for each CSV file that is missing
// or shorter than at the checkpoint (a new series starts there). Then lists
// plan.files in the manifest too. Removes nothing.
OutputManifest prepare_resumed_output_folder(const FolderPlan& plan, std::uint64_t run_id,
                                             const std::vector<std::uint64_t>& output_bytes, double time_s);

}  // namespace gfem
