#include "core/run/checkpoint.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <boost/crc.hpp>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>

#include "core/api/error.hpp"
#include "core/output/result_files.hpp"

namespace strand {

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

constexpr char kMagic[8] = {'S', 'T', 'R', 'A', 'N', 'D', 'C', 'K'};
constexpr std::size_t kHeaderBytes = 8 + 4 + 8 + 4;

std::uint32_t crc32(const std::uint8_t* data, std::size_t size) {
  boost::crc_32_type crc;
  crc.process_bytes(data, size);
  return crc.checksum();
}

std::string system_error(const std::string& what) { return what + ": " + std::strerror(errno); }

// run.check_tangents' result, made once at t = 0: a restarted run reports it as the first did.
json encode(const TangentCheckReport& c) {
  return {{"t", double_bits(c.t)}, {"tolerance", double_bits(c.tolerance)}, {"tangents_checked", c.tangents_checked},
          {"worst_relative_error", double_bits(c.worst_relative_error)}, {"where", c.where}, {"matrix", c.matrix},
          {"row", c.row}, {"column", c.column}, {"row_dof", c.row_dof}, {"column_dof", c.column_dof},
          {"analytic", double_bits(c.analytic)}, {"finite_difference", double_bits(c.finite_difference)}};
}

TangentCheckReport decode_tangent_check(const json& j) {
  TangentCheckReport c;
  c.t = double_from_bits(j.at("t"));
  c.tolerance = double_from_bits(j.at("tolerance"));
  c.tangents_checked = j.at("tangents_checked").get<int>();
  c.worst_relative_error = double_from_bits(j.at("worst_relative_error"));
  c.where = j.at("where").get<std::string>();
  c.matrix = j.at("matrix").get<std::string>();
  c.row = j.at("row").get<int>();
  c.column = j.at("column").get<int>();
  c.row_dof = j.at("row_dof").get<std::string>();
  c.column_dof = j.at("column_dof").get<std::string>();
  c.analytic = double_from_bits(j.at("analytic"));
  c.finite_difference = double_from_bits(j.at("finite_difference"));
  return c;
}

json encode(const LoopState& s) {
  const RunReport& r = s.report;
  json cuts = json::array();
  for (const StepCut& c : r.cuts)
    cuts.push_back({{"t", double_bits(c.t)}, {"dt_failed", double_bits(c.dt_failed)},
                    {"dt_next", double_bits(c.dt_next)}, {"reason", c.reason}});
  json controllers = json::array();
  for (const auto& c : s.controllers) controllers.push_back(double_bits(c));
  json report = {{"steps", r.steps},
                 {"newton_iterations", r.newton_iterations},
                 {"line_search_cuts", r.line_search_cuts},
                 {"max_iterations_in_a_step", r.max_iterations_in_a_step},
                 {"cuts", cuts},
                 {"error_rejections", r.error_rejections},
                 {"last_residuals", double_bits(r.last_residuals)}};
  if (r.tangent_check) report["tangent_check"] = encode(*r.tangent_check);
  return {
      {"state", {{"t", double_bits(s.state.t)},
                 {"d", double_bits(std::span<const double>(s.state.d.data(), s.state.d.size()))},
                 {"v", double_bits(std::span<const double>(s.state.v.data(), s.state.v.size()))},
                 {"a", double_bits(std::span<const double>(s.state.a.data(), s.state.a.size()))}}},
      {"dt", double_bits(s.dt)},
      {"good_since_cut", s.good_since_cut},
      {"since_record", s.since_record},
      {"recorded_last", s.recorded_last},
      {"report", report},
      {"checks", double_bits(s.checks)},
      {"integrator", double_bits(s.integrator)},
      {"controllers", controllers},
      {"solver", double_bits(s.solver)},
  };
}

Vector vector_from_bits(const json& j) {
  const std::vector<double> v = doubles_from_bits(j);
  return Eigen::Map<const Vector>(v.data(), static_cast<Eigen::Index>(v.size()));
}

LoopState decode(const json& j) {
  LoopState s;
  const json& state = j.at("state");
  s.state.t = double_from_bits(state.at("t"));
  s.state.d = vector_from_bits(state.at("d"));
  s.state.v = vector_from_bits(state.at("v"));
  s.state.a = vector_from_bits(state.at("a"));
  s.dt = double_from_bits(j.at("dt"));
  s.good_since_cut = j.at("good_since_cut").get<int>();
  s.since_record = j.at("since_record").get<int>();
  s.recorded_last = j.at("recorded_last").get<bool>();
  const json& r = j.at("report");
  s.report.steps = r.at("steps").get<int>();
  s.report.newton_iterations = r.at("newton_iterations").get<int>();
  s.report.line_search_cuts = r.at("line_search_cuts").get<int>();
  s.report.max_iterations_in_a_step = r.at("max_iterations_in_a_step").get<int>();
  for (const json& c : r.at("cuts"))
    s.report.cuts.push_back({double_from_bits(c.at("t")), double_from_bits(c.at("dt_failed")),
                             double_from_bits(c.at("dt_next")), c.at("reason").get<std::string>()});
  s.report.error_rejections = r.value("error_rejections", 0);  // absent in files of earlier strands
  if (r.contains("tangent_check")) s.report.tangent_check = decode_tangent_check(r.at("tangent_check"));
  s.report.last_residuals = doubles_from_bits(r.at("last_residuals"));
  s.checks = doubles_from_bits(j.at("checks"));
  s.integrator = doubles_from_bits(j.at("integrator"));
  for (const json& c : j.at("controllers")) s.controllers.push_back(doubles_from_bits(c));
  s.solver = doubles_from_bits(j.at("solver"));
  return s;
}

// Writes all of data to a new file and fsyncs it.
void write_durably(const fs::path& file, const std::vector<std::uint8_t>& data) {
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw Error(system_error(file.string() + ": cannot open for writing"));
  std::size_t done = 0;
  while (done < data.size()) {
    const ssize_t n = ::write(fd, data.data() + done, data.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string message = system_error(file.string() + ": write failed");
      ::close(fd);
      throw Error(message);
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) {
    const std::string message = system_error(file.string() + ": fsync failed");
    ::close(fd);
    throw Error(message);
  }
  if (::close(fd) != 0) throw Error(system_error(file.string() + ": close failed"));
}

}  // namespace


std::uint64_t scenario_fingerprint(const Scenario& scenario) {
  json what = {{"scenario", yaml_to_json(scenario.doc.root())}, {"format", kCheckpointFormatVersion}};
  json plugins = json::array();
  for (const TypeUse& u : scenario.types_used) plugins.push_back({u.kind, u.type, u.plugin, u.version});
  what["plugins"] = plugins;
  const std::string text = what.dump();
  boost::crc_optimal<64, 0x42F0E1EBA9EA3693ULL, ~0ULL, ~0ULL, true, true> crc;  // CRC-64/XZ
  crc.process_bytes(text.data(), text.size());
  return crc.checksum();
}

void sync_path(const fs::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw Error(system_error(path.string() + ": cannot open to sync"));
  const int rc = ::fsync(fd);
  const std::string message = rc != 0 ? system_error(path.string() + ": fsync failed") : "";
  ::close(fd);
  if (rc != 0) throw Error(message);
}

void write_checkpoint(const fs::path& file, const Checkpoint& checkpoint) {
  const json payload = {{"fingerprint", checkpoint.fingerprint},
                        {"loop", encode(checkpoint.loop)},
                        {"output", {{"probe_bytes", checkpoint.output.probe_bytes},
                                    {"probe_crc", checkpoint.output.probe_crc},
                                    {"frames", checkpoint.output.frames}}}};
  const std::vector<std::uint8_t> body = json::to_cbor(payload);
  std::vector<std::uint8_t> data(kMagic, kMagic + 8);
  put_le(data, kCheckpointFormatVersion, 4);
  put_le(data, body.size(), 8);
  put_le(data, crc32(body.data(), body.size()), 4);
  data.insert(data.end(), body.begin(), body.end());

  const fs::path tmp = file.string() + ".tmp";
  write_durably(tmp, data);
  std::error_code ec;
  fs::rename(tmp, file, ec);
  if (ec) throw Error(file.string() + ": cannot replace: " + ec.message());
  sync_path(file.parent_path().empty() ? fs::path(".") : file.parent_path());
}

Checkpoint read_checkpoint(const fs::path& file) {
  const std::string where = file.string() + ": ";
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(system_error(where + "cannot open the checkpoint"));
  const std::vector<std::uint8_t> data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw Error(system_error(where + "cannot read the checkpoint"));
  if (data.size() < kHeaderBytes || std::memcmp(data.data(), kMagic, 8) != 0)
    throw Error(where + "not a strand checkpoint (it does not start with the " + std::to_string(kHeaderBytes) +
                "-byte STRANDCK header)");
  const auto version = static_cast<std::uint32_t>(get_le(data.data() + 8, 4));
  if (version != kCheckpointFormatVersion)
    throw Error(where + "checkpoint format version " + std::to_string(version) + ", this strand reads version " +
                std::to_string(kCheckpointFormatVersion));
  const std::uint64_t length = get_le(data.data() + 12, 8);
  const std::size_t held = data.size() - kHeaderBytes;
  if (length != held)
    throw Error(where + "truncated or damaged checkpoint: its header gives " + std::to_string(length) +
                " bytes of data, the file holds " + std::to_string(held));
  const auto crc = static_cast<std::uint32_t>(get_le(data.data() + 20, 4));
  if (crc32(data.data() + kHeaderBytes, held) != crc)
    throw Error(where + "corrupt checkpoint: the CRC-32 of its data does not match the one in its header");
  try {
    const json payload = json::from_cbor(data.begin() + kHeaderBytes, data.end());
    Checkpoint c;
    c.fingerprint = payload.at("fingerprint").get<std::uint64_t>();
    c.loop = decode(payload.at("loop"));
    const json& output = payload.at("output");
    c.output.probe_bytes = output.at("probe_bytes").get<std::uint64_t>();
    c.output.probe_crc = output.at("probe_crc").get<std::uint32_t>();
    c.output.frames = output.at("frames");
    return c;
  } catch (const json::exception& e) {
    throw Error(where + "corrupt checkpoint (bad data: " + e.what() + ")");
  } catch (const Error& e) {
    throw Error(where + "corrupt checkpoint (" + e.what() + ")");
  }
}

}  // namespace strand
