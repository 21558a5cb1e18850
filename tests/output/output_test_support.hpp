#pragma once
// Helpers of the output tests: fresh folders, running a scenario text, reading CSV and
// numbers exactly.
#include <charconv>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

#include "core/run/run_job.hpp"
#include "test_support.hpp"

namespace strand::test {

inline std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("strand_output_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline void write_text(const std::filesystem::path& file, const std::string& text) {
  std::ofstream out(file);
  out << text;
}

/// Every number in a whitespace-separated text, read exactly.
inline std::vector<double> numbers_in(const std::string& text) {
  std::vector<double> values;
  std::istringstream in(text);
  for (std::string token; in >> token;) {
    double v = 0.0;
    std::from_chars(token.data(), token.data() + token.size(), v);
    values.push_back(v);
  }
  return values;
}

/// probes.csv as columns by name.
inline std::map<std::string, std::vector<double>> read_probes(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream header(line);
  for (std::string n; std::getline(header, n, ',');) names.push_back(n);
  std::map<std::string, std::vector<double>> columns;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::size_t k = 0;
    for (std::string cell; std::getline(row, cell, ','); ++k) {
      double v = 0.0;
      std::from_chars(cell.data(), cell.data() + cell.size(), v);
      columns[names.at(k)].push_back(v);
    }
  }
  return columns;
}

/// Builds the scenario text and runs it into dir.
inline RunReport run_text(const std::string& yaml, const std::filesystem::path& dir) {
  Scenario scenario = scenario_from_text(yaml);
  RunJobOptions options;
  options.force = true;
  return run_job(scenario, dir, options);
}

}  // namespace strand::test
