#include "tasks/output_folder.hpp"

#include <fmt/format.h>

#include <cstdio>

#include "tasks/checkpoint.hpp"

namespace gfem {

namespace fs = std::filesystem;

namespace {

// A few names in full, more as a count: the message stays one line.
std::string listing(const std::vector<std::string>& files) {
  constexpr std::size_t kShown = 5;
  std::string text;
  for (std::size_t k = 0; k < files.size() && k < kShown; ++k) text += (k ? ", " : "") + files[k];
  if (files.size() > kShown) text += fmt::format(" and {} more", files.size() - kShown);
  return text;
}

}  // namespace

OutputManifest prepare_fresh_output_folder(const FolderPlan& plan) {
  const std::optional<OutputManifest> old = read_output_manifest(plan.dir);
  const OutputRemoval removal = remove_listed_outputs(plan.dir, old);
  if (!removal.removed.empty())
    fmt::print(stderr, "{}: removed {} file{} of the earlier run {:016x}: {}\n", plan.dir.string(),
               removal.removed.size(), removal.removed.size() == 1 ? "" : "s", old->run_id, listing(removal.removed));
  if (!removal.unlisted.empty())
    fmt::print(stderr, "{}: warning: kept {} file{} named like gfem output that {} does not list (not written by "
                       "gfem, or by a gfem before manifests): {}; a file of the same name this run writes replaces it\n",
               plan.dir.string(), removal.unlisted.size(), removal.unlisted.size() == 1 ? "" : "s",
               kOutputManifestName, listing(removal.unlisted));
  OutputManifest manifest;
  manifest.run_id = new_run_id();
  manifest.add(plan.files);
  write_output_manifest(plan.dir, manifest);
  return manifest;
}

OutputManifest prepare_resumed_output_folder(const FolderPlan& plan, std::uint64_t run_id,
                                             const std::vector<std::uint64_t>& output_bytes, double time_s) {
  std::optional<OutputManifest> manifest = read_output_manifest(plan.dir);
  const fs::path manifest_file = plan.dir / kOutputManifestName;
  constexpr const char* kWhatToDo = "restart into the folder the checkpoint was written in, or into an empty one";
  if (manifest && manifest->run_id != run_id)
    throw CheckpointError(fmt::format("{}: the outputs in {} belong to run {:016x}, the checkpoint to run {:016x}; "
                                      "resuming would cut another run's files at the checkpoint's offsets and append "
                                      "to them ({})",
                                      manifest_file.string(), plan.dir.string(), manifest->run_id, run_id, kWhatToDo));
  for (std::size_t k = 0; k < plan.row_files.size(); ++k) {
    const fs::path file = plan.dir / plan.row_files[k];
    std::error_code ec;
    const auto size = fs::file_size(file, ec);
    const bool present = !ec && size > 0;
    if (present && !manifest)
      throw CheckpointError(fmt::format("{}: no {} says which run wrote it, so it may be another run's; resuming "
                                        "would cut it at the checkpoint's offsets and append to it ({})",
                                        file.string(), manifest_file.string(), kWhatToDo));
    const std::uint64_t needed = k < output_bytes.size() ? output_bytes[k] : 0;
    if (!present)
      fmt::print(stderr, "{}: warning: missing; a new series starts at the checkpoint's t = {} s\n", file.string(),
                 time_s);
    else if (size < needed)
      fmt::print(stderr, "{}: warning: shorter than at the checkpoint ({} of {} bytes); a new series starts at the "
                         "checkpoint's t = {} s\n",
                 file.string(), size, needed, time_s);
  }
  if (!manifest) manifest = OutputManifest{run_id, {}};
  manifest->add(plan.files);
  write_output_manifest(plan.dir, *manifest);
  return *manifest;
}

}  // namespace gfem
