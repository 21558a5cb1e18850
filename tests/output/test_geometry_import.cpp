// Element sets meshed from geometry files (geometry: {file, group, element_size}): nodes,
// names, shared corners, named points, formats, and the errors for bad files.
#include <gtest/gtest.h>

#include "output_test_support.hpp"

namespace strand {
namespace {

namespace fs = std::filesystem;

const char* kFrameObj = R"(# L frame: a column and a girder, a named base and tip
v 0 0 0
v 0 3 0
v 4 3 0
o column
l 1 2
o girder
l 2 3
o base
p 1
o tip
p 3
)";

const char* kBeam = "type: svq_beam2d, E: 100, G: 40, A: 1, I: 0.1, rho: 1";

class GeometryImport : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::fresh_dir("import"); }
  void TearDown() override { fs::remove_all(dir_); }

  std::string file(const std::string& name, const std::string& text) {
    test::write_text(dir_ / name, text);
    return (dir_ / name).string();
  }
  // A scenario with the given element sets (YAML list items) and nothing else to do.
  static std::string scenario(const std::string& sets) {
    return "model:\n  element_sets:\n" + sets + "integrator: {type: newmark}\nrun: {t_end: 1, dt: 0.1}\n";
  }
  static Eigen::Vector2d at(const Scenario& sc, const std::string& node) {
    const auto n = sc.model.find_node(node);
    EXPECT_TRUE(n) << "no node " << node;
    return n ? sc.model.nodes[*n].position : Eigen::Vector2d(NAN, NAN);
  }
  static int index(const Scenario& sc, const std::string& node) { return sc.model.find_node(node).value_or(-1); }

  fs::path dir_;
};

TEST_F(GeometryImport, EverySegmentGetsElementsOfAtMostTheSizeAndCornersAreNodes) {
  const std::string obj = file("l.obj", "v 0 0 0\nv 0 3 0\nv 4 3 0\no frame\nl 1 2 3\n");
  const Scenario sc = test::scenario_from_text(scenario(
      "    - {name: frame, " + std::string(kBeam) + ", geometry: {file: " + obj + ", element_size: 1.1}}\n"));
  const ElementSet& set = sc.model.element_sets.at(0);
  ASSERT_EQ(set.elements.size(), 3u + 4u);  // ceil(3 / 1.1) and ceil(4 / 1.1)
  ASSERT_EQ(sc.model.nodes.size(), 8u);
  for (int i = 0; i <= 3; ++i) EXPECT_TRUE(at(sc, "frame." + std::to_string(i)).isApprox(Eigen::Vector2d(0, i)));
  for (int i = 4; i <= 7; ++i) EXPECT_TRUE(at(sc, "frame." + std::to_string(i)).isApprox(Eigen::Vector2d(i - 3, 3)));
  EXPECT_EQ(at(sc, "frame.3"), Eigen::Vector2d(0, 3));  // the corner, exactly
  EXPECT_EQ(index(sc, "frame.start"), index(sc, "frame.0"));
  EXPECT_EQ(index(sc, "frame.end"), index(sc, "frame.7"));
  const std::vector<int> chain = {0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5, 6, 6, 7};
  for (std::size_t k = 0; k < chain.size(); ++k)
    EXPECT_EQ(set.nodes[k], index(sc, "frame." + std::to_string(chain[k])));
}

TEST_F(GeometryImport, TwoGroupsShareTheirCornerAndNamedPointsNameNodes) {
  const std::string obj = file("frame.obj", kFrameObj);
  const Scenario sc = test::scenario_from_text(scenario(
      "    - {name: column, " + std::string(kBeam) + ", geometry: {file: " + obj + ", group: column, element_size: 1}}\n" +
      "    - {name: girder, " + std::string(kBeam) + ", geometry: {file: " + obj + ", group: girder, element_size: 1}}\n"));
  EXPECT_EQ(sc.model.nodes.size(), 4u + 4u);  // column.0..3, girder.1..4 (girder.0 is column.3)
  EXPECT_EQ(index(sc, "girder.0"), index(sc, "column.3"));
  EXPECT_EQ(index(sc, "girder.start"), index(sc, "column.end"));
  EXPECT_EQ(index(sc, "base"), index(sc, "column.0"));
  EXPECT_EQ(index(sc, "tip"), index(sc, "girder.4"));
  EXPECT_EQ(at(sc, "tip"), Eigen::Vector2d(4, 3));
}

TEST_F(GeometryImport, JoinFalseKeepsTheSetsApart) {
  const std::string obj = file("frame.obj", kFrameObj);
  const Scenario sc = test::scenario_from_text(scenario(
      "    - {name: column, " + std::string(kBeam) + ", geometry: {file: " + obj + ", group: column, element_size: 1}}\n" +
      "    - {name: girder, " + std::string(kBeam) + ", geometry: {file: " + obj +
      ", group: girder, element_size: 1, join: false}}\n"));
  EXPECT_EQ(sc.model.nodes.size(), 4u + 5u);
  EXPECT_NE(index(sc, "girder.0"), index(sc, "column.3"));
  EXPECT_EQ(at(sc, "girder.0"), at(sc, "column.3"));
}

TEST_F(GeometryImport, ThreeNodeElementsGetTheirMiddleNodes) {
  const std::string obj = file("frame.obj", kFrameObj);
  const Scenario sc = test::scenario_from_text(scenario(
      "    - {name: column, type: svq_beam2d3, E: 100, G: 40, A: 1, I: 0.1, rho: 1, geometry: {file: " + obj +
      ", group: column, element_size: 1.5}}\n"));
  const ElementSet& set = sc.model.element_sets.at(0);
  ASSERT_EQ(set.elements.size(), 2u);
  ASSERT_EQ(sc.model.nodes.size(), 5u);
  for (int i = 0; i <= 4; ++i) EXPECT_TRUE(at(sc, "column." + std::to_string(i)).isApprox(Eigen::Vector2d(0, 0.75 * i)));
}

TEST_F(GeometryImport, CoordinatesAreTheDecimalsWrittenInTheFile) {
  // assimp reads single precision; 0.1 in the file must still be 0.1.
  const std::string obj = file("short.obj", "v 0.1 0.3 0\nv 0.7 0.3 0\nl 1 2\n");
  const Scenario sc = test::scenario_from_text(scenario(
      "    - {name: b, " + std::string(kBeam) + ", geometry: {file: " + obj + ", element_size: 1}}\n"));
  EXPECT_EQ(at(sc, "b.start"), Eigen::Vector2d(0.1, 0.3));
  EXPECT_EQ(at(sc, "b.end"), Eigen::Vector2d(0.7, 0.3));
}

TEST_F(GeometryImport, PlaneAndScaleMapFileCoordinatesToTheModel) {
  // A column drawn along z in millimetres.
  const std::string obj = file("mm.obj", "v 0 5 0\nv 0 5 2000\nl 1 2\n");
  const Scenario sc = test::scenario_from_text(scenario(
      "    - {name: c, " + std::string(kBeam) + ", geometry: {file: " + obj +
      ", element_size: 0.5, plane: xz, scale: 0.001}}\n"));
  EXPECT_EQ(sc.model.element_sets.at(0).elements.size(), 4u);
  EXPECT_EQ(at(sc, "c.end"), Eigen::Vector2d(0, 2));
}

// A glTF 2 file with one LINE_STRIP primitive (0,0) → (0,3) → (4,3), its node translated by
// (1, 0, 0): the node's transform applies.
std::string gltf_line_strip() {
  const float points[] = {0, 0, 0, 0, 3, 0, 4, 3, 0};
  const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto* bytes = reinterpret_cast<const unsigned char*>(points);
  const std::size_t size = sizeof points;
  std::string b64;
  for (std::size_t i = 0; i < size; i += 3) {
    const unsigned v = bytes[i] << 16 | (i + 1 < size ? bytes[i + 1] << 8 : 0) | (i + 2 < size ? bytes[i + 2] : 0);
    b64 += digits[v >> 18 & 63];
    b64 += digits[v >> 12 & 63];
    b64 += i + 1 < size ? digits[v >> 6 & 63] : '=';
    b64 += i + 2 < size ? digits[v & 63] : '=';
  }
  return R"({"asset": {"version": "2.0"},
 "buffers": [{"byteLength": 36, "uri": "data:application/octet-stream;base64,)" + b64 + R"("}],
 "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36}],
 "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [4, 3, 0]}],
 "meshes": [{"name": "frame_mesh", "primitives": [{"attributes": {"POSITION": 0}, "mode": 3}]}],
 "nodes": [{"name": "frame", "mesh": 0, "translation": [1, 0, 0]}],
 "scenes": [{"nodes": [0]}], "scene": 0})";
}

TEST_F(GeometryImport, GltfLineStripWithANodeTransform) {
  const std::string gltf = file("frame.gltf", gltf_line_strip());
  const Scenario sc = test::scenario_from_text(scenario(
      "    - {name: f, " + std::string(kBeam) + ", geometry: {file: " + gltf + ", group: frame, element_size: 1}}\n"));
  EXPECT_EQ(sc.model.element_sets.at(0).elements.size(), 7u);
  EXPECT_EQ(at(sc, "f.start"), Eigen::Vector2d(1, 0));
  EXPECT_EQ(at(sc, "f.3"), Eigen::Vector2d(1, 3));
  EXPECT_EQ(at(sc, "f.end"), Eigen::Vector2d(5, 3));
}

TEST_F(GeometryImport, FileIsRelativeToTheScenarioFile) {
  file("frame.obj", kFrameObj);
  test::write_text(dir_ / "frame.yaml",
                   scenario("    - {name: column, " + std::string(kBeam) +
                            ", geometry: {file: frame.obj, group: column, element_size: 1}}\n"));
  const Scenario sc = build_scenario(ScenarioDocument::load_file(dir_ / "frame.yaml"), test::builtin_registry());
  EXPECT_EQ(sc.model.element_sets.at(0).elements.size(), 3u);
}

// The message of building a single set from `geometry` (a YAML map's inside).
std::string error_of(const std::string& geometry) {
  return test::scenario_error("model:\n  element_sets:\n    - {name: b, " + std::string(kBeam) + ", geometry: {" +
                              geometry + "}}\nintegrator: {type: newmark}\nrun: {t_end: 1, dt: 0.1}\n");
}

#define EXPECT_CONTAINS(text, part) EXPECT_NE((text).find(part), std::string::npos) << (text)

TEST_F(GeometryImport, UnknownGroupListsTheGroupsFound) {
  const std::string obj = file("frame.obj", kFrameObj);
  const std::string e = error_of("file: " + obj + ", group: beam3, element_size: 1");
  EXPECT_CONTAINS(e, "test.yaml:");
  EXPECT_CONTAINS(e, "model.element_sets[0].geometry.group: " + obj +
                         " has no group 'beam3' with line primitives; groups with lines: column, girder");
}

TEST_F(GeometryImport, GroupIsNeededWhenTheFileHasSeveral) {
  const std::string obj = file("frame.obj", kFrameObj);
  EXPECT_CONTAINS(error_of("file: " + obj + ", element_size: 1"),
                  obj + " has 2 groups with lines (column, girder): name one with group:");
}

TEST_F(GeometryImport, FileWithoutLinesSaysSo) {
  const std::string obj = file("plate.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\no plate\nf 1 2 3\n");
  EXPECT_CONTAINS(error_of("file: " + obj + ", element_size: 1"),
                  "geometry.file: " + obj + ": no line primitives (only surfaces, in the groups: plate)");
}

TEST_F(GeometryImport, UnreadableFilesGiveAssimpsMessage) {
  EXPECT_CONTAINS(error_of("file: " + (dir_ / "missing.obj").string() + ", element_size: 1"),
                  (dir_ / "missing.obj").string() + ": cannot read the geometry file: Unable to open file");
  const std::string broken = file("broken.gltf", "{\"asset\": ");
  EXPECT_CONTAINS(error_of("file: " + broken + ", element_size: 1"), broken + ": cannot read the geometry file: ");
}

// The extension picks the reader; assimp never guesses another from the content.
TEST_F(GeometryImport, OnlyObjAndGltfAreRead) {
  const std::string unknown = file("frame.xyz123", "nothing");
  EXPECT_CONTAINS(error_of("file: " + unknown + ", element_size: 1"),
                  unknown + ": the centerline file must be OBJ (.obj) or glTF 2 (.gltf, .glb), not '.xyz123'");
  const std::string obj_in_gltf = file("frame.gltf", kFrameObj);  // assimp would guess OBJ
  EXPECT_CONTAINS(error_of("file: " + obj_in_gltf + ", element_size: 1"),
                  obj_in_gltf + ": cannot read the geometry file: ");
  const std::string upper = file("FRAME.OBJ", kFrameObj);
  const Scenario sc = test::scenario_from_text(scenario("    - {name: c, " + std::string(kBeam) + ", geometry: {file: " +
                                                        upper + ", group: column, element_size: 1}}\n"));
  EXPECT_EQ(sc.model.element_sets.at(0).elements.size(), 3u);
}

TEST_F(GeometryImport, AGroupOutOfThePlaneIsAnError) {
  const std::string obj = file("skew.obj", "v 0 0 0\nv 1 0 1\nl 1 2\n");
  EXPECT_CONTAINS(error_of("file: " + obj + ", element_size: 1"),
                  "geometry.plane: " + obj + ": group 'defaultobject' does not lie in a plane parallel to xy");
}

TEST_F(GeometryImport, LineGeometryAndConnectivityAreExclusive) {
  const std::string obj = file("frame.obj", kFrameObj);
  const std::string e = test::scenario_error(
      "model:\n  element_sets:\n    - {name: b, " + std::string(kBeam) + ", line: {from: [0, 0], to: [1, 0], elements: 1}, " +
      "geometry: {file: " + obj + ", group: column, element_size: 1}}\nintegrator: {type: newmark}\nrun: {t_end: 1, dt: 0.1}\n");
  EXPECT_CONTAINS(e, "model.element_sets[0]: give exactly one of 'line', 'geometry' and 'connectivity'");
}

// Files the glTF fuzzer found on which assimp asks for tens of gigabytes, and files on which
// its glTF reader crashes (docs/security.md). assimp reads in a child process with a memory
// budget: both are "cannot read the geometry file" with exit code 2, never strand's crash.
class HostileGeometry : public GeometryImport {
 protected:
  // strand validate on a scenario whose set reads `file`: the exit code and the output.
  test::CommandResult validate(const std::string& file) {
    test::write_text(dir_ / "s.yaml",
                     scenario("    - {name: b, " + std::string(kBeam) + ", geometry: {file: " + file + ", element_size: 1}}\n"));
    return test::run_shell(std::string(STRAND_EXECUTABLE) + " validate " + (dir_ / "s.yaml").string());
  }
  static std::vector<std::string> inputs(const std::string& folder) {
    std::vector<std::string> files;
    for (const auto& e : fs::directory_iterator(fs::path(STRAND_SOURCE_DIR) / "tests" / "fuzz" / folder))
      files.push_back(e.path().string());
    return files;
  }
};

TEST_F(HostileGeometry, AssimpsHugeAllocationsAreAReadError) {
  const auto files = inputs("assimp-oom");
  EXPECT_GE(files.size(), 1u);
  for (const std::string& gltf : files) {
    const test::CommandResult r = validate(gltf);
    EXPECT_EQ(r.code, 2) << gltf << ": " << r.output;
    // std::bad_alloc beyond the budget; below it, assimp finds the file shorter than it says
    // ("GLTF: Could not read the file contents"); under AddressSanitizer a failed allocation
    // ends the child ("assimp's reader stopped with exit code 1").
    EXPECT_CONTAINS(r.output, gltf + ": cannot read the geometry file: ");
  }
}

TEST_F(HostileGeometry, AssimpsCrashesAreAReadError) {
  const auto files = inputs("assimp-crash");
  EXPECT_GE(files.size(), 1u);
  for (const std::string& gltf : files) {
    const test::CommandResult r = validate(gltf);
    EXPECT_EQ(r.code, 2) << gltf << ": " << r.output;
    EXPECT_CONTAINS(r.output, gltf + ": cannot read the geometry file: assimp's reader stopped");
    EXPECT_CONTAINS(r.output, "(a malformed file; see docs/security.md)");
  }
}

}  // namespace
}  // namespace strand
