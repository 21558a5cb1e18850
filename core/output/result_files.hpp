#pragma once
// Result files: probes.csv written as the run goes, run.json written atomically.
#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include <boost/crc.hpp>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace strand {

/// probes.csv: header `t,name1,name2,...`, one row per record, full double precision.
class ProbeCsvWriter {
 public:
  ProbeCsvWriter(const std::filesystem::path& file, const std::vector<std::string>& names, int flush_every);
  /// Where a file written so far stands: its length and the CRC-32 of its bytes.
  struct Position {
    std::uint64_t bytes = 0;
    std::uint32_t crc = 0;
  };
  /// Continues a file after a restart: keeps its first position.bytes bytes, which must be
  /// there with that CRC-32, and drops the rest. Throws strand::Error naming the file.
  ProbeCsvWriter(const std::filesystem::path& file, const Position& position, int flush_every);
  void write(const std::vector<double>& row);
  void flush();
  /// Everything written so far (flushed to the file first).
  Position position();

 private:
  void put(const std::string& text);
  std::filesystem::path file_;
  std::ofstream out_;
  int flush_every_;
  int pending_ = 0;
  std::uint64_t bytes_ = 0;
  boost::crc_32_type crc_;
};

/// A YAML tree as JSON: numbers and booleans typed, everything else strings.
nlohmann::json yaml_to_json(const YAML::Node& node);

/// Writes text to file via a temporary file and a rename, so a reader never sees half a file.
void write_file_atomically(const std::filesystem::path& file, const std::string& text);

}  // namespace strand
