#pragma once
// Restart files: `strand run --checkpoint-every N` writes them, `strand run --restart FILE`
// continues from one exactly as the run would have gone on (docs/architecture.md, "State
// and checkpoints").
//
// A file is a 24-byte header — "STRANDCK", the format version (uint32), the payload's length
// (uint64) and its CRC-32 (uint32), little-endian — then the payload: a CBOR map (nlohmann
// json) of the run's fingerprint, the loop's state (core/run/run_driver.hpp) and how far the
// outputs got. Every double is stored as its 8 raw IEEE-754 bytes (a CBOR byte string), never
// as decimal text.
#include <cstdint>
#include <filesystem>
#include <span>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/output/double_bits.hpp"
#include "core/run/run_driver.hpp"
#include "core/scenario/scenario.hpp"

namespace strand {

inline constexpr std::uint32_t kCheckpointFormatVersion = 1;

/// How far the output files had got at the checkpoint.
struct OutputPosition {
  std::uint64_t probe_bytes = 0;  ///< length of probes.csv, header included
  std::uint32_t probe_crc = 0;    ///< CRC-32 of those bytes
  nlohmann::json frames = nlohmann::json::array();  ///< FrameWriter::save_state() of each writer
};

struct Checkpoint {
  std::uint64_t fingerprint = 0;  ///< scenario_fingerprint() of the run that wrote it
  LoopState loop;
  OutputPosition output;
};

/// What must agree between the run that wrote a checkpoint and the run continuing it: a
/// CRC-64 of the scenario document after --set overrides (as run.json's "scenario") and of
/// the plugin types and versions it uses.
std::uint64_t scenario_fingerprint(const Scenario& scenario);

/// Writes the file atomically and durably: a temporary file in the same folder, fsync,
/// rename over `file`, fsync of the folder. Throws strand::Error on failure.
void write_checkpoint(const std::filesystem::path& file, const Checkpoint& checkpoint);
/// Reads a file written by write_checkpoint. A missing, truncated, corrupt or foreign file
/// throws strand::Error naming the file and what is wrong with it.
Checkpoint read_checkpoint(const std::filesystem::path& file);

/// fsync of a file or folder by path; throws strand::Error on failure.
void sync_path(const std::filesystem::path& path);

}  // namespace strand
