#include "core/output/vtk_output.hpp"

#include <cctype>
#include <charconv>
#include <cstdio>
#include <fstream>
#include <map>
#include <optional>

#include "core/output/double_bits.hpp"
#include "core/api/error.hpp"
#include "core/output/result_files.hpp"

namespace strand {

namespace {

namespace fs = std::filesystem;

enum VtkCellType : int { kVertex = 1, kPolyLine = 4, kLine = 3, kQuadraticEdge = 21 };

int cell_type(int nodes_per_element) {
  switch (nodes_per_element) {
    case 1: return kVertex;
    case 2: return kLine;
    case 3: return kQuadraticEdge;
    default: return kPolyLine;
  }
}

// Position in strand's element of the k-th VTK cell point: a quadratic edge lists its two
// ends first, then the middle node.
int strand_index(int nodes_per_element, int k) {
  if (nodes_per_element != 3) return k;
  static const int order[3] = {0, 2, 1};
  return order[k];
}

std::string file_stem_of(const std::string& name) {
  std::string stem = name;
  for (char& c : stem)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-') c = '_';
  return stem;
}

std::string frame_number(int frame) {
  char buffer[16];
  std::snprintf(buffer, sizeof buffer, "%06d", frame);
  return buffer;
}

// Writes the shortest decimal that reads back to the same double.
void put(std::ostream& out, double value) {
  char buffer[32];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, value).ptr;
  out.write(buffer, end - buffer);
}

class DataArray {
 public:
  DataArray(std::ostream& out, const std::string& type, const std::string& name, int components) : out_(out) {
    out_ << "        <DataArray type=\"" << type << "\"";
    if (!name.empty()) out_ << " Name=\"" << xml_escaped(name) << "\"";
    if (components > 1) out_ << " NumberOfComponents=\"" << components << "\"";
    out_ << " format=\"ascii\">\n";
  }
  ~DataArray() { out_ << "        </DataArray>\n"; }
  DataArray(const DataArray&) = delete;
  DataArray& operator=(const DataArray&) = delete;

 private:
  std::ostream& out_;
};

}  // namespace

std::string xml_escaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

VtkWriter::VtkWriter(const Model& model, const fs::path& dir)
    : model_(model), dir_(dir) {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec) throw Error(dir_.string() + ": cannot create the folder: " + ec.message());
  for (std::size_t s = 0; s < model.element_sets.size(); ++s) {
    const ElementSet& set = model.element_sets[s];
    SetLayout layout;
    layout.name = set.name;
    layout.file_stem = file_stem_of(set.name);
    layout.set = s;
    std::map<int, int> point_of_node;
    for (int node : set.nodes)
      if (point_of_node.emplace(node, static_cast<int>(layout.points.size())).second) layout.points.push_back(node);
    const std::size_t count = set.elements.size();
    for (std::size_t e = 0; e < count; ++e)
      for (int k = 0; k < set.nodes_per_element; ++k)
        layout.cell_points.push_back(point_of_node.at(set.nodes[e * set.nodes_per_element + strand_index(set.nodes_per_element, k)]));
    // Cell data only when every element of the set has the same results.
    if (count > 0)
      if (const ElementResults* first = element_results(*set.elements[0])) {
        layout.result_names = first->result_names();
        for (std::size_t e = 1; e < count; ++e) {
          const ElementResults* r = element_results(*set.elements[e]);
          if (!r || r->result_names() != layout.result_names) {
            layout.result_names.clear();
            break;
          }
        }
      }
    sets_.push_back(std::move(layout));
  }
}

void VtkWriter::write_frame(System& system, const State& state) {
  system.set_time(state.t);  // the values of prescribed DOFs
  for (std::size_t part = 0; part < sets_.size(); ++part)
    write_set(sets_[part], system, state, dir_ / (sets_[part].file_stem + "_" + frame_number(frame_) + ".vtu"));
  add_entries(state.t);
  write_pvd();
}

// The frame's entries in run.pvd (one per set), and the next frame number.
void VtkWriter::add_entries(double t) {
  for (std::size_t part = 0; part < sets_.size(); ++part)
    entries_.push_back({t, static_cast<int>(part), sets_[part].file_stem + "_" + frame_number(frame_) + ".vtu"});
  frame_times_.push_back(t);
  ++frame_;
}

nlohmann::json VtkWriter::save_frames() const { return {{"times", double_bits(frame_times_)}}; }

void VtkWriter::restore_frames(const nlohmann::json& frames) {
  entries_.clear();
  frame_times_.clear();
  frame_ = 0;
  for (double t : doubles_from_bits(frames.at("times"))) add_entries(t);
  write_pvd();
}

void VtkWriter::write_set(const SetLayout& layout, System& system, const State& state, const fs::path& file) {
  const ElementSet& set = model_.element_sets[layout.set];
  auto value = [&](const Vector& source, int node, const char* dof, int derivative) {
    const std::optional<DofId> d = model_.find_dof(node, dof);
    return d ? system.dof_value(source, *d, derivative) : 0.0;
  };
  std::ofstream out(file);
  if (!out) throw Error(file.string() + ": cannot open for writing");
  const std::size_t cells = set.elements.size();
  out << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
      << "  <UnstructuredGrid>\n"
      << "    <FieldData>\n";
  {
    DataArray a(out, "Float64", "TimeValue", 1);
    put(out, state.t);
    out << '\n';
  }
  out << "    </FieldData>\n"
      << "    <Piece NumberOfPoints=\"" << layout.points.size() << "\" NumberOfCells=\"" << cells << "\">\n"
      << "      <PointData Vectors=\"displacement\" Scalars=\"rotation\">\n";
  auto vector_array = [&](const char* name, const Vector& source, int derivative) {
    DataArray a(out, "Float64", name, 3);
    for (int node : layout.points) {
      put(out, value(source, node, "ux", derivative));
      out << ' ';
      put(out, value(source, node, "uy", derivative));
      out << " 0\n";
    }
  };
  vector_array("displacement", state.d, 0);
  {
    DataArray a(out, "Float64", "rotation", 1);
    for (int node : layout.points) {
      put(out, value(state.d, node, "rz", 0));
      out << '\n';
    }
  }
  vector_array("velocity", state.v, 1);
  out << "      </PointData>\n      <CellData>\n";
  if (!layout.result_names.empty()) {
    // results[e * names + k]: result k of element e.
    const std::size_t names = layout.result_names.size();
    std::vector<double> results(cells * names), local(set.dofs_per_element);
    for (std::size_t e = 0; e < cells; ++e) {
      const auto dofs = set.element_dofs(e);
      for (std::size_t i = 0; i < dofs.size(); ++i) local[i] = system.dof_value(state.d, dofs[i], 0);
      element_results(*set.elements[e])->results(local, std::span<double>(results.data() + e * names, names));
    }
    for (std::size_t k = 0; k < names; ++k) {
      DataArray a(out, "Float64", layout.result_names[k], 1);
      for (std::size_t e = 0; e < cells; ++e) {
        put(out, results[e * names + k]);
        out << '\n';
      }
    }
  }
  out << "      </CellData>\n      <Points>\n";
  {
    DataArray a(out, "Float64", "", 3);
    for (int node : layout.points) {
      const Eigen::Vector2d& x = model_.nodes[node].position;
      put(out, x.x() + value(state.d, node, "ux", 0));
      out << ' ';
      put(out, x.y() + value(state.d, node, "uy", 0));
      out << " 0\n";
    }
  }
  out << "      </Points>\n      <Cells>\n";
  {
    DataArray a(out, "Int64", "connectivity", 1);
    for (std::size_t i = 0; i < layout.cell_points.size(); ++i)
      out << layout.cell_points[i] << ((i + 1) % set.nodes_per_element ? ' ' : '\n');
  }
  {
    DataArray a(out, "Int64", "offsets", 1);
    for (std::size_t e = 1; e <= cells; ++e) out << e * set.nodes_per_element << '\n';
  }
  {
    DataArray a(out, "UInt8", "types", 1);
    for (std::size_t e = 0; e < cells; ++e) out << cell_type(set.nodes_per_element) << '\n';
  }
  out << "      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
  out.flush();
  if (!out) throw Error(file.string() + ": write failed (disk full?)");
}

void VtkWriter::write_pvd() const {
  std::string text =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
      "  <Collection>\n";
  char t[32];
  for (const auto& e : entries_) {
    const auto end = std::to_chars(t, t + sizeof t, e.t).ptr;
    text += "    <DataSet timestep=\"" + std::string(t, end) + "\" group=\"\" part=\"" + std::to_string(e.part) +
            "\" name=\"" + xml_escaped(sets_[e.part].name) + "\" file=\"" + xml_escaped(e.file) + "\"/>\n";
  }
  text += "  </Collection>\n</VTKFile>\n";
  write_file_atomically(dir_ / "run.pvd", text);
}

}  // namespace strand
