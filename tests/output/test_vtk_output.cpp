// output.vtk: the .vtu and .pvd files read back with an XML parser and compared with the
// state, recorded independently in probes.csv at the same steps.
#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <functional>

#include "core/api/element_results.hpp"
#include "elements/svq_beam2d/svq_beam2d.hpp"
#include "output_test_support.hpp"

namespace strand {
namespace {

using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;

constexpr int kTwoNodeElements = 4, kThreeNodeElements = 2;
const svq::SvqBeamSection kSection{100.0, 40.0, 1.0, 0.1, 1.0, 1.0};

// Two cantilevers (2- and 3-node elements), clamped at x = 0, pushed up at the tip; every
// node's DOFs recorded as probes at the steps the VTK output writes (every 2 steps of 5, with
// the initial and the last state).
std::string scenario_text() {
  std::string probes;
  for (const char* set : {"beam", "beam3"})
    for (int i = 0; i <= 4; ++i)
      for (const char* dof : {"ux", "uy", "rz"}) {
        const std::string node = std::string(set) + "." + std::to_string(i);
        probes += "    - {node: " + node + ", dof: " + dof + "}\n";
        if (std::string(dof) != "rz") probes += "    - {node: " + node + ", dof: " + dof + ", quantity: velocity}\n";
      }
  return R"(
model:
  element_sets:
    - {name: beam, type: svq_beam2d, line: {from: [0, 0], to: [2, 0], elements: 4}, E: 100, G: 40, A: 1, I: 0.1, rho: 1}
    - {name: beam3, type: svq_beam2d3, line: {from: [0, 1], to: [2, 1], elements: 2}, E: 100, G: 40, A: 1, I: 0.1, rho: 1}
constraints: [{type: fixed, node: beam.start}, {type: fixed, node: beam3.start}]
loads:
  - {type: nodal_force, node: beam.end, dof: uy, value: 5}
  - {type: nodal_force, node: beam3.end, dof: uy, value: 5}
integrator: {type: newmark}
run: {t_end: 0.5, dt: 0.1}
output:
  every: 2
  vtk: {every: 2}
  probes:
)" + probes;
}

XMLElement* child(XMLElement* parent, const char* name) {
  XMLElement* e = parent ? parent->FirstChildElement(name) : nullptr;
  EXPECT_NE(e, nullptr) << "no <" << name << ">";
  return e;
}

// The DataArray called name under parent (the unnamed one when name is empty).
XMLElement* data_array(XMLElement* parent, const std::string& name) {
  for (XMLElement* a = parent->FirstChildElement("DataArray"); a; a = a->NextSiblingElement("DataArray")) {
    const char* n = a->Attribute("Name");
    if ((n ? std::string(n) : std::string()) == name) return a;
  }
  ADD_FAILURE() << "no DataArray '" << name << "'";
  return nullptr;
}

std::vector<double> values(XMLElement* array) {
  EXPECT_STREQ(array->Attribute("format"), "ascii");
  return test::numbers_in(array->GetText() ? array->GetText() : "");
}

struct PvdEntry {
  double t;
  int part;
  std::string file;
};

std::vector<PvdEntry> read_pvd(const std::filesystem::path& file) {
  XMLDocument doc;
  EXPECT_EQ(doc.LoadFile(file.c_str()), tinyxml2::XML_SUCCESS) << file;
  XMLElement* root = doc.RootElement();
  EXPECT_STREQ(root->Attribute("type"), "Collection");
  std::vector<PvdEntry> entries;
  for (XMLElement* d = child(root, "Collection")->FirstChildElement("DataSet"); d; d = d->NextSiblingElement("DataSet"))
    entries.push_back({d->DoubleAttribute("timestep"), d->IntAttribute("part"), d->Attribute("file")});
  return entries;
}

class VtkOutput : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new std::filesystem::path(test::fresh_dir("vtk"));
    const RunReport r = test::run_text(scenario_text(), *dir_);
    ASSERT_TRUE(r.completed) << r.message;
    probes_ = new std::map<std::string, std::vector<double>>(test::read_probes(*dir_ / "probes.csv"));
  }
  static void TearDownTestSuite() {
    std::filesystem::remove_all(*dir_);
    delete dir_;
    delete probes_;
  }
  static double probe(const std::string& name, std::size_t row) { return probes_->at(name).at(row); }

  static std::filesystem::path* dir_;
  static std::map<std::string, std::vector<double>>* probes_;
};
std::filesystem::path* VtkOutput::dir_ = nullptr;
std::map<std::string, std::vector<double>>* VtkOutput::probes_ = nullptr;

TEST_F(VtkOutput, PvdListsEachSetAtTheInitialEverySecondAndTheLastStep) {
  const auto entries = read_pvd(*dir_ / "vtk" / "run.pvd");
  const std::vector<double>& t = probes_->at("t");
  ASSERT_EQ(t.size(), 4u);  // steps 0, 2, 4 and the last, 5
  ASSERT_EQ(entries.size(), 2 * t.size());
  for (std::size_t frame = 0; frame < t.size(); ++frame)
    for (int part = 0; part < 2; ++part) {
      const PvdEntry& e = entries[2 * frame + part];
      EXPECT_EQ(e.t, t[frame]);
      EXPECT_EQ(e.part, part);
      char number[32];
      std::snprintf(number, sizeof number, "%06zu", frame);
      EXPECT_EQ(e.file, std::string(part == 0 ? "beam_" : "beam3_") + number + ".vtu");
      EXPECT_TRUE(std::filesystem::exists(*dir_ / "vtk" / e.file)) << e.file;
    }
}

// Checks one .vtu of a set against the probes of that frame.
void check_points(XMLElement* piece, const std::string& set, double y0, std::size_t row,
                  const std::function<double(const std::string&, std::size_t)>& probe) {
  ASSERT_EQ(piece->IntAttribute("NumberOfPoints"), 5);
  const auto x = values(data_array(child(piece, "Points"), ""));
  XMLElement* point_data = child(piece, "PointData");
  const auto u = values(data_array(point_data, "displacement"));
  const auto rz = values(data_array(point_data, "rotation"));
  const auto v = values(data_array(point_data, "velocity"));
  ASSERT_EQ(x.size(), 15u);
  ASSERT_EQ(u.size(), 15u);
  ASSERT_EQ(rz.size(), 5u);
  ASSERT_EQ(v.size(), 15u);
  for (int i = 0; i <= 4; ++i) {
    const std::string node = set + "." + std::to_string(i);
    const double ux = probe(node + ".ux", row), uy = probe(node + ".uy", row);
    EXPECT_EQ(x[3 * i], 0.5 * i + ux) << node;  // reference x = 2 i / 4, exact
    EXPECT_EQ(x[3 * i + 1], y0 + uy) << node;
    EXPECT_EQ(x[3 * i + 2], 0.0);
    EXPECT_EQ(u[3 * i], ux);
    EXPECT_EQ(u[3 * i + 1], uy);
    EXPECT_EQ(u[3 * i + 2], 0.0);
    EXPECT_EQ(rz[i], probe(node + ".rz", row));
    EXPECT_EQ(v[3 * i], probe(node + ".ux.v", row));
    EXPECT_EQ(v[3 * i + 1], probe(node + ".uy.v", row));
  }
}

std::vector<double> local_vector(const std::string& set, std::initializer_list<int> nodes, std::size_t row,
                                 const std::function<double(const std::string&, std::size_t)>& probe) {
  std::vector<double> d;
  for (int i : nodes)
    for (const char* dof : {".ux", ".uy", ".rz"}) d.push_back(probe(set + "." + std::to_string(i) + dof, row));
  return d;
}

TEST_F(VtkOutput, TwoNodeBeamPointsCellsAndSectionForcesEqualTheState) {
  const auto entries = read_pvd(*dir_ / "vtk" / "run.pvd");
  for (std::size_t row = 0; row < 4; ++row) {
    XMLDocument doc;
    ASSERT_EQ(doc.LoadFile((*dir_ / "vtk" / entries[2 * row].file).c_str()), tinyxml2::XML_SUCCESS);
    XMLElement* grid = child(doc.RootElement(), "UnstructuredGrid");
    EXPECT_STREQ(doc.RootElement()->Attribute("type"), "UnstructuredGrid");
    EXPECT_EQ(values(data_array(child(grid, "FieldData"), "TimeValue")), std::vector<double>{probe("t", row)});
    XMLElement* piece = child(grid, "Piece");
    check_points(piece, "beam", 0.0, row, probe);
    ASSERT_EQ(piece->IntAttribute("NumberOfCells"), kTwoNodeElements);
    XMLElement* cells = child(piece, "Cells");
    EXPECT_EQ(values(data_array(cells, "connectivity")), (std::vector<double>{0, 1, 1, 2, 2, 3, 3, 4}));
    EXPECT_EQ(values(data_array(cells, "offsets")), (std::vector<double>{2, 4, 6, 8}));
    EXPECT_EQ(values(data_array(cells, "types")), (std::vector<double>{3, 3, 3, 3}));  // VTK_LINE
    XMLElement* cell_data = child(piece, "CellData");
    const auto N = values(data_array(cell_data, "N")), V = values(data_array(cell_data, "V")),
               M = values(data_array(cell_data, "M"));
    for (int e = 0; e < kTwoNodeElements; ++e) {
      const svq::SvqBeam2d element(kSection, svq::MassKind::consistent, {0.5 * e, 0.0}, {0.5 * (e + 1), 0.0});
      const auto d = local_vector("beam", {e, e + 1}, row, probe);
      const svq::SectionResultants r = element.section_resultants(d);
      EXPECT_DOUBLE_EQ(N.at(e), r.N) << "element " << e << " row " << row;
      EXPECT_DOUBLE_EQ(V.at(e), r.V);
      EXPECT_DOUBLE_EQ(M.at(e), r.M);
    }
    if (row > 0) {
      EXPECT_NE(M.at(0), 0.0);  // the load bends the beam: the check is not vacuous
    }
  }
}

TEST_F(VtkOutput, ThreeNodeBeamIsQuadraticEdgesWithGaussPointForces) {
  const auto entries = read_pvd(*dir_ / "vtk" / "run.pvd");
  const std::size_t row = 3;
  XMLDocument doc;
  ASSERT_EQ(doc.LoadFile((*dir_ / "vtk" / entries[2 * row + 1].file).c_str()), tinyxml2::XML_SUCCESS);
  XMLElement* piece = child(child(doc.RootElement(), "UnstructuredGrid"), "Piece");
  check_points(piece, "beam3", 1.0, row, probe);
  XMLElement* cells = child(piece, "Cells");
  // VTK's quadratic edge lists both ends, then the middle.
  EXPECT_EQ(values(data_array(cells, "connectivity")), (std::vector<double>{0, 2, 1, 2, 4, 3}));
  EXPECT_EQ(values(data_array(cells, "offsets")), (std::vector<double>{3, 6}));
  EXPECT_EQ(values(data_array(cells, "types")), (std::vector<double>{21, 21}));  // VTK_QUADRATIC_EDGE
  XMLElement* cell_data = child(piece, "CellData");
  for (int e = 0; e < kThreeNodeElements; ++e) {
    const svq::SvqBeam2d3 element(kSection, svq::MassKind::consistent, {1.0 * e, 1.0}, {1.0 * (e + 1), 1.0});
    const auto r = element.section_resultants(local_vector("beam3", {2 * e, 2 * e + 1, 2 * e + 2}, row, probe));
    for (int g = 0; g < 2; ++g) {
      const std::string suffix = "_gauss" + std::to_string(g + 1);
      EXPECT_DOUBLE_EQ(values(data_array(cell_data, "N" + suffix)).at(e), r[g].N);
      EXPECT_DOUBLE_EQ(values(data_array(cell_data, "V" + suffix)).at(e), r[g].V);
      EXPECT_DOUBLE_EQ(values(data_array(cell_data, "M" + suffix)).at(e), r[g].M);
    }
    EXPECT_DOUBLE_EQ(values(data_array(cell_data, "M")).at(e), 0.5 * (r[0].M + r[1].M));
  }
}

TEST(ElementResultsInterface, IsFoundOnElementsMadeByThePlugin) {
  Scenario sc = test::scenario_from_text(scenario_text());
  for (const auto& set : sc.model.element_sets) {
    const ElementResults* r = element_results(*set.elements[0]);
    ASSERT_NE(r, nullptr) << set.type;
    EXPECT_EQ(r->result_names().front(), "N");
    EXPECT_EQ(r->result_names().size(), set.type == "svq_beam2d" ? 3u : 9u);
  }
}

TEST(VtkOutputTimes, WritesTheFirstStateAtOrAfterEachTime) {
  const auto dir = test::fresh_dir("vtk_times");
  std::string text = scenario_text();
  text.replace(text.find("vtk: {every: 2}"), 15, "vtk: {times: [0.25, 0.3, 0.31]}");
  ASSERT_TRUE(test::run_text(text, dir).completed);
  const auto entries = read_pvd(dir / "vtk" / "run.pvd");
  ASSERT_EQ(entries.size(), 4u);  // t = 0.3 (for 0.25 and 0.3), t = 0.4 (for 0.31); two sets each
  EXPECT_NEAR(entries[0].t, 0.3, 1e-12);
  EXPECT_NEAR(entries[2].t, 0.4, 1e-12);
  std::filesystem::remove_all(dir);
}

TEST(VtkOutputSchema, EveryAndTimesAreExclusive) {
  std::string text = scenario_text();
  text.replace(text.find("vtk: {every: 2}"), 15, "vtk: {every: 2, times: [0.1]}");
  EXPECT_NE(test::scenario_error(text).find("output.vtk.times: give every or times, not both"), std::string::npos)
      << test::scenario_error(text);
}

}  // namespace
}  // namespace strand
