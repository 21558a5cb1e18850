// The bad-input corpus: every file in cases/ is a malformed scenario whose first line says
// the message it must produce ("# expect: {file}:LINE:COL key: ..." — a prefix of the
// message; {dir} is the file's folder, where cases/geometry/ holds the geometry files some
// cases read). Each must fail to load with exactly that message, and `strand validate` must
// exit with code 2 and print it — never crash, hang or accept the file.
#include <gtest/gtest.h>
#include <filesystem>

#include "core/assembly/system.hpp"
#include "test_support.hpp"

namespace strand {
namespace {

namespace fs = std::filesystem;
const fs::path kCases = fs::path(STRAND_SOURCE_DIR) / "tests" / "input_errors" / "cases";

std::vector<fs::path> case_files() {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(kCases))
    if (e.path().extension() == ".yaml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

// The expected message prefix, with {file} replaced by the file's path and {dir} by its folder.
std::string expectation(const fs::path& file) {
  const std::string text = test::read_file(file.string());
  const std::string tag = "# expect: ";
  EXPECT_EQ(text.rfind(tag, 0), 0u) << file << " must start with '" << tag << "'";
  std::string expected = text.substr(tag.size(), text.find('\n') - tag.size());
  auto replace = [&](const std::string& placeholder, const std::string& with) {
    for (auto at = expected.find(placeholder); at != std::string::npos; at = expected.find(placeholder, at + with.size()))
      expected.replace(at, placeholder.size(), with);
  };
  replace("{file}", file.string());
  replace("{dir}", file.parent_path().string());
  return expected;
}

std::string load_error(const fs::path& file) {
  try {
    Scenario sc = build_scenario(ScenarioDocument::load_file(file), test::builtin_registry());
    System system(sc.model, sc.run.solver);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error: the file was accepted)";
}

TEST(InputErrors, CorpusHasAtLeastFortyCases) { EXPECT_GE(case_files().size(), 40u); }

TEST(InputErrors, EachCaseFailsWithItsMessage) {
  for (const auto& file : case_files()) {
    const std::string expected = expectation(file);
    const std::string actual = load_error(file);
    EXPECT_EQ(actual.substr(0, expected.size()), expected) << file.filename();
  }
}

TEST(InputErrors, ValidateExitsWithCodeTwoAndTheMessage) {
  for (const auto& file : case_files()) {
    const test::CommandResult r = test::run_strand("validate " + file.string());
    const std::string& out = r.output;
    ASSERT_NE(r.code, -1) << file.filename() << ": killed by a signal";
    EXPECT_EQ(r.code, 2) << file.filename() << ": " << out;
    EXPECT_EQ(out.rfind("error: " + expectation(file), 0), 0u) << file.filename() << ": " << out;
  }
}

}  // namespace
}  // namespace strand
