#pragma once
// Checkpoints: the complete state of a run, to resume it to the same bits.
//
// File layout (little-endian, this machine's doubles):
//   header   magic "GFEMCKPT", format version (u32), byte-order mark (u32),
//            gfem version (16 chars), CRC-32 of the scenario file (u64),
//            payload size (u64), CRC-32 of the payload (u32, zlib)
//   payload  step counter, per node x / v / omega, the length of each output
//            file at the checkpoint, the sphere and plane pair lists (key,
//            ids, tangential history) and the touching sphere-facet
//            contacts (the same, with the feature and point they lie on),
//            and the resultants of every shell element.
// The Verlet lists themselves are not needed: the list is rebuilt on the
// first step after a restart and the history is carried by pair key, which
// gives the same forces (only touching pairs add, in key order).
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "tasks/simulation.hpp"

namespace gfem {

// 2: adds the sphere-facet contacts and the shell elements' state.
inline constexpr std::uint32_t kCheckpointFormatVersion = 2;

// A checkpoint that cannot be used: not one, another format or scenario,
// truncated, or corrupted. The message says which.
class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Checkpoint {
  std::uint64_t steps = 0;
  std::vector<Vec3> position, velocity, angular_velocity;
  std::vector<std::uint64_t> output_bytes;  // series.csv, then each probe file
  PairList sphere_pairs, plane_pairs;       // keys, ids and history only
  FacetContactList facet_contacts;          // keys, ids, history, feature and point
  std::vector<ShellState> shell_state;      // resultants of every shell element
};

// Writes atomically: a temporary file beside `path`, flushed and fsync'ed,
// then renamed over it; the previous checkpoint stays valid until then.
// Throws std::runtime_error if the file system refuses.
void write_checkpoint(const std::filesystem::path& path, const Simulation& sim, std::uint64_t scenario_crc,
                      const std::vector<std::uint64_t>& output_bytes);

// Reads and checks a checkpoint for the given scenario and model.
Checkpoint read_checkpoint(const std::filesystem::path& path, std::uint64_t scenario_crc, const Model& model);

// Puts the checkpoint's state into a simulation built from the same scenario.
void restore(Simulation& sim, const Checkpoint& checkpoint);

// CRC-32 (zlib) of a byte string.
std::uint64_t crc32_of(std::string_view bytes);

}  // namespace gfem
