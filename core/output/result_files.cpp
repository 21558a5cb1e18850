#include "core/output/result_files.hpp"

#include <charconv>
#include <cstdio>

#include "core/api/error.hpp"

namespace strand {

ProbeCsvWriter::ProbeCsvWriter(const std::filesystem::path& file, const std::vector<std::string>& names,
                               int flush_every)
    : file_(file), out_(file, std::ios::binary), flush_every_(flush_every) {
  if (!out_) throw Error(file.string() + ": cannot open for writing");
  std::string header = "t";
  for (const auto& n : names) header += "," + n;
  put(header + "\n");
  flush();
}

ProbeCsvWriter::ProbeCsvWriter(const std::filesystem::path& file, const Position& position, int flush_every)
    : file_(file), flush_every_(flush_every) {
  const std::string where = file.string() + ": ";
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(where + "cannot open the probes of the run to continue (restart into the output folder "
                               "of the run that wrote the checkpoint)");
  std::string kept(position.bytes, '\0');
  in.read(kept.data(), static_cast<std::streamsize>(kept.size()));
  if (static_cast<std::uint64_t>(in.gcount()) != position.bytes)
    throw Error(where + "holds " + std::to_string(in.gcount()) + " bytes, fewer than the " +
                std::to_string(position.bytes) + " the checkpoint was written after");
  crc_.process_bytes(kept.data(), kept.size());
  if (crc_.checksum() != position.crc)
    throw Error(where + "its first " + std::to_string(position.bytes) +
                " bytes differ from those of the run that wrote the checkpoint");
  in.close();
  std::error_code ec;
  std::filesystem::resize_file(file, position.bytes, ec);
  if (ec) throw Error(where + "cannot cut back to the checkpoint: " + ec.message());
  bytes_ = position.bytes;
  out_.open(file, std::ios::binary | std::ios::app);
  if (!out_) throw Error(where + "cannot open for appending");
}

void ProbeCsvWriter::put(const std::string& text) {
  out_.write(text.data(), static_cast<std::streamsize>(text.size()));
  crc_.process_bytes(text.data(), text.size());
  bytes_ += text.size();
}

void ProbeCsvWriter::write(const std::vector<double>& row) {
  std::string line;
  char buffer[32];
  for (std::size_t i = 0; i < row.size(); ++i) {
    // Shortest representation that reads back to the same double.
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, row[i]);
    if (i) line += ',';
    line.append(buffer, result.ptr);
  }
  line += '\n';
  put(line);
  if (++pending_ >= flush_every_) flush();
}

ProbeCsvWriter::Position ProbeCsvWriter::position() {
  flush();
  return {bytes_, crc_.checksum()};
}

void ProbeCsvWriter::flush() {
  out_.flush();
  pending_ = 0;
  if (!out_) throw Error(file_.string() + ": write failed (disk full?)");
}

nlohmann::json yaml_to_json(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map: {
      nlohmann::json j = nlohmann::json::object();
      for (const auto& kv : node) j[kv.first.as<std::string>()] = yaml_to_json(kv.second);
      return j;
    }
    case YAML::NodeType::Sequence: {
      nlohmann::json j = nlohmann::json::array();
      for (const auto& item : node) j.push_back(yaml_to_json(item));
      return j;
    }
    case YAML::NodeType::Scalar: {
      const std::string& s = node.Scalar();
      if (node.Tag() != "!") {  // unquoted: type it
        long i = 0;
        const auto ri = std::from_chars(s.data(), s.data() + s.size(), i);
        if (ri.ec == std::errc() && ri.ptr == s.data() + s.size()) return i;
        double d = 0;
        if (YAML::convert<double>::decode(node, d) && s.find_first_of("0123456789") != std::string::npos) return d;
        bool b = false;
        if (YAML::convert<bool>::decode(node, b)) return b;
      }
      return s;
    }
    default:
      return nullptr;
  }
}

void write_file_atomically(const std::filesystem::path& file, const std::string& text) {
  const std::filesystem::path tmp = file.string() + ".tmp";
  {
    std::ofstream out(tmp);
    if (!out) throw Error(tmp.string() + ": cannot open for writing");
    out << text;
    out.flush();
    if (!out) throw Error(tmp.string() + ": write failed (disk full?)");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, file, ec);
  if (ec) throw Error(file.string() + ": cannot replace: " + ec.message());
}

}  // namespace strand
